#include "typeset/tex_parser.h"

#include <QHash>

#include <utility>

namespace crashspeed::typeset {
namespace {

// Thrown inside the parser only: parseTex catches it and returns the error.
struct Failure {
    ParseError error;
};

struct SymbolCommand {
    QString text;
    AtomClass atom = AtomClass::ord;
    bool italic = false;
};

// The commands that stand for one symbol. Lowercase Greek is italic, as
// TeX sets it; capital Greek is upright (The TeXbook, ch. 16).
const QHash<QString, SymbolCommand>& symbolCommands() {
    static const QHash<QString, SymbolCommand> commands = [] {
        QHash<QString, SymbolCommand> c;
        const auto greek = [&c](const char* name, char16_t letter) {
            c.insert(QLatin1String(name), {QString(QChar(letter)), AtomClass::ord, true});
        };
        greek("alpha", u'α');
        greek("beta", u'β');
        greek("gamma", u'γ');
        greek("delta", u'δ');
        greek("eta", u'η');
        greek("theta", u'θ');
        greek("lambda", u'λ');
        greek("mu", u'μ');
        greek("pi", u'π');
        greek("rho", u'ρ');
        greek("sigma", u'σ');
        greek("tau", u'τ');
        greek("varphi", u'φ');
        greek("phi", u'ϕ');
        greek("omega", u'ω');
        c.insert(QStringLiteral("Delta"), {QStringLiteral("Δ"), AtomClass::ord, false});
        c.insert(QStringLiteral("cdot"), {QStringLiteral("·"), AtomClass::bin, false});
        c.insert(QStringLiteral("times"), {QStringLiteral("×"), AtomClass::bin, false});
        c.insert(QStringLiteral("pm"), {QStringLiteral("±"), AtomClass::bin, false});
        c.insert(QStringLiteral("mp"), {QStringLiteral("∓"), AtomClass::bin, false});
        c.insert(QStringLiteral("le"), {QStringLiteral("≤"), AtomClass::rel, false});
        c.insert(QStringLiteral("ge"), {QStringLiteral("≥"), AtomClass::rel, false});
        c.insert(QStringLiteral("approx"), {QStringLiteral("≈"), AtomClass::rel, false});
        return c;
    }();
    return commands;
}

bool isFunctionName(const QString& name) {
    static const QStringList names{
        QStringLiteral("sin"), QStringLiteral("cos"), QStringLiteral("tan"), QStringLiteral("arcsin"),
        QStringLiteral("arccos"), QStringLiteral("arctan"), QStringLiteral("ln"), QStringLiteral("exp"),
        QStringLiteral("min"), QStringLiteral("max")};
    return names.contains(name);
}

bool isLatinLetter(QChar c) {
    return (c >= QLatin1Char('a') && c <= QLatin1Char('z')) || (c >= QLatin1Char('A') && c <= QLatin1Char('Z'));
}

bool isNumberChar(QChar c) { return c.isDigit() && c.unicode() < 128; }

// The single characters of the subset that are not letters or digits.
std::optional<SymbolCommand> operatorChar(QChar c) {
    switch (c.unicode()) {
    case '+': return SymbolCommand{QStringLiteral("+"), AtomClass::bin};
    case '-': return SymbolCommand{QStringLiteral("−"), AtomClass::bin};  // a real minus sign
    case '=': return SymbolCommand{QStringLiteral("="), AtomClass::rel};
    case '<': return SymbolCommand{QStringLiteral("<"), AtomClass::rel};
    case '>': return SymbolCommand{QStringLiteral(">"), AtomClass::rel};
    case ',': return SymbolCommand{QStringLiteral(","), AtomClass::punct};
    case ';': return SymbolCommand{QStringLiteral(";"), AtomClass::punct};
    case '/': return SymbolCommand{QStringLiteral("/"), AtomClass::ord};
    case '(': return SymbolCommand{QStringLiteral("("), AtomClass::open};
    case '[': return SymbolCommand{QStringLiteral("["), AtomClass::open};
    case ')': return SymbolCommand{QStringLiteral(")"), AtomClass::close};
    case ']': return SymbolCommand{QStringLiteral("]"), AtomClass::close};
    case u'～': return SymbolCommand{QStringLiteral("～"), AtomClass::ord};  // a range in Chinese: 41.9～43.5
    default: return std::nullopt;
    }
}

enum class Stop { end, brace, right };

class Parser {
public:
    explicit Parser(const QString& tex) : tex_(tex) {}

    TexTree run() {
        tree_.root = parseSequence(Stop::end, 0, false);
        return std::move(tree_);
    }

private:
    [[noreturn]] void fail(int position, const QString& message) const { throw Failure{{position, message}}; }

    bool atEnd() const { return pos_ >= tex_.size(); }
    QChar peek() const { return atEnd() ? QChar() : tex_.at(pos_); }

    void skipSpaces() {
        while (!atEnd() && peek().isSpace()) {
            ++pos_;
        }
    }

    int add(Node node) {
        tree_.nodes.push_back(std::move(node));
        return static_cast<int>(tree_.nodes.size()) - 1;
    }

