// GUI tests (offscreen) of chained calculations (issue #17): an input taken
// from another calculation's output through "Take from Calculation…", the
// linked row and its following the upstream live, unlinking, undo and redo
// of each, the question before removing a calculation others take from and
// its undo, the renumbering of later links, the cycles and units the dialog
// does not offer, and the links kept through save and open. The values are
// the hand derivation of tests/test_case_chain.cpp (row 9 and 5.2 written
// out) or casefile::evaluateInCase, never the panel's own output.
#include "gui_fixture.h"

#include "case/case_view.h"
#include "casefile/case_chain.h"
#include "casefile/case_io.h"
#include "casefile/case_text.h"
#include "models/case_document.h"
#include "models/case_links.h"
#include "models/message_texts.h"
#include "panel/chart_tabs.h"
#include "panel/form_panel.h"
#include "panel/input_row.h"
#include "panel/link_dialog.h"
#include "shell/main_window.h"
#include "models/uncertainty_runner.h"
#include "uncertainty/uncertainty_inputs.h"
#include "uncertainty/uncertainty_view.h"
#include "widgets/elided_label.h"
#include "registry.h"

#include <QAction>
#include <QComboBox>
#include <QSignalSpy>
#include <QLabel>
#include <QToolButton>
#include <QListWidget>
#include <QPushButton>
#include <QScrollArea>
#include <QScrollBar>
#include <QTreeWidget>
#include <QUndoStack>
#include "pedestrian_braking_by_hand.h"

#include <QtTest>

#include <cmath>
#include <memory>

using namespace crashspeed;
using namespace crashspeed::ui;
using crashspeed::test::typeInto;

namespace {

const QString kExample = QStringLiteral(CRASHSPEED_SOURCE_DIR "/resources/examples/pedestrian-braking.json");
const QString kPedestrian = QStringLiteral("gbt-pedestrian");
const QString kBraking = QStringLiteral("gbt-braking");
const QString kStopping = QStringLiteral("gbt-time-distance");

using test::row9;
using test::startOfBraking;

bool near(double a, double b, double relative = 1e-9) {
    return std::abs(a - b) <= relative * std::max(std::abs(a), std::abs(b));
}

double outputOf(const casefile::CalculationOutcome& o, const char* id) {
    return o.result.nominal.output(o.form->outputIndex(id)).value();
}

Band bandOf(const casefile::CalculationOutcome& o, const char* id) {
    return o.result.bands.at(static_cast<std::size_t>(o.form->outputIndex(id))).value();
}

double panelOutput(const FormPanel* panel, const char* id) {
    return panel->model().evaluation().result.nominal.output(panel->form().outputIndex(id)).value();
}

Band panelBand(const FormPanel* panel, const char* id) {
    return panel->model().evaluation().result.bands.at(static_cast<std::size_t>(panel->form().outputIndex(id))).value();
}

} // namespace

class TestUiLinks : public test::WindowSuite {
    Q_OBJECT

private slots:
    void init();

    void linkedRowShowsItsSource();
    void panelBandsAreTheChainsJointOnes();
    void followsTheUpstreamLive();
    void unlinkKeepsTheBandAndUndoes();
    void linkThroughTheDialogAndUndo();
    void unitMismatchNotOffered();
    void cycleNotOffered();
    void removalAsksAndUndoRestoresTheLink();
    void laterLinksRenumberedAfterARemoval();
    void saveAndReopenKeepsLinks();
    void caseViewMarksTheChain();
    void linkedRowFitsAt150Percent();
    void uncertaintyRunsThroughTheChain();

private:
    int input(const QString& formId, const char* id);
    // Removes calculation `index` through the case view; `answer` the
    // question's button, when one is expected.
    void removeThroughCaseView(int index, std::optional<QMessageBox::StandardButton> answer);
    // The dialog of input `id` of `formId`'s panel: its candidates' links.
    std::vector<casefile::InputLink> offered(const QString& formId, const char* id);

    QTemporaryDir dir_;
    QString casePath_;
};

void TestUiLinks::init() {
    fixture_->clearRecovery();
    // A copy: opening leaves a lock beside the case.
    casePath_ = dir_.filePath(QStringLiteral("case-%1.json").arg(QTest::currentTestFunction()));
    QVERIFY(test::UiTestFixture::writableCopy(kExample, casePath_));
    QVERIFY(fixture_->openWindow(window_));
    QVERIFY(window_->openCase(casePath_));
    QCOMPARE(window_->document()->calculationCount(), 3);
}

