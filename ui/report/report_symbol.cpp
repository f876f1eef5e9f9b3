#include "report/report_symbol.h"

#include "report/report_text.h"

#include "typeset/tex_parser.h"

#include "form.h"

namespace crashspeed::report::detail {
namespace {

QString nodeHtml(const typeset::TexTree& tree, int id) {
    const typeset::Node& n = tree.node(id);
    QString html;
    switch (n.kind) {
    case typeset::NodeKind::sequence:
    case typeset::NodeKind::radical:
    case typeset::NodeKind::fraction:
        // A symbol has neither fraction nor radical; if one had, its parts side by side.
        for (const int child : n.children) {
            html += nodeHtml(tree, child);
        }
        return html;
    case typeset::NodeKind::symbol: return n.italic ? QStringLiteral("<i>%1</i>").arg(esc(n.text)) : esc(n.text);
    case typeset::NodeKind::function:
    case typeset::NodeKind::text: return esc(n.text);
    case typeset::NodeKind::space: return QStringLiteral(" ");
    case typeset::NodeKind::fenced:
        return esc(n.text.left(1)) + nodeHtml(tree, n.children[0]) + esc(n.text.mid(1, 1));
    case typeset::NodeKind::scripts:
        html = nodeHtml(tree, n.children[0]);
        if (n.children[1] >= 0) {
            html += QStringLiteral("<sub>%1</sub>").arg(nodeHtml(tree, n.children[1]));
        }
        if (n.children[2] >= 0) {
            html += QStringLiteral("<sup>%1</sup>").arg(nodeHtml(tree, n.children[2]));
        }
        return html;
    }
    return html;
}

} // namespace

QString symbolHtml(const QString& tex) {
    const typeset::ParseResult parsed = typeset::parseTex(tex);
    if (!parsed.ok() || parsed.tree.root < 0) {
        return esc(tex);
    }
    return nodeHtml(parsed.tree, parsed.tree.root);
}

QString symbolHtml(const InputSpec& spec) {
    return spec.isChoice() ? QString() : symbolHtml(QString::fromStdString(spec.texSymbol()));
}

QString symbolHtml(const OutputSpec& spec) { return symbolHtml(QString::fromStdString(spec.texSymbol())); }

} // namespace crashspeed::report::detail
