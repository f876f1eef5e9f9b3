// GUI tests (offscreen) of values in the window (issue #15): a range typed in
// one field in each notation, shown in the language; a case opened in the
// window shows its calculations in their panels; an input its choice leaves
// unused is disabled, with the reason; an invalid input marks its
// calculation not current in the case view; a value typed over an Annex B
// cell keeps its basis, marked modified, and undo restores the cell's; a bad
// case's warning in Chinese is Chinese. Through the shared UiTestFixture.
#include "gui_fixture.h"

#include "case/case_view.h"
#include "casefile/case_io.h"
#include "models/case_document.h"
#include "panel/form_panel.h"
#include "panel/input_row.h"
#include "models/core_text.h"
#include "models/number_format.h"
#include "shell/main_window.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QLineEdit>
#include <QToolButton>
#include <QTreeWidget>
#include <QUndoStack>
#include <QtTest>

#include <cmath>
#include <memory>

using namespace crashspeed;
using namespace crashspeed::ui;
using crashspeed::test::typeInto;

namespace {

const QString kFrontal = QStringLiteral("gbt-frontal");

// The example case (resources/examples/gbt-frontal.json) copied to dir,
// with `edit` applied to its JSON first.
QString exampleCopy(const QString& dir, const QString& name, const std::function<void(QJsonObject&)>& edit = {}) {
    QFile in(QStringLiteral(CRASHSPEED_SOURCE_DIR "/resources/examples/gbt-frontal.json"));
    if (!in.open(QIODevice::ReadOnly)) {
        return {};
    }
    QJsonObject root = QJsonDocument::fromJson(in.readAll()).object();
    if (edit) {
        edit(root);
    }
    const QString path = QDir(dir).filePath(name);
    QFile out(path);
    if (!out.open(QIODevice::WriteOnly)) {
        return {};
    }
    out.write(QJsonDocument(root).toJson());
    return path;
}

// The text the case view shows for calculation `index` (its label widget).
QString caseItemText(CaseView* view, int index) {
    view->refresh();
    QTreeWidgetItem* item = view->list()->topLevelItem(index);
    auto* label = item == nullptr ? nullptr : qobject_cast<QLabel*>(view->list()->itemWidget(item, 1));
    return label == nullptr ? QString() : label->text();
}

} // namespace

class TestUiValues : public test::WindowSuite {
    Q_OBJECT

private slots:
    void init();

    void rangesTypedInOneField();
    void anOpenedCaseIsInItsPanels();
    void unusedInputsAreDisabled();
    void anInvalidInputIsNotCurrentInTheCaseView();
    void typingOverAnAnnexValueKeepsItsBasis();
    void aBadCaseSpeaksChinese();

private:

    QTemporaryDir dir_;
};

void TestUiValues::init() {
    fixture_->language().apply(QStringLiteral("en"));
    fixture_->clearRecovery();
    QVERIFY(fixture_->openWindow(window_));
}

void TestUiValues::rangesTypedInOneField() {
    FormPanel* panel = showPanel(kFrontal);
    FormModel& model = window_->document()->panel(kFrontal)->model;
    const int phi1 = model.indexOf("phi1");
    // The "0.45..0.55", refused before with "more than one separator".
    for (const QString& typed : {QStringLiteral("0.45..0.55"), QStringLiteral("0.45~0.55"), QStringLiteral("0.45～0.55"),
                                 QStringLiteral("0.45–0.55")}) {
        typeInto(panel->row("phi1")->valueEdit(), typed, test::Leave::tab);
        QVERIFY2(model.input(phi1).valid(), qPrintable(model.problemMessage(phi1)));
        QVERIFY(model.input(phi1).value.ranged());
        QCOMPARE(*model.input(phi1).value.lo, 0.45);
        QCOMPARE(*model.input(phi1).value.hi, 0.55);
        QVERIFY(model.evaluation().ok());
        QCOMPARE(panel->row("phi1")->valueEdit()->text(), typed);  // the field keeps what was typed
    }
    // Its band is shown in the language: "a–b" in English.
    const auto band = model.evaluation().result.bands[static_cast<std::size_t>(model.form().outputIndex("v1"))];
    QVERIFY(band);
    const QString en = rangeText(formatResult(band->min, "km/h"), formatResult(band->max, "km/h"));
    QVERIFY2(en.contains(QStringLiteral("–")), qPrintable(en));
    QVERIFY(fixture_->language().apply(QStringLiteral("zh_CN")));
    typeInto(panel->row("phi1")->valueEdit(), QStringLiteral("0.45-0.55"), test::Leave::tab);  // a hyphen too
    const QString zh = rangeText(formatResult(band->min, "km/h"), formatResult(band->max, "km/h"));
    QVERIFY2(zh.contains(QStringLiteral("～")), qPrintable(zh));
    bool shown = false;
    for (QLabel* label : panel->findChildren<QLabel*>()) {
        shown = shown || label->text() == zh;
    }
    QVERIFY2(shown, qPrintable(zh));
}

void TestUiValues::anOpenedCaseIsInItsPanels() {
    FormPanel* panel = showPanel(kFrontal);
    typeInto(panel->row("m1")->valueEdit(), QStringLiteral("999"), test::Leave::tab);  // scratch
    const QString path = exampleCopy(dir_.path(), QStringLiteral("frontal.json"));
    QVERIFY(window_->openCase(path));
    CaseDocument* doc = window_->document();
    QCOMPARE(doc->panelCalculation(kFrontal), 0);
    QCOMPARE(panel->row("m1")->valueEdit()->text(), QStringLiteral("1520"));
    QCOMPARE(panel->row("phi1")->lowEdit()->text(), QStringLiteral("0.6"));
    QCOMPARE(panel->row("phi1")->highEdit()->text(), QStringLiteral("0.7"));
    QVERIFY(!doc->isModified());
    QVERIFY(!doc->undoStack()->canUndo());
    // The case view lists the result the panel shows: Table A.1 row 1 at the
    // ranges' midpoints, 42.69 km/h (tests/test_models.cpp writes it out).
    QVERIFY2(caseItemText(window_->caseView(), 0).contains(QStringLiteral("42.69")), qPrintable(caseItemText(window_->caseView(), 0)));
}

