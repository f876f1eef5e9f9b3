// Inside the typesetter: a laid-out piece of a formula (TeX's box), with
// its origin at the left end of its baseline, y down (so its top is at
// -ascent). Pieces are placed into each other with an offset.
#pragma once

#include "typeset/formula_layout.h"

namespace crashspeed::typeset {

struct Fragment {
    qreal width = 0;
    qreal ascent = 0;   // above the baseline
    qreal descent = 0;  // below the baseline
    // The overhang of a last italic letter: a superscript after it moves
    // right by as much (TeX's italic correction, Appendix G rule 17).
    qreal italicCorrection = 0;
    // One character: TeX places scripts on it at fixed shifts instead of
    // below its top and above its bottom (Appendix G, rule 18a).
    bool character = false;

    std::vector<Box> boxes;
    std::vector<GlyphItem> glyphs;
    std::vector<QRectF> rules;
    std::vector<PathItem> paths;

    qreal height() const { return ascent + descent; }
    // The rectangle of the fragment placed at (x, baseline).
    QRectF rectAt(qreal x, qreal baseline) const { return {x, baseline - ascent, width, ascent + descent}; }

    // Moves `part`'s items into this one, its origin at (dx, dy). Does not
    // change this fragment's extent.
    void place(Fragment&& part, qreal dx, qreal dy);
    void addBox(Box::Kind kind, const QRectF& rect, int node, qreal baseline, qreal em);
    // A rule and, optionally, a path joined to it (moved with it).
    void addRule(const QRectF& rule, const QPainterPath& joined = {});
    void addPath(const QPainterPath& path);
};

} // namespace crashspeed::typeset
