// Inside the typesetter: the outlines of a radical sign and of brackets
// grown beyond the font's glyphs, as filled paths (y down, device units).
// Every stroke is a quadrilateral of the same orientation in one path with
// the winding fill rule, so overlapping strokes fill once.
#pragma once

#include <QChar>
#include <QPainterPath>
#include <QRectF>

namespace crashspeed::typeset {

struct StrokeSizes {
    qreal em = 0;    // of the style
    qreal rule = 0;  // the bar's thickness
    qreal stem = 0;  // the font's vertical stroke
};

// A radical sign from `left`, its top at `top` (the bar's top) and its
// bottom at `bottom`: a short rising tick, a heavy stroke down to a pointed
// foot and a thin one up to the bar. The foot keeps its size in a tall sign,
// growing a little, as TeX's extensible radical's bottom piece does.
struct SurdShape {
    QPainterPath path;
    qreal barLeft = 0;  // where the thin stroke's left edge meets the top: the bar starts here
    qreal right = 0;    // the sign's rightmost point
};
SurdShape surdShape(qreal left, qreal top, qreal bottom, const StrokeSizes& sizes);

// The width of `which` (one of ( ) [ ] |) grown to `height`.
qreal grownDelimiterWidth(QChar which, qreal height, const StrokeSizes& sizes);
// `which` filling `box`.
QPainterPath grownDelimiterPath(QChar which, const QRectF& box, const StrokeSizes& sizes);

} // namespace crashspeed::typeset