    int addSymbol(const SymbolCommand& s, bool upright, int position) {
        Node node{NodeKind::symbol, s.atom, s.text, s.italic && !upright};
        node.position = position;
        return add(std::move(node));
    }

    // Atoms up to the end of the input, a closing brace or \right (not
    // consumed), as a sequence node.
    int parseSequence(Stop stop, int depth, bool upright) {
        if (depth > kMaxTexNesting) {
            fail(pos_, QStringLiteral("the formula is nested too deeply"));
        }
        Node sequence{NodeKind::sequence};
        sequence.position = pos_;
        std::vector<int> atoms;
        for (;;) {
            skipSpaces();
            if (atEnd()) {
                if (stop == Stop::brace) {
                    fail(pos_, QStringLiteral("missing }"));
                }
                if (stop == Stop::right) {
                    fail(pos_, QStringLiteral("\\left without \\right"));
                }
                break;
            }
            if (peek() == QLatin1Char('}')) {
                if (stop != Stop::brace) {
                    fail(pos_, QStringLiteral("} without {"));
                }
                break;
            }
            if (tex_.mid(pos_, 6) == QLatin1String("\\right") && !(pos_ + 6 < tex_.size() && isLatinLetter(tex_.at(pos_ + 6)))) {
                if (stop != Stop::right) {
                    fail(pos_, QStringLiteral("\\right without \\left"));
                }
                break;
            }
            atoms.push_back(parseAtomWithScripts(depth, upright));
        }
        sequence.children = std::move(atoms);
        return add(std::move(sequence));
    }

    int parseAtomWithScripts(int depth, bool upright) {
        const QChar c = peek();
        if (c == QLatin1Char('_') || c == QLatin1Char('^')) {
            fail(pos_, QStringLiteral("%1 needs something before it").arg(c));
        }
        const int base = parseNucleus(depth, upright);
        int sub = -1;
        int sup = -1;
        const int start = tree_.node(base).position;
        for (;;) {
            skipSpaces();
            const QChar s = peek();
            if (s != QLatin1Char('_') && s != QLatin1Char('^')) {
                break;
            }
            int& slot = s == QLatin1Char('_') ? sub : sup;
            if (slot >= 0) {
                fail(pos_, s == QLatin1Char('_') ? QStringLiteral("double subscript")
                                                                   : QStringLiteral("double superscript"));
            }
            ++pos_;
            slot = parseScriptArgument(depth + 1, upright);
        }
        if (sub < 0 && sup < 0) {
            return base;
        }
        Node scripts{NodeKind::scripts};
        scripts.position = start;
        scripts.children = {base, sub, sup};
        return add(std::move(scripts));
    }

    // After _ or ^: a {group}, one letter or digit, or one symbol command.
    int parseScriptArgument(int depth, bool upright) {
        skipSpaces();
        const int start = pos_;
        const QChar c = peek();
        if (c == QLatin1Char('{')) {
            return parseGroup(depth, upright);
        }
        if (isLatinLetter(c) || isNumberChar(c)) {
            ++pos_;
            return addSymbol({QString(c), AtomClass::ord, isLatinLetter(c)}, upright, start);
        }
        if (c == QLatin1Char('\\')) {
            ++pos_;
            const QString name = readCommandName();
            if (const auto it = symbolCommands().constFind(name); it != symbolCommands().constEnd()) {
                return addSymbol(*it, upright, start);
            }
            fail(start, QStringLiteral("a script other than one letter, digit or symbol needs braces"));
        }
        fail(start, atEnd() ? QStringLiteral("a script is missing at the end") : QStringLiteral("a script is missing"));
    }

    // {..} as a sequence node; the braces consumed.
    int parseGroup(int depth, bool upright) {
        skipSpaces();
        if (peek() != QLatin1Char('{')) {
            fail(pos_, QStringLiteral("{ expected"));
        }
        const int open = pos_;
        ++pos_;
        const int group = parseSequence(Stop::brace, depth + 1, upright);
        ++pos_;  // the }
        tree_.nodes[static_cast<std::size_t>(group)].position = open;
        return group;
    }

    int parseNucleus(int depth, bool upright) {
        const int start = pos_;
        const QChar c = peek();
        if (c == QLatin1Char('{')) {
            return parseGroup(depth, upright);
        }
        if (c == QLatin1Char('\\')) {
            ++pos_;
            return parseCommand(readCommandName(), start, depth, upright);
        }
        if (isLatinLetter(c)) {
            ++pos_;
            return addSymbol({QString(c), AtomClass::ord, true}, upright, start);
        }
        if (isNumberChar(c) || c == QLatin1Char('.')) {
            while (!atEnd() && (isNumberChar(peek()) || peek() == QLatin1Char('.'))) {
                ++pos_;
            }
            return addSymbol({tex_.mid(start, pos_ - start), AtomClass::ord}, upright, start);
        }
        if (const auto op = operatorChar(c)) {
            ++pos_;
            return addSymbol(*op, upright, start);
        }
        fail(start, QStringLiteral("unexpected character '%1'").arg(c));
    }

