// Every file CrashSpeed writes is complete or unchanged (issue #18 §1): a full
// disk (a real tmpfs of 64 KiB where this process may mount one, and always a
// file-size limit, which fails the write the same way), a file that is not a
// regular file, a link, kept permissions and interrupted saves' leftovers.
#include "casefile/case_io.h"
#include "casefile/case_json.h"
#include "casefile/safe_file.h"
#include "small_disk.h"

#include <QCryptographicHash>
#include <QDir>
#include <QFile>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include <csignal>

#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

using namespace crashspeed::casefile;

namespace {

const QString kExample = QStringLiteral(CRASHSPEED_SOURCE_DIR "/resources/examples/gbt-frontal.json");

QByteArray contents(const QString& path) {
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

QByteArray sha(const QString& path) { return QCryptographicHash::hash(contents(path), QCryptographicHash::Sha256).toHex(); }

// A file-size limit for the process while it lives: a write past it fails
// with EFBIG ("File too large") as a write past a full disk fails with
// ENOSPC, and needs no privilege.
class FileSizeLimit {
public:
    explicit FileSizeLimit(rlim_t bytes) {
        ::getrlimit(RLIMIT_FSIZE, &old_);
        previous_ = std::signal(SIGXFSZ, SIG_IGN);
        rlimit limit = old_;
        limit.rlim_cur = bytes;
        ::setrlimit(RLIMIT_FSIZE, &limit);
    }
    ~FileSizeLimit() {
        ::setrlimit(RLIMIT_FSIZE, &old_);
        std::signal(SIGXFSZ, previous_);
    }

private:
    rlimit old_{};
    void (*previous_)(int) = nullptr;
};

Case exampleCase() {
    const ReadResult r = loadCase(kExample);
    if (!r.ok()) {
        qFatal("example case: %s", qPrintable(r.error.text()));
    }
    return *r.value;
}

} // namespace

class TestSafeWrite : public QObject {
    Q_OBJECT

private slots:
    void fullDiskKeepsTheCase_data();
    void fullDiskKeepsTheCase();
    void fileSizeLimitKeepsTheFile();
    void refusesWhatIsNotARegularFile();
    void followsALinkAndKeepsPermissions();
    void leftoversGoAtTheNextSave();
};

void TestSafeWrite::fullDiskKeepsTheCase_data() {
    QTest::addColumn<qint64>("free");
    QTest::newRow("no byte free") << qint64(0);
    QTest::newRow("8 KiB free") << qint64(8 * 1024);
}

// §1 as reported: a case under 16 KiB on a 64 KiB tmpfs, the rest filled, an
// edit, a save: the save fails with the system's words and the file on the
// disk is the one that was there, byte for byte.
void TestSafeWrite::fullDiskKeepsTheCase() {
    QFETCH(qint64, free);
    crashspeed::testing::SmallDisk disk(64);
    if (!disk.mounted()) {
        QSKIP("mounting a tmpfs needs root; fileSizeLimitKeepsTheFile covers the same path");
    }
    const QString path = QDir(disk.path()).filePath(QStringLiteral("gbt-frontal.json"));
    QVERIFY(QFile::copy(kExample, path));
    const QByteArray before = sha(path);
    crashspeed::testing::fill(disk.path(), free);

    Case c = exampleCase();
    c.metadata.summary += QStringLiteral(" (edited)");
    const SaveResult s = saveCase(c, path);
    QVERIFY(!s.ok);
    QVERIFY2(s.error.contains(QStringLiteral("No space left on device")), qPrintable(s.error));
    QVERIFY2(s.error.contains(path), qPrintable(s.error));
    QCOMPARE(sha(path), before);
    QVERIFY(SafeFile::leftovers(path).isEmpty());
    // The same for a recovery file and for any other file written.
    const QString recovery = QDir(disk.path()).filePath(QStringLiteral("r.crashspeed-recovery.json"));
    QVERIFY(!saveRecovery(c, recovery, RecoveryInfo{path}).ok);
    QVERIFY(!QFile::exists(recovery));
    QVERIFY(!writeFileSafely(path, QByteArray(32 * 1024, 'y')).isEmpty());
    QCOMPARE(sha(path), before);

    // Room again: the same save goes through.
    QVERIFY(QFile::remove(QDir(disk.path()).filePath(QStringLiteral("filler"))));
    QVERIFY(saveCase(c, path).ok);
    QCOMPARE(loadCase(path).value->metadata.summary, c.metadata.summary);
}

void TestSafeWrite::fileSizeLimitKeepsTheFile() {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("case.json"));
    QVERIFY(QFile::copy(kExample, path));
    const QByteArray before = sha(path);
    Case c = exampleCase();
    c.metadata.summary = QString(20000, QLatin1Char('s'));  // a file of over 20 kB
    SaveResult s;
    {
        const FileSizeLimit limit(8192);
        s = saveCase(c, path);
    }
    QVERIFY(!s.ok);
    QVERIFY2(s.error.contains(QStringLiteral("File too large")), qPrintable(s.error));
    QCOMPARE(sha(path), before);
    QVERIFY(SafeFile::leftovers(path).isEmpty());
    QCOMPARE(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden), QStringList{QStringLiteral("case.json")});
}

