#include "typeset/delimiter_paths.h"

#include <QLineF>
#include <QPolygonF>
#include <QTransform>

#include <algorithm>
#include <cmath>
#include <vector>

namespace crashspeed::typeset {
namespace {

struct Stroke {
    QPointF from;
    QPointF to;
    qreal half = 0;  // half its thickness
};

// The edge of a stroke on one side (+1 or -1), as a line.
QLineF edgeOf(const Stroke& s, int side) {
    const QLineF centre(s.from, s.to);
    const qreal length = std::max<qreal>(centre.length(), 1e-9);
    const QPointF normal(-(s.to.y() - s.from.y()) / length * s.half * side, (s.to.x() - s.from.x()) / length * s.half * side);
    return centre.translated(normal);
}

QPointF meet(const QLineF& a, const QLineF& b) {
    QPointF point;
    return a.intersects(b, &point) == QLineF::NoIntersection ? a.p2() : point;
}

// The outline of a polyline of straight strokes of their own thickness,
// joined with mitres, its start cut square and its end cut by the
// horizontal line y = cutY: one side forwards, the other back.
std::vector<QPointF> strokeOutline(const std::vector<Stroke>& strokes, qreal cutY) {
    const QLineF cut(0, cutY, 1, cutY);
    std::vector<QPointF> outline;
    for (const int side : {1, -1}) {
        std::vector<QPointF> edge{edgeOf(strokes.front(), side).p1()};
        for (std::size_t i = 0; i + 1 < strokes.size(); ++i) {
            edge.push_back(meet(edgeOf(strokes[i], side), edgeOf(strokes[i + 1], side)));
        }
        edge.push_back(meet(edgeOf(strokes.back(), side), cut));
        if (side < 0) {
            std::reverse(edge.begin(), edge.end());
        }
        outline.insert(outline.end(), edge.begin(), edge.end());
    }
    return outline;
}

// A left parenthesis in `box`: a crescent whose outer and inner edges are
// cubic curves, thickest in the middle, thin at the tips.
QPainterPath leftParenthesis(const QRectF& box, const StrokeSizes& sizes) {
    const qreal thick = std::min(sizes.stem * 1.3, box.width() * 0.5);
    const qreal tip = sizes.stem * 0.35;
    const qreal top = box.top();
    const qreal bottom = box.bottom();
    const qreal right = box.right();
    // A cubic from (right, top) to (right, bottom) with both control points
    // at x reaches x = right - 3/4 (right - x) at its middle.
    const qreal roundness = 0.22 * box.height();
    const qreal outer = right - (right - box.left()) * 4 / 3;
    const qreal inner = right - (right - box.left() - thick) * 4 / 3;
    QPainterPath path;
    path.moveTo(right, top);
    path.cubicTo(outer, top + roundness, outer, bottom - roundness, right, bottom);
    path.lineTo(right, bottom - tip);
    path.cubicTo(inner, bottom - roundness, inner, top + roundness, right, top + tip);
    path.closeSubpath();
    return path;
}

// A left square bracket: a stem and two arms.
QPainterPath leftSquareBracket(const QRectF& box, const StrokeSizes& sizes) {
    const qreal stem = sizes.stem;
    const qreal arm = std::max(sizes.rule, sizes.stem * 0.8);
    const qreal l = box.left();
    const qreal r = box.right();
    const qreal t = box.top();
    const qreal b = box.bottom();
    QPainterPath path;
    path.addPolygon(QPolygonF{{l, t}, {r, t}, {r, t + arm}, {l + stem, t + arm}, {l + stem, b - arm}, {r, b - arm},
                              {r, b}, {l, b}});
    path.closeSubpath();
    return path;
}

QPainterPath mirrored(const QPainterPath& path, const QRectF& box) {
    return QTransform(-1, 0, 0, 1, box.left() + box.right(), 0).map(path);
}

} // namespace

SurdShape surdShape(qreal left, qreal top, qreal bottom, const StrokeSizes& sizes) {
    const qreal em = sizes.em;
    const qreal height = bottom - top;
    const qreal foot = std::clamp(std::sqrt(height / (1.15 * em)), 1.0, 1.5) * em;
    const qreal rise = 0.30 * em * std::pow(std::max(height / (1.15 * em), 1.0), 0.35);
    const QPointF tickStart(left, bottom - 0.40 * foot);
    const QPointF tickTop(left + 0.13 * foot, bottom - 0.48 * foot);
    const qreal topX = left + 0.40 * foot + rise;
    const qreal heavy = std::max(sizes.stem, 1.5 * sizes.rule) / 2;
    const qreal thin = sizes.rule / 2;
    // The knee goes up by as much as its pointed bottom reaches below
    // `bottom` (found by a first try).
    std::vector<QPointF> outline;
    qreal kneeY = bottom;
    for (int attempt = 0; attempt < 2; ++attempt) {
        const QPointF knee(left + 0.40 * foot, kneeY);
        outline = strokeOutline({{tickStart, tickTop, thin * 1.3}, {tickTop, knee, heavy}, {knee, {topX, top}, thin}}, top);
        qreal lowest = bottom;
        for (const QPointF& p : outline) {
            lowest = std::max(lowest, p.y());
        }
        kneeY -= lowest - bottom;
    }
    SurdShape shape;
    shape.path.addPolygon(QPolygonF(QList<QPointF>(outline.begin(), outline.end())));
    shape.path.closeSubpath();
    const QPointF& cutA = outline[outline.size() / 2 - 1];
    const QPointF& cutB = outline[outline.size() / 2];
    shape.barLeft = std::min(cutA.x(), cutB.x());
    shape.right = std::max(cutA.x(), cutB.x());
    return shape;
}

qreal grownDelimiterWidth(QChar which, qreal height, const StrokeSizes& sizes) {
    switch (which.unicode()) {
    case '(':
    case ')': return std::min(sizes.em * 0.30 + height * 0.07, sizes.em * 0.75);
    case '[':
    case ']': return std::min(sizes.em * 0.28 + height * 0.03, sizes.em * 0.45);
    default: return sizes.stem;
    }
}

QPainterPath grownDelimiterPath(QChar which, const QRectF& box, const StrokeSizes& sizes) {
    switch (which.unicode()) {
    case '(': return leftParenthesis(box, sizes);
    case ')': return mirrored(leftParenthesis(box, sizes), box);
    case '[': return leftSquareBracket(box, sizes);
    case ']': return mirrored(leftSquareBracket(box, sizes), box);
    default: {
        QPainterPath path;
        path.addRect(box);
        return path;
    }
    }
}

} // namespace crashspeed::typeset
