// Parsing of numbers typed into the panels: the locale's decimal separator
// and '.' are both accepted, so are full-width digits and punctuation typed
// with a Chinese input method ("０．６", "0，6") and the minus sign "−".
#pragma once

#include <QLocale>
#include <QString>

#include <optional>

namespace crashspeed::ui {

enum class ParseProblem { none, empty, notANumber, twoSeparators };

struct ParsedNumber {
    std::optional<double> value;
    ParseProblem problem = ParseProblem::none;
};

// Maps full-width digits and punctuation, the Unicode minus and the
// ideographic full stop to their ASCII forms and trims white space.
QString normalizeNumberText(const QString& text);

ParsedNumber parseNumberText(const QString& text, const QLocale& locale = QLocale());

} // namespace crashspeed::ui
