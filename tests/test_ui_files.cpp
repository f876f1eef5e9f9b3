// GUI tests (offscreen) of what issue #18 found losing data: a save onto a
// full disk, two writers on one file, and an attachment the dialog took but
// the case could not save. Through the shared UiTestFixture.
#include "gui_fixture.h"

#include "models/case_document.h"
#include "case/case_info_dialog.h"
#include "casefile/case_io.h"
#include "panel/form_panel.h"
#include "panel/input_row.h"
#include "shell/main_window.h"
#include "casefile/safe_file.h"
#include "small_disk.h"

#include <QCryptographicHash>
#include <QFileDialog>
#include <QProgressDialog>
#include <QPushButton>
#include <QLineEdit>
#include <QElapsedTimer>
#include <QtTest>

#include <memory>

using namespace crashspeed;
using namespace crashspeed::ui;
using crashspeed::test::typeInto;

namespace {

const QString kExample = QStringLiteral(CRASHSPEED_SOURCE_DIR "/resources/examples/gbt-frontal.json");
const QString kFrontal = QStringLiteral("gbt-frontal");

QByteArray sha(const QString& path) {
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? QCryptographicHash::hash(f.readAll(), QCryptographicHash::Sha256).toHex() : QByteArray();
}

double savedInput(const QString& path, const char* id) {
    const casefile::ReadResult r = casefile::loadCase(path);
    return r.ok() ? r.value->calculations[0].input(QString::fromLatin1(id))->value : -1;
}

// Another program (or CrashSpeed elsewhere) saves the case with m2 changed.
void saveElsewhere(const QString& path, double m2) {
    casefile::Case c = *casefile::loadCase(path).value;
    c.calculations[0].input(QStringLiteral("m2"))->value = m2;
    QVERIFY(casefile::saveCase(c, path).ok);
}

} // namespace

class TestUiFiles : public test::WindowSuite {
    Q_OBJECT

private slots:
    void init();
    void cleanup();

    void fullDiskKeepsCaseRecoveryAndMark();
    void recoveryThatCannotBeWrittenIsNotClaimed();
    void secondWindowIsWarnedAndOpensReadOnly();
    void fileChangedOnDiskIsNotOverwrittenSilently();
    void attachmentsTheDialogTakesCanBeSaved();
    void reportRunsOffTheGuiThreadAndCancels();

private:
    void openAndEdit(const QString& path, const QString& m1);
    QString writableExample(const QString& name) const;
    QTemporaryDir dir_;
};

void TestUiFiles::init() {
    fixture_->clearRecovery();
    CaseDocument::setRecoveryDirectory(fixture_->recoveryPath());
    QVERIFY(fixture_->openWindow(window_));
}

void TestUiFiles::cleanup() {
    test::UiTestFixture::closeWindow(window_);
    CaseDocument::setRecoveryDirectory(fixture_->recoveryPath());
    fixture_->verifyNoUnexpectedDialog();
}

// A copy of the example case in the test's folder that its owner may write;
// empty when it cannot be made.
QString TestUiFiles::writableExample(const QString& name) const {
    const QString path = dir_.filePath(name);
    return test::UiTestFixture::writableCopy(kExample, path) ? path : QString();
}

void TestUiFiles::openAndEdit(const QString& path, const QString& m1) {
    QVERIFY(window_->openCase(path));
    FormPanel* panel = window_->formPanel(kFrontal);
    QVERIFY(panel != nullptr);
    typeInto(panel->row("m1")->valueEdit(), m1, test::Leave::tab);
    QVERIFY(window_->isWindowModified());
}

