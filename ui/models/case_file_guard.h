// Who else has a case's file: the lock beside it says that another CrashSpeed
// has it open, and the file as it was opened or last saved (size,
// modification time, SHA-256) says whether anyone changed it since, so that
// two writers never silently lose each other's edits (issue #18 §2).
#pragma once

#include <QByteArray>
#include <QDateTime>
#include <QLockFile>
#include <QString>

#include <memory>
#include <optional>

namespace crashspeed::ui {

class CaseFileGuard {
public:
    struct Holder {
        qint64 pid = 0;
        QString host;
        QString application;
    };

    // The lock of a case file: ".NAME.crashspeed-lock" beside it.
    static QString lockPath(const QString& casePath);
    // Who holds the lock of casePath, when another process (or another
    // document of this one) holds it. A lock whose process is gone is stale
    // and counts as free.
    std::optional<Holder> otherHolder(const QString& casePath) const;

    // Takes the lock of casePath (releasing any other it held). False when
    // someone else holds it.
    bool lock(const QString& casePath);
    void release();
    bool holdsLockOf(const QString& casePath) const;

    // Remembers the file as it is on the disk now (after opening or saving it).
    void remember(const QString& casePath);
    void forget();
    // The file on the disk is not the one remembered: its size, modification
    // time or content differ (a file that is gone has not changed: saving
    // writes it again and nobody's edits are lost).
    bool changedOnDisk() const;

private:
    struct Stamp {
        bool exists = false;
        qint64 size = -1;
        QDateTime modified;
        QByteArray sha256;
        friend bool operator==(const Stamp&, const Stamp&) = default;
    };
    static Stamp stampOf(const QString& path);

    std::unique_ptr<QLockFile> lock_;
    QString lockedPath_;
    QString rememberedPath_;
    Stamp remembered_;
};

} // namespace crashspeed::ui
