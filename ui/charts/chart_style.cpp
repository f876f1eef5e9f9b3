#include "charts/chart_style.h"

#include "expr.h"
#include "models/core_text.h"

namespace crashspeed::ui::chartstyle {
namespace {

bool isLetter(QChar c) { return (c >= QLatin1Char('a') && c <= QLatin1Char('z')) || (c >= QLatin1Char('A') && c <= QLatin1Char('Z')); }

// A command's name after "\" at `i` ("\alpha" -> "\alpha").
QString readCommand(const QString& tex, qsizetype& i) {
    const qsizetype start = i++;
    while (i < tex.size() && isLetter(tex[i])) {
        ++i;
    }
    return tex.mid(start, i - start);
}

// The argument of "_", "^" or a command at `i`: a {…} group, a command or
// one character.
QString readGroup(const QString& tex, qsizetype& i) {
    if (i >= tex.size()) {
        return {};
    }
    if (tex[i] == QLatin1Char('\\')) {
        return readCommand(tex, i);
    }
    if (tex[i] != QLatin1Char('{')) {
        return QString(tex[i++]);
    }
    const qsizetype start = ++i;
    for (int depth = 1; i < tex.size(); ++i) {
        depth += tex[i] == QLatin1Char('{') ? 1 : tex[i] == QLatin1Char('}') ? -1 : 0;
        if (depth == 0) {
            return tex.mid(start, i++ - start);
        }
    }
    return tex.mid(start);
}

} // namespace

QString symbolHtml(const QString& tex) {
    QString out;
    qsizetype i = 0;
    while (i < tex.size()) {
        const QChar c = tex[i];
        if (c == QLatin1Char('_') || c == QLatin1Char('^')) {
            ++i;
            const QString tag = c == QLatin1Char('_') ? QStringLiteral("sub") : QStringLiteral("sup");
            out += QStringLiteral("<%1>%2</%1>").arg(tag, symbolHtml(readGroup(tex, i)));
        } else if (c == QLatin1Char('\\')) {
            const QString command = readCommand(tex, i);
            if (command == QLatin1String("\\mathrm") || command == QLatin1String("\\text") ||
                command == QLatin1String("\\operatorname")) {
                out += symbolHtml(readGroup(tex, i));
            } else {  // a Greek letter or a sign, as the core writes it in plain text
                out += QString::fromStdString(expr::plainSymbol(command.toStdString())).toHtmlEscaped();
            }
        } else if (c == QLatin1Char('{') || c == QLatin1Char('}')) {
            ++i;
        } else {
            out += QString(c).toHtmlEscaped();
            ++i;
        }
    }
    return out;
}

QString quantityHtml(const std::string& tex, const std::string& unit) {
    const QString symbol = symbolHtml(tex);
    return unit.empty() ? symbol : QStringLiteral("%1 (%2)").arg(symbol, unitText(unit).toHtmlEscaped());
}

} // namespace crashspeed::ui::chartstyle
