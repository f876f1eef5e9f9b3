// A formula in the LaTeX subset of tex_parser.h, laid out for one font, one
// paint device and one maximum width, and painted with a QPainter on any
// device (a widget, a QImage, a QPdfWriter) as text and filled paths.
//
//   auto layout = typeset::cachedLayout(tex, font, width, &device);
//   typeset::paintFormula(painter, *layout, topLeft, color);
//
// The layout follows TeX's rules for fractions, radicals, scripts, \left
// \right and the spaces between atoms (The TeXbook, Appendix G), simplified;
// it breaks a formula wider than the maximum width before a top-level
// relation or binary operator (line_breaking.cpp).
#pragma once

#include "typeset/tex_tree.h"

#include <QFont>
#include <QPainterPath>
#include <QRectF>

#include <limits>
#include <memory>
#include <optional>
#include <vector>

class QPainter;
class QPaintDevice;

namespace crashspeed::typeset {

inline constexpr qreal kNoLineBreaking = std::numeric_limits<qreal>::infinity();

// A positioned part of the layout, for tests and hit-testing.
struct Box {
    enum class Kind {
        glyphRun,              // a symbol, a number, a function name, a text
        fractionNumerator,
        fractionDenominator,
        fractionBar,
        radicalSign,
        radicalBar,
        radicalArgument,
        subscript,
        superscript,
        bracketLeft,           // \left.. (grown), or a plain ( [ drawn as a glyph run
        bracketRight,
        line,                  // one line of a broken formula
    };
    Kind kind = Kind::glyphRun;
    QRectF rect;        // in layout coordinates: top left (0, 0), y down
    int node = -1;      // the TexTree node shown (-1: a line)
    qreal baseline = 0; // the baseline of the box's content
    qreal em = 0;       // the size of the box's font (an em, in device units)
};

struct GlyphItem {
    QPointF origin;  // the left end of the baseline
    QString text;
    int font = 0;    // index into FormulaLayout::fonts
};

// A filled path (a radical sign, a grown bracket). `rule`: the index of the
// rule it joins (a radical sign its bar), moved with it when rules are
// snapped to device pixels; -1 for none.
struct PathItem {
    QPainterPath path;
    int rule = -1;
};

struct FormulaLayout {
    QSizeF size{0, 0};
    qreal ascent = 0;     // the first line's baseline, from the top
    int lineCount = 0;
    bool overflow = false;  // a piece that cannot be broken is wider than the maximum width
    std::optional<ParseError> error;  // set: nothing is laid out
    TexTree tree;

    std::vector<Box> boxes;
    std::vector<GlyphItem> glyphs;
    std::vector<QRectF> rules;    // fraction bars and radical bars
    std::vector<PathItem> paths;
    std::vector<QFont> fonts;

    std::vector<const Box*> boxesOfKind(Box::Kind kind) const;
};

// Lays `tex` out in `font` for painting on `device` (nullptr: the screen),
// breaking lines at `maxWidth` (device units). A parse error gives an empty
// layout with `error` set.
FormulaLayout layoutFormula(const QString& tex, const QFont& font, qreal maxWidth = kNoLineBreaking,
                            const QPaintDevice* device = nullptr);

// The same, remembered by (tex, font, maxWidth, device resolution): a formula
// laid out once is not laid out again. Safe to call from any thread.
std::shared_ptr<const FormulaLayout> cachedLayout(const QString& tex, const QFont& font,
                                                  qreal maxWidth = kNoLineBreaking,
                                                  const QPaintDevice* device = nullptr);
void clearLayoutCache();

// Paints the layout with its top left at `topLeft`, in `color`, as text and
// filled paths (vector output on a QPdfWriter). On a device under 150 dpi
// with a translating painter, bars fall on whole pixels.
void paintFormula(QPainter& painter, const FormulaLayout& layout, const QPointF& topLeft, const QColor& color);

// The leftmost x (layout coordinates) of what paintFormula paints
// differently for `a` and for `b`: a glyph run, bar or path of either that
// the other does not have at the same place, in the same font and order;
// infinity when they paint the same. Ink reaches a little to the left of a
// glyph's origin (its side bearing, antialiasing), as much as an em at most.
// For a view that repaints only what a new layout changed.
qreal leftmostDifference(const FormulaLayout& a, const FormulaLayout& b);

} // namespace crashspeed::typeset
