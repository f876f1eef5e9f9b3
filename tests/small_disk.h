// A small file system for tests of a full disk: a tmpfs mounted on a fresh
// folder (where this process may mount, i.e. as root), and filling it.
#pragma once

#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QtTest>

#include <algorithm>

#include <sys/mount.h>
#include <unistd.h>

namespace crashspeed::testing {

// Fills the file system of `folder` to the last byte, then frees `leave`
// bytes of it again.
inline void fill(const QString& folder, qint64 leave) {
    QFile filler(QDir(folder).filePath(QStringLiteral("filler")));
    QVERIFY(filler.open(QIODevice::WriteOnly | QIODevice::Unbuffered));
    const QByteArray block(4096, 'x');
    while (filler.write(block) == block.size()) {
    }
    filler.close();
    QVERIFY(filler.resize(std::max<qint64>(0, filler.size() - leave)));
}

// A tmpfs of `kib` KiB mounted on a fresh folder for the test's life;
// mounted() is false where mounting is not allowed.
class SmallDisk {
public:
    explicit SmallDisk(int kib) {
        if (::geteuid() != 0) {
            return;
        }
        const QByteArray options = "size=" + QByteArray::number(kib) + "k";
        mounted_ = ::mount("tmpfs", QFile::encodeName(dir_.path()).constData(), "tmpfs", 0, options.constData()) == 0;
    }
    ~SmallDisk() {
        if (mounted_) {
            ::umount2(QFile::encodeName(dir_.path()).constData(), MNT_DETACH);
        }
    }
    bool mounted() const { return mounted_; }
    QString path() const { return dir_.path(); }

private:
    QTemporaryDir dir_;
    bool mounted_ = false;
};

} // namespace crashspeed::testing
