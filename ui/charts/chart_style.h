// The one palette and the one notation of every chart.
//
// Colours: Okabe & Ito, "Color Universal Design" (2008), eight colours that
// stay distinct under the common colour-vision deficiencies; yellow is left
// out (it does not show on white). Symbols: the source's notation with real
// subscripts ("v_C0" -> v<sub>C0</sub>), as Qt Charts' axis titles and the
// chart legend take rich text.
#pragma once

#include <QColor>
#include <QString>

#include <array>
#include <string>

namespace crashspeed::ui::chartstyle {

inline const QColor kBlack{0x00, 0x00, 0x00};
inline const QColor kOrange{0xe6, 0x9f, 0x00};
inline const QColor kSkyBlue{0x56, 0xb4, 0xe9};
inline const QColor kBluishGreen{0x00, 0x9e, 0x73};
inline const QColor kBlue{0x00, 0x72, 0xb2};
inline const QColor kVermillion{0xd5, 0x5e, 0x00};
inline const QColor kReddishPurple{0xcc, 0x79, 0xa7};
inline const QColor kGrey{0x77, 0x77, 0x77};  // references (the road, equality lines)

// The colours of a family of curves or a set of categories, in this order.
inline const std::array<QColor, 6> kSeries{kBlue, kOrange, kBluishGreen, kVermillion, kSkyBlue, kReddishPurple};
// The current case: drawn in black, on top, thinner than the curves.
inline const QColor& current() { return kBlack; }

// A symbol in LaTeX (InputSpec::texSymbol(): "v_{C0}", "s_{P}", "\\theta^{*}",
// "u_α") as rich text: "_" a subscript, "^" a superscript, Greek letters as
// Unicode (expr::plainSymbol), \\mathrm and \\text as their text.
QString symbolHtml(const QString& tex);
inline QString symbolHtml(const std::string& tex) { return symbolHtml(QString::fromStdString(tex)); }
inline QString symbolHtml(const char* tex) { return symbolHtml(QString::fromUtf8(tex)); }
// An axis title: the symbol and its unit, "v<sub>C0</sub> (km/h)".
QString quantityHtml(const std::string& tex, const std::string& unit);

} // namespace crashspeed::ui::chartstyle