// §1 as reported: the case on a 64 KiB tmpfs, the rest filled, m1 edited,
// Ctrl+S. The save fails and says why; the file is the one that was there;
// the unsaved mark and the recovery file (elsewhere) stay.
void TestUiFiles::fullDiskKeepsCaseRecoveryAndMark() {
    testing::SmallDisk disk(64);
    if (!disk.mounted()) {
        QSKIP("mounting a tmpfs needs root; test_safe_write covers the save itself under a file-size limit");
    }
    const QString path = QDir(disk.path()).filePath(QStringLiteral("gbt-frontal.json"));
    QVERIFY(QFile::copy(kExample, path));
    const QByteArray before = sha(path);
    openAndEdit(path, QStringLiteral("1600"));
    testing::fill(disk.path(), 0);

    fixture_->answerMessageBox(QMessageBox::Ok);
    QTest::keySequence(window_.get(), QKeySequence::Save);
    QTRY_VERIFY(fixture_->dialogHandled());
    QCOMPARE(fixture_->messageObjectName(), QStringLiteral("save-failed"));
    QVERIFY2(fixture_->messageText().contains(QStringLiteral("No space left on device")), qPrintable(fixture_->messageText()));
    QCOMPARE(sha(path), before);
    QVERIFY(window_->isWindowModified());
    QVERIFY(window_->document()->recoveryIsCurrent());
    const QString recovery = window_->document()->recoveryFile();
    QVERIFY2(fixture_->messageText().contains(QDir::toNativeSeparators(recovery)), qPrintable(fixture_->messageText()));
    const casefile::ReadResult kept = casefile::loadRecovery(recovery);
    QVERIFY(kept.ok());
    QCOMPARE(kept.value->calculations[0].input(QStringLiteral("m1"))->value, 1600.0);

    // Room again: the same Ctrl+S saves, and the recovery file goes.
    QVERIFY(QFile::remove(QDir(disk.path()).filePath(QStringLiteral("filler"))));
    QVERIFY(window_->saveCase());
    QCOMPARE(savedInput(path, "m1"), 1600.0);
    QVERIFY(!window_->isWindowModified());
    QVERIFY(!QFile::exists(recovery));
}

// Where the recovery file cannot be written either, the message says so
// instead of promising one.
void TestUiFiles::recoveryThatCannotBeWrittenIsNotClaimed() {
    const QString path = writableExample(QStringLiteral("no-recovery.json"));
    QVERIFY(!path.isEmpty());
    // A recovery folder that cannot be: its parent is a file.
    const QString blocker = dir_.filePath(QStringLiteral("blocker"));
    QVERIFY(casefile::writeFileSafely(blocker, "x").isEmpty());
    CaseDocument::setRecoveryDirectory(blocker + QStringLiteral("/recovery"));
    openAndEdit(path, QStringLiteral("1700"));
    QVERIFY(!window_->document()->recoveryIsCurrent());
    // The save fails too: the case's folder is now a file's name.
    fixture_->answerMessageBox(QMessageBox::Ok);
    QVERIFY(!window_->saveCaseAs(blocker + QStringLiteral("/case.json")));
    QVERIFY(fixture_->dialogHandled());
    QVERIFY2(fixture_->messageText().contains(QStringLiteral("NOT in a recovery file")), qPrintable(fixture_->messageText()));
    QVERIFY(!fixture_->messageText().contains(QStringLiteral("and in the recovery file")));
    QVERIFY(window_->isWindowModified());
}

