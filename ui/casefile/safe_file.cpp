#include "casefile/safe_file.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QRandomGenerator>

#include <cerrno>
#include <cstdio>

#ifdef Q_OS_UNIX
#include <fcntl.h>
#include <unistd.h>
#endif

namespace crashspeed::casefile {
namespace {
struct Text {
    Q_DECLARE_TR_FUNCTIONS(casefile)
};

const QString kInfix = QStringLiteral(".crashspeed-");
const QString kSuffix = QStringLiteral(".part");
constexpr int kRandomDigits = 8;

QString native(const QString& path) { return QDir::toNativeSeparators(path); }

// The name of a temporary file for `target`, hidden, in its folder.
QString temporaryName(const QString& target) {
    const QFileInfo info(target);
    const QString random = QStringLiteral("%1").arg(QRandomGenerator::global()->generate(), kRandomDigits, 16, QLatin1Char('0'));
    return info.dir().filePath(QLatin1Char('.') + info.fileName() + kInfix + random + kSuffix);
}

bool isTemporaryOf(const QString& name, const QString& targetName) {
    const QString prefix = QLatin1Char('.') + targetName + kInfix;
    if (!name.startsWith(prefix) || !name.endsWith(kSuffix) ||
        name.size() != prefix.size() + kRandomDigits + kSuffix.size()) {
        return false;
    }
    for (qsizetype i = prefix.size(); i < prefix.size() + kRandomDigits; ++i) {
        if (!QStringLiteral("0123456789abcdef").contains(name[i])) {
            return false;
        }
    }
    return true;
}

#ifdef Q_OS_UNIX
// The folder's entry of the rename on the disk too (errors ignored: not
// every file system syncs folders, and the data itself is synced already).
void syncFolder(const QString& folder) {
    const int fd = ::open(QFile::encodeName(folder).constData(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd >= 0) {
        ::fsync(fd);
        ::close(fd);
    }
}
#endif
} // namespace

// A file whose first failed write is remembered: later writes are refused,
// and commit() sees it even when the writer (QPdfWriter) never looked.
class SafeFile::Device : public QFile {
public:
    using QFile::QFile;
    bool failed() const { return failed_; }
    QString failure() const { return failure_; }
    qint64 written() const { return written_; }

protected:
    qint64 writeData(const char* data, qint64 len) override {
        if (failed_) {
            return -1;
        }
        // A short write is followed by another, which then names the
        // system's error ("No space left on device").
        qint64 done = 0;
        while (done < len) {
            const qint64 n = QFile::writeData(data + done, len - done);
            if (n <= 0) {
                failed_ = true;
                failure_ = errorString();
                return -1;
            }
            done += n;
        }
        written_ += done;
        return done;
    }

private:
    bool failed_ = false;
    QString failure_;
    qint64 written_ = 0;
};

SafeFile::SafeFile(const QString& path) : path_(path) {}

SafeFile::~SafeFile() { cancel(); }

bool SafeFile::fail(const QString& what) {
    error_ = Text::tr("cannot write %1: %2").arg(native(path_), what);
    cancel();
    return false;
}

bool SafeFile::open() {
    error_.clear();
    const QFileInfo info(path_);
    target_ = info.absoluteFilePath();
    if (info.isSymLink()) {
        // Replace the file the link names, keep the link.
        target_ = info.symLinkTarget();
    }
    const QFileInfo target(target_);
    if (target.exists() && !target.isFile()) {
        return fail(target.isDir() ? Text::tr("it is a folder") : Text::tr("it is not a regular file (a device or a pipe), and CrashSpeed replaces only regular files"));
    }
    if (!target.dir().exists()) {
        return fail(Text::tr("the folder %1 does not exist").arg(native(target.absolutePath())));
    }
    // A few names, in case one is taken; NewOnly never opens an existing file.
    for (int attempt = 0; attempt < 8; ++attempt) {
        file_ = std::make_unique<Device>(temporaryName(target_));
        if (file_->open(QIODevice::WriteOnly | QIODevice::NewOnly | QIODevice::Unbuffered)) {
            if (target.exists()) {
                file_->setPermissions(target.permissions());
            }
            return true;
        }
        if (QFile::exists(file_->fileName())) {
            continue;
        }
        const QString why = file_->errorString();
        file_.reset();
        return fail(why);
    }
    file_.reset();
    return fail(Text::tr("no temporary file could be created beside it"));
}

QIODevice* SafeFile::device() { return file_.get(); }

bool SafeFile::commit() {
    if (!file_ || !file_->isOpen()) {
        return fail(Text::tr("the file was not open"));
    }
    if (file_->failed()) {
        return fail(file_->failure());
    }
#ifdef Q_OS_UNIX
    if (::fsync(file_->handle()) != 0) {
        return fail(qt_error_string(errno));
    }
#endif
    const qint64 written = file_->written();
    file_->close();
    if (file_->error() != QFileDevice::NoError) {
        return fail(file_->errorString());
    }
    // What is on the disk is what was written, or the rename does not happen.
    if (QFileInfo(file_->fileName()).size() != written) {
        return fail(Text::tr("the file on the disk has %1 bytes, not the %2 written").arg(QFileInfo(file_->fileName()).size()).arg(written));
    }
    const QByteArray from = QFile::encodeName(file_->fileName());
    const QByteArray to = QFile::encodeName(target_);
    if (std::rename(from.constData(), to.constData()) != 0) {
        return fail(qt_error_string(errno));
    }
    file_.reset();  // renamed: nothing to remove
#ifdef Q_OS_UNIX
    syncFolder(QFileInfo(target_).absolutePath());
#endif
    for (const QString& old : leftovers(target_)) {
        QFile::remove(old);
    }
    return true;
}

void SafeFile::cancel() {
    if (file_) {
        file_->close();
        file_->remove();
        file_.reset();
    }
}

QStringList SafeFile::leftovers(const QString& path) {
    const QFileInfo info(path);
    const QDir dir = info.dir();
    QStringList out;
    const QStringList names = dir.entryList({QStringLiteral(".*") + kSuffix}, QDir::Files | QDir::Hidden | QDir::System);
    for (const QString& name : names) {
        if (isTemporaryOf(name, info.fileName())) {
            out << dir.filePath(name);
        }
    }
    return out;
}

QString writeFileSafely(const QString& path, const QByteArray& bytes) {
    SafeFile file(path);
    if (!file.open()) {
        return file.errorString();
    }
    file.device()->write(bytes);  // a failure is remembered; commit() names it
    if (!file.commit()) {
        return file.errorString();
    }
    return {};
}

} // namespace crashspeed::casefile