int TestUiLinks::input(const QString& formId, const char* id) { return findForm(formId.toStdString())->inputIndex(id); }

void TestUiLinks::removeThroughCaseView(int index, std::optional<QMessageBox::StandardButton> answer) {
    if (answer) {
        fixture_->answerMessageBox(*answer);
    }
    window_->caseView()->selectCalculation(index);
    QTest::mouseClick(window_->caseView()->findChild<QPushButton*>(QStringLiteral("case-remove")), Qt::LeftButton);
    if (answer) {
        QTRY_VERIFY(fixture_->dialogHandled());
        QCOMPARE(fixture_->messageObjectName(), QStringLiteral("remove-linked-calculation"));
    }
}

std::vector<casefile::InputLink> TestUiLinks::offered(const QString& formId, const char* id) {
    FormPanel* panel = showPanel(formId);
    std::vector<casefile::InputLink> links;
    fixture_->expectDialog([&links](QDialog* dialog) {
        auto* d = qobject_cast<LinkDialog*>(dialog);
        QVERIFY(d);
        QCOMPARE(d->list()->count(), static_cast<int>(d->candidates().size()));
        for (const LinkCandidate& c : d->candidates()) {
            links.push_back(c.link);
        }
        d->reject();
    });
    const bool linked = panel->takeFromCalculation(input(formId, id));
    [&] {
        QVERIFY(!linked);
        QTRY_VERIFY(fixture_->dialogHandled());
    }();
    return links;
}

// Calculation 2's v_end takes calculation 1's v: its row says so, its
// fields are read-only with the reason in their tooltip and description,
// and they show v's value and band.
void TestUiLinks::linkedRowShowsItsSource() {
    FormPanel* braking = showPanel(kBraking);
    QVERIFY(!window_->document()->isModified());  // following the links changes nothing
    InputRow* row = braking->row("v_end");
    QVERIFY(braking->model().input(row->index()).link.has_value());
    QVERIFY2(row->nameLabel()->text().endsWith(QStringLiteral("  = v of calculation 1")), qPrintable(row->nameLabel()->text()));
    // With its band (x is a range): the range fields, read-only.
    QVERIFY(row->lowEdit()->isVisible() && row->highEdit()->isVisible());
    QVERIFY(row->lowEdit()->isReadOnly() && row->highEdit()->isReadOnly() && row->valueEdit()->isReadOnly());
    QVERIFY(row->lowEdit()->toolTip().contains(QStringLiteral("Follows v of calculation 1")));
    QVERIFY(row->lowEdit()->accessibleDescription().startsWith(QStringLiteral("Follows v of calculation 1")));
    QVERIFY(!row->rangeButton()->isEnabled());
    const casefile::CalculationOutcome up = casefile::evaluateInCase(window_->document()->caseData(), 0);
    const Band v = bandOf(up, "v");
    // As the results round a speed.
    QCOMPARE(row->lowEdit()->text(), casefile::roundedResult(v.min, "km/h"));
    QCOMPARE(row->highEdit()->text(), casefile::roundedResult(v.max, "km/h"));
    QVERIFY(row->unlinkAction()->isEnabled());
}

// The braking panel shows the joint bands of the chain: evaluateInCase's,
// and at the nominal values the hand derivation's v0 = 66.07 km/h.
void TestUiLinks::panelBandsAreTheChainsJointOnes() {
    FormPanel* braking = showPanel(kBraking);
    const casefile::CalculationOutcome joint = casefile::evaluateInCase(window_->document()->caseData(), 1);
    const double v0 = startOfBraking(row9(0.52, 18.9, 1.0, 9.8), 0.625, 0.65) * 3.6;
    QVERIFY(std::abs(v0 - 66.07) < 0.005);
    QVERIFY(near(panelOutput(braking, "v0"), v0));
    QVERIFY(near(panelBand(braking, "v0").min, bandOf(joint, "v0").min, 1e-12));
    QVERIFY(near(panelBand(braking, "v0").max, bandOf(joint, "v0").max, 1e-12));
    QVERIFY(near(panelBand(braking, "t").min, bandOf(joint, "t").min, 1e-12));
    // Its warning says whose ranges the band is over: the chain's, not only its own.
    QVERIFY(warningTexts(braking->model()).join(QLatin1Char(' ')).contains(QStringLiteral("those of the calculations it takes inputs from")));
    QVERIFY(!warningTexts(showPanel(QStringLiteral("gbt-pedestrian"))->model()).join(QLatin1Char(' ')).contains(QStringLiteral("takes inputs")));
}

