// GUI tests (offscreen) of the case in the application: a case built in the
// panels, saved and opened again; undo and redo of every kind of edit; the
// recovery file after a crash; a failed save; the unsaved-changes question;
// the exports. Through the shared UiTestFixture.
#include "gui_fixture.h"
#include "widgets/elided_label.h"
#include "test_support.h"

#include "panel/basis_dialog.h"
#include "models/case_bridge.h"
#include "models/case_document.h"
#include "case/case_info_dialog.h"
#include "casefile/case_io.h"
#include "case/case_view.h"
#include "panel/chart_tabs.h"
#include "models/form_model.h"
#include "panel/form_panel.h"
#include "panel/input_row.h"
#include "shell/main_window.h"
#include "models/number_format.h"
#include "charts/histogram_chart.h"
#include "registry.h"
#include "uncertainty/uncertainty_inputs.h"
#include "models/uncertainty_runner.h"
#include "uncertainty/uncertainty_view.h"

#include <QButtonGroup>
#include <QCheckBox>
#include <QClipboard>
#include <QComboBox>
#include <QDateEdit>
#include <QLabel>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QRadioButton>
#include <QSignalSpy>
#include <QTableWidget>
#include <QToolButton>
#include <QTreeWidget>
#include <QUndoStack>
#include <QtTest>

#include <memory>
#include <unistd.h>

using namespace crashspeed;
using namespace crashspeed::ui;
using crashspeed::test::typeInto;

namespace {

const QString kFrontal = QStringLiteral("gbt-frontal");
const QString kThrow = QStringLiteral("throw-analysis");

void chooseChoice(InputRow* row, int index) {
    if (QButtonGroup* group = row->choiceGroup()) {
        QTest::mouseClick(group->button(index), Qt::LeftButton);
    } else {
        row->choiceCombo()->setCurrentIndex(index);
        emit row->choiceCombo()->activated(index);
    }
}

QByteArray fileBytes(const QString& path) {
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

// A small PNG for the scene diagram.
QString writeDiagram(const QString& dir) {
    QImage image(64, 48, QImage::Format_RGB32);
    image.fill(Qt::white);
    const QString path = QDir(dir).filePath(QStringLiteral("现场图.png"));
    image.save(path, "PNG");
    return path;
}

} // namespace

class TestUiCase : public test::WindowSuite {
    Q_OBJECT

private slots:
    void init();

    void titleShowsFileAndModifiedMark();
    void caseInfoShowsTheDraftedOpinion();
    void roundTripThroughTheGui();
    void undoRedoValueRangeChoiceBasis();
    void undoRedoCaseEdits();
    void openingACalculationPutsItBack();
    void recoveryAfterCrash();
    void autosaveTimerWritesRecovery();
    void failedSaveKeepsTheOldFile();
    void unsavedChangesPromptOnClose();
    void openAsksAboutUnsavedChanges();
    void recentFiles();
    void exports();
    void uncertaintyKeptUndoneAndReopened();
    void uncertaintyFromAFileSurvivesThePanel();
    void percentilesAreTypedMarkedUndoneAndRun();
    void percentileNamesAreOrdinals();

private:
    void setBasis(FormPanel* panel, const char* input, BasisDialog::Kind kind, const QString& note);
    void fillCaseInfo(const QString& diagram);

