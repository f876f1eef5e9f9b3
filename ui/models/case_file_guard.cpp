#include "models/case_file_guard.h"

#include <QCryptographicHash>
#include <QDir>
#include <QFile>
#include <QFileInfo>

namespace crashspeed::ui {

QString CaseFileGuard::lockPath(const QString& casePath) {
    const QFileInfo info(casePath);
    return info.absoluteDir().filePath(QLatin1Char('.') + info.fileName() + QStringLiteral(".crashspeed-lock"));
}

std::optional<CaseFileGuard::Holder> CaseFileGuard::otherHolder(const QString& casePath) const {
    if (holdsLockOf(casePath)) {
        return std::nullopt;
    }
    QLockFile probe(lockPath(casePath));
    probe.setStaleLockTime(0);  // only a lock whose process is gone is stale
    if (probe.tryLock(0)) {
        probe.unlock();
        return std::nullopt;
    }
    if (probe.error() != QLockFile::LockFailedError) {
        return std::nullopt;  // no lock can be made there (a read-only folder): nobody holds one
    }
    Holder h;
    probe.getLockInfo(&h.pid, &h.host, &h.application);
    return h;
}

bool CaseFileGuard::lock(const QString& casePath) {
    const QString absolute = QFileInfo(casePath).absoluteFilePath();
    if (holdsLockOf(absolute)) {
        return true;
    }
    auto next = std::make_unique<QLockFile>(lockPath(absolute));
    next->setStaleLockTime(0);
    if (!next->tryLock(0)) {
        // A folder where no lock can be made (read-only media) locks nobody out.
        return next->error() != QLockFile::LockFailedError;
    }
    release();
    lock_ = std::move(next);
    lockedPath_ = absolute;
    return true;
}

void CaseFileGuard::release() {
    lock_.reset();  // unlocks and removes the lock file
    lockedPath_.clear();
}

bool CaseFileGuard::holdsLockOf(const QString& casePath) const {
    return lock_ != nullptr && !lockedPath_.isEmpty() && lockedPath_ == QFileInfo(casePath).absoluteFilePath();
}

CaseFileGuard::Stamp CaseFileGuard::stampOf(const QString& path) {
    Stamp s;
    const QFileInfo info(path);
    if (!info.isFile()) {
        return s;
    }
    s.exists = true;
    s.size = info.size();
    s.modified = info.lastModified();
    QFile file(path);
    if (file.open(QIODevice::ReadOnly)) {
        QCryptographicHash hash(QCryptographicHash::Sha256);
        hash.addData(&file);
        s.sha256 = hash.result();
    }
    return s;
}

void CaseFileGuard::remember(const QString& casePath) {
    rememberedPath_ = QFileInfo(casePath).absoluteFilePath();
    remembered_ = stampOf(rememberedPath_);
}

void CaseFileGuard::forget() {
    rememberedPath_.clear();
    remembered_ = {};
}

bool CaseFileGuard::changedOnDisk() const {
    if (rememberedPath_.isEmpty() || !remembered_.exists) {
        return false;
    }
    // A file that is gone lost nobody's edits: saving writes it again.
    const Stamp now = stampOf(rememberedPath_);
    return now.exists && !(now == remembered_);
}

} // namespace crashspeed::ui