    // The command's name after its backslash: letters, or one other character.
    QString readCommandName() {
        const int start = pos_;
        while (!atEnd() && isLatinLetter(peek())) {
            ++pos_;
        }
        if (pos_ == start && !atEnd()) {
            ++pos_;
        }
        if (pos_ == start) {
            fail(start - 1, QStringLiteral("\\ at the end"));
        }
        return tex_.mid(start, pos_ - start);
    }

    int parseCommand(const QString& name, int start, int depth, bool upright) {
        if (const auto it = symbolCommands().constFind(name); it != symbolCommands().constEnd()) {
            return addSymbol(*it, upright, start);
        }
        if (isFunctionName(name)) {
            return addNode(NodeKind::function, name, start);
        }
        if (name == QLatin1String(",") || name == QLatin1String("quad")) {
            Node space{NodeKind::space};
            space.spaceMu = name == QLatin1String(",") ? 3 : 18;  // \thinspace and \quad (The TeXbook, ch. 18)
            space.position = start;
            return add(std::move(space));
        }
        if (name == QLatin1String("frac")) {
            const int numerator = parseArgument(depth, upright, start, QStringLiteral("\\frac needs {numerator}{denominator}"));
            const int denominator = parseArgument(depth, upright, start, QStringLiteral("\\frac needs {numerator}{denominator}"));
            return addNode(NodeKind::fraction, {}, start, {numerator, denominator});
        }
        if (name == QLatin1String("sqrt")) {
            skipSpaces();
            if (peek() == QLatin1Char('[')) {
                fail(pos_, QStringLiteral("\\sqrt[..] (a root other than square) is not supported"));
            }
            const int argument = parseArgument(depth, upright, start, QStringLiteral("\\sqrt needs {argument}"));
            return addNode(NodeKind::radical, {}, start, {argument});
        }
        if (name == QLatin1String("mathrm")) {
            return parseArgument(depth, true, start, QStringLiteral("\\mathrm needs {argument}"));
        }
        if (name == QLatin1String("text")) {
            return addNode(NodeKind::text, readPlainArgument(name, true), start);
        }
        if (name == QLatin1String("operatorname")) {
            return addNode(NodeKind::function, readPlainArgument(name, false), start);
        }
        if (name == QLatin1String("left")) {
            return parseFenced(start, depth, upright);
        }
        fail(start, QStringLiteral("unknown command \\%1").arg(name));
    }

    int addNode(NodeKind kind, const QString& text, int start, std::vector<int> children = {}) {
        Node node{kind};
        node.text = text;
        node.position = start;
        node.children = std::move(children);
        return add(std::move(node));
    }

    int parseArgument(int depth, bool upright, int command, const QString& usage) {
        skipSpaces();
        if (peek() != QLatin1Char('{')) {
            fail(atEnd() ? pos_ : command, usage);
        }
        return parseGroup(depth, upright);
    }

    // {..} of \text (spaces kept) or \operatorname (spaces dropped): plain
    // characters, no commands or groups.
    QString readPlainArgument(const QString& command, bool keepSpaces) {
        skipSpaces();
        if (peek() != QLatin1Char('{')) {
            fail(pos_, QStringLiteral("\\%1 needs {text}").arg(command));
        }
        const int open = pos_;
        ++pos_;
        QString text;
        for (;;) {
            if (atEnd()) {
                fail(open, QStringLiteral("missing } after \\%1{").arg(command));
            }
            const QChar c = peek();
            if (c == QLatin1Char('}')) {
                ++pos_;
                return text;
            }
            if (c == QLatin1Char('{') || c == QLatin1Char('\\')) {
                fail(pos_, QStringLiteral("\\%1{..} takes plain characters only").arg(command));
            }
            if (!(c.isSpace() && !keepSpaces)) {
                text += c.isSpace() ? QChar(QLatin1Char(' ')) : c;
            }
            ++pos_;
        }
    }

    QString readDelimiter(const QString& command) {
        skipSpaces();
        const QChar c = peek();
        if (c == QLatin1Char('(') || c == QLatin1Char(')') || c == QLatin1Char('[') || c == QLatin1Char(']') ||
            c == QLatin1Char('|')) {
            ++pos_;
            return QString(c);
        }
        fail(pos_, QStringLiteral("\\%1 needs one of ( ) [ ] |").arg(command));
    }

    int parseFenced(int start, int depth, bool upright) {
        const QString left = readDelimiter(QStringLiteral("left"));
        const int content = parseSequence(Stop::right, depth + 1, upright);
        pos_ += 6;  // \right
        const QString right = readDelimiter(QStringLiteral("right"));
        return addNode(NodeKind::fenced, left + right, start, {content});
    }

    const QString& tex_;
    int pos_ = 0;  // the input is at most kMaxTexLength long
    TexTree tree_;
};

} // namespace

ParseResult parseTex(const QString& tex) {
    if (tex.size() > kMaxTexLength) {
        return {{}, ParseError{kMaxTexLength, QStringLiteral("the formula is longer than %1 characters").arg(kMaxTexLength)}};
    }
    try {
        return {Parser(tex).run(), std::nullopt};
    } catch (const Failure& failure) {
        return {{}, failure.error};
    }
}

} // namespace crashspeed::typeset
