#include "typeset/plain_text.h"

#include "typeset/math_style.h"
#include "typeset/tex_parser.h"

#include <QHash>

namespace crashspeed::typeset {
namespace {

QHash<QChar, QChar> charMap(const QString& from, const QString& to) {
    QHash<QChar, QChar> map;
    for (qsizetype i = 0; i < from.size() && i < to.size(); ++i) {
        map.insert(from.at(i), to.at(i));
    }
    return map;
}

// The characters with a Unicode subscript or superscript form.
const QHash<QChar, QChar>& subscriptChars() {
    static const QHash<QChar, QChar> map = charMap(QStringLiteral("0123456789+−=()aehijklmnoprstuvxβγρφχ"),
                                                   QStringLiteral("₀₁₂₃₄₅₆₇₈₉₊₋₌₍₎ₐₑₕᵢⱼₖₗₘₙₒₚᵣₛₜᵤᵥₓᵦᵧᵨᵩᵪ"));
    return map;
}

const QHash<QChar, QChar>& superscriptChars() {
    static const QHash<QChar, QChar> map =
        charMap(QStringLiteral("0123456789+−=()ni"), QStringLiteral("⁰¹²³⁴⁵⁶⁷⁸⁹⁺⁻⁼⁽⁾ⁿⁱ"));
    return map;
}

class PlainWriter {
public:
    explicit PlainWriter(const TexTree& tree) : tree_(tree) {}

    QString node(int id, bool script) const {
        const Node& n = tree_.node(id);
        switch (n.kind) {
        case NodeKind::sequence: return sequence(id, script);
        case NodeKind::symbol:
        case NodeKind::function:
        case NodeKind::text: return n.text;
        case NodeKind::space: return QStringLiteral(" ");
        case NodeKind::fraction:
            return wrapped(n.children[0], script) + QLatin1Char('/') + wrapped(n.children[1], script);
        case NodeKind::radical: return QStringLiteral("√") + wrapped(n.children[0], script);
        case NodeKind::fenced: return n.text.at(0) + node(n.children[0], script) + n.text.at(1);
        case NodeKind::scripts: {
            QString text = node(n.children[0], script);
            if (n.children[1] >= 0) {
                text += scriptText(n.children[1], subscriptChars(), QLatin1Char('_'));
            }
            if (n.children[2] >= 0) {
                text += scriptText(n.children[2], superscriptChars(), QLatin1Char('^'));
            }
            return text;
        }
        }
        return {};
    }

private:
    // Atoms with a space wherever TeX puts one (not the thin space between
    // digits and a letter, which TeX does not put either).
    QString sequence(int id, bool script) const {
        const Node& seq = tree_.node(id);
        const std::vector<AtomClass> classes = listClasses(tree_, id);
        QString text;
        int previous = -1;
        for (std::size_t i = 0; i < seq.children.size(); ++i) {
            const int child = seq.children[i];
            const bool glue = tree_.node(child).kind == NodeKind::space;
            if (!glue && previous >= 0 &&
                spaceBetween(classes[static_cast<std::size_t>(previous)], classes[i], script ? Style::script : Style::text) > 0) {
                text += QLatin1Char(' ');
            }
            text += node(child, script);
            if (!glue) {
                previous = static_cast<int>(i);
            }
        }
        return text.simplified();
    }

    // A single atom (a letter, a number, a scripted letter) as it is, anything
    // else in parentheses.
    bool isSingleAtom(int id) const {
        const Node* n = &tree_.node(id);
        while (n->kind == NodeKind::sequence && n->children.size() == 1) {
            n = &tree_.node(n->children[0]);
        }
        if (n->kind == NodeKind::scripts) {
            n = &tree_.node(n->children[0]);
        }
        return n->kind == NodeKind::symbol || n->kind == NodeKind::fenced;
    }

    QString wrapped(int id, bool script) const {
        const QString text = node(id, script);
        return isSingleAtom(id) ? text : QLatin1Char('(') + text + QLatin1Char(')');
    }

    QString scriptText(int id, const QHash<QChar, QChar>& map, QChar mark) const {
        const QString text = node(id, true);
        QString mapped;
        for (const QChar c : text) {
            const auto it = map.constFind(c);
            if (it == map.constEnd()) {
                mapped.clear();
                break;
            }
            mapped += *it;
        }
        if (!mapped.isEmpty()) {
            return mapped;
        }
        return mark + (text.contains(QLatin1Char(' ')) ? QLatin1Char('(') + text + QLatin1Char(')') : text);
    }

    const TexTree& tree_;
};

} // namespace

QString plainText(const TexTree& tree) {
    if (tree.root < 0) {
        return {};
    }
    return PlainWriter(tree).node(tree.root, false);
}

QString texToPlainText(const QString& tex) {
    const ParseResult parsed = parseTex(tex);
    return parsed.ok() ? plainText(parsed.tree) : tex;
}

} // namespace crashspeed::typeset
