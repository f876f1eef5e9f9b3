// User text in the report (report_text.h).
#include "report/report_text.h"

#include "report/report_labels.h"

#include <QLocale>
#include <QStringList>

#include <algorithm>

namespace crashspeed::report::detail {

using casefile::Language;

QString esc(const QString& s) { return s.toHtmlEscaped(); }

QString visibleBidiControls(const QString& s) {
    QString out;
    out.reserve(s.size());
    for (const QChar ch : s) {
        const char16_t u = ch.unicode();
        if ((u >= 0x202A && u <= 0x202E) || (u >= 0x2066 && u <= 0x2069)) {
            out += QStringLiteral("[U+%1]").arg(QString::number(u, 16).toUpper());
        } else {
            out += ch;
        }
    }
    return out;
}

QString isolated(const QString& line) {
    if (line.isEmpty()) {
        return line;
    }
    return QChar(0x2068) + visibleBidiControls(line) + QChar(0x2069);
}

QString para(const QString& s) {
    QStringList lines = s.split(QLatin1Char('\n'));
    for (QString& line : lines) {
        line = esc(isolated(line));
    }
    return lines.join(QStringLiteral("<br/>"));
}

QString count(qint64 n) { return QLocale(QLocale::English).toString(n); }

TextExcerpt textExcerpt(const QByteArray& data, Language lang) {
    TextExcerpt x;
    const char* bytes = data.constData();
    const qsizetype size = data.size();
    for (qsizetype i = 0; i < size; ++i) {
        const auto b = static_cast<unsigned char>(bytes[i]);
        x.characters += (b & 0xC0U) != 0x80U ? 1 : 0;
        x.lines += b == '\n' ? 1 : 0;
    }
    if (size > 0 && bytes[size - 1] != '\n') {
        ++x.lines;  // the last line has no line end
    }
    QStringList shown;
    qsizetype shownCharacters = 0;
    qsizetype at = 0;
    while (at < size && x.shownLines < kMaxShownLines) {
        qsizetype end = data.indexOf('\n', at);
        if (end < 0) {
            end = size;
        }
        qsizetype lineEnd = end;
        if (lineEnd > at && bytes[lineEnd - 1] == '\r') {
            --lineEnd;
        }
        // At most kMaxLineCharacters + 1 characters are converted (4 bytes each at most).
        const qsizetype take = std::min(lineEnd - at, 4 * (kMaxLineCharacters + 1));
        QString line = QString::fromUtf8(bytes + at, take);
        const qsizetype lineCharacters = line.size();
        if (x.shownLines > 0 && shownCharacters + std::min(lineCharacters, kMaxLineCharacters) > kMaxShownCharacters) {
            break;
        }
        QString marker;
        if (lineCharacters > kMaxLineCharacters || take < lineEnd - at) {
            qsizetype cut = kMaxLineCharacters;
            if (cut < line.size() && line[cut - 1].isHighSurrogate()) {
                --cut;  // never half a character
            }
            cut = std::min(cut, line.size());
            qsizetype rest = 0;  // the characters left out of this line
            for (qsizetype k = at; k < lineEnd; ++k) {
                rest += (static_cast<unsigned char>(bytes[k]) & 0xC0U) != 0x80U ? 1 : 0;
            }
            rest -= QStringView(line).left(cut).toUcs4().size();
            line.truncate(cut);
            marker = QStringLiteral(" <i>%1</i>").arg(esc(label("text.lineCut", lang).arg(count(rest))));
            ++x.cutLines;
        }
        shownCharacters += line.size();
        shown << esc(visibleBidiControls(line)) + marker;
        ++x.shownLines;
        at = end + 1;
    }
    x.html = shown.join(QLatin1Char('\n'));
    return x;
}

} // namespace crashspeed::report::detail