// Editing x in calculation 1's panel moves calculation 2's v_end and v0 at
// once, with no undo step of their own; undo brings them back.
void TestUiLinks::followsTheUpstreamLive() {
    FormPanel* braking = showPanel(kBraking);
    FormPanel* pedestrian = showPanel(kPedestrian);
    QUndoStack* stack = window_->document()->undoStack();
    const int steps = stack->count();
    typeInto(pedestrian->row("x")->lowEdit(), QStringLiteral("19"), test::Leave::tab);
    typeInto(pedestrian->row("x")->highEdit(), QStringLiteral("19.7"), test::Leave::tab);
    QCOMPARE(stack->count(), steps + 2);  // the two typed ends, nothing downstream
    const casefile::Case& c = window_->document()->caseData();
    const double v = row9(0.52, 19.35, 1.0, 9.8) * 3.6;  // x at the midpoint of 19..19.7
    const int vEnd = input(kBraking, "v_end");
    QVERIFY(near(braking->model().input(vEnd).value.value, v));
    QVERIFY(near(*braking->model().input(vEnd).value.lo, bandOf(casefile::evaluateInCase(c, 0), "v").min, 1e-12));
    QVERIFY(near(c.calculations[1].input(QStringLiteral("v_end"))->value, v));
    const double v0 = startOfBraking(v / 3.6, 0.625, 0.65) * 3.6;
    QVERIFY(near(panelOutput(braking, "v0"), v0));
    const casefile::CalculationOutcome joint = casefile::evaluateInCase(c, 1);
    QVERIFY(near(panelBand(braking, "v0").max, bandOf(joint, "v0").max, 1e-12));
    QVERIFY(near(panelBand(braking, "v0").min, bandOf(joint, "v0").min, 1e-12));
    stack->undo();
    stack->undo();
    QVERIFY(near(panelOutput(braking, "v0"), startOfBraking(row9(0.52, 18.9, 1.0, 9.8), 0.625, 0.65) * 3.6));
    QVERIFY(near(braking->model().input(vEnd).value.value, row9(0.52, 18.9, 1.0, 9.8) * 3.6));
    stack->redo();
    stack->redo();
    QVERIFY(near(panelOutput(braking, "v0"), v0));
}

// Unlink keeps v's band as a typed range, one undo step; undo links again.
void TestUiLinks::unlinkKeepsTheBandAndUndoes() {
    FormPanel* braking = showPanel(kBraking);
    const casefile::Case before = window_->document()->caseData();
    const Band v = bandOf(casefile::evaluateInCase(before, 0), "v");
    const int vEnd = input(kBraking, "v_end");
    const int steps = window_->document()->undoStack()->count();
    braking->row("v_end")->unlinkAction()->trigger();
    QCOMPARE(window_->document()->undoStack()->count(), steps + 1);
    const InputState& state = braking->model().input(vEnd);
    QVERIFY(!state.link);
    QVERIFY(state.ranged);
    QVERIFY(near(*state.value.lo, v.min, 1e-15) && near(*state.value.hi, v.max, 1e-15));
    const casefile::InputEntry* entry = window_->document()->caseData().calculations[1].input(QStringLiteral("v_end"));
    QVERIFY(!entry->link && entry->kind == casefile::InputEntry::Kind::Range);
    QVERIFY(!braking->row("v_end")->lowEdit()->isReadOnly());
    QVERIFY(!braking->row("v_end")->nameLabel()->text().contains(QLatin1Char('=')));
    window_->document()->undoStack()->undo();
    QVERIFY(braking->model().input(vEnd).link.has_value());
    QCOMPARE(window_->document()->caseData(), before);
    window_->document()->undoStack()->redo();
    QVERIFY(!braking->model().input(vEnd).link);
}