    QTemporaryDir dir_;
};

void TestUiCase::init() {
    fixture_->language().apply(QStringLiteral("en"));
    fixture_->clearRecovery();
    QVERIFY(fixture_->openWindow(window_));
}

void TestUiCase::setBasis(FormPanel* panel, const char* input, BasisDialog::Kind kind, const QString& note) {
    fixture_->expectDialog([kind, note](QDialog* dialog) {
        auto* basis = qobject_cast<BasisDialog*>(dialog);
        QVERIFY(basis);
        basis->setKind(kind);
        basis->setNote(note);
        basis->accept();
    });
    QTest::mouseClick(panel->row(input)->basisButton(), Qt::LeftButton);
    QTRY_VERIFY(fixture_->dialogHandled());
}

void TestUiCase::fillCaseInfo(const QString& diagram) {
    fixture_->expectDialog([diagram](QDialog* dialog) {
        auto* info = qobject_cast<CaseInfoDialog*>(dialog);
        QVERIFY(info);
        auto text = [info](const char* name, const QString& value) {
            if (auto* edit = info->findChild<QLineEdit*>(QLatin1String(name))) {
                edit->setText(value);
            } else {
                auto* plain = info->findChild<QPlainTextEdit*>(QLatin1String(name));
                QVERIFY2(plain, name);
                plain->setPlainText(value);
            }
        };
        text("case-number", QStringLiteral("示例鉴〔2024〕车速 017 号"));
        text("commissioning-party", QStringLiteral("某市公安局交通警察支队"));
        text("institution", QStringLiteral("某司法鉴定所"));
        text("summary", QStringLiteral("两车正面碰撞。"));
        text("vehicle-data", QStringLiteral("车1：1520 kg"));
        text("damage", QStringLiteral("车1 前部变形"));
        text("notes", QStringLiteral("free notes"));
        info->findChild<QCheckBox*>(QStringLiteral("accepted-given"))->setChecked(true);
        info->findChild<QDateEdit*>(QStringLiteral("accepted"))->setDate(QDate(2024, 3, 12));
        QTest::mouseClick(info->findChild<QPushButton*>(QStringLiteral("add-examiner")), Qt::LeftButton);
        auto* examiners = info->findChild<QTableWidget*>(QStringLiteral("examiners"));
        examiners->item(0, 0)->setText(QStringLiteral("张三"));
        examiners->item(0, 1)->setText(QStringLiteral("310000000001"));
        QString error;
        QVERIFY2(info->addAttachment(diagram, casefile::Attachment::Role::SceneDiagram, &error), qPrintable(error));
        info->accept();
    });
    QVERIFY(window_->editCaseInfo());
    QVERIFY(fixture_->dialogHandled());
}

void TestUiCase::caseInfoShowsTheDraftedOpinion() {
    // No opinion in the case: the field shows the draft, marked as drafted,
    // and keeps none (the report drafts it) until it is changed or confirmed.
    casefile::Metadata none;
    const QString draft = QStringLiteral("1 车事故瞬间车速约为 41.88～43.49 km/h。");
    {
        CaseInfoDialog dialog(none, {});
        dialog.setDraftOpinion(draft);
        auto* opinion = dialog.findChild<QPlainTextEdit*>(QStringLiteral("opinion"));
        auto* state = dialog.findChild<QLabel*>(QStringLiteral("opinion-state"));
        auto* confirm = dialog.findChild<QCheckBox*>(QStringLiteral("confirm-opinion"));
        QVERIFY(opinion && state && confirm);
        QCOMPARE(opinion->toPlainText(), draft);
        QVERIFY(dialog.opinionDrafted());
        QVERIFY(!state->isHidden() && !confirm->isHidden());
        QVERIFY(dialog.metadata().opinion.isEmpty());
        confirm->setChecked(true);
        QVERIFY(!dialog.opinionDrafted());
        QCOMPARE(dialog.metadata().opinion, draft);
        confirm->setChecked(false);
        opinion->setPlainText(draft + QStringLiteral("（经复核）"));
        QVERIFY(!dialog.opinionDrafted());
        QCOMPARE(dialog.metadata().opinion, draft + QStringLiteral("（经复核）"));
    }
    // The examiner's own opinion: shown as written, no draft, no mark.
    casefile::Metadata own;
    own.opinion = QStringLiteral("written");
    CaseInfoDialog dialog(own, {});
    dialog.setDraftOpinion(draft);
    QCOMPARE(dialog.findChild<QPlainTextEdit*>(QStringLiteral("opinion"))->toPlainText(), QStringLiteral("written"));
    QVERIFY(!dialog.opinionDrafted());
    QVERIFY(dialog.findChild<QLabel*>(QStringLiteral("opinion-state"))->isHidden());
    QCOMPARE(dialog.metadata().opinion, QStringLiteral("written"));
}

void TestUiCase::titleShowsFileAndModifiedMark() {
    QVERIFY(window_->windowTitle().contains(QStringLiteral("Untitled")));
    QVERIFY(!window_->isWindowModified());
    // A scratch panel is not the case: no unsaved changes.
    FormPanel* panel = showPanel(kThrow);
    typeInto(panel->row("vc0")->valueEdit(), QStringLiteral("60"), test::Leave::tab);
    QVERIFY(!window_->isWindowModified());
    QCOMPARE(window_->addCurrentToCase(), 0);
    QVERIFY(window_->isWindowModified());
    QVERIFY(window_->windowTitle().contains(QStringLiteral("[*]")));
    const QString path = QDir(dir_.path()).filePath(QStringLiteral("title.json"));
    QVERIFY(window_->saveCaseAs(path));
    QVERIFY(!window_->isWindowModified());
    QVERIFY2(window_->windowTitle().startsWith(QStringLiteral("CrashSpeed — title.json[*]")), qPrintable(window_->windowTitle()));
    // The panel now edits the case's calculation: an edit marks the case.
    typeInto(panel->row("vc0")->valueEdit(), QStringLiteral("61"), test::Leave::tab);
    QVERIFY(window_->isWindowModified());
    QCOMPARE(window_->document()->calculation(0).input(QStringLiteral("vc0"))->value, 61.0);
    // Typed back to the saved value: nothing unsaved.
    typeInto(panel->row("vc0")->valueEdit(), QStringLiteral("60"), test::Leave::tab);
    QVERIFY(!window_->isWindowModified());
    QVERIFY(panel->caseLabel()->text().contains(QStringLiteral("Calculation 1")));
}

void TestUiCase::roundTripThroughTheGui() {
    const QString diagram = writeDiagram(dir_.path());
    // Calculation 1: the frontal collision, with a value, a range from
    // Annex B, a choice and bases of every kind.
    FormPanel* frontal = showPanel(kFrontal);
    typeInto(frontal->row("m1")->valueEdit(), QStringLiteral("1520"), test::Leave::tab);
    setBasis(frontal, "m1", BasisDialog::Kind::text, QStringLiteral("车辆检验记录"));
    typeInto(frontal->row("s1")->valueEdit(), QStringLiteral("3,2"), test::Leave::tab);  // decimal comma
    setBasis(frontal, "s1", BasisDialog::Kind::measured, QStringLiteral("现场图"));
    QVERIFY(fixture_->pickAnnexCell(frontal->row("phi1"), 4, 1));
    InputRow* m2 = frontal->row("m2");
    QTest::mouseClick(m2->rangeButton(), Qt::LeftButton);
    typeInto(m2->lowEdit(), QStringLiteral("1290"), test::Leave::tab);
    typeInto(m2->highEdit(), QStringLiteral("1330"), test::Leave::tab);
    chooseChoice(frontal->row("shape"), 0);
    QVERIFY(frontal->model().evaluation().ok());
    QTest::mouseClick(frontal->addToCaseButton(), Qt::LeftButton);
    QCOMPARE(window_->document()->calculationCount(), 1);
    // Its label through the case view's dialog.
    fixture_->expectDialog([](QDialog* dialog) {
        auto* label = dialog->findChild<QLineEdit*>(QStringLiteral("calculation-label"));
        QVERIFY(label);
        label->setText(QStringLiteral("车1 与车2 正面碰撞"));
        dialog->findChild<QPlainTextEdit*>(QStringLiteral("calculation-notes"))->setPlainText(QStringLiteral("note"));
        dialog->accept();
    });
    QTest::mouseClick(window_->caseView()->findChild<QPushButton*>(QStringLiteral("case-rename")), Qt::LeftButton);
    QTRY_VERIFY(fixture_->dialogHandled());
    // Calculation 2: the pedestrian throw, μ from Table B.4.
    FormPanel* throwPanel = showPanel(kThrow);
    typeInto(throwPanel->row("vc0")->valueEdit(), QStringLiteral("52"), test::Leave::tab);
    QVERIFY(fixture_->pickAnnexCell(throwPanel->row("mu"), 0, 0));
    QCOMPARE(window_->addCurrentToCase(), 1);
    fillCaseInfo(diagram);

    const casefile::Case built = window_->document()->caseData();
    QCOMPARE(built.calculations.size(), std::size_t(2));
    const casefile::Calculation& c1 = built.calculations[0];
    QCOMPARE(c1.label, QStringLiteral("车1 与车2 正面碰撞"));
    QCOMPARE(c1.input(QStringLiteral("m1"))->value, 1520.0);
    QCOMPARE(c1.input(QStringLiteral("m1"))->basis, casefile::Basis::fromText(QStringLiteral("车辆检验记录")));
    QCOMPARE(c1.input(QStringLiteral("s1"))->value, 3.2);
    QCOMPARE(c1.input(QStringLiteral("s1"))->basis, casefile::Basis::measured(QStringLiteral("现场图")));
    QCOMPARE(c1.input(QStringLiteral("phi1"))->kind, casefile::InputEntry::Kind::Range);
    QCOMPARE(c1.input(QStringLiteral("phi1"))->basis, casefile::Basis::annex(QStringLiteral("B.1"), 4, 1));
    QCOMPARE(c1.input(QStringLiteral("m2"))->kind, casefile::InputEntry::Kind::Range);
    QCOMPARE(c1.input(QStringLiteral("m2"))->min, 1290.0);
    QCOMPARE(c1.input(QStringLiteral("m2"))->max, 1330.0);
    QCOMPARE(c1.input(QStringLiteral("shape"))->choice, QStringLiteral("a1"));
    QCOMPARE(built.metadata.examiners.size(), std::size_t(1));
    QCOMPARE(built.metadata.accepted, QDate(2024, 3, 12));
    QCOMPARE(built.attachments.size(), std::size_t(1));
    QCOMPARE(built.attachments[0].role, casefile::Attachment::Role::SceneDiagram);

    const QString path = QDir(dir_.path()).filePath(QStringLiteral("round-trip.json"));
    QVERIFY(window_->saveCaseAs(path));
    QVERIFY(!window_->isWindowModified());
    window_.reset();
    QVERIFY(fixture_->recoveryFiles().isEmpty());  // saved: nothing to recover

    // A new window opens it: the same case, and the panels show it.
    QVERIFY(fixture_->openWindow(window_));
    QVERIFY(window_->openCase(path));
    QVERIFY(window_->document()->caseData() == built ||
            (window_->document()->caseData().metadata == built.metadata &&
             window_->document()->caseData().attachments == built.attachments));
    const casefile::Case& opened = window_->document()->caseData();
    QCOMPARE(opened.calculations.size(), built.calculations.size());
    for (std::size_t i = 0; i < opened.calculations.size(); ++i) {
        QCOMPARE(opened.calculations[i].formId, built.calculations[i].formId);
        QCOMPARE(opened.calculations[i].label, built.calculations[i].label);
        QCOMPARE(opened.calculations[i].notes, built.calculations[i].notes);
        QVERIFY2(opened.calculations[i].inputs == built.calculations[i].inputs, qPrintable(QString::number(i)));
    }
    QCOMPARE(window_->currentEntry(), kFrontal);  // opening shows the first calculation
    FormPanel* reopened = window_->formPanel(kFrontal);
    QCOMPARE(reopened->row("m1")->valueEdit()->text(), QStringLiteral("1520"));
    QCOMPARE(reopened->row("s1")->valueEdit()->text(), QStringLiteral("3.2"));
    QVERIFY(reopened->row("m2")->rangeButton()->isChecked());
    QCOMPARE(reopened->row("m2")->lowEdit()->text(), QStringLiteral("1290"));
    QVERIFY(reopened->findChild<ElidedLabel*>(QStringLiteral("basis-text-m1"))->text().contains(QStringLiteral("车辆检验记录")));
    QVERIFY(reopened->findChild<ElidedLabel*>(QStringLiteral("basis-text-s1"))->text().contains(QStringLiteral("measured")));
    QVERIFY(reopened->findChild<ElidedLabel*>(QStringLiteral("basis-text-phi1"))->text().contains(QStringLiteral("B.1")));
    QCOMPARE(reopened->model().input(reopened->form().inputIndex("shape")).choice, 0);
    QVERIFY(!window_->isWindowModified());
    QCOMPARE(window_->caseView()->list()->topLevelItemCount(), 2);
}

void TestUiCase::undoRedoValueRangeChoiceBasis() {
    FormPanel* panel = showPanel(kFrontal);
    QCOMPARE(window_->addCurrentToCase(), 0);
    CaseDocument* doc = window_->document();
    QAction* undo = window_->action(QStringLiteral("undo"));
    QAction* redo = window_->action(QStringLiteral("redo"));
    auto entry = [doc](const char* id) { return *doc->calculation(0).input(QLatin1String(id)); };

    // A value: the keystrokes of one field are one step.
    QLineEdit* m1 = panel->row("m1")->valueEdit();
    const int before = doc->undoStack()->index();
    typeInto(m1, QStringLiteral("1525"), test::Leave::tab);
    QCOMPARE(doc->undoStack()->index(), before + 1);
    QCOMPARE(entry("m1").value, 1525.0);
    undo->trigger();
    QCOMPARE(m1->text(), QStringLiteral("1500"));
    QCOMPARE(entry("m1").value, 1500.0);
    redo->trigger();
    QCOMPARE(m1->text(), QStringLiteral("1525"));
    QCOMPARE(entry("m1").value, 1525.0);
    // Ctrl+Z in the field is the document's undo too.
    m1->setFocus();
    QTest::keySequence(m1, QKeySequence::Undo);
    QCOMPARE(m1->text(), QStringLiteral("1500"));
    QTest::keySequence(m1, QKeySequence::Redo);
    QCOMPARE(m1->text(), QStringLiteral("1525"));

    // A range: the toggle, then each end.
    InputRow* s1 = panel->row("s1");
    QTest::mouseClick(s1->rangeButton(), Qt::LeftButton);
    typeInto(s1->lowEdit(), QStringLiteral("2.8"), test::Leave::tab);
    typeInto(s1->highEdit(), QStringLiteral("3.4"), test::Leave::tab);
    QCOMPARE(entry("s1").kind, casefile::InputEntry::Kind::Range);
    QCOMPARE(entry("s1").max, 3.4);
    undo->trigger();
    QCOMPARE(s1->highEdit()->text(), QStringLiteral("3"));
    QCOMPARE(entry("s1").max, 3.0);
    undo->trigger();
    QCOMPARE(entry("s1").min, 3.0);
    undo->trigger();
    QVERIFY(!s1->rangeButton()->isChecked());
    QCOMPARE(entry("s1").kind, casefile::InputEntry::Kind::Value);
    redo->trigger();
    redo->trigger();
    redo->trigger();
    QCOMPARE(entry("s1").kind, casefile::InputEntry::Kind::Range);
    QCOMPARE(s1->lowEdit()->text(), QStringLiteral("2.8"));
    QCOMPARE(s1->highEdit()->text(), QStringLiteral("3.4"));

    // A choice.
    const int shape = panel->form().inputIndex("shape");
    chooseChoice(panel->row("shape"), 0);
    QCOMPARE(entry("shape").choice, QStringLiteral("a1"));
    undo->trigger();
    QCOMPARE(entry("shape").choice, QStringLiteral("a2"));
    QCOMPARE(panel->model().input(shape).choice, 1);
    redo->trigger();
    QCOMPARE(panel->model().input(shape).choice, 0);

    // Bases: an Annex B pick, then a text basis replacing it.
    QVERIFY(fixture_->pickAnnexCell(panel->row("phi1"), 4, 1));
    QCOMPARE(entry("phi1").basis.kind, casefile::Basis::Kind::Annex);
    setBasis(panel, "phi1", BasisDialog::Kind::text, QStringLiteral("现场勘验"));
    QCOMPARE(entry("phi1").basis, casefile::Basis::fromText(QStringLiteral("现场勘验")));
    undo->trigger();
    QCOMPARE(entry("phi1").basis, casefile::Basis::annex(QStringLiteral("B.1"), 4, 1));
    QVERIFY(panel->findChild<ElidedLabel*>(QStringLiteral("basis-text-phi1"))->text().contains(QStringLiteral("B.1")));
    undo->trigger();  // the pick itself
    QCOMPARE(entry("phi1").basis.kind, casefile::Basis::Kind::None);
    QCOMPARE(entry("phi1").value, 0.7);
    redo->trigger();
    redo->trigger();
    QCOMPARE(entry("phi1").basis.text, QStringLiteral("现场勘验"));
    setBasis(panel, "m1", BasisDialog::Kind::measured, QString());
    QCOMPARE(entry("m1").basis, casefile::Basis::measured(QString()));
    undo->trigger();
    QCOMPARE(entry("m1").basis.kind, casefile::Basis::Kind::None);

    // Reset of the panel: one step.
    window_->action(QStringLiteral("reset"))->trigger();
    QCOMPARE(entry("m1").value, 1500.0);
    QCOMPARE(entry("s1").kind, casefile::InputEntry::Kind::Value);
    undo->trigger();
    QCOMPARE(entry("m1").value, 1525.0);
    QCOMPARE(entry("s1").kind, casefile::InputEntry::Kind::Range);
    QCOMPARE(s1->lowEdit()->text(), QStringLiteral("2.8"));

    // Undo all the way: the case as it was when the calculation was added.
    while (doc->undoStack()->canUndo() && doc->undoStack()->index() > 1) {
        undo->trigger();
    }
    QVERIFY(doc->calculation(0) == casefile::newCalculation(panel->form()));
}

void TestUiCase::undoRedoCaseEdits() {
    CaseDocument* doc = window_->document();
    QAction* undo = window_->action(QStringLiteral("undo"));
    QAction* redo = window_->action(QStringLiteral("redo"));
    showPanel(kThrow);
    QCOMPARE(window_->addCurrentToCase(), 0);
    showPanel(kFrontal);
    QCOMPARE(window_->addCurrentToCase(), 1);
    fillCaseInfo(writeDiagram(dir_.path()));
    QCOMPARE(doc->caseData().metadata.commissioningParty, QStringLiteral("某市公安局交通警察支队"));
    QCOMPARE(doc->caseData().attachments.size(), std::size_t(1));
    undo->trigger();
    QVERIFY(doc->caseData().metadata == casefile::Metadata{});
    QVERIFY(doc->caseData().attachments.empty());
    redo->trigger();
    QCOMPARE(doc->caseData().metadata.caseNumber, QStringLiteral("示例鉴〔2024〕车速 017 号"));
    QCOMPARE(doc->caseData().attachments.size(), std::size_t(1));
    // Remove a calculation: its panel no longer edits the case; undo brings both back.
    QCOMPARE(doc->panelCalculation(kFrontal), 1);
    window_->caseView()->selectCalculation(1);
    QTest::mouseClick(window_->caseView()->findChild<QPushButton*>(QStringLiteral("case-remove")), Qt::LeftButton);
    QCOMPARE(doc->calculationCount(), 1);
    QCOMPARE(doc->panelCalculation(kFrontal), -1);
    QVERIFY(window_->formPanel(kFrontal)->caseLabel()->text().contains(QStringLiteral("Not in the case")));
    undo->trigger();
    QCOMPARE(doc->calculationCount(), 2);
    QCOMPARE(doc->panelCalculation(kFrontal), 1);
    // Undo the additions: an empty case, not modified.
    undo->trigger();  // case information
    undo->trigger();  // add frontal
    undo->trigger();  // add throw
    QCOMPARE(doc->calculationCount(), 0);
    QVERIFY(!doc->isModified());
    QVERIFY(!window_->isWindowModified());
}

void TestUiCase::openingACalculationPutsItBack() {
    CaseDocument* doc = window_->document();
    FormPanel* panel = showPanel(kThrow);
    typeInto(panel->row("vc0")->valueEdit(), QStringLiteral("45"), test::Leave::tab);
    QCOMPARE(window_->addCurrentToCase(), 0);
    // Another calculation of the same form: the panel edits that one now.
    QCOMPARE(window_->addCurrentToCase(), 1);
    typeInto(panel->row("vc0")->valueEdit(), QStringLiteral("55"), test::Leave::tab);
    QCOMPARE(doc->calculation(0).input(QStringLiteral("vc0"))->value, 45.0);
    QCOMPARE(doc->calculation(1).input(QStringLiteral("vc0"))->value, 55.0);
    window_->showEntry(kFrontal);
    // Opening calculation 1 from the case view puts it in its panel.
    auto* list = window_->caseView()->list();
    list->setCurrentItem(list->topLevelItem(0));
    QTest::mouseClick(window_->caseView()->findChild<QPushButton*>(QStringLiteral("case-open")), Qt::LeftButton);
    QCOMPARE(window_->currentEntry(), kThrow);
    QCOMPARE(panel->row("vc0")->valueEdit()->text(), QStringLiteral("45"));
    QCOMPARE(doc->panelCalculation(kThrow), 0);
    typeInto(panel->row("vc0")->valueEdit(), QStringLiteral("46"), test::Leave::tab);
    QCOMPARE(doc->calculation(0).input(QStringLiteral("vc0"))->value, 46.0);
    QCOMPARE(doc->calculation(1).input(QStringLiteral("vc0"))->value, 55.0);
    // Undo goes back through the opening: the panel edits calculation 2 again.
    window_->action(QStringLiteral("undo"))->trigger();
    window_->action(QStringLiteral("undo"))->trigger();
    QCOMPARE(doc->panelCalculation(kThrow), 1);
    QCOMPARE(panel->row("vc0")->valueEdit()->text(), QStringLiteral("55"));
}

void TestUiCase::recoveryAfterCrash() {
    CaseDocument* doc = window_->document();
    FormPanel* panel = showPanel(kThrow);
    typeInto(panel->row("vc0")->valueEdit(), QStringLiteral("47"), test::Leave::tab);
    QCOMPARE(window_->addCurrentToCase(), 0);
    setBasis(panel, "vc0", BasisDialog::Kind::text, QStringLiteral("监控视频"));
    QVERIFY(doc->autosaveNow());
    const QString recovery = doc->recoveryFile();
    QVERIFY(QFile::exists(recovery));
    QVERIFY(casefile::loadRecovery(recovery).ok());
    const casefile::Case before = doc->caseData();
    // The crash: the process ends without closing the window. The running
    // window's recovery file is not offered while it lives.
    QVERIFY(CaseDocument::orphanedRecoveryFiles().isEmpty());
    window_.reset();
    QCOMPARE(CaseDocument::orphanedRecoveryFiles(), QStringList{recovery});

    // The next start offers it; restore.
    QVERIFY(fixture_->openWindow(window_));
    QVERIFY(!window_->document()->isModified());
    fixture_->answerMessageBox(QStringLiteral("Restore"));
    QVERIFY(window_->offerRecovery());
    QVERIFY(fixture_->dialogHandled());
    QCOMPARE(fixture_->messageObjectName(), QStringLiteral("offer-recovery"));
    QVERIFY(fixture_->messageText().contains(QStringLiteral("Calculations: 1")));
    CaseDocument* restored = window_->document();
    QCOMPARE(restored->calculationCount(), 1);
    QVERIFY(restored->calculation(0).inputs == before.calculations[0].inputs);
    QCOMPARE(restored->calculation(0).input(QStringLiteral("vc0"))->basis.text, QStringLiteral("监控视频"));
    QVERIFY(restored->isModified());
    QVERIFY(window_->isWindowModified());
    QCOMPARE(window_->formPanel(kThrow)->row("vc0")->valueEdit()->text(), QStringLiteral("47"));
    // The old file went once this window had its own.
    QVERIFY(!QFile::exists(recovery));
    QVERIFY(QFile::exists(restored->recoveryFile()));
    QVERIFY(CaseDocument::orphanedRecoveryFiles().isEmpty());

    // "Not now" keeps a recovery file for later; "Delete it" removes it.
    window_.reset();  // modified: its recovery file stays
    QVERIFY(fixture_->openWindow(window_));
    fixture_->answerMessageBox(QStringLiteral("Not Now"));
    QVERIFY(!window_->offerRecovery());
    QCOMPARE(CaseDocument::orphanedRecoveryFiles().size(), 1);
    fixture_->answerMessageBox(QStringLiteral("Delete It"));
    QVERIFY(!window_->offerRecovery());
    QVERIFY(CaseDocument::orphanedRecoveryFiles().isEmpty());
    QVERIFY(!window_->offerRecovery());  // nothing left: no question
}

void TestUiCase::autosaveTimerWritesRecovery() {
    CaseDocument* doc = window_->document();
    doc->setAutosaveInterval(50);
    showPanel(kThrow);
    QCOMPARE(window_->addCurrentToCase(), 0);
    QTRY_VERIFY(!doc->recoveryFile().isEmpty() && QFile::exists(doc->recoveryFile()));
    const QString recovery = doc->recoveryFile();
    // A clean save removes it.
    QVERIFY(window_->saveCaseAs(QDir(dir_.path()).filePath(QStringLiteral("autosave.json"))));
    QVERIFY(!QFile::exists(recovery));
    FormPanel* panel = window_->formPanel(kThrow);
    typeInto(panel->row("vc0")->valueEdit(), QStringLiteral("58"), test::Leave::tab);
    QTRY_VERIFY(!doc->recoveryFile().isEmpty() && QFile::exists(doc->recoveryFile()));
    const casefile::ReadResult r = casefile::loadRecovery(doc->recoveryFile());
    QVERIFY(r.ok());
    QCOMPARE(r.value->calculations[0].input(QStringLiteral("vc0"))->value, 58.0);
    QVERIFY(r.recovery);
    QVERIFY(r.recovery->originalPath.endsWith(QStringLiteral("autosave.json")));
}

void TestUiCase::failedSaveKeepsTheOldFile() {
    const QString path = QDir(dir_.path()).filePath(QStringLiteral("kept.json"));
    showPanel(kThrow);
    QCOMPARE(window_->addCurrentToCase(), 0);
    QVERIFY(window_->saveCaseAs(path));
    const QByteArray saved = fileBytes(path);
    QVERIFY(!saved.isEmpty());
    typeInto(window_->formPanel(kThrow)->row("vc0")->valueEdit(), QStringLiteral("70"), test::Leave::tab);
    QVERIFY(window_->isWindowModified());

    // Save As into a folder that cannot be: the path's parent is a file.
    const QString notAFolder = QDir(dir_.path()).filePath(QStringLiteral("not-a-folder.txt"));
    QVERIFY(testing::writeAll(notAFolder, "x"));
    fixture_->answerMessageBox(QMessageBox::Ok);
    QVERIFY(!window_->saveCaseAs(notAFolder + QStringLiteral("/case.json")));
    QVERIFY(fixture_->dialogHandled());
    QCOMPARE(fixture_->messageObjectName(), QStringLiteral("save-failed"));
    QVERIFY(fixture_->messageText().contains(QStringLiteral("could not be saved")));
    QCOMPARE(fileBytes(path), saved);
    QCOMPARE(fileBytes(notAFolder), QByteArray("x"));
    QCOMPARE(window_->document()->filePath(), QFileInfo(path).absoluteFilePath());
    QVERIFY(window_->isWindowModified());
    // The unsaved edit is in the recovery file meanwhile.
    QVERIFY(QFile::exists(window_->document()->recoveryFile()));

    // Save over the file in a folder that became read-only (not for root,
    // who may write anyway).
    if (::geteuid() != 0) {
        QVERIFY(QFile::setPermissions(dir_.path(), QFileDevice::ReadOwner | QFileDevice::ExeOwner));
        fixture_->answerMessageBox(QMessageBox::Ok);
        QVERIFY(!window_->saveCase());
        QVERIFY(fixture_->dialogHandled());
        QFile::setPermissions(dir_.path(), QFileDevice::ReadOwner | QFileDevice::WriteOwner | QFileDevice::ExeOwner);
        QCOMPARE(fileBytes(path), saved);
        QVERIFY(window_->isWindowModified());
    }
    // And a good save still works afterwards.
    QVERIFY(window_->saveCase());
    QVERIFY(!window_->isWindowModified());
    QCOMPARE(casefile::loadCase(path).value->calculations[0].input(QStringLiteral("vc0"))->value, 70.0);
}

void TestUiCase::unsavedChangesPromptOnClose() {
    showPanel(kThrow);
    QCOMPARE(window_->addCurrentToCase(), 0);
    // Cancel: the window stays, with its changes.
    fixture_->answerMessageBox(QMessageBox::Cancel);
    QVERIFY(!window_->close());
    QVERIFY(fixture_->dialogHandled());
    QCOMPARE(fixture_->messageObjectName(), QStringLiteral("unsaved-changes"));
    QVERIFY(window_->isVisible());
    QVERIFY(window_->document()->isModified());
    const QString recovery = window_->document()->recoveryFile();
    QVERIFY(QFile::exists(recovery));  // written before the question
    // Save (the case has a file): saved, then closed.
    const QString path = QDir(dir_.path()).filePath(QStringLiteral("on-close.json"));
    QVERIFY(window_->saveCaseAs(path));
    typeInto(window_->formPanel(kThrow)->row("vc0")->valueEdit(), QStringLiteral("65"), test::Leave::tab);
    fixture_->answerMessageBox(QMessageBox::Save);
    QVERIFY(window_->close());
    QCOMPARE(casefile::loadCase(path).value->calculations[0].input(QStringLiteral("vc0"))->value, 65.0);
    QVERIFY(fixture_->recoveryFiles().isEmpty());
    // Don't save: closed, and no recovery file is left behind.
    QVERIFY(fixture_->openWindow(window_));
    showPanel(kThrow);
    QCOMPARE(window_->addCurrentToCase(), 0);
    window_->document()->autosaveNow();
    fixture_->answerMessageBox(QMessageBox::Discard);
    QVERIFY(window_->close());
    window_.reset();
    QVERIFY(fixture_->recoveryFiles().isEmpty());
    // A case without changes closes without a question (the watchdog would
    // reject one, and the close with it).
    QVERIFY(fixture_->openWindow(window_));
    QVERIFY(window_->close());
}

void TestUiCase::openAsksAboutUnsavedChanges() {
    const QString path = QDir(dir_.path()).filePath(QStringLiteral("other.json"));
    casefile::Case other;
    other.metadata.caseNumber = QStringLiteral("B-2");
    other.calculations.push_back(casefile::newCalculation(*findForm(kFrontal.toStdString())));
    QVERIFY(casefile::saveCase(other, path).ok);
    showPanel(kThrow);
    QCOMPARE(window_->addCurrentToCase(), 0);
    fixture_->answerMessageBox(QMessageBox::Cancel);
    QVERIFY(!window_->openCase(path));
    QCOMPARE(window_->document()->calculation(0).formId, kThrow);
    fixture_->answerMessageBox(QMessageBox::Discard);
    QVERIFY(window_->openCase(path));
    QCOMPARE(window_->document()->caseData().metadata.caseNumber, QStringLiteral("B-2"));
    QVERIFY(!window_->document()->isModified());
    // A file that does not open: an error, and the open case stays.
    const QString bad = QDir(dir_.path()).filePath(QStringLiteral("bad.json"));
    QVERIFY(testing::writeAll(bad, "{\"format\": \"crashspeed-case\", \"version\": 1,"));
    fixture_->answerMessageBox(QMessageBox::Ok);
    QVERIFY(!window_->openCase(bad));
    QCOMPARE(window_->document()->caseData().metadata.caseNumber, QStringLiteral("B-2"));
    // New: an empty case (no question: nothing unsaved).
    QVERIFY(window_->newCase());
    QCOMPARE(window_->document()->calculationCount(), 0);
    QVERIFY(window_->windowTitle().contains(QStringLiteral("Untitled")));
}

void TestUiCase::recentFiles() {
    QSettings().remove(QStringLiteral("files/recent"));
    showPanel(kThrow);
    QCOMPARE(window_->addCurrentToCase(), 0);
    QStringList paths;
    for (int i = 0; i < 10; ++i) {
        paths << QDir(dir_.path()).filePath(QStringLiteral("recent-%1.json").arg(i));
        QVERIFY(window_->saveCaseAs(paths.back()));
    }
    const QStringList recent = window_->recentFiles();
    QCOMPARE(recent.size(), 8);
    QCOMPARE(recent.front(), QFileInfo(paths.back()).absoluteFilePath());
    QVERIFY(!recent.contains(QFileInfo(paths.front()).absoluteFilePath()));
    // The menu opens them.
    QAction* second = window_->findChild<QAction*>(QStringLiteral("recent-1"));
    QVERIFY(second);
    second->trigger();
    QCOMPARE(window_->document()->filePath(), recent[1]);
    QCOMPARE(window_->recentFiles().front(), recent[1]);
}

void TestUiCase::exports() {
    FormPanel* panel = showPanel(kThrow);
    typeInto(panel->row("vc0")->valueEdit(), QStringLiteral("50"), test::Leave::tab);
    QCOMPARE(window_->addCurrentToCase(), 0);
    fillCaseInfo(writeDiagram(dir_.path()));
    const QString pdf = QDir(dir_.path()).filePath(QStringLiteral("report.pdf"));
    QVERIFY(window_->exportPdf(pdf));
    QVERIFY(fileBytes(pdf).startsWith("%PDF"));
    const QString csv = QDir(dir_.path()).filePath(QStringLiteral("case.csv"));
    QVERIFY(window_->exportCsv(csv));
    const QByteArray csvBytes = fileBytes(csv);
    QVERIFY(csvBytes.startsWith("\xEF\xBB\xBF"));
    QVERIFY(csvBytes.contains("throw-analysis"));
    QVERIFY(csvBytes.contains("vc0"));
    window_->copyCaseResults();
    QVERIFY(QApplication::clipboard()->text().contains(QStringLiteral("示例鉴〔2024〕车速 017 号")));
    // A failed export says so.
    fixture_->answerMessageBox(QMessageBox::Ok);
    QVERIFY(!window_->exportCsv(QDir(dir_.path()).filePath(QStringLiteral("no/such/folder/case.csv"))));
    QVERIFY(fixture_->dialogHandled());
    QVERIFY(window_->action(QStringLiteral("print")));
}

void TestUiCase::uncertaintyKeptUndoneAndReopened() {
    const QString form = QStringLiteral("throw-searle");
    CaseDocument* doc = window_->document();
    QAction* undo = window_->action(QStringLiteral("undo"));
    QAction* redo = window_->action(QStringLiteral("redo"));
    FormPanel* panel = showPanel(form);
    QCOMPARE(window_->addCurrentToCase(), 0);
    auto* view = qobject_cast<UncertaintyView*>(panel->charts()->showChart(ChartTabs::Kind::uncertainty));
    QVERIFY(view);
    QVERIFY(!view->keepBox()->isChecked());
    QVERIFY(!doc->calculation(0).uncertainty);  // nothing set up: nothing kept
    const auto kept = [doc] { return doc->calculation(0).uncertainty; };
    const auto chooseKind = [view](const char* input, DistributionKind kind) {
        QComboBox* combo = view->inputs()->row(input)->kind;
        const int index = combo->findData(static_cast<int>(kind));
        combo->setCurrentIndex(index);
        emit combo->activated(index);
    };

    // The first edit keeps the set-up with the calculation. sp uniform
    // follows the panel's value: 16 m ± 10 %.
    chooseKind("sp", DistributionKind::Uniform);
    QVERIFY(view->keepBox()->isChecked());
    QVERIFY(kept());
    QCOMPARE(kept()->inputs.size(), std::size_t(1));
    QCOMPARE(kept()->inputs[0].parameter, QStringLiteral("sp"));
    QCOMPARE(kept()->inputs[0].a, 14.4);
    QCOMPARE(kept()->inputs[0].b, 17.6);
    // mu normal: suggested mean 0.6 (the panel's) and sd 5 % of it; then typed.
    chooseKind("mu", DistributionKind::Normal);
    QCOMPARE(kept()->input(QStringLiteral("mu"))->b, 0.03);
    QLineEdit* sd = view->inputs()->row("mu")->fields[1];
    typeInto(sd, QStringLiteral("0.04"), test::Leave::tab);
    QCOMPARE(kept()->input(QStringLiteral("mu"))->b, 0.04);
    // A wrong shape is marked and not taken (the case stays savable).
    const int steps = doc->undoStack()->count();
    typeInto(sd, QStringLiteral("-1"), test::Leave::tab);
    QVERIFY(sd->styleSheet().contains(QStringLiteral("background")));
    QVERIFY(sd->toolTip().contains(QStringLiteral("positive standard deviation")));
    QCOMPARE(kept()->input(QStringLiteral("mu"))->b, 0.04);
    QCOMPARE(doc->undoStack()->count(), steps);
    typeInto(sd, QStringLiteral("0.04"), test::Leave::tab);
    QVERIFY(sd->styleSheet().isEmpty());  // corrected: no longer marked
    view->samplesBox()->setValue(50000);
    view->samplesBox()->setValue(60000);  // one step with the previous (the same field)
    QCOMPARE(kept()->samples, 60000);
    // The panel's sp moves: the uniform that follows it moves too.
    typeInto(panel->row("sp")->valueEdit(), QStringLiteral("20"), test::Leave::tab);
    QCOMPARE(kept()->input(QStringLiteral("sp"))->a, 18.0);
    QCOMPARE(kept()->input(QStringLiteral("sp"))->b, 22.0);

    // Undo, step by step: sp, N, the typed sd, mu's kind, sp's kind.
    undo->trigger();
    QCOMPARE(kept()->input(QStringLiteral("sp"))->b, 17.6);
    undo->trigger();
    QCOMPARE(kept()->samples, 20000);
    QCOMPARE(view->samplesBox()->value(), 20000);
    undo->trigger();
    QCOMPARE(kept()->input(QStringLiteral("mu"))->b, 0.03);
    QCOMPARE(sd->text(), QStringLiteral("0.03"));
    undo->trigger();
    QVERIFY(!kept()->input(QStringLiteral("mu")));
    QCOMPARE(view->inputs()->row("mu")->kind->currentData().toInt(), static_cast<int>(DistributionKind::Fixed));
    undo->trigger();
    QVERIFY(!kept());
    QVERIFY(!view->keepBox()->isChecked());
    for (int k = 0; k < 5; ++k) {
        redo->trigger();
    }
    QCOMPARE(kept()->input(QStringLiteral("mu"))->b, 0.04);
    QCOMPARE(kept()->samples, 60000);
    QCOMPARE(kept()->input(QStringLiteral("sp"))->a, 18.0);
    QVERIFY(view->keepBox()->isChecked());

    // Saved and opened again: the panel shows the set-up as it was.
    const QString path = QDir(dir_.path()).filePath(QStringLiteral("uncertainty.json"));
    QVERIFY(window_->saveCaseAs(path));
    QVERIFY(fileBytes(path).contains("\"uncertainty\""));
    const casefile::Uncertainty saved = *kept();
    QVERIFY(fixture_->openWindow(window_));
    QVERIFY(window_->openCase(path));
    QCOMPARE(window_->document()->calculation(0).uncertainty, std::optional<casefile::Uncertainty>(saved));
    panel = window_->formPanel(form);
    QVERIFY(panel);
    view = qobject_cast<UncertaintyView*>(panel->charts()->showChart(ChartTabs::Kind::uncertainty));
    QVERIFY(view->keepBox()->isChecked());
    QCOMPARE(view->samplesBox()->value(), 60000);
    QCOMPARE(view->inputs()->row("mu")->fields[1]->text(), QStringLiteral("0.04"));
    QCOMPARE(view->inputs()->row("sp")->kind->currentData().toInt(), static_cast<int>(DistributionKind::Uniform));
    QCOMPARE(view->inputs()->row("sp")->fields[0]->text(), QStringLiteral("18"));
    // The uniform still follows the panel (it was the suggested one).
    typeInto(panel->row("sp")->valueEdit(), QStringLiteral("10"), test::Leave::tab);
    QCOMPARE(window_->document()->calculation(0).uncertainty->input(QStringLiteral("sp"))->a, 9.0);
    // Unchecked: the calculation keeps no set-up; undo brings it back.
    view->keepBox()->click();
    QVERIFY(!window_->document()->calculation(0).uncertainty);
    window_->action(QStringLiteral("undo"))->trigger();
    QVERIFY(window_->document()->calculation(0).uncertainty);
    QVERIFY(view->keepBox()->isChecked());
}

void TestUiCase::uncertaintyFromAFileSurvivesThePanel() {
    // A set-up written by another program (other percentiles, a correlation,
    // parameters the panel would not suggest, a range kept fixed) goes
    // through the panel and is saved again unchanged: nothing is lost.
    casefile::Case c;
    casefile::Calculation calc = casefile::newCalculation(*findForm("throw-reconstruction"));
    *calc.input(QStringLiteral("mu")) = casefile::InputEntry::range(QStringLiteral("mu"), 0.5, 0.7);
    *calc.input(QStringLiteral("h")) = casefile::InputEntry::range(QStringLiteral("h"), 0.9, 1.1);
    casefile::Uncertainty u;
    u.samples = 12345;
    u.seed = 77;
    u.percentiles = {10, 90};
    u.inputs = {{QStringLiteral("s0"), Distribution::Kind::Normal, 2.1, 0.25, 0},
                {QStringLiteral("theta"), Distribution::Kind::Triangular, 12, 15, 24},
                {QStringLiteral("mu"), Distribution::Kind::Uniform, 0.5, 0.7, 0},  // the panel's default for the range
                {QStringLiteral("sp"), Distribution::Kind::Normal, 16, 0.4, 0}};
    u.correlations = {{QStringLiteral("s0"), QStringLiteral("sp"), 0.3}};
    calc.uncertainty = u;  // h is a range but kept fixed
    c.calculations.push_back(calc);
    CaseDocument* doc = window_->document();
    doc->setCase(c, QString());
    doc->openCalculation(0);
    QVERIFY(window_->formPanel(QStringLiteral("throw-reconstruction")));
    QCOMPARE(doc->calculation(0).uncertainty, std::optional<casefile::Uncertainty>(u));
    // An edit of an input the set-up does not follow changes nothing in it.
    FormPanel* panel = window_->formPanel(QStringLiteral("throw-reconstruction"));
    typeInto(panel->row("mc")->valueEdit(), QStringLiteral("1500"), test::Leave::tab);
    QCOMPARE(doc->calculation(0).uncertainty, std::optional<casefile::Uncertainty>(u));
    const QString path = QDir(dir_.path()).filePath(QStringLiteral("foreign.json"));
    QVERIFY(window_->saveCaseAs(path));
    const casefile::ReadResult back = casefile::loadCase(path);
    QVERIFY(back.ok());
    QCOMPARE(back.value->calculations[0].uncertainty, std::optional<casefile::Uncertainty>(u));
}

void TestUiCase::percentilesAreTypedMarkedUndoneAndRun() {
    const QString form = QStringLiteral("throw-searle");
    CaseDocument* doc = window_->document();
    FormPanel* panel = showPanel(form);
    QCOMPARE(window_->addCurrentToCase(), 0);
    auto* view = qobject_cast<UncertaintyView*>(panel->charts()->showChart(ChartTabs::Kind::uncertainty));
    QVERIFY(view);
    QLineEdit* field = view->percentilesEdit();
    QCOMPARE(field->text(), QStringLiteral("2.5; 5; 25; 50; 75; 95; 97.5"));  // the panel's default
    const auto kept = [doc] { return doc->calculation(0).uncertainty; };

    // Typed and left: taken, kept with the calculation, shown as taken.
    typeInto(field, QStringLiteral("1 50;99"), test::Leave::tab);
    QVERIFY(kept());
    QCOMPARE(kept()->percentiles, (std::vector<double>{1, 50, 99}));
    QCOMPARE(field->text(), QStringLiteral("1; 50; 99"));
    QVERIFY(view->keepBox()->isChecked());
    // A comma is a decimal sign, as in every field: "5,5" is 5.5, and the
    // field says so once left.
    typeInto(field, QStringLiteral("5,5 50"), test::Leave::tab);
    QCOMPARE(kept()->percentiles, (std::vector<double>{5.5, 50}));
    QCOMPARE(field->text(), QStringLiteral("5.5; 50"));

    // Not a list of percentiles: marked, the rule in the tooltip, not taken
    // (no undo step), and the typed text stays.
    const int steps = doc->undoStack()->count();
    const struct {
        const char* text;
        const char* says;
    } wrong[] = {
        {"5 150", "0 to 100, not 150"},
        {"5,50,95", "is not a number"},
        {"", "expected 1 to 20 percentiles, found 0"},
        {"1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21", "expected 1 to 20 percentiles, found 21"},
    };
    for (const auto& w : wrong) {
        typeInto(field, QString::fromUtf8(w.text), test::Leave::tab);
        QVERIFY2(field->styleSheet().contains(QStringLiteral("background")), w.text);
        QVERIFY2(field->toolTip().contains(QString::fromUtf8(w.says)), qPrintable(field->toolTip()));
        QVERIFY2(field->toolTip().contains(QStringLiteral("5.5; 50")), qPrintable(field->toolTip()));  // what the set-up keeps
        QCOMPARE(field->text(), QString::fromUtf8(w.text));
        QCOMPARE(kept()->percentiles, (std::vector<double>{5.5, 50}));
        QCOMPARE(doc->undoStack()->count(), steps);
    }
    typeInto(field, QStringLiteral("10 50 90"), test::Leave::tab);
    QVERIFY(field->styleSheet().isEmpty());  // corrected: no longer marked
    QCOMPARE(kept()->percentiles, (std::vector<double>{10, 50, 90}));

    // Undo: the previous list, in the set-up and in the field.
    window_->action(QStringLiteral("undo"))->trigger();
    QCOMPARE(kept()->percentiles, (std::vector<double>{5.5, 50}));
    QCOMPARE(field->text(), QStringLiteral("5.5; 50"));
    window_->action(QStringLiteral("redo"))->trigger();
    QCOMPARE(field->text(), QStringLiteral("10; 50; 90"));

    // A run reports those percentiles. sp uniform on 14.4..17.6 m alone
    // (the panel's 16 m ± 10 %): v0_min rises with sp, so its percentiles are
    // eq. (34) at sp's, P10 at 14.72 m, P50 at 16 m, P90 at 17.28 m
    // (testing::searleV0MinKmh).
    QComboBox* sp = view->inputs()->row("sp")->kind;
    const int uniform = sp->findData(static_cast<int>(DistributionKind::Uniform));
    sp->setCurrentIndex(uniform);
    emit sp->activated(uniform);
    view->samplesBox()->setValue(200000);
    QSignalSpy finished(view->runner(), &UncertaintyRunner::finished);
    QVERIFY(view->run());
    QVERIFY(finished.wait(60000));
    const int v0 = panel->form().outputIndex("v0_min");
    view->outputCombo()->setCurrentIndex(view->outputCombo()->findData(v0));
    QTableWidget* table = view->statistics();
    QCOMPARE(table->item(2, 0)->text(), QStringLiteral("10th percentile"));
    QCOMPARE(table->item(4, 0)->text(), QStringLiteral("90th percentile"));
    for (const auto& [k, q] : {std::pair{0, 0.1}, {1, 0.5}, {2, 0.9}}) {
        const double expected = testing::searleV0MinKmh(14.4 + 3.2 * q);
        const double got = table->item(2 + k, 1)->data(Qt::UserRole).toDouble();
        QVERIFY2(std::abs(got - expected) < testing::quantileTolerance([](double x) { return testing::searleV0MinKmh(x); }, 14.4, 17.6, q, 200000),
                 qPrintable(QStringLiteral("%1 vs %2").arg(got).arg(expected)));
    }
    // The summary names the intervals the list gives: P10..P90 is the 80 % one.
    const QString summary = view->summary()->text();
    QVERIFY2(summary.contains(QStringLiteral("; median ") + formatResult(table->item(3, 1)->data(Qt::UserRole).toDouble(), "km/h")),
             qPrintable(summary));
    QVERIFY2(summary.contains(QStringLiteral("; 80 % interval ")), qPrintable(summary));
    QVERIFY2(!summary.contains(QStringLiteral("95 %")) && !summary.contains(missingValue()), qPrintable(summary));
    // A new list makes the run old.
    typeInto(field, QStringLiteral("5 95"), test::Leave::tab);
    QVERIFY(view->status()->text().contains(QStringLiteral("run again")));
}

void TestUiCase::percentileNamesAreOrdinals() {
    const std::pair<double, const char*> names[] = {{1, "1st"},   {2, "2nd"},   {3, "3rd"},     {4, "4th"},
                                                    {11, "11th"}, {12, "12th"}, {13, "13th"},   {21, "21st"},
                                                    {50, "50th"}, {92, "92nd"}, {2.5, "2.5th"}, {97.5, "97.5th"}};
    for (const auto& [percent, name] : names) {
        QCOMPARE(percentileName(percent), QString::fromUtf8(name));
    }
}

QTEST_MAIN(TestUiCase)
#include "test_ui_case.moc"
