#include "typeset/layout_engine.h"

#include <algorithm>

namespace crashspeed::typeset {

void Fragment::place(Fragment&& part, qreal dx, qreal dy) {
    const QPointF offset(dx, dy);
    const int ruleBase = static_cast<int>(rules.size());
    for (Box& box : part.boxes) {
        box.rect.translate(offset);
        box.baseline += dy;
        boxes.push_back(box);
    }
    for (GlyphItem& glyph : part.glyphs) {
        glyph.origin += offset;
        glyphs.push_back(std::move(glyph));
    }
    for (const QRectF& rule : part.rules) {
        rules.push_back(rule.translated(offset));
    }
    for (PathItem& item : part.paths) {
        item.path.translate(offset);
        if (item.rule >= 0) {
            item.rule += ruleBase;
        }
        paths.push_back(std::move(item));
    }
}

void Fragment::addBox(Box::Kind kind, const QRectF& rect, int node, qreal baseline, qreal em) {
    boxes.push_back({kind, rect, node, baseline, em});
}

void Fragment::addRule(const QRectF& rule, const QPainterPath& joined) {
    rules.push_back(rule);
    if (!joined.isEmpty()) {
        paths.push_back({joined, static_cast<int>(rules.size()) - 1});
    }
}

void Fragment::addPath(const QPainterPath& path) { paths.push_back({path, -1}); }

Fragment Layouter::layout(int node, StyleState style) {
    const Node& n = tree_.node(node);
    switch (n.kind) {
    case NodeKind::sequence: return join(layoutAtoms(node, style));
    case NodeKind::symbol: return symbol(node, style);
    case NodeKind::function:
    case NodeKind::text: return glyphRun(n.text, fonts_.faceIndex(style.style, false), node, false);
    case NodeKind::space: return space(node, style);
    case NodeKind::fraction: return fraction(node, style);
    case NodeKind::radical: return radical(node, style);
    case NodeKind::fenced: return fenced(node, style);
    case NodeKind::scripts: return scripts(node, style);
    }
    return {};
}

// A run of characters in one face. Its height and depth are those of its
// ink, as TeX takes a character's from its font metrics.
Fragment Layouter::glyphRun(const QString& text, int face, int node, bool italic) {
    const ShapedFont::Metrics& m = fonts_.textMetrics(face, text);
    Fragment f;
    f.width = m.advance;
    f.ascent = std::max<qreal>(0, -m.ink.top());
    f.descent = std::max<qreal>(0, m.ink.bottom());
    if (italic && !text.isEmpty()) {
        f.italicCorrection = std::max<qreal>(0, -m.lastRightBearing);
    }
    f.character = text.size() == 1 || (text.size() == 2 && text.at(0).isHighSurrogate());
    f.glyphs.push_back({QPointF(0, 0), text, face});
    f.addBox(Box::Kind::glyphRun, f.rectAt(0, 0), node, 0, fonts_.faceEm(face));
    return f;
}

Fragment Layouter::symbol(int node, StyleState style) {
    const Node& n = tree_.node(node);
    return glyphRun(n.text, fonts_.faceIndex(style.style, n.italic), node, n.italic);
}

Fragment Layouter::space(int node, StyleState style) {
    Fragment f;
    f.width = tree_.node(node).spaceMu * fonts_.mu(style.style);
    return f;
}

// The atoms of a list (classes by rules 5 and 6, tex_tree.h) and the
// spaces between them by their classes (Appendix G, rule 20). \, and \quad
// are glue: they add their width and leave the atoms' spacing as it is.
std::vector<LaidOutAtom> Layouter::layoutAtoms(int sequence, StyleState style) {
    const Node& seq = tree_.node(sequence);
    const std::vector<AtomClass> classes = listClasses(tree_, sequence);
    std::vector<LaidOutAtom> atoms(seq.children.size());
    int previous = -1;  // the last atom that is not glue
    for (std::size_t i = 0; i < atoms.size(); ++i) {
        LaidOutAtom& atom = atoms[i];
        atom.node = seq.children[i];
        atom.glue = tree_.node(atom.node).kind == NodeKind::space;
        atom.atom = classes[i];
        atom.fragment = layout(atom.node, style);
        if (atom.glue) {
            continue;
        }
        if (previous >= 0) {
            const int mu = spaceBetween(classes[static_cast<std::size_t>(previous)], atom.atom, style.style);
            atom.spaceBefore = mu * fonts_.mu(style.style);
        }
        previous = static_cast<int>(i);
    }
    return atoms;
}

Fragment Layouter::join(std::vector<LaidOutAtom>&& atoms) {
    Fragment f;
    qreal x = 0;
    for (LaidOutAtom& atom : atoms) {
        x += atom.spaceBefore;
        f.ascent = std::max(f.ascent, atom.fragment.ascent);
        f.descent = std::max(f.descent, atom.fragment.descent);
        f.italicCorrection = atom.fragment.italicCorrection;
        const qreal width = atom.fragment.width;
        f.place(std::move(atom.fragment), x, 0);
        x += width;
    }
    f.width = x;
    return f;
}

// Sub- and superscripts, Appendix G rules 18a–18f: a script on a single
// character sits at fixed shifts, on a bigger base it hangs from the base's
// top (superscript) or bottom (subscript); a subscript alone goes down at
// least σ16, a superscript up at least σ13/σ14/σ15 by the style; with both,
// at least 4θ lie between them. The superscript moves right by the base's
// italic correction; \scriptspace follows the scripts.
Fragment Layouter::scripts(int node, StyleState style) {
    const Node& n = tree_.node(node);
    const Style s = style.style;
    Fragment base = layout(n.children[0], style);
    const StyleState supStyle = superscriptStyle(style);
    const StyleState subStyle = subscriptStyle(style);
    const bool hasSub = n.children[1] >= 0;
    const bool hasSup = n.children[2] >= 0;
    Fragment sub = hasSub ? layout(n.children[1], subStyle) : Fragment{};
    Fragment sup = hasSup ? layout(n.children[2], supStyle) : Fragment{};

    const qreal xHeight = fonts_.xHeight(s);
    qreal u = base.character ? 0 : base.ascent - fonts_.parameter(tex::supDrop, supStyle.style);
    qreal v = base.character ? 0 : base.descent + fonts_.parameter(tex::subDrop, subStyle.style);
    if (!hasSup) {
        v = std::max({v, fonts_.parameter(tex::sub1, s), sub.ascent - 0.8 * xHeight});
    } else {
        const qreal p = s == Style::display ? tex::sup1 : style.cramped ? tex::sup3 : tex::sup2;
        u = std::max({u, fonts_.parameter(p, s), sup.descent + xHeight / 4});
        if (hasSub) {
            v = std::max(v, fonts_.parameter(tex::sub2, s));
            const qreal gap = (u - sup.descent) - (sub.ascent - v);
            const qreal minimumGap = 4 * fonts_.rule();
            if (gap < minimumGap) {
                v += minimumGap - gap;
                const qreal psi = 0.8 * xHeight - (u - sup.descent);
                if (psi > 0) {
                    u += psi;
                    v -= psi;
                }
            }
        }
    }

    Fragment f;
    const qreal x = base.width;
    const qreal supX = x + base.italicCorrection;
    f.ascent = std::max(base.ascent, hasSup ? u + sup.ascent : 0);
    f.descent = std::max(base.descent, hasSub ? v + sub.descent : 0);
    f.width = std::max(hasSup ? supX + sup.width : x, hasSub ? x + sub.width : x) + tex::scriptSpace * fonts_.em(s);
    f.place(std::move(base), 0, 0);
    if (hasSup) {
        f.addBox(Box::Kind::superscript, sup.rectAt(supX, -u), n.children[2], -u, fonts_.em(supStyle.style));
        f.place(std::move(sup), supX, -u);
    }
    if (hasSub) {
        f.addBox(Box::Kind::subscript, sub.rectAt(x, v), n.children[1], v, fonts_.em(subStyle.style));
        f.place(std::move(sub), x, v);
    }
    return f;
}

} // namespace crashspeed::typeset