// §2: a second CrashSpeed (here a second document in this process) opening
// a case that is open is told who has it, and opens it read-only.
void TestUiFiles::secondWindowIsWarnedAndOpensReadOnly() {
    const QString path = writableExample(QStringLiteral("shared.json"));
    QVERIFY(!path.isEmpty());
    CaseDocument first;
    QVERIFY(first.open(path).ok());
    QVERIFY(QFile::exists(CaseFileGuard::lockPath(path)));
    const QByteArray before = sha(path);

    fixture_->answerMessageBox(QStringLiteral("Open Read-Only"));
    QVERIFY(window_->openCase(path));
    QVERIFY(fixture_->dialogHandled());
    QCOMPARE(fixture_->messageObjectName(), QStringLiteral("case-locked"));
    QVERIFY2(fixture_->messageText().contains(QString::number(QCoreApplication::applicationPid())), qPrintable(fixture_->messageText()));
    QVERIFY(window_->document()->isReadOnly());
    QVERIFY2(window_->windowTitle().contains(QStringLiteral("(read-only)")), qPrintable(window_->windowTitle()));
    // Saving a read-only case asks for another name; cancelled, nothing is written.
    typeInto(window_->formPanel(kFrontal)->row("m1")->valueEdit(), QStringLiteral("1600"), test::Leave::tab);
    fixture_->expectDialog([](QDialog* dialog) {
        QVERIFY(qobject_cast<QFileDialog*>(dialog) != nullptr);
        dialog->reject();
    });
    QVERIFY(!window_->saveCase());
    QVERIFY(fixture_->dialogHandled());
    QCOMPARE(sha(path), before);
    QVERIFY(!window_->document()->save().ok);  // and the document refuses it too
    QCOMPARE(sha(path), before);
    // Save As to another file: saved there, no longer read-only.
    const QString copy = dir_.filePath(QStringLiteral("shared-copy.json"));
    QVERIFY(window_->saveCaseAs(copy));
    QVERIFY(!window_->document()->isReadOnly());
    QCOMPARE(savedInput(copy, "m1"), 1600.0);
    QCOMPARE(sha(path), before);

    // Cancel opens nothing.
    fixture_->answerMessageBox(QStringLiteral("Cancel"));
    QVERIFY(!window_->openCase(path));
    QCOMPARE(window_->document()->filePath(), QFileInfo(copy).absoluteFilePath());
    // Once the first one closes the case, no question.
    first.newCase();
    QVERIFY(!QFile::exists(CaseFileGuard::lockPath(path)));
    QVERIFY(window_->openCase(path));
    QVERIFY(!window_->document()->isReadOnly());
}

// §2: A and B have the case open (B "anyway"); A saves; B's save is not a
// silent overwrite: B is asked, and Cancel, Overwrite and Reload do what they say.
void TestUiFiles::fileChangedOnDiskIsNotOverwrittenSilently() {
    const QString path = writableExample(QStringLiteral("two-writers.json"));
    QVERIFY(!path.isEmpty());
    {
        CaseDocument first;
        QVERIFY(first.open(path).ok());
        fixture_->answerMessageBox(QStringLiteral("Open Anyway"));
        openAndEdit(path, QStringLiteral("1600"));
        QVERIFY(!window_->document()->isReadOnly());
    }
    saveElsewhere(path, 1400);  // A changed m2 and saved

    fixture_->answerMessageBox(QStringLiteral("Cancel"));
    QVERIFY(!window_->saveCase());
    QVERIFY(fixture_->dialogHandled());
    QCOMPARE(fixture_->messageObjectName(), QStringLiteral("changed-on-disk"));
    QCOMPARE(savedInput(path, "m2"), 1400.0);
    QCOMPARE(savedInput(path, "m1"), 1520.0);
    QVERIFY(window_->isWindowModified());

    fixture_->answerMessageBox(QStringLiteral("Overwrite"));
    QVERIFY(window_->saveCase());
    QCOMPARE(savedInput(path, "m1"), 1600.0);
    QCOMPARE(savedInput(path, "m2"), 1310.0);  // B's case, as B chose
    // Saved: the file is B's again, and the next save asks nothing.
    typeInto(window_->formPanel(kFrontal)->row("m1")->valueEdit(), QStringLiteral("1650"), test::Leave::tab);
    QVERIFY(window_->saveCase());
    QCOMPARE(savedInput(path, "m1"), 1650.0);

    // Changed once more elsewhere; Reload takes the file as it is now.
    saveElsewhere(path, 1450);
    typeInto(window_->formPanel(kFrontal)->row("m1")->valueEdit(), QStringLiteral("1700"), test::Leave::tab);
    fixture_->answerMessageBox(QStringLiteral("Reload"));
    QVERIFY(!window_->saveCase());
    QVERIFY(!window_->isWindowModified());
    QCOMPARE(window_->document()->caseData().calculations[0].input(QStringLiteral("m2"))->value, 1450.0);
    QCOMPARE(savedInput(path, "m1"), 1650.0);
}

