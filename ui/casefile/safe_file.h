// Writing a file so that it is either complete or unchanged: every file
// CrashSpeed writes (case, recovery, report, CSV) goes through SafeFile.
//
// The bytes go to a hidden temporary file beside the target
// (".NAME.crashspeed-XXXXXXXX.part"); every write is checked as it happens
// (unbuffered, so a full disk is seen at the write that hits it, not at a
// flush nobody checks), the data is synced to the disk, and only then is the
// temporary renamed over the target. On any failure the temporary goes and
// the target is untouched. QSaveFile was not enough: in Qt 6.4 its commit()
// renames over the target even when the final flush failed (ENOSPC), which
// turned a full disk into an empty case file.
//
// A target that exists and is not a regular file (a FIFO, a device, a
// folder) is refused, never replaced. A symbolic link is followed: the file
// it names is replaced and the link stays.
#pragma once

#include <QByteArray>
#include <QString>

#include <memory>

class QIODevice;

namespace crashspeed::casefile {

class SafeFile {
public:
    explicit SafeFile(const QString& path);
    ~SafeFile();  // not committed: the temporary file is removed
    SafeFile(const SafeFile&) = delete;
    SafeFile& operator=(const SafeFile&) = delete;

    // Creates the temporary file. False with errorString() when the target
    // cannot be written (not a regular file, folder missing or read-only).
    bool open();
    // Where to write. Valid between open() and commit()/cancel().
    QIODevice* device();
    // Checks every write, syncs and renames over the target. False with
    // errorString() on any failure; the target is then unchanged.
    bool commit();
    // Drops what was written; the target is unchanged.
    void cancel();
    // Why the last step failed, naming the file: "No space left on device".
    QString errorString() const { return error_; }
    QString path() const { return path_; }

    // The temporary files of saves of `path` that were interrupted (killed
    // before the rename), as left beside it; they are removed by the next
    // successful commit() to the same target.
    static QStringList leftovers(const QString& path);

private:
    class Device;
    bool fail(const QString& what);
    QString path_;    // the target as given
    QString target_;  // the regular file to replace (a link resolved)
    std::unique_ptr<Device> file_;
    QString error_;
};

// The whole of `bytes` to `path` through a SafeFile. Empty on success, else
// the error (naming the file).
QString writeFileSafely(const QString& path, const QByteArray& bytes);

} // namespace crashspeed::casefile