void TestSafeWrite::refusesWhatIsNotARegularFile() {
    QTemporaryDir dir;
    const QString fifo = dir.filePath(QStringLiteral("pipe"));
    QCOMPARE(::mkfifo(QFile::encodeName(fifo).constData(), 0600), 0);
    QString error = writeFileSafely(fifo, "x");
    QVERIFY2(error.contains(QStringLiteral("not a regular file")), qPrintable(error));
    QFileInfo info(fifo);
    QVERIFY(!info.isFile() && info.exists());  // still the pipe
    error = writeFileSafely(QStringLiteral("/dev/null"), "x");
    QVERIFY2(error.contains(QStringLiteral("not a regular file")), qPrintable(error));
    error = writeFileSafely(dir.path(), "x");
    QVERIFY2(error.contains(QStringLiteral("folder")), qPrintable(error));
    error = writeFileSafely(dir.filePath(QStringLiteral("missing/x.json")), "x");
    QVERIFY2(error.contains(QStringLiteral("does not exist")), qPrintable(error));
}

void TestSafeWrite::followsALinkAndKeepsPermissions() {
    QTemporaryDir dir;
    const QString real = dir.filePath(QStringLiteral("real.json"));
    const QString link = dir.filePath(QStringLiteral("link.json"));
    QVERIFY(writeFileSafely(real, "old").isEmpty());
    QVERIFY(QFile::setPermissions(real, QFileDevice::ReadOwner | QFileDevice::WriteOwner | QFileDevice::ReadGroup));
    QVERIFY(QFile::link(real, link));
    QVERIFY(writeFileSafely(link, "new").isEmpty());
    QVERIFY(QFileInfo(link).isSymLink());
    QCOMPARE(contents(real), QByteArray("new"));
    QCOMPARE(QFile::permissions(real),
             QFileDevice::ReadOwner | QFileDevice::WriteOwner | QFileDevice::ReadUser | QFileDevice::WriteUser | QFileDevice::ReadGroup);
    // A new file gets the permissions of the umask, as any program's would.
    const mode_t mask = ::umask(022);
    const QString fresh = dir.filePath(QStringLiteral("fresh.json"));
    QVERIFY(writeFileSafely(fresh, "x").isEmpty());
    ::umask(mask);
    struct stat st {};
    QCOMPARE(::stat(QFile::encodeName(fresh).constData(), &st), 0);
    QCOMPARE(st.st_mode & 0777, mode_t(0644));
}

// A save killed before its rename leaves its complete temporary file; the
// next save of that case removes it, and nothing else.
void TestSafeWrite::leftoversGoAtTheNextSave() {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("case.json"));
    QVERIFY(writeFileSafely(path, "v1").isEmpty());
    {
        SafeFile killed(path);
        QVERIFY(killed.open());
        killed.device()->write("v2");
        // As if killed here: the temporary file stays (copied, since the
        // object removes its own when it goes).
        const QStringList left = SafeFile::leftovers(path);
        QCOMPARE(left.size(), 1);
        QVERIFY(QFile::copy(left.front(), dir.filePath(QStringLiteral(".case.json.crashspeed-0badc0de.part"))));
    }
    const QStringList others{QStringLiteral(".case.json.crashspeed-notmine.part"), QStringLiteral("case.json.backup"),
                             QStringLiteral(".other.json.crashspeed-0badc0de.part")};
    for (const QString& name : others) {
        QVERIFY(writeFileSafely(dir.filePath(name), "keep").isEmpty());
    }
    QCOMPARE(SafeFile::leftovers(path).size(), 1);
    QVERIFY(writeFileSafely(path, "v3").isEmpty());
    QVERIFY(SafeFile::leftovers(path).isEmpty());
    QCOMPARE(contents(path), QByteArray("v3"));
    for (const QString& name : others) {
        QCOMPARE(contents(dir.filePath(name)), QByteArray("keep"));
    }
}

QTEST_GUILESS_MAIN(TestSafeWrite)
#include "test_safe_write.moc"
