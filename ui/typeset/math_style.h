// TeX's styles, sizes and spaces, simplified (The TeXbook, ch. 17 and 18,
// Appendix G), and the fonts of one layout: the caller's font at the three
// sizes TeX uses (text, script, scriptscript), upright and italic.
#pragma once

#include "typeset/shaped_text.h"
#include "typeset/tex_tree.h"

#include <QFont>
#include <QFontMetricsF>

#include <array>
#include <vector>

class QPaintDevice;

namespace crashspeed::typeset {

// D (display), T (text), S (script), SS (scriptscript); a cramped style
// raises superscripts less (TeX's D', T', S', SS').
enum class Style { display, text, script, scriptScript };

struct StyleState {
    Style style = Style::display;
    bool cramped = false;
};

// The styles TeX derives (Appendix G, rules 15b and 18a): a superscript is one
// size smaller (S after D or T, SS after S or SS), a subscript the same and
// cramped; a fraction's numerator one step smaller (T after D, S after T, SS
// after S), its denominator the same and cramped.
StyleState superscriptStyle(StyleState s);
StyleState subscriptStyle(StyleState s);
StyleState numeratorStyle(StyleState s);
StyleState denominatorStyle(StyleState s);

// The space between two adjacent atoms, in mu (18 mu = 1 em of the style):
// TeX's table on p. 170 of The TeXbook (thin 3 mu, medium 4 mu, thick 5 mu;
// the medium and thick spaces vanish in the script styles).
int spaceBetween(AtomClass left, AtomClass right, Style style);

// The fonts of one layout, and the sizes derived from them. Font parameters
// of TeX's cmsy10 (Appendix G, σ8–σ19, in em) are scaled by the font's
// x-height against Computer Modern's, since a sans serif with a large
// x-height needs its scripts and numerators higher.
class MathFonts {
public:
    MathFonts(const QFont& font, const QPaintDevice* device);

    // Index into fonts(): the face of a style, italic or upright.
    int faceIndex(Style style, bool italic) const;
    const QFontMetricsF& metrics(int face) const { return metrics_[static_cast<std::size_t>(face)]; }
    // A text's advance, ink and last right bearing in a face, measured once
    // per thread (shaped_text.h): a keystroke's new formula measures only
    // its new numbers.
    const ShapedFont::Metrics& textMetrics(int face, const QString& text) const {
        const auto f = static_cast<std::size_t>(face);
        return measured_[f]->metrics(text, metrics_[f]);
    }
    const std::vector<QFont>& fonts() const { return fonts_; }

    qreal em(Style style) const { return em_[level(style)]; }
    qreal faceEm(int face) const { return em_[static_cast<std::size_t>(face) / 2]; }
    qreal mu(Style style) const { return em(style) / 18; }
    qreal xHeight(Style style) const { return xHeight_[level(style)]; }
    // The math axis: the height of the minus sign's middle, where fraction
    // bars lie and around which brackets are centred.
    qreal axis(Style style) const { return axis_[level(style)]; }
    // Fraction bars and radical bars (TeX's default rule thickness, the same
    // in every style): the text size's minus sign's, at least one device pixel.
    qreal rule() const { return rule_; }
    // The thickness of a vertical stroke of the font (its '|'), for the
    // brackets and the radical sign drawn as paths.
    qreal stem(Style style) const { return stem_[level(style)]; }
    // A TeX font parameter (in em of Computer Modern) at the given style.
    qreal parameter(qreal cmValue, Style style) const { return cmValue * em(style) * xHeightScale_; }
    qreal fontDpi() const { return dpi_; }

private:
    static std::size_t level(Style style);

    std::vector<QFont> fonts_;             // level * 2 + italic
    std::vector<QFontMetricsF> metrics_;   // the same order
    std::vector<std::shared_ptr<ShapedFont>> measured_;  // the same order
    std::array<qreal, 3> em_{};
    std::array<qreal, 3> xHeight_{};
    std::array<qreal, 3> axis_{};
    std::array<qreal, 3> stem_{};
    qreal rule_ = 1;
    qreal xHeightScale_ = 1;
    qreal dpi_ = 96;
};

// TeX's font parameters (cmsy10, in em; The TeXbook, Appendix G).
namespace tex {
inline constexpr qreal num1 = 0.677;      // σ8: numerator shift, display
inline constexpr qreal num2 = 0.394;      // σ9: numerator shift, text
inline constexpr qreal denom1 = 0.686;    // σ11: denominator shift, display
inline constexpr qreal denom2 = 0.345;    // σ12: denominator shift, text
inline constexpr qreal sup1 = 0.413;      // σ13: superscript shift, display
inline constexpr qreal sup2 = 0.363;      // σ14: superscript shift, other
inline constexpr qreal sup3 = 0.289;      // σ15: superscript shift, cramped
inline constexpr qreal sub1 = 0.150;      // σ16: subscript shift, no superscript
inline constexpr qreal sub2 = 0.247;      // σ17: subscript shift with a superscript
inline constexpr qreal supDrop = 0.386;   // σ18: superscript drop below a box's top
inline constexpr qreal subDrop = 0.050;   // σ19: subscript drop below a box's bottom
inline constexpr qreal scriptSpace = 0.05;       // \scriptspace 0.5pt at 10pt
inline constexpr qreal nullDelimiterSpace = 0.12;  // \nulldelimiterspace 1.2pt at 10pt
} // namespace tex

} // namespace crashspeed::typeset