// Take from Calculation… offers calculation 1's v (the only km/h output of
// another calculation that makes no cycle); choosing it links, one step.
void TestUiLinks::linkThroughTheDialogAndUndo() {
    FormPanel* braking = showPanel(kBraking);
    const int vEnd = input(kBraking, "v_end");
    window_->document()->unlinkInput(kBraking, vEnd);
    const casefile::Case unlinked = window_->document()->caseData();
    fixture_->expectDialog([](QDialog* dialog) {
        auto* d = qobject_cast<LinkDialog*>(dialog);
        QVERIFY(d);
        QCOMPARE(d->list()->count(), 1);
        QCOMPARE(d->candidates()[0].link, (casefile::InputLink{0, QStringLiteral("v")}));
        QVERIFY2(d->list()->item(0)->text().startsWith(QStringLiteral("Calculation 1 (")), qPrintable(d->list()->item(0)->text()));
        QVERIFY(d->list()->item(0)->text().endsWith(QStringLiteral("= 42.36 km/h")));  // row 9 by hand, x 18.9 m
        d->list()->setCurrentRow(0);
        d->accept();
    });
    QVERIFY(braking->takeFromCalculation(vEnd));
    QVERIFY(fixture_->dialogHandled());
    const InputState& state = braking->model().input(vEnd);
    QCOMPARE(state.link, (std::optional<casefile::InputLink>{casefile::InputLink{0, QStringLiteral("v")}}));
    QVERIFY(near(state.value.value, row9(0.52, 18.9, 1.0, 9.8) * 3.6));
    QVERIFY(near(panelOutput(braking, "v0"), startOfBraking(row9(0.52, 18.9, 1.0, 9.8), 0.625, 0.65) * 3.6));
    window_->document()->undoStack()->undo();
    QVERIFY(!braking->model().input(vEnd).link);
    QCOMPARE(window_->document()->caseData(), unlinked);
    window_->document()->undoStack()->redo();
    QVERIFY(braking->model().input(vEnd).link.has_value());
}

// A distance (m) is offered only outputs in m: calculation 3's s_b, s_r, s.
void TestUiLinks::unitMismatchNotOffered() {
    const std::vector<casefile::InputLink> links = offered(kBraking, "s1");
    QCOMPARE(links.size(), std::size_t(3));
    const FormSpec* stopping = findForm(kStopping.toStdString());
    for (const auto& l : links) {
        QCOMPARE(l.calculation, 2);
        QCOMPARE(QString::fromStdString(stopping->outputs[static_cast<std::size_t>(stopping->outputIndex(l.output.toStdString()))].unit),
                 QStringLiteral("m"));
    }
}

// Once calculation 3 takes v0 from calculation 2 (which takes from 1), no
// output of 2 or 3 is offered to calculation 1: it would close a cycle.
void TestUiLinks::cycleNotOffered() {
    QCOMPARE(offered(kPedestrian, "x").size(), std::size_t(3));  // calculation 3's distances, before
    showPanel(kStopping);
    QVERIFY(window_->document()->linkInput(kStopping, input(kStopping, "v0"), {1, QStringLiteral("v0")}));
    QVERIFY(offered(kPedestrian, "x").empty());
    // And the document refuses one asked for directly.
    QVERIFY(!window_->document()->linkInput(kPedestrian, input(kPedestrian, "x"), {2, QStringLiteral("s")}));
}

// Removing calculation 1 asks first (default No); No keeps it, Yes removes
// it and leaves v_end at v's band as a typed range; undo restores it all.
void TestUiLinks::removalAsksAndUndoRestoresTheLink() {
    FormPanel* braking = showPanel(kBraking);
    const casefile::Case before = window_->document()->caseData();
    const Band v = bandOf(casefile::evaluateInCase(before, 0), "v");
    removeThroughCaseView(0, QMessageBox::No);
    QVERIFY(fixture_->messageText().contains(QStringLiteral("takes vₑ from calculation 1")));
    QCOMPARE(window_->document()->calculationCount(), 3);
    removeThroughCaseView(0, QMessageBox::Yes);
    QCOMPARE(window_->document()->calculationCount(), 2);
    const casefile::InputEntry* entry = window_->document()->caseData().calculations[0].input(QStringLiteral("v_end"));
    QVERIFY(!entry->link);
    QCOMPARE(entry->kind, casefile::InputEntry::Kind::Range);
    QVERIFY(near(entry->min, v.min, 1e-15) && near(entry->max, v.max, 1e-15));
    QVERIFY(!braking->model().input(input(kBraking, "v_end")).link);
    window_->document()->undoStack()->undo();
    QCOMPARE(window_->document()->caseData(), before);
    QVERIFY(braking->model().input(input(kBraking, "v_end")).link.has_value());
    QVERIFY(braking->row("v_end")->nameLabel()->text().endsWith(QStringLiteral("= v of calculation 1")));
}

