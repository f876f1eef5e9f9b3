#include "models/number_format.h"

#include "models/core_text.h"
#include "message.h"

#include <cmath>

namespace crashspeed::ui {

int decimalsForUnit(const std::string& unit) {
    if (unit == "kg") {
        return 0;
    }
    if (unit.empty() || unit == "m²" || unit == "m⁴") {
        return 3;
    }
    return 2;  // km/h, m, s, deg, %, m/s²
}

QString missingValue() { return QStringLiteral("—"); }

QString formatResult(std::optional<double> value, const std::string& unit, const QLocale& locale) {
    if (!value || !std::isfinite(*value)) {
        return missingValue();
    }
    int decimals = decimalsForUnit(unit);
    if (unit.empty() && *value != 0 && std::abs(*value) < 0.1) {
        decimals = 4;  // small coefficients keep their significant digits
    }
    double shown = *value;
    const double scale = std::pow(10.0, decimals);
    if (std::round(std::abs(shown) * scale) == 0) {
        shown = 0;  // never "-0.00"
    }
    return locale.toString(shown, 'f', decimals);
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
    const QString symbol = symbolText(input.symbol);
    const QString unit = input.unit.empty() ? QString() : QLatin1Char(' ') + unitText(input.unit);
    return QStringLiteral("%1 %2 %3 %4 %5%6")
        .arg(formatInput(input.min, locale), input.minOpen ? QStringLiteral("<") : QStringLiteral("≤"),
             symbol, input.maxOpen ? QStringLiteral("<") : QStringLiteral("≤"),
             formatInput(input.max, locale), unit);
}

} // namespace crashspeed::ui
