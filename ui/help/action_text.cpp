#include "help/action_text.h"

#include <QRegularExpression>

namespace crashspeed::ui {

QString plainActionText(const QString& text) {
    // The Chinese convention puts the letter in brackets after the words.
    static const QRegularExpression bracketed(QStringLiteral("\\s*\\(&[^&]\\)"));
    QString out = QString(text).remove(bracketed);
    QString plain;
    plain.reserve(out.size());
    for (qsizetype i = 0; i < out.size(); ++i) {
        if (out[i] == QLatin1Char('&') && i + 1 < out.size()) {
            ++i;  // "&x" → "x", "&&" → "&"
        }
        plain += out[i];
    }
    return plain;
}

QChar acceleratorOf(const QString& text) {
    for (qsizetype i = 0; i + 1 < text.size(); ++i) {
        if (text[i] == QLatin1Char('&')) {
            if (text[i + 1] != QLatin1Char('&')) {
                return text[i + 1].toLower();
            }
            ++i;
        }
    }
    return {};
}

} // namespace crashspeed::ui
