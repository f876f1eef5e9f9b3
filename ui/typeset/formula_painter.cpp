#include "typeset/formula_layout.h"
#include "typeset/shaped_text.h"

#include <QFontMetricsF>
#include <QPaintDevice>
#include <QPaintEngine>
#include <QPainter>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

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
    // Clipped to a part (a view repainting what changed): the texts whose
    // ink ends left of it are not drawn (drawing them clipped away cost
    // nearly what drawing them does).
    const qreal clipLeft = painter.hasClipping() ? painter.clipBoundingRect().left()
                                                 : -std::numeric_limits<qreal>::infinity();
    int font = -1;
    std::shared_ptr<ShapedFont> shapedTexts;
    std::optional<QFontMetricsF> fm;
    qreal spare = 0;  // antialiasing and hinting to spare, for this font
    for (const GlyphItem& glyph : layout.glyphs) {
        if (glyph.font != font) {
            font = glyph.font;
            painter.setFont(layout.fonts[static_cast<std::size_t>(font)]);
            shapedTexts = shaped ? shapedFont(painter.font(), painter.device()) : nullptr;
            fm.reset();
        }
        if (shapedTexts != nullptr && std::isfinite(clipLeft)) {
            if (!fm) {
                fm.emplace(painter.font(), painter.device());
                spare = fm->height() * 0.25 + 2;
            }
            const qreal inkRight = topLeft.x() + glyph.origin.x() + shapedTexts->metrics(glyph.text, *fm).ink.right();
            if (inkRight + spare < clipLeft) {
                continue;
            }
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
        if (std::isfinite(clipLeft) && topLeft.x() + item.path.boundingRect().right() + 2 < clipLeft) {
            continue;
        }
        const qreal dy = item.rule >= 0 ? ruleShift[static_cast<std::size_t>(item.rule)] : 0;
        painter.drawPath(item.path.translated(topLeft + QPointF(0, dy)));
    }
    painter.restore();
}

namespace {

template <class Item, class Same, class Left>
void leftmostOfDifferent(const std::vector<Item>& a, const std::vector<Item>& b, Same same, Left left, qreal& x) {
    for (std::size_t i = 0; i < std::max(a.size(), b.size()); ++i) {
        if (i < a.size() && i < b.size() && same(a[i], b[i])) {
            continue;
        }
        if (i < a.size()) {
            x = std::min(x, left(a[i]));
        }
        if (i < b.size()) {
            x = std::min(x, left(b[i]));
        }
    }
}

} // namespace

qreal leftmostDifference(const FormulaLayout& a, const FormulaLayout& b) {
    qreal x = std::numeric_limits<qreal>::infinity();
    leftmostOfDifferent(
        a.glyphs, b.glyphs,
        [&](const GlyphItem& g, const GlyphItem& h) {
            return g.origin == h.origin && g.text == h.text &&
                   a.fonts[static_cast<std::size_t>(g.font)] == b.fonts[static_cast<std::size_t>(h.font)];
        },
        [](const GlyphItem& g) { return g.origin.x(); }, x);
    leftmostOfDifferent(
        a.rules, b.rules, [](const QRectF& r, const QRectF& s) { return r == s; }, [](const QRectF& r) { return r.left(); }, x);
    leftmostOfDifferent(
        a.paths, b.paths,
        [&](const PathItem& p, const PathItem& q) {
            // A path moves with its rule (a radical sign with its bar, snapped to pixels).
            const bool sameRule = p.rule < 0 ? q.rule < 0
                                             : q.rule >= 0 && a.rules[static_cast<std::size_t>(p.rule)] ==
                                                                  b.rules[static_cast<std::size_t>(q.rule)];
            return sameRule && p.path == q.path;
        },
        [](const PathItem& p) { return p.path.boundingRect().left(); }, x);
    return x;
}

} // namespace crashspeed::typeset
