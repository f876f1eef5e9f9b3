#include "models/number_parse.h"

#include "value_parse.h"

#include <QRegularExpression>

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
    // Letters, spaces or other signs make it no number, whatever its
    // separators ("0.45 bis 0.55" is not "more than one separator").
    static const QRegularExpression numberCharacters(QStringLiteral("^[0-9.,+\\-eE]*$"));
    if (!numberCharacters.match(s).hasMatch()) {
        out.problem = ParseProblem::notANumber;
        return out;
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

std::optional<std::pair<QString, QString>> splitRangeText(const QString& typed) {
    const QString text = typed.trimmed();
    const auto split = [&](qsizetype at, qsizetype width) {
        return std::optional<std::pair<QString, QString>>{std::pair{text.left(at), text.mid(at + width)}};
    };
    if (const qsizetype dots = text.indexOf(QStringLiteral("..")); dots >= 0) {
        return split(dots, 2);
    }
    for (const QChar tilde : {QChar(u'~'), QChar(u'\uFF5E')}) {  // ~ and the full-width ～
        if (const qsizetype at = text.indexOf(tilde); at >= 0) {
            return split(at, 1);
        }
    }
    // An en dash (or a hyphen, typed for one) separates the ends, unless it
    // is a sign: at the start, after another sign or after an exponent's e
    // ("–3–-1" and "-3--1" are −3 to −1; "1e-3" is one number).
    static const QString signs = QStringLiteral("-+eE\u2013\u2212\uFF0D\uFF0B");
    for (qsizetype at = 1; at < text.size(); ++at) {
        const QChar c = text.at(at);
        if ((c == QChar(u'\u2013') || c == QLatin1Char('-')) && !signs.contains(text.at(at - 1))) {
            return split(at, 1);
        }
    }
    return std::nullopt;
}

ParsedValueText parseValueText(const QString& text, const QLocale& locale) {
    ParsedValueText out;
    const auto ends = splitRangeText(text);
    if (!ends) {
        const ParsedNumber number = parseNumberText(text, locale);
        out.lo = out.hi = number.value;
        out.problem = number.problem;
        if (number.problem != ParseProblem::none) {
            out.bad = text;
        }
        return out;
    }
    out.range = true;
    for (const auto& [end, value] : {std::pair{&ends->first, &out.lo}, std::pair{&ends->second, &out.hi}}) {
        const ParsedNumber number = parseNumberText(*end, locale);
        *value = number.value;
        if (number.problem != ParseProblem::none && out.problem == ParseProblem::none) {
            out.problem = number.problem;
            out.bad = end->trimmed();
        }
    }
    return out;
}

} // namespace crashspeed::ui
