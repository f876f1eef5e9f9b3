#include "typeset/shaped_text.h"

#include <QPaintDevice>
#include <QTextLayout>

#include <vector>

namespace crashspeed::typeset {
namespace {

// Texts a font keeps (symbols, names and numbers of the formulas shown),
// and fonts a thread keeps, before starting afresh.
constexpr std::size_t kTextsPerFont = 4000;
constexpr std::size_t kFonts = 24;

QList<QGlyphRun> shape(const QString& text, const QFont& font) {
    QTextLayout layout(text, font);
    layout.beginLayout();
    QTextLine line = layout.createLine();
    layout.endLayout();
    if (!line.isValid()) {
        return {};
    }
    // The runs' positions lie on the line's baseline (y = its ascent); moved
    // onto y = 0.
    QList<QGlyphRun> runs = line.glyphRuns();
    const qreal ascent = line.ascent();
    for (QGlyphRun& run : runs) {
        QList<QPointF> positions = run.positions();
        for (QPointF& p : positions) {
            p.ry() -= ascent;
        }
        run.setPositions(positions);
    }
    return runs;
}

struct KnownFont {
    QFont font;
    int dpiX = 0;
    int dpiY = 0;
    std::shared_ptr<ShapedFont> shaped;
};

} // namespace

const QList<QGlyphRun>& ShapedFont::runs(const QString& text) {
    if (const auto it = runs_.find(text); it != runs_.end()) {
        return it->second;
    }
    if (runs_.size() >= kTextsPerFont) {
        runs_.clear();
    }
    return runs_.emplace(text, shape(text, font_)).first->second;
}

const ShapedFont::Metrics& ShapedFont::metrics(const QString& text, const QFontMetricsF& fm) {
    if (const auto it = metrics_.find(text); it != metrics_.end()) {
        return it->second;
    }
    if (metrics_.size() >= kTextsPerFont) {
        metrics_.clear();
    }
    Metrics m{fm.horizontalAdvance(text), fm.tightBoundingRect(text), text.isEmpty() ? 0 : fm.rightBearing(text.back())};
    return metrics_.emplace(text, m).first->second;
}

std::shared_ptr<ShapedFont> shapedFont(const QFont& font, const QPaintDevice* device) {
    thread_local std::vector<KnownFont> known;
    const int dpiX = device == nullptr ? 0 : device->logicalDpiX();
    const int dpiY = device == nullptr ? 0 : device->logicalDpiY();
    for (KnownFont& k : known) {
        if (k.dpiX == dpiX && k.dpiY == dpiY && k.font == font && k.font.families() == font.families()) {
            return k.shaped;
        }
    }
    if (known.size() >= kFonts) {
        known.clear();
    }
    known.push_back({font, dpiX, dpiY, std::make_shared<ShapedFont>(font, device)});
    return known.back().shaped;
}

} // namespace crashspeed::typeset
