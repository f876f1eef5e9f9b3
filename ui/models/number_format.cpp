#include "models/number_format.h"

#include "models/core_text.h"

#include "casefile/case_text.h"
#include "message.h"

#include <cmath>

namespace crashspeed::ui {

QString missingValue() { return QStringLiteral("—"); }

QString formatResult(std::optional<double> value, const std::string& unit, const QLocale& locale) {
    if (!value || !std::isfinite(*value)) {
        return missingValue();
    }
    return casefile::roundedResult(*value, unit, locale);
}

QString formatInput(double value, const QLocale& locale) {
    if (!std::isfinite(value)) {
        return missingValue();
    }
    QString text = QString::fromStdString(formatNumber(value));
    const QString point = locale.decimalPoint();
    if (point != QStringLiteral(".")) {
        text.replace(QLatin1Char('.'), point);
    }
    return text;
}

QString allowedRangeText(const InputSpec& input, const QLocale& locale) {
    const QString symbol = displaySymbol(input);
    const QString unit = input.unit.empty() ? QString() : QLatin1Char(' ') + unitText(input.unit);
    return QStringLiteral("%1 %2 %3 %4 %5%6")
        .arg(formatInput(input.min, locale), input.minOpen ? QStringLiteral("<") : QStringLiteral("≤"),
             symbol, input.maxOpen ? QStringLiteral("<") : QStringLiteral("≤"),
             formatInput(input.max, locale), unit);
}

} // namespace crashspeed::ui
