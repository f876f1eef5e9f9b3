#include "casefile/attachment_rule.h"

#include <QCoreApplication>
#include <QStringDecoder>

#include <algorithm>

namespace crashspeed::casefile {
namespace {
struct Text {
    Q_DECLARE_TR_FUNCTIONS(casefile)
};
constexpr int kMaxNameChars = 255;

bool isValidUtf8(const QByteArray& data) {
    // decode() is lazy: only its conversion to QString decodes (the old
    // dialog's "(void)decode(data)" took any bytes for UTF-8 text).
    QStringDecoder utf8(QStringDecoder::Utf8, QStringDecoder::Flag::Stateless);
    [[maybe_unused]] const QString text = utf8(data);
    return !utf8.hasError();
}
} // namespace

bool isForbiddenInName(QChar c) {
    if (c == QLatin1Char('/') || c == QLatin1Char('\\')) {
        return true;
    }
    switch (c.category()) {
    case QChar::Other_Control:        // C0, DEL, C1 (U+0085, U+009B)
    case QChar::Other_Format:         // U+200B, U+202E, U+2066 …
    case QChar::Separator_Line:       // U+2028
    case QChar::Separator_Paragraph:  // U+2029
        return true;
    default:
        return false;
    }
}

QString attachmentNameProblem(const QString& name) {
    if (name.trimmed().isEmpty() || name.size() > kMaxNameChars || !QStringView(name).isValidUtf16() ||
        std::any_of(name.begin(), name.end(), isForbiddenInName)) {
        return Text::tr("expected a file name of 1 to %1 characters without / or \\, control or bidirectional characters").arg(kMaxNameChars);
    }
    return {};
}

QString attachmentNameFor(const QString& fileName) {
    QString name = fileName.left(kMaxNameChars);
    for (QChar& c : name) {
        if (isForbiddenInName(c) || c.isSurrogate()) {
            c = QLatin1Char('_');
        }
    }
    return name.trimmed().isEmpty() ? QStringLiteral("attachment") : name;
}

QString attachmentMimeOf(const QByteArray& data) {
    if (data.startsWith("\x89PNG\r\n\x1a\n")) {
        return QStringLiteral("image/png");
    }
    if (data.startsWith("\xff\xd8\xff")) {
        return QStringLiteral("image/jpeg");
    }
    return isValidUtf8(data) ? QStringLiteral("text/plain") : QString();
}

QString attachmentDataProblem(const QByteArray& data, const QString& mimeType, Attachment::Role role) {
    if (data.isEmpty()) {
        return Text::tr("the attachment is empty");
    }
    if (data.size() > limits::kMaxAttachmentBytes) {
        return Text::tr("the attachment is larger than %1 MiB").arg(limits::kMaxAttachmentBytes / limits::kMebibyte);
    }
    if (mimeType == QLatin1String("image/png")) {
        if (!data.startsWith("\x89PNG\r\n\x1a\n")) {
            return Text::tr("the data is not a PNG image");
        }
    } else if (mimeType == QLatin1String("image/jpeg")) {
        if (!data.startsWith("\xFF\xD8\xFF")) {
            return Text::tr("the data is not a JPEG image");
        }
    } else if (mimeType == QLatin1String("text/plain")) {
        if (!isValidUtf8(data)) {
            return Text::tr("the text is not valid UTF-8");
        }
    } else {
        return Text::tr("expected \"image/png\", \"image/jpeg\" or \"text/plain\", found %1").arg(mimeType.left(40));
    }
    if (role == Attachment::Role::SceneDiagram && !mimeType.startsWith(QLatin1String("image/"))) {
        return Text::tr("a scene diagram must be a PNG or JPEG image");
    }
    return {};
}

} // namespace crashspeed::casefile
