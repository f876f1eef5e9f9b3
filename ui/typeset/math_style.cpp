#include "typeset/math_style.h"

#include <QPaintDevice>

#include <algorithm>

namespace crashspeed::typeset {
namespace {

// Computer Modern's x-height (cmsy10 σ5), against which the font's own scales
// TeX's parameters.
constexpr qreal kCmXHeight = 0.4306;

// The script sizes: 70 % and 50 % of the text size (plain TeX's 7pt and 5pt
// at 10pt).
constexpr std::array<qreal, 3> kLevelScale{1.0, 0.7, 0.5};

QFont scaledFont(const QFont& font, qreal scale, bool italic) {
    QFont f = font;
    if (font.pointSizeF() > 0) {
        f.setPointSizeF(font.pointSizeF() * scale);
    } else {
        f.setPixelSize(std::max(1, qRound(font.pixelSize() * scale)));
    }
    f.setItalic(italic);
    return f;
}

// The font's proportions in em, measured at a large size: at a screen's
// small sizes the metrics come rounded to whole pixels. (tightBoundingRect
// of a string reaches down to the baseline; boundingRect of a character is
// its ink.)
struct Proportions {
    qreal xHeight = 0.45;
    qreal axis = 0.25;            // the middle of the minus sign
    qreal minusThickness = 0.05;  // the bars are as thick, as in TeX (0.4pt at 10pt in Computer Modern)
    qreal stem = 0.08;            // the width of '|'
};

Proportions proportionsOf(const QFont& font) {
    constexpr int size = 256;
    QFont reference = font;
    reference.setPixelSize(size);
    reference.setItalic(false);
    const QFontMetricsF fm(reference);
    Proportions p;
    p.xHeight = fm.xHeight() / size;
    if (fm.inFont(QChar(0x2212))) {
        const QRectF minus = fm.boundingRect(QChar(0x2212));
        p.axis = -minus.center().y() / size;
        p.minusThickness = std::clamp(minus.height() / size, 0.03, 0.1);
    }
    if (fm.inFont(QLatin1Char('|'))) {
        p.stem = std::clamp(fm.boundingRect(QLatin1Char('|')).width() / size, 0.04, 0.14);
    }
    return p;
}

} // namespace

StyleState superscriptStyle(StyleState s) {
    return {s.style == Style::display || s.style == Style::text ? Style::script : Style::scriptScript, s.cramped};
}

StyleState subscriptStyle(StyleState s) { return {superscriptStyle(s).style, true}; }

StyleState numeratorStyle(StyleState s) {
    switch (s.style) {
    case Style::display: return {Style::text, s.cramped};
    case Style::text: return {Style::script, s.cramped};
    case Style::script:
    case Style::scriptScript: return {Style::scriptScript, s.cramped};
    }
    return s;
}

StyleState denominatorStyle(StyleState s) { return {numeratorStyle(s).style, true}; }

int spaceBetween(AtomClass left, AtomClass right, Style style) {
    // Rows: the left atom, columns: the right one, in the order of AtomClass
    // (ord op bin rel open close punct inner). 0: none, 1: thin, 2: medium,
    // 3: thick; negative: only in display and text style. The impossible
    // pairs (a binary operator next to a relation, ...) are 0: rules 5 and 6
    // of Appendix G turn such a binary operator into an ordinary atom first.
    static constexpr int table[8][8] = {
        {0, 1, -2, -3, 0, 0, 0, -1},
        {1, 1, 0, -3, 0, 0, 0, -1},
        {-2, -2, 0, 0, -2, 0, 0, -2},
        {-3, -3, 0, 0, -3, 0, 0, -3},
        {0, 0, 0, 0, 0, 0, 0, 0},
        {0, 1, -2, -3, 0, 0, 0, -1},
        {-1, -1, 0, -1, -1, -1, -1, -1},
        {-1, 1, -2, -3, -1, 0, -1, -1},
    };
    const int entry = table[static_cast<int>(left)][static_cast<int>(right)];
    const bool scriptStyle = style == Style::script || style == Style::scriptScript;
    if (entry < 0 && scriptStyle) {
        return 0;
    }
    static constexpr int muOf[4] = {0, 3, 4, 5};
    return muOf[std::abs(entry)];
}

std::size_t MathFonts::level(Style style) {
    switch (style) {
    case Style::display:
    case Style::text: return 0;
    case Style::script: return 1;
    case Style::scriptScript: return 2;
    }
    return 0;
}

MathFonts::MathFonts(const QFont& font, const QPaintDevice* device) {
    fonts_.reserve(6);
    metrics_.reserve(6);
    for (std::size_t l = 0; l < 3; ++l) {
        for (const bool italic : {false, true}) {
            fonts_.push_back(scaledFont(font, kLevelScale[l], italic));
            metrics_.emplace_back(fonts_.back(), device);
            measured_.push_back(shapedFont(fonts_.back(), device));
        }
    }
    dpi_ = metrics_.front().fontDpi();
    const Proportions p = proportionsOf(font);
    for (std::size_t l = 0; l < 3; ++l) {
        const QFont& f = fonts_[l * 2];
        em_[l] = f.pointSizeF() > 0 ? f.pointSizeF() * dpi_ / 72 : f.pixelSize();
        xHeight_[l] = p.xHeight * em_[l];
        axis_[l] = p.axis * em_[l];
        stem_[l] = p.stem * em_[l];
    }
    xHeightScale_ = std::clamp(p.xHeight / kCmXHeight, 0.9, 1.35);
    rule_ = std::max(p.minusThickness * em_[0], 1.0);
}

int MathFonts::faceIndex(Style style, bool italic) const {
    return static_cast<int>(level(style) * 2 + (italic ? 1 : 0));
}

} // namespace crashspeed::typeset
