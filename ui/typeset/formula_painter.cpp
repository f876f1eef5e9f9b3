#include "typeset/formula_layout.h"
#include "typeset/shaped_text.h"

#include <QPaintDevice>
#include <QPaintEngine>
#include <QPainter>

#include <cmath>

namespace crashspeed::typeset {
namespace {

// Bars on a screen: a bar of one pixel that straddles two rows draws two
// grey rows; on whole pixels it is one black row. Only where the painter
// maps the layout onto the device by a translation (any scale, rotation or
// high resolution needs no help).
bool snapsToPixels(const QPainter& painter) {
    const QPaintDevice* device = painter.device();
    return device != nullptr && device->logicalDpiY() < 150 &&
           painter.deviceTransform().type() <= QTransform::TxTranslate;
}

// Glyphs shaped once and kept (shaped_text.h) on a screen's raster
// devices: a PDF gets its text as text, shaped by the writer.
bool drawsShapedText(const QPainter& painter) {
    const QPaintDevice* device = painter.device();
    return device != nullptr && painter.paintEngine() != nullptr &&
           painter.paintEngine()->type() == QPaintEngine::Raster && device->logicalDpiY() < 150;
}

} // namespace

void paintFormula(QPainter& painter, const FormulaLayout& layout, const QPointF& topLeft, const QColor& color) {
    painter.save();
    painter.setRenderHint(QPainter::Antialiasing, true);
    painter.setRenderHint(QPainter::TextAntialiasing, true);
    painter.setPen(color);
    const bool shaped = drawsShapedText(painter);
    int font = -1;
    std::shared_ptr<ShapedFont> shapedTexts;
    for (const GlyphItem& glyph : layout.glyphs) {
        if (glyph.font != font) {
            font = glyph.font;
            painter.setFont(layout.fonts[static_cast<std::size_t>(font)]);
            shapedTexts = shaped ? shapedFont(painter.font(), painter.device()) : nullptr;
        }
        if (shapedTexts != nullptr) {
            for (const QGlyphRun& run : shapedTexts->runs(glyph.text)) {
                painter.drawGlyphRun(topLeft + glyph.origin, run);
            }
        } else {
            painter.drawText(topLeft + glyph.origin, glyph.text);
        }
    }

    painter.setPen(Qt::NoPen);
    painter.setBrush(color);
    const bool snap = snapsToPixels(painter);
    const qreal deviceDy = painter.deviceTransform().dy();
    std::vector<qreal> ruleShift(layout.rules.size(), 0.0);
    for (std::size_t r = 0; r < layout.rules.size(); ++r) {
        QRectF rule = layout.rules[r].translated(topLeft);
        if (snap) {
            const qreal top = rule.top() + deviceDy;
            const qreal snapped = std::round(top);
            ruleShift[r] = snapped - top;
            rule = QRectF(rule.left(), snapped - deviceDy, rule.width(), std::max<qreal>(1, std::round(rule.height())));
        }
        painter.drawRect(rule);
    }
    for (const PathItem& item : layout.paths) {
        const qreal dy = item.rule >= 0 ? ruleShift[static_cast<std::size_t>(item.rule)] : 0;
        painter.drawPath(item.path.translated(topLeft + QPointF(0, dy)));
    }
    painter.restore();
}

} // namespace crashspeed::typeset
