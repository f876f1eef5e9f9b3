// Display formatting of values: results by the one rounding rule
// (casefile::roundedResult: fixed decimals per unit, as the report prints
// them), the locale's decimal separator, never "NaN" or "inf".
#pragma once

#include "form.h"

#include <QLocale>
#include <QString>

#include <optional>
#include <string>

namespace crashspeed::ui {

// A result value: "42.66"; "—" when the value is absent or not finite.
QString formatResult(std::optional<double> value, const std::string& unit,
                     const QLocale& locale = QLocale());

// An input value as the user would type it: the shortest exact form
// ("9.81", "0.6", "1460"), with the locale's decimal separator.
QString formatInput(double value, const QLocale& locale = QLocale());

// The placeholder shown for missing values.
QString missingValue();

// The allowed range of a numeric input: "0 < μ ≤ 3".
QString allowedRangeText(const InputSpec& input, const QLocale& locale = QLocale());

} // namespace crashspeed::ui
