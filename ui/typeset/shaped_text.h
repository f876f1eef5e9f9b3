// Inside the typesetter: a formula's texts shaped once and kept, so that
// painting a formula again (a keystroke's new numbers beside unchanged
// symbols) draws glyphs without shaping every symbol afresh.
#pragma once

#include <QFont>
#include <QGlyphRun>
#include <QList>

#include <unordered_map>

class QPaintDevice;

namespace crashspeed::typeset {

// The texts of one font on one device, shaped as glyph runs whose
// positions are relative to the left end of the baseline: drawn with
// QPainter::drawGlyphRun at a baseline origin they give the pixels
// QPainter::drawText gives there.
class ShapedFont {
public:
    // The font resolved for the device's resolution (no reference to it is kept).
    ShapedFont(const QFont& font, const QPaintDevice* device) : font_(device == nullptr ? font : QFont(font, device)) {}
    const QList<QGlyphRun>& runs(const QString& text);

private:
    QFont font_;
    std::unordered_map<QString, QList<QGlyphRun>> runs_;
};

// The shaped texts of `font` on devices of `device`'s resolution,
// remembered per thread (a few fonts: the formulas' three sizes, upright
// and italic, at the zooms used).
ShapedFont& shapedFont(const QFont& font, const QPaintDevice* device);

} // namespace crashspeed::typeset