void TestUiValues::unusedInputsAreDisabled() {
    FormPanel* panel = showPanel(kFrontal);
    // Fig. A.2 (the default): x1 = (x10 + x11)/2 has no y10, y11.
    QVERIFY(!panel->row("y10")->valueEdit()->isEnabled());
    QVERIFY(!panel->row("y11")->valueEdit()->isEnabled());
    QVERIFY(panel->row("x10")->valueEdit()->isEnabled());
    QVERIFY(panel->row("y10")->valueEdit()->toolTip().contains(QStringLiteral("not used with “Fig. A.2")));
    // Fig. A.1: both count.
    FormModel& model = window_->document()->panel(kFrontal)->model;
    const int shape = model.indexOf("shape");
    window_->document()->editInput(kFrontal, shape, model.withChoice(shape, model.spec(shape).choiceIndex("a1")), InputEdit::choice);
    QVERIFY(panel->row("y10")->valueEdit()->isEnabled());
    QVERIFY(panel->row("y11")->valueEdit()->isEnabled());
}

void TestUiValues::anInvalidInputIsNotCurrentInTheCaseView() {
    const QString path = exampleCopy(dir_.path(), QStringLiteral("frontal-stale.json"));
    QVERIFY(window_->openCase(path));
    FormPanel* panel = showPanel(kFrontal);
    CaseView* view = window_->caseView();
    QVERIFY(caseItemText(view, 0).contains(QStringLiteral("42.69")));
    typeInto(panel->row("m1")->valueEdit(), QStringLiteral("15x"));
    const QString stale = caseItemText(view, 0);
    QVERIFY2(stale.contains(QStringLiteral("not current")) && !stale.contains(QStringLiteral("42.69")), qPrintable(stale));
    QVERIFY(view->list()->topLevelItem(0)->toolTip(1).contains(QStringLiteral("15x")));
    typeInto(panel->row("m1")->valueEdit(), QStringLiteral("1520"));
    QVERIFY(caseItemText(view, 0).contains(QStringLiteral("42.69")));
}

void TestUiValues::typingOverAnAnnexValueKeepsItsBasis() {
    FormPanel* panel = showPanel(kFrontal);
    CaseDocument* doc = window_->document();
    FormModel& model = doc->panel(kFrontal)->model;
    const int phi1 = model.indexOf("phi1");
    // Table B.1, asphalt, new, dry, above 48 km/h: 0.60~0.70.
    QVERIFY(fixture_->pickAnnexCell(panel->row("phi1"), 3, 1));
    const AnnexChoice cell = model.input(phi1).basis;
    QVERIFY(cell.valid());
    QVERIFY(!InputRow::basisText(model.input(phi1)).contains(QStringLiteral("modified")));
    // Back to one field, then typed over.
    QTest::mouseClick(panel->row("phi1")->rangeButton(), Qt::LeftButton);
    typeInto(panel->row("phi1")->valueEdit(), QStringLiteral("0.72"), test::Leave::tab);
    QCOMPARE(model.input(phi1).basis, cell);
    QVERIFY2(InputRow::basisText(model.input(phi1)).startsWith(QStringLiteral("modified from GB/T 33195-2016 Table B.1")),
             qPrintable(InputRow::basisText(model.input(phi1))));
    // Undo the typing and the single value: the cell's range and its plain basis.
    window_->action(QStringLiteral("undo"))->trigger();
    window_->action(QStringLiteral("undo"))->trigger();
    QVERIFY(model.input(phi1).value.ranged());
    QCOMPARE(*model.input(phi1).value.lo, 0.6);
    QCOMPARE(*model.input(phi1).value.hi, 0.7);
    QCOMPARE(model.input(phi1).basis, cell);
    QVERIFY(!InputRow::basisText(model.input(phi1)).contains(QStringLiteral("modified")));
}

void TestUiValues::aBadCaseSpeaksChinese() {
    QVERIFY(fixture_->language().apply(QStringLiteral("zh_CN")));
    // m1 = -1650 kg: below the 100 kg a vehicle mass may have; the file
    // recorded results, which today's program cannot compute.
    const QString path = exampleCopy(dir_.path(), QStringLiteral("bad.json"), [](QJsonObject& root) {
        QJsonArray calculations = root[QStringLiteral("calculations")].toArray();
        QJsonObject calc = calculations[0].toObject();
        QJsonObject inputs = calc[QStringLiteral("inputs")].toObject();
        QJsonObject m1 = inputs[QStringLiteral("m1")].toObject();
        m1[QStringLiteral("value")] = -1650;
        inputs[QStringLiteral("m1")] = m1;
        calc[QStringLiteral("inputs")] = inputs;
        calculations[0] = calc;
        root[QStringLiteral("calculations")] = calculations;
    });
    fixture_->answerMessageBox(QMessageBox::Ok);
    QVERIFY(window_->openCase(path));
    QVERIFY(fixture_->dialogHandled());
    const QString text = fixture_->messageText();
    QVERIFY2(text.contains(QStringLiteral("超出有效范围")), qPrintable(text));
    QVERIFY2(!text.contains(QStringLiteral("outside its valid range")) && !text.contains(QStringLiteral("today it fails")),
             qPrintable(text));
}

QTEST_MAIN(TestUiValues)
#include "test_ui_values.moc"