// With calculation 3 taking v0 from 2, removing 1 renumbers that link to
// calculation 1 (2 moved up); removing the last, which nobody takes from,
// asks nothing.
void TestUiLinks::laterLinksRenumberedAfterARemoval() {
    FormPanel* stopping = showPanel(kStopping);
    const int v0 = input(kStopping, "v0");
    QVERIFY(window_->document()->linkInput(kStopping, v0, {1, QStringLiteral("v0")}));
    const casefile::Case before = window_->document()->caseData();
    removeThroughCaseView(0, QMessageBox::Yes);
    const casefile::Case& after = window_->document()->caseData();
    QCOMPARE(after.calculations[1].input(QStringLiteral("v0"))->link, (std::optional<casefile::InputLink>{{0, QStringLiteral("v0")}}));
    QCOMPARE(stopping->model().input(v0).link->calculation, 0);
    QVERIFY2(stopping->row("v0")->nameLabel()->text().endsWith(QStringLiteral("= v₀ of calculation 1")),
             qPrintable(stopping->row("v0")->nameLabel()->text()));
    // v0 now follows the braking calculation alone (v_end fixed at v's band).
    QVERIFY(near(stopping->model().input(v0).value.value, outputOf(casefile::evaluateInCase(after, 0), "v0")));
    window_->document()->undoStack()->undo();
    QCOMPARE(window_->document()->caseData(), before);
    QCOMPARE(stopping->model().input(v0).link->calculation, 1);
    removeThroughCaseView(2, std::nullopt);  // no question
    QCOMPARE(window_->document()->calculationCount(), 2);
}

// The links go into the file and come back: version 3, v_end and v0 linked.
void TestUiLinks::saveAndReopenKeepsLinks() {
    showPanel(kStopping);
    QVERIFY(window_->document()->linkInput(kStopping, input(kStopping, "v0"), {1, QStringLiteral("v0")}));
    const QString path = dir_.filePath(QStringLiteral("linked-saved.json"));
    QVERIFY(window_->saveCaseAs(path));
    test::UiTestFixture::closeWindow(window_);  // its lock goes with it
    window_ = std::make_unique<MainWindow>(fixture_->language(), fixture_->zoom());
    QVERIFY(window_->openCase(path));
    const casefile::Case& c = window_->document()->caseData();
    QCOMPARE(c.calculations[2].input(QStringLiteral("v0"))->link, (std::optional<casefile::InputLink>{{1, QStringLiteral("v0")}}));
    QCOMPARE(c.calculations[1].input(QStringLiteral("v_end"))->link, (std::optional<casefile::InputLink>{{0, QStringLiteral("v")}}));
    FormPanel* stopping = showPanel(kStopping);
    QVERIFY(stopping->model().input(input(kStopping, "v0")).link.has_value());
    const double v0 = startOfBraking(row9(0.52, 18.9, 1.0, 9.8), 0.625, 0.65) * 3.6;
    QVERIFY(near(stopping->model().input(input(kStopping, "v0")).value.value, v0));
}

// The case view marks calculation 2 as taking from 1 and shows its result
// in the case (v0 = 66.07 km/h, not v_end's file value alone).
void TestUiLinks::caseViewMarksTheChain() {
    CaseView* view = window_->caseView();
    view->refresh();
    QTreeWidgetItem* item = view->list()->topLevelItem(1);
    QCOMPARE(item->text(0), QStringLiteral("2 ← 1"));
    QVERIFY(item->toolTip(0).contains(QStringLiteral("Takes v")));
    auto* label = qobject_cast<QLabel*>(view->list()->itemWidget(item, 1));
    QVERIFY(label);
    QVERIFY2(label->text().contains(QStringLiteral("66.07")), qPrintable(label->text()));
}

