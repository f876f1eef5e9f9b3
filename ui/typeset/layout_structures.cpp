// Fractions, radicals and \left..\right (The TeXbook, Appendix G, rules 15,
// 11 and 19, simplified).
#include "typeset/delimiter_paths.h"
#include "typeset/layout_engine.h"

#include <algorithm>

namespace crashspeed::typeset {
namespace {

// The bar reaches this far beyond the wider of numerator and denominator on
// either side (TeX's bar is exactly as wide; a little more reads better
// with a sans serif).
constexpr qreal kBarOverhang = 0.08;  // em
// The smallest radical sign, as tall as TeX's smallest surd with room for a
// sans serif's taller digits.
constexpr qreal kSmallestSurd = 1.15;  // em
// Space between the sign and its argument and after the argument under the bar.
constexpr qreal kRadicalPadding = 0.06;  // em
// A grown bracket reaches this far beyond its content above and below.
constexpr qreal kBracketReach = 0.1;  // em
// The side bearing of a grown bracket.
constexpr qreal kBracketBearing = 0.08;  // em

} // namespace

// Rule 15: the numerator's baseline at least σ8 (display) or σ9 above the
// baseline, the denominator's at least σ11 or σ12 below it; each at least
// 3θ (display) or θ clear of the bar, which lies on the axis; both centred;
// \nulldelimiterspace on either side.
Fragment Layouter::fraction(int node, StyleState style) {
    const Node& n = tree_.node(node);
    const Style s = style.style;
    const bool display = s == Style::display;
    const StyleState numStyle = numeratorStyle(style);
    const StyleState denStyle = denominatorStyle(style);
    Fragment num = layout(n.children[0], numStyle);
    Fragment den = layout(n.children[1], denStyle);

    const qreal rule = fonts_.rule();
    const qreal axis = fonts_.axis(s);
    const qreal clearance = display ? 3 * rule : rule;
    qreal u = fonts_.parameter(display ? tex::num1 : tex::num2, s);
    qreal v = fonts_.parameter(display ? tex::denom1 : tex::denom2, s);
    const qreal numClear = (u - num.descent) - (axis + rule / 2);
    if (numClear < clearance) {
        u += clearance - numClear;
    }
    const qreal denClear = (axis - rule / 2) - (den.ascent - v);
    if (denClear < clearance) {
        v += clearance - denClear;
    }

    const qreal em = fonts_.em(s);
    const qreal side = tex::nullDelimiterSpace * em;
    const qreal barWidth = std::max(num.width, den.width) + 2 * kBarOverhang * em;
    const qreal numX = side + (barWidth - num.width) / 2;
    const qreal denX = side + (barWidth - den.width) / 2;
    const QRectF bar(side, -(axis + rule / 2), barWidth, rule);

    Fragment f;
    f.width = barWidth + 2 * side;
    f.ascent = u + num.ascent;
    f.descent = v + den.descent;
    f.addBox(Box::Kind::fractionNumerator, num.rectAt(numX, -u), n.children[0], -u, fonts_.em(numStyle.style));
    f.addBox(Box::Kind::fractionDenominator, den.rectAt(denX, v), n.children[1], v, fonts_.em(denStyle.style));
    f.addBox(Box::Kind::fractionBar, bar, node, 0, em);
    f.addRule(bar);
    f.place(std::move(num), numX, -u);
    f.place(std::move(den), denX, v);
    return f;
}

// Rule 11: the argument in the cramped style; the bar θ thick, at least
// φ = θ + σ5/4 (display) or θ + θ/4 above the argument; the sign reaches
// from the bar's top to the argument's bottom and is at least as tall as
// the smallest surd, any excess split between above and below.
Fragment Layouter::radical(int node, StyleState style) {
    const Node& n = tree_.node(node);
    const Style s = style.style;
    Fragment argument = layout(n.children[0], {s, true});

    const qreal em = fonts_.em(s);
    const qreal rule = fonts_.rule();
    const qreal clearance = s == Style::display ? rule + fonts_.xHeight(s) / 4 : rule * 1.25;
    qreal barTop = argument.ascent + clearance + rule;
    qreal signDepth = argument.descent + rule;  // the foot a little below the argument
    const qreal excess = kSmallestSurd * em - (barTop + signDepth);
    if (excess > 0) {
        barTop += excess / 2;
        signDepth += excess / 2;
    }
    const StrokeSizes sizes{em, rule, fonts_.stem(s)};
    const qreal signLeft = kRadicalPadding * em / 2;  // the tick's low end leaves room above it
    const SurdShape surd = surdShape(signLeft, -barTop, signDepth, sizes);
    const QRectF sign(signLeft, -barTop, surd.right - signLeft, barTop + signDepth);
    const qreal argumentX = surd.right + kRadicalPadding * em;
    const QRectF bar(surd.barLeft, -barTop, argumentX + argument.width + kRadicalPadding * em - surd.barLeft, rule);

    Fragment f;
    f.width = bar.right() + kRadicalPadding * em;
    f.ascent = barTop + rule;  // TeX's kern θ above the bar
    f.descent = std::max(argument.descent, signDepth);
    f.addBox(Box::Kind::radicalSign, sign, node, 0, em);
    f.addBox(Box::Kind::radicalBar, bar, node, 0, em);
    f.addBox(Box::Kind::radicalArgument, argument.rectAt(argumentX, 0), n.children[0], 0, em);
    f.addRule(bar, surd.path);
    f.place(std::move(argument), argumentX, 0);
    return f;
}

// Rule 19: the delimiters centred on the axis and as tall as twice the
// content's greater reach from the axis (TeX lets them fall short by 10 %
// or 5pt; here they reach beyond the content instead).
Fragment Layouter::fenced(int node, StyleState style) {
    const Node& n = tree_.node(node);
    const Style s = style.style;
    Fragment content = layout(n.children[0], style);
    const qreal axis = fonts_.axis(s);
    const qreal reach = std::max(content.ascent - axis, content.descent + axis);
    Fragment left = delimiter(n.text.at(0), true, 2 * reach, node, style);
    Fragment right = delimiter(n.text.at(1), false, 2 * reach, node, style);

    Fragment f;
    f.ascent = std::max({left.ascent, content.ascent, right.ascent});
    f.descent = std::max({left.descent, content.descent, right.descent});
    const qreal contentX = left.width;
    const qreal rightX = contentX + content.width;
    f.width = rightX + right.width;
    f.place(std::move(left), 0, 0);
    f.place(std::move(content), contentX, 0);
    f.place(std::move(right), rightX, 0);
    return f;
}

// The font's glyph while the content fits in its height, else a path a
// little taller than the content.
Fragment Layouter::delimiter(QChar which, bool left, qreal content, int node, StyleState style) {
    const Style s = style.style;
    const int face = fonts_.faceIndex(s, false);
    const Box::Kind kind = left ? Box::Kind::bracketLeft : Box::Kind::bracketRight;
    const QString glyph(which);
    if (content <= fonts_.textMetrics(face, glyph).ink.height()) {
        Fragment f = glyphRun(glyph, face, node, false);
        f.boxes.back().kind = kind;
        return f;
    }
    const qreal em = fonts_.em(s);
    const qreal axis = fonts_.axis(s);
    const qreal size = content + 2 * kBracketReach * em;
    const StrokeSizes sizes{em, fonts_.rule(), fonts_.stem(s)};
    const qreal bearing = kBracketBearing * em;
    const QRectF shape(bearing, -(axis + size / 2), grownDelimiterWidth(which, size, sizes), size);
    Fragment f;
    f.width = shape.width() + 2 * bearing;
    f.ascent = std::max<qreal>(0, -shape.top());
    f.descent = std::max<qreal>(0, shape.bottom());
    f.addBox(kind, shape, node, 0, em);
    f.addPath(grownDelimiterPath(which, shape, sizes));
    return f;
}

} // namespace crashspeed::typeset
