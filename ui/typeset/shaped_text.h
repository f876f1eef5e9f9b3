// Inside the typesetter: a formula's texts shaped once and kept, so that
// painting a formula again (a keystroke's new numbers beside unchanged
// symbols) draws glyphs without shaping every symbol afresh, and laying a
// formula out again measures only its new texts.
#pragma once

#include <QFont>
#include <QGlyphRun>
#include <QFontMetricsF>
#include <QList>
#include <QRectF>

#include <memory>
#include <unordered_map>

class QPaintDevice;

namespace crashspeed::typeset {

// The texts of one font on one device, shaped as glyph runs whose
// positions are relative to the left end of the baseline: drawn with
// QPainter::drawGlyphRun at a baseline origin they give the pixels
// QPainter::drawText gives there.
class ShapedFont {
public:
    // What the layout measures of a text (QFontMetricsF's advance, tight
    // bounding rectangle and the last character's right bearing).
    struct Metrics {
        qreal advance = 0;
        QRectF ink;
        qreal lastRightBearing = 0;
    };

    // The font resolved for the device's resolution (no reference to it is kept).
    ShapedFont(const QFont& font, const QPaintDevice* device) : font_(device == nullptr ? font : QFont(font, device)) {}
    const QList<QGlyphRun>& runs(const QString& text);
    // Measured with `fm` (the layout's metrics of this font) the first time.
    const Metrics& metrics(const QString& text, const QFontMetricsF& fm);

private:
    QFont font_;
    std::unordered_map<QString, QList<QGlyphRun>> runs_;
    std::unordered_map<QString, Metrics> metrics_;
};

// The shaped texts of `font` on devices of `device`'s resolution,
// remembered per thread (a few fonts: the formulas' three sizes, upright
// and italic, at the zooms used).
std::shared_ptr<ShapedFont> shapedFont(const QFont& font, const QPaintDevice* device);

} // namespace crashspeed::typeset