// 1920 × 1080 at 150 % (test_ui_layout's rule): the braking sheet with its
// linked row needs no horizontal scroll bar, and the row's source is there.
void TestUiLinks::linkedRowFitsAt150Percent() {
    test::UiTestFixture::closeWindow(window_);
    fixture_->zoom().setFactor(1.5);
    QVERIFY(fixture_->openWindow(window_, QSize(1920, 1080)));
    QVERIFY(window_->openCase(casePath_));
    FormPanel* braking = showPanel(kBraking);
    QTest::qWait(0);
    QCoreApplication::processEvents();
    QVERIFY(window_->width() <= 1920);
    QScrollArea* scroll = braking->sheetScroll();
    QVERIFY2(!scroll->horizontalScrollBar()->isVisible(),
             qPrintable(QStringLiteral("sheet %1 px in %2 px").arg(scroll->widget()->minimumSizeHint().width()).arg(scroll->viewport()->width())));
    InputRow* row = braking->row("v_end");
    const int right = row->highEdit()->mapTo(scroll->viewport(), QPoint(row->highEdit()->width(), 0)).x();
    QVERIFY(right <= scroll->viewport()->width());
    // Its name and source whole, inside the sheet.
    QVERIFY(row->nameLabel()->width() >= row->nameLabel()->sizeHint().width());
    QVERIFY(row->nameLabel()->mapTo(scroll->viewport(), QPoint(row->nameLabel()->width(), 0)).x() <= scroll->viewport()->width());
    fixture_->zoom().reset();
}

// The Uncertainty tab of calculation 2: v_end is no distribution of its
// own (it follows calculation 1 sample by sample), and the run goes through
// the chain: the statistics of casefile::runUncertainty(case, 1), which
// tests/test_case_chain.cpp proves equal to the samples pushed by hand.
void TestUiLinks::uncertaintyRunsThroughTheChain() {
    FormPanel* braking = showPanel(kBraking);
    auto* view = qobject_cast<UncertaintyView*>(braking->charts()->showChart(ChartTabs::Kind::uncertainty));
    QVERIFY(view);
    QComboBox* vEnd = view->inputs()->row("v_end")->kind;
    QVERIFY(!vEnd->isEnabled());
    QCOMPARE(vEnd->currentData().toInt(), static_cast<int>(DistributionKind::Fixed));
    QVERIFY(vEnd->toolTip().contains(QStringLiteral("Follows calculation 1 sample by sample")));
    QSignalSpy finished(view->runner(), &UncertaintyRunner::finished);
    QVERIFY(view->run());
    QVERIFY(finished.wait(60000));
    const std::optional<MonteCarloResult> expected = casefile::runUncertainty(window_->document()->caseData(), 1);
    QVERIFY(expected && !expected->error);
    const MonteCarloResult& got = view->runner()->result();
    QVERIFY(!got.error);
    const auto o = static_cast<std::size_t>(braking->form().outputIndex("v0"));
    QCOMPARE(got.samples, expected->samples);
    QVERIFY(near(got.outputs[o]->mean, expected->outputs[o]->mean, 1e-12));
    QVERIFY(near(got.outputs[o]->sd, expected->outputs[o]->sd, 1e-12));
    // A spread from x of calculation 1 too: wider than φ1, φ2 alone give.
    const std::optional<MonteCarloResult> own = casefile::runUncertainty(window_->document()->caseData().calculations[1]);
    QVERIFY(own && own->outputs[o]->sd < got.outputs[o]->sd);
    // The run is current. x of calculation 1 widened about its midpoint: the
    // linked v_end keeps its value, but the run drew x from the old range,
    // so it is stale; the undo makes it current again.
    const QString stale = QStringLiteral("changed since this run");
    QVERIFY2(!view->status()->text().contains(stale), qPrintable(view->status()->text()));
    FormPanel* pedestrian = showPanel(kPedestrian);
    const InputState& x = pedestrian->model().input(input(kPedestrian, "x"));
    QVERIFY(x.value.lo && x.value.hi);
    const double lo = *x.value.lo;
    const double hi = *x.value.hi;
    const double vEndBefore = braking->model().input(input(kBraking, "v_end")).value.value;
    typeInto(pedestrian->row("x")->lowEdit(), QString::number(lo - 0.25), test::Leave::tab);
    typeInto(pedestrian->row("x")->highEdit(), QString::number(hi + 0.25), test::Leave::tab);
    QVERIFY(near(braking->model().input(input(kBraking, "v_end")).value.value, vEndBefore, 1e-12));
    QVERIFY2(view->status()->text().contains(stale), qPrintable(view->status()->text()));
    window_->document()->undoStack()->undo();
    window_->document()->undoStack()->undo();
    QVERIFY2(!view->status()->text().contains(stale), qPrintable(view->status()->text()));
}

QTEST_MAIN(TestUiLinks)
#include "test_ui_links.moc"