// §3: an empty text is refused by the dialog with the case's own words; a
// name with "\" or bidirectional controls is made one the case takes; what
// the dialog takes, the case saves, and the recovery file holds it.
void TestUiFiles::attachmentsTheDialogTakesCanBeSaved() {
    const QString empty = dir_.filePath(QStringLiteral("empty.txt"));
    QVERIFY(casefile::writeFileSafely(empty, QByteArray()).isEmpty());
    const QString backslash = dir_.filePath(QStringLiteral("a\\b\u202Etxt.txt"));
    QVERIFY(casefile::writeFileSafely(backslash, "note\n").isEmpty());

    CaseInfoDialog dialog(casefile::Metadata{}, {}, window_.get());
    QString error;
    QVERIFY(!dialog.addAttachment(empty, casefile::Attachment::Role::Supplementary, &error));
    QVERIFY2(error.contains(QStringLiteral("empty")), qPrintable(error));
    QVERIFY(dialog.addAttachment(backslash, casefile::Attachment::Role::Supplementary, &error));
    QCOMPARE(dialog.attachments().size(), std::size_t(1));
    QCOMPARE(dialog.attachments()[0].name, QStringLiteral("a_b_txt.txt"));

    window_->document()->setCaseInfo(dialog.metadata(), dialog.attachments());
    QVERIFY(window_->document()->autosaveNow());
    QVERIFY(window_->document()->recoveryIsCurrent());
    const casefile::ReadResult recovered = casefile::loadRecovery(window_->document()->recoveryFile());
    QVERIFY2(recovered.ok(), qPrintable(recovered.error.text()));
    QCOMPARE(recovered.value->attachments[0].name, QStringLiteral("a_b_txt.txt"));
    QVERIFY(window_->saveCaseAs(dir_.filePath(QStringLiteral("with-attachment.json"))));
}

// §5: a report with heavy Monte Carlo runs is made off the GUI thread: the
// window's event loop goes on (the watchdog's timer finds the progress
// dialog), Cancel stops it, and nothing is written.
void TestUiFiles::reportRunsOffTheGuiThreadAndCancels() {
    casefile::Case c = *casefile::loadCase(QStringLiteral(CRASHSPEED_SOURCE_DIR "/resources/examples/pedestrian.json")).value;
    QVERIFY(c.calculations[1].uncertainty.has_value());  // throw-reconstruction's
    c.calculations[1].uncertainty->samples = casefile::limits::kMaxSamples;
    const casefile::Calculation heavy = c.calculations[1];
    for (int i = 0; i < 8; ++i) {
        c.calculations.push_back(heavy);  // about 8 s of Monte Carlo in all
    }
    window_->document()->setCase(c, QString());
    const QString pdf = dir_.filePath(QStringLiteral("cancelled.pdf"));
    bool seen = false;
    fixture_->expectDialog([&seen](QDialog* dialog) {
        auto* progress = qobject_cast<QProgressDialog*>(dialog);
        QVERIFY(progress != nullptr);
        QCOMPARE(progress->objectName(), QStringLiteral("report-progress"));
        seen = progress->isVisible();
        // As the user does: the Cancel button.
        const QList<QPushButton*> buttons = progress->findChildren<QPushButton*>();
        QCOMPARE(buttons.size(), 1);
        buttons.front()->click();
    });
    QElapsedTimer clock;
    clock.start();
    QVERIFY(!window_->exportPdf(pdf));
    QVERIFY(seen);
    QVERIFY2(clock.elapsed() < 6000, qPrintable(QString::number(clock.elapsed())));  // stopped, not run to the end
    QVERIFY(!QFile::exists(pdf));
    QVERIFY(QDir(dir_.path()).entryList({QStringLiteral(".cancelled.pdf*")}, QDir::Files | QDir::Hidden).isEmpty());
}

QTEST_MAIN(TestUiFiles)
#include "test_ui_files.moc"
