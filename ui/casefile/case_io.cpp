#include "casefile/case_io.h"

#include "casefile/safe_file.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>

namespace crashspeed::casefile {
namespace {
struct Text {
    Q_DECLARE_TR_FUNCTIONS(casefile)
};

ReadResult failure(const QString& path, const QString& what) {
    ReadResult r;
    r.error = CaseError{QString(), QDir::toNativeSeparators(path), what};
    return r;
}

ReadResult readFile(const QString& path) {
    const QFileInfo info(path);
    if (!info.exists()) {
        return failure(path, Text::tr("the file does not exist"));
    }
    if (!info.isFile()) {
        return failure(path, Text::tr("this is not a regular file"));
    }
    if (info.size() > limits::kMaxFileBytes) {
        return failure(path, Text::tr("the file is %1 MiB, larger than the %2 MiB a case file may have")
                                 .arg(info.size() / limits::kMebibyte)
                                 .arg(limits::kMaxFileBytes / limits::kMebibyte));
    }
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) {
        return failure(path, Text::tr("cannot read the file: %1").arg(file.errorString()));
    }
    // Never more than the limit, even if the file grows while it is read.
    const QByteArray bytes = file.read(limits::kMaxFileBytes + 1);
    if (file.error() != QFileDevice::NoError) {
        return failure(path, Text::tr("cannot read the file: %1").arg(file.errorString()));
    }
    ReadResult r = readCase(bytes);
    if (!r.ok()) {
        // Name the file as well as the place in it.
        const QString name = QDir::toNativeSeparators(path);
        r.error.where = r.error.where.isEmpty() ? name : name + QStringLiteral(", ") + r.error.where;
    }
    return r;
}

SaveResult writeFile(const Case& c, const QString& path, const WriterInfo& writer,
                     const std::optional<RecoveryInfo>& recovery) {
    SaveResult result;
    if (const CaseError e = validateCase(c); e.isError()) {
        result.error = Text::tr("the case cannot be saved: %1").arg(e.text());
        return result;
    }
    const QByteArray bytes = serializeCase(c, writer, recovery);
    if (bytes.size() > limits::kMaxFileBytes) {
        result.error = Text::tr("the case cannot be saved: it would be %1 MiB, larger than the %2 MiB a case file may have (make the attachments smaller)")
                           .arg(bytes.size() / limits::kMebibyte)
                           .arg(limits::kMaxFileBytes / limits::kMebibyte);
        return result;
    }
    result.error = writeFileSafely(path, bytes);
    if (!result.error.isEmpty()) {
        return result;
    }
    result.ok = true;
    return result;
}
} // namespace

ReadResult loadCase(const QString& path) { return readFile(path); }

SaveResult saveCase(const Case& c, const QString& path, const WriterInfo& writer) {
    return writeFile(c, path, writer, std::nullopt);
}

SaveResult saveRecovery(const Case& c, const QString& recoveryPath, const RecoveryInfo& info,
                        const WriterInfo& writer) {
    return writeFile(c, recoveryPath, writer, info);
}

ReadResult loadRecovery(const QString& recoveryPath) { return readFile(recoveryPath); }

} // namespace crashspeed::casefile
