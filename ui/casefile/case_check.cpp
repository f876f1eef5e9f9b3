// Where a problem of a case file lies, and the checks that the reader and
// the validator both apply (case_check.h).
#include "casefile/case_check.h"

namespace crashspeed::casefile {

QString CaseError::text() const {
    return where.isEmpty() ? what : where + QStringLiteral(": ") + what;
}

namespace detail {

namespace {
QString escapePointer(QString key) {
    key.replace(QLatin1Char('~'), QStringLiteral("~0"));
    key.replace(QLatin1Char('/'), QStringLiteral("~1"));
    return key;
}
} // namespace

Loc Loc::child(const QString& key, const QString& human) const {
    return {pointer + QLatin1Char('/') + escapePointer(key),
            where.isEmpty() ? human : (human.isEmpty() ? where : where + QStringLiteral(", ") + human)};
}

Loc Loc::field(const QString& key) const { return child(key, Text::tr("field \"%1\"").arg(key)); }

Loc Loc::item(int index, const QString& human) const {
    return {pointer + QLatin1Char('/') + QString::number(index), human};
}

void Loc::fail(const QString& what) const { throw Failure{CaseError{pointer, where, what}}; }

QString shortQuote(const QString& s) {
    QString t = s.left(40);
    for (QChar& ch : t) {
        if (ch.unicode() < 0x20) {
            ch = QLatin1Char(' ');
        }
    }
    return QLatin1Char('"') + t + (s.size() > 40 ? QStringLiteral("…\"") : QStringLiteral("\""));
}

void checkText(const QString& s, const Loc& loc, int maxChars) {
    if (!QStringView(s).isValidUtf16()) {
        loc.fail(Text::tr("the text is not valid Unicode"));
    }
    if (s.size() > maxChars) {
        loc.fail(Text::tr("expected at most %1 characters, found %2").arg(maxChars).arg(s.size()));
    }
}

QString numberText(double x) { return QString::fromLatin1(jsonNumber(x)); }

} // namespace detail

} // namespace crashspeed::casefile
