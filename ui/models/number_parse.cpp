#include "models/number_parse.h"

#include "value_parse.h"

namespace crashspeed::ui {

QString normalizeNumberText(const QString& text) {
    QString out;
    out.reserve(text.size());
    for (const QChar c : text.trimmed()) {
        const char16_t u = c.unicode();
        if (u >= 0xFF10 && u <= 0xFF19) {  // full-width digits
            out += QChar(static_cast<char16_t>(u'0' + (u - 0xFF10)));
        } else if (u == 0xFF0E || u == 0x3002) {  // full-width full stop, ideographic full stop
            out += QLatin1Char('.');
        } else if (u == 0xFF0C || u == 0x3001) {  // full-width comma, ideographic comma
            out += QLatin1Char(',');
        } else if (u == 0x2212 || u == 0xFF0D || u == 0x2013) {  // minus signs, en dash
            out += QLatin1Char('-');
        } else if (u == 0xFF0B) {
            out += QLatin1Char('+');
        } else if (u == 0xFF45 || u == 0xFF25) {  // full-width e, E
            out += QLatin1Char('e');
        } else {
            out += c;
        }
    }
    return out;
}

ParsedNumber parseNumberText(const QString& text, const QLocale& locale) {
    ParsedNumber out;
    QString s = normalizeNumberText(text);
    if (s.isEmpty()) {
        out.problem = ParseProblem::empty;
        return out;
    }
    // The locale's decimal separator (',' in many European locales) and '.'
    // are both decimal separators; ',' is accepted in every locale, because
    // "0,6" is what the paper's spreadsheets print. No group separators:
    // "1,460.5" is ambiguous and refused.
    const QString localePoint = locale.decimalPoint();
    if (localePoint.size() == 1 && localePoint != QStringLiteral(".")) {
        s.replace(localePoint, QStringLiteral(","));
    }
    const auto commas = s.count(QLatin1Char(','));
    const auto points = s.count(QLatin1Char('.'));
    if (commas + points > 1) {
        out.problem = ParseProblem::twoSeparators;
        return out;
    }
    s.replace(QLatin1Char(','), QLatin1Char('.'));
    const QByteArray ascii = s.toLatin1();
    if (QString::fromLatin1(ascii) != s) {
        out.problem = ParseProblem::notANumber;
        return out;
    }
    out.value = parseNumber(std::string_view(ascii.constData(), static_cast<std::size_t>(ascii.size())));
    if (!out.value) {
        out.problem = ParseProblem::notANumber;
    }
    return out;
}

} // namespace crashspeed::ui
