// GUI tests (offscreen) of the desktop application: the generic panel, live
// results, bands, validation, the Annex B picker, language switching, the
// charts, zoom and the screenshots. Through the shared UiTestFixture.
#include "gui_fixture.h"
#include "test_support.h"
#include "widgets/symbol_label.h"
#include "widgets/elided_label.h"

#include "annex_b.h"
#include "casefile/case_text.h"
#include "band.h"
#include "widgets/band_bar.h"
#include "charts/chart_series.h"
#include "panel/chart_tabs.h"
#include "panel/derivation_view.h"
#include "widgets/formula_view.h"
#include "charts/factor_chart.h"
#include "charts/sweep_chart.h"
#include "charts/trajectory_chart.h"
#include "models/core_text.h"
#include "models/form_model.h"
#include "shell/first_frame.h"
#include "panel/form_panel.h"
#include "panel/input_row.h"
#include "shell/main_window.h"
#include "shell/navigator.h"
#include "models/number_format.h"
#include "models/number_parse.h"
#include "registry.h"
#include "panel/result_view.h"
#include "shell/screenshot.h"
#include "panel/solutions_view.h"

#include <QButtonGroup>
#include <QComboBox>
#include <QLabel>
#include <QLineEdit>
#include <QLineSeries>
#include <QMenuBar>
#include <QScatterSeries>
#include <QSplitter>
#include <QStyle>
#include <QToolBar>
#include <QToolButton>
#include <QtTest>

#include <cmath>
#include <map>
#include <memory>

using namespace crashspeed;
using namespace crashspeed::ui;
using crashspeed::test::typeInto;
using crashspeed::testing::columns;

namespace {

// Replaces the text of a field as a user does: select all, type.
QString resultText(FormPanel* panel, const char* output) {
    return panel->results()->valueLabel(panel->form().outputIndex(output))->text();
}

// Every label of a widget tree, for "no NaN on screen".
QStringList allLabelTexts(QWidget* root) {
    QStringList texts;
    for (auto* label : root->findChildren<QLabel*>()) {
        texts << label->text();
    }
    return texts;
}

} // namespace

class TestUi : public test::WindowSuite {
    Q_OBJECT

private slots:
    void init();

    void numberParsing_data();
    void numberParsing();
    void formattingNeverShowsNaN();
    void oneRoundingRuleForPanelAndReport();
    void typingUpdatesResults();
    void decimalCommaAndPoint();
    void rangeGivesBand();
    void invalidInputMarksFieldAndLeavesNoStaleResult();
    void refusedZeroCoefficientSaysWhy();
    void undoWithinField();
    void annexPickerFillsRange();
    void switchingLanguageRetranslates();
    void everyPanelEvaluatesItsDefaults();
    void panelsKeepTheirValues();
    void sheetTakesSixtyPercentOfThePanel();
    void chartsReceiveExpectedSeries();
    void chartsRedrawLive();
    void sweepKeepsItsIntervalWhileTyping();
    void everyRootIsShownWithItsStatus();
    void zoomScalesTheFont();
    void toolbarIconsAreDrawnInThePaletteAtEverySize();
    void settingsStayInTheFixture();
    void screenshotsAreWritten();
    void resultNumbersAreSelectableUnderTheMouse();
    void choicesShowNoSymbol();
    void firstFrameRunsAfterThePaint();
    void firstFrameFallsBackWithoutPaint();
};

void TestUi::init() {
    fixture_->language().apply(QStringLiteral("en"));
    fixture_->zoom().reset();
    QVERIFY(fixture_->openWindow(window_));
}

void TestUi::numberParsing_data() {
    columns<QString, bool, double>("text", "ok", "value");
    QTest::newRow("point") << QStringLiteral("0.6") << true << 0.6;
    QTest::newRow("comma") << QStringLiteral("0,6") << true << 0.6;
    QTest::newRow("full-width") << QStringLiteral("０．６") << true << 0.6;
    QTest::newRow("ideographic-comma") << QStringLiteral("0，6") << true << 0.6;
    QTest::newRow("unicode-minus") << QStringLiteral("−3") << true << -3.0;
    QTest::newRow("exponent") << QStringLiteral("1e3") << true << 1000.0;
    QTest::newRow("spaces") << QStringLiteral("  16 ") << true << 16.0;
    QTest::newRow("group-separator") << QStringLiteral("1,460.5") << false << 0.0;
    QTest::newRow("two-points") << QStringLiteral("1.4.6") << false << 0.0;
    QTest::newRow("letters") << QStringLiteral("abc") << false << 0.0;
    QTest::newRow("nan") << QStringLiteral("nan") << false << 0.0;
    QTest::newRow("inf") << QStringLiteral("inf") << false << 0.0;
    QTest::newRow("empty") << QString() << false << 0.0;
}

void TestUi::numberParsing() {
    QFETCH(QString, text);
    QFETCH(bool, ok);
    QFETCH(double, value);
    const ParsedNumber parsed = parseNumberText(text, QLocale::c());
    QCOMPARE(parsed.value.has_value(), ok);
    if (ok) {
        QCOMPARE(*parsed.value, value);
    }
    // A locale with a decimal comma reads the same numbers.
    const ParsedNumber german = parseNumberText(text, QLocale(QLocale::German));
    QCOMPARE(german.value.has_value(), ok);
}

void TestUi::formattingNeverShowsNaN() {
    const QLocale c = QLocale::c();
    QCOMPARE(formatResult(std::nan(""), "km/h", c), missingValue());
    QCOMPARE(formatResult(INFINITY, "m", c), missingValue());
    QCOMPARE(formatResult(std::nullopt, "m", c), missingValue());
    QCOMPARE(formatResult(-0.001, "km/h", c), QStringLiteral("0.00"));
    QCOMPARE(formatResult(49.9949, "km/h", c), QStringLiteral("49.99"));
    QCOMPARE(formatResult(0.04278, "", c), QStringLiteral("0.0428"));
    QCOMPARE(formatInput(9.81, c), QStringLiteral("9.81"));
    QCOMPARE(formatInput(1460, c), QStringLiteral("1460"));
}

// One rounding rule (#13): the panel rounds as the report and the summary do
// (casefile::roundedResult), m² and m⁴ included. Those units are the steps of
// throw-flight (the quadratic's A, B, C and its discriminant D) and of
// throw-flight-searle (the quartic's a0 … a4): the steps tab shows each with
// the digits the lower layer gives.
void TestUi::oneRoundingRuleForPanelAndReport() {
    const QLocale c = QLocale::c();
    for (const char* unit : {"m²", "m⁴", "", "km/h", "kg", "m", "%", "deg"}) {
        for (const double v : {0.0, -0.0004, 0.04278, 0.1, -64.72296, 238.39888, 40484.38494883841}) {
            QCOMPARE(formatResult(v, unit, c), casefile::roundedResult(v, unit));
        }
    }
    QCOMPARE(casefile::roundedResult(-64.72296, "m²"), QStringLiteral("-64.723"));
    QCOMPARE(casefile::roundedResult(0.04278, "m²"), QStringLiteral("0.0428"));
    // The Steps tab is the derivation: Fig. 7's A, B, C, D and Fig. 8's
    // a0 … a4 as the paper prints them (ERRATA.md B3, B5).
    const std::map<std::string, QString> printed = {
        {"A", QStringLiteral("-64.72")}, {"B", QStringLiteral("238.4")},  {"C", QStringLiteral("-63.15")},
        {"D", QStringLiteral("40484")},  {"a0", QStringLiteral("96.43")}, {"a1", QStringLiteral("83.38")},
        {"a2", QStringLiteral("-340")},  {"a3", QStringLiteral("-99.67")}, {"a4", QStringLiteral("95.12")}};
    int seen = 0;
    for (const char* id : {"throw-flight", "throw-flight-searle"}) {
        const QString entry = QString::fromLatin1(id);
        FormPanel* panel = window_->formPanel(entry);
        QVERIFY2(panel, id);
        window_->showEntry(entry);
        QVERIFY(panel->charts()->hasChart(ChartTabs::Kind::steps));
        panel->charts()->showChart(ChartTabs::Kind::steps);
        const DerivationView* steps = panel->charts()->derivationView();
        QVERIFY2(steps, id);
        std::size_t row = 0;
        for (const DerivationCell& cell : steps->derivation().cells) {
            if (cell.isInput()) {
                continue;
            }
            const QString tex = steps->rows().at(row++)->formulas().front().tex;
            if (const auto it = printed.find(cell.id); it != printed.end()) {
                ++seen;
                QVERIFY2(tex.endsWith(QStringLiteral(" = ") + it->second), qPrintable(tex));
            }
        }
        QCOMPARE(row, steps->rows().size());
    }
    QCOMPARE(seen, 9);
}

void TestUi::typingUpdatesResults() {
    FormPanel* panel = window_->formPanel(QStringLiteral("throw-reconstruction"));
    QVERIFY(panel);
    window_->showEntry(QStringLiteral("throw-reconstruction"));
    // Fig. 3 of the paper: vc0 = 49.99 km/h at the defaults.
    QCOMPARE(resultText(panel, "vc0"), QStringLiteral("49.99"));
    typeInto(panel->row("sp")->valueEdit(), QStringLiteral("20"));
    std::vector<double> values = panel->form().defaults();
    values[static_cast<std::size_t>(panel->form().inputIndex("sp"))] = 20;
    const EvalResult expected = evaluate(panel->form(), values);
    QVERIFY(expected.ok());
    QCOMPARE(resultText(panel, "vc0"), formatResult(expected.output(panel->form().outputIndex("vc0")), "km/h"));
    QVERIFY(resultText(panel, "vc0") != QStringLiteral("49.99"));
    QVERIFY(panel->status()->text().contains(QStringLiteral("current")));
}

void TestUi::decimalCommaAndPoint() {
    FormPanel* panel = window_->formPanel(QStringLiteral("throw-searle"));
    window_->showEntry(QStringLiteral("throw-searle"));
    typeInto(panel->row("mu")->valueEdit(), QStringLiteral("0,55"));
    const QString withComma = resultText(panel, "vc0_min");
    QVERIFY(panel->model().evaluation().ok());
    typeInto(panel->row("mu")->valueEdit(), QStringLiteral("0.55"));
    QCOMPARE(resultText(panel, "vc0_min"), withComma);
    QCOMPARE(panel->model().input(panel->form().inputIndex("mu")).value.value, 0.55);
}

void TestUi::rangeGivesBand() {
    FormPanel* panel = window_->formPanel(QStringLiteral("throw-searle"));
    window_->showEntry(QStringLiteral("throw-searle"));
    InputRow* mu = panel->row("mu");
    QVERIFY(mu->rangeButton());
    QTest::mouseClick(mu->rangeButton(), Qt::LeftButton);
    QVERIFY(panel->model().input(mu->index()).ranged);
    QVERIFY(mu->lowEdit()->isVisible());
    typeInto(mu->lowEdit(), QStringLiteral("0.5"));
    typeInto(mu->highEdit(), QStringLiteral("0.7"));
    const int out = panel->form().outputIndex("vc0_min");
    std::vector<InputValue> values;
    for (double v : panel->form().defaults()) {
        values.push_back(InputValue::fixed(v));
    }
    values[static_cast<std::size_t>(mu->index())] = InputValue::range(0.5, 0.7);
    const BandedResult expected = evaluateWithBands(panel->form(), values);
    QVERIFY(expected.hasBands());
    const Band band = *expected.bands[static_cast<std::size_t>(out)];
    QCOMPARE(panel->results()->bandLabel(out)->text(),
             QStringLiteral("%1–%2").arg(formatResult(band.min, "km/h"), formatResult(band.max, "km/h")));  // casefile::rangeText, English
    QVERIFY(panel->results()->bandLabel(out)->isVisible());
    BandBar* bar = panel->results()->bandBar(out);
    QVERIFY(bar->hasBand());
    QVERIFY(bar->bandMin() < bar->bandMax());
    QVERIFY(panel->status()->text().contains(QStringLiteral("band")));
    // Back to a single value: the band disappears.
    QTest::mouseClick(mu->rangeButton(), Qt::LeftButton);
    QVERIFY(!panel->model().evaluation().result.hasBands());
    QVERIFY(!panel->results()->bandLabel(out)->isVisible());
}

void TestUi::invalidInputMarksFieldAndLeavesNoStaleResult() {
    FormPanel* panel = window_->formPanel(QStringLiteral("throw-analysis"));
    window_->showEntry(QStringLiteral("throw-analysis"));
    QLineEdit* mu = panel->row("mu")->valueEdit();
    for (const QString& bad : {QStringLiteral("abc"), QStringLiteral("5"), QStringLiteral("-0.2"), QString()}) {
        typeInto(mu, bad);
        QVERIFY2(mu->property("invalid").toBool(), qPrintable(bad));
        QVERIFY(!panel->model().evaluation().current);
        QVERIFY(panel->status()->text().contains(QStringLiteral("not current")));
        QVERIFY(panel->status()->text().contains(QStringLiteral("μ")));
        for (std::size_t o = 0; o < panel->form().outputs.size(); ++o) {
            QCOMPARE(panel->results()->valueLabel(static_cast<int>(o))->text(), missingValue());
        }
        QVERIFY(!mu->toolTip().isEmpty());
    }
    // The message names what is allowed.
    QVERIFY(panel->model().problemMessage(panel->form().inputIndex("mu")).contains(QStringLiteral("0 < μ ≤ 3")));
    typeInto(mu, QStringLiteral("0.6"));
    QVERIFY(!mu->property("invalid").toBool());
    QVERIFY(panel->model().evaluation().ok());
    QCOMPARE(resultText(panel, "sp"), QStringLiteral("16.00"));
    // No physical solution (μ cannot stop the pedestrian downhill): an error, never NaN.
    typeInto(panel->row("p")->valueEdit(), QStringLiteral("-30"));
    typeInto(mu, QStringLiteral("0.2"));
    QVERIFY(!panel->model().evaluation().ok());
    QVERIFY(panel->status()->text().contains(QStringLiteral("No result")));
    for (const QString& text : allLabelTexts(panel)) {
        QVERIFY2(!text.contains(QStringLiteral("nan"), Qt::CaseInsensitive), qPrintable(text));
        QVERIFY2(!text.contains(QStringLiteral("inf"), Qt::CaseSensitive) || text.contains(QStringLiteral("info")), qPrintable(text));
    }
}

void TestUi::undoWithinField() {
    FormPanel* panel = window_->formPanel(QStringLiteral("throw-analysis"));
    window_->showEntry(QStringLiteral("throw-analysis"));
    QLineEdit* vc0 = panel->row("vc0")->valueEdit();
    vc0->setFocus();
    vc0->end(false);
    QTest::keyClicks(vc0, QStringLiteral("5"));
    QCOMPARE(vc0->text(), QStringLiteral("505"));
    const QString changed = resultText(panel, "sp");
    QTest::keySequence(vc0, QKeySequence::Undo);
    QCOMPARE(vc0->text(), QStringLiteral("50"));
    QVERIFY(resultText(panel, "sp") != changed);
    QCOMPARE(resultText(panel, "sp"), QStringLiteral("16.00"));
}

void TestUi::annexPickerFillsRange() {
    // The first coefficient input whose Annex B table has a cell holding a
    // range (φ of the GB/T forms, Table B.1).
    const FormSpec* form = nullptr;
    const AnnexTable* table = nullptr;
    int input = -1, row = -1, column = -1;
    for (const auto& f : forms()) {
        for (std::size_t i = 0; i < f.inputs.size() && form == nullptr; ++i) {
            const AnnexTable* t = findAnnexTable(f.inputs[i].annexTable);
            for (std::size_t r = 0; t != nullptr && r < t->rows.size() && form == nullptr; ++r) {
                for (std::size_t c = 0; c < t->rows[r].cells.size(); ++c) {
                    const auto& cell = t->rows[r].cells[c];
                    if (cell && cell->min < cell->max && f.inputs[i].contains(cell->min) && f.inputs[i].contains(cell->max)) {
                        form = &f;
                        table = t;
                        input = static_cast<int>(i);
                        row = static_cast<int>(r);
                        column = static_cast<int>(c);
                        break;
                    }
                }
            }
        }
    }
    if (form == nullptr) {
        QSKIP("no Annex B table with a range in the core yet");
    }
    const QString id = QString::fromStdString(form->id);
    FormPanel* panel = window_->formPanel(id);
    window_->showEntry(id);
    InputRow* inputRow = panel->row(input);
    QVERIFY(inputRow->annexButton());
    QVERIFY(fixture_->pickAnnexCell(inputRow, row, column));
    const auto& cell = *table->rows[static_cast<std::size_t>(row)].cells[static_cast<std::size_t>(column)];
    const InputState& state = panel->model().input(input);
    QVERIFY(state.ranged);
    QCOMPARE(*state.value.lo, cell.min);
    QCOMPARE(*state.value.hi, cell.max);
    QVERIFY(state.basis.valid());
    QCOMPARE(state.basis.table, table->id);
    QCOMPARE(inputRow->lowEdit()->text(), formatInput(cell.min));
    QCOMPARE(inputRow->highEdit()->text(), formatInput(cell.max));
    QVERIFY(panel->model().evaluation().ok());
    QVERIFY(panel->model().evaluation().result.hasBands());
    QVERIFY(panel->resultsText().contains(QStringLiteral("Table ") + QString::fromStdString(table->id)));
    // The undo of the field takes the picked value back.
    inputRow->lowEdit()->setFocus();
    QTest::keySequence(inputRow->lowEdit(), QKeySequence::Undo);
    QVERIFY(inputRow->lowEdit()->text() != formatInput(cell.min));
    // Editing the value away from the cell drops the basis.
    typeInto(inputRow->lowEdit(), formatInput(cell.min * 0.9));
    QVERIFY(!panel->model().input(input).basis.valid());
    // The pedestrian μ takes Table B.4 (single values): a value, no range.
    FormPanel* throwPanel = window_->formPanel(QStringLiteral("throw-analysis"));
    const AnnexTable* b4 = findAnnexTable("B.4");
    if (b4 != nullptr && !b4->rows.empty() && b4->rows.front().cells.front()) {
        window_->showEntry(QStringLiteral("throw-analysis"));
        QVERIFY(fixture_->pickAnnexCell(throwPanel->row("mu"), 0, 0));
        const InputState& mu = throwPanel->model().input(throwPanel->form().inputIndex("mu"));
        QCOMPARE(mu.value.value, b4->rows.front().cells.front()->min);
        QVERIFY(mu.basis.valid());
        QVERIFY(throwPanel->findChild<ElidedLabel*>(QStringLiteral("basis-text-mu"))->text().contains(QStringLiteral("B.4")));
    }
}

// A coefficient's refused 0 says why in the panel, in both languages, and
// row 2's f2 takes 0 (no rolling resistance, issue #12).
void TestUi::refusedZeroCoefficientSaysWhy() {
    const FormSpec* form = findForm("gbt-rear-end");
    QVERIFY(form != nullptr);
    FormModel model(*form);
    const int phi1 = form->inputIndex("phi1");
    QVERIFY(!model.setText(phi1, QStringLiteral("0")));
    QVERIFY2(model.problemMessage(phi1).contains(QStringLiteral("a sliding car would never stop")), qPrintable(model.problemMessage(phi1)));
    QVERIFY(model.problemMessage(phi1).contains(QStringLiteral("φ₁ = 0")));  // the symbol, as the panel writes it
    QVERIFY(fixture_->language().apply(QStringLiteral("zh_CN")));
    QVERIFY2(model.problemMessage(phi1).contains(QStringLiteral("滑动附着系数为 0")), qPrintable(model.problemMessage(phi1)));
    QVERIFY(fixture_->language().apply(QStringLiteral("en")));
    // Above the maximum: the panel's own sentence.
    QVERIFY(!model.setText(phi1, QStringLiteral("2")));
    QVERIFY(model.problemMessage(phi1).contains(QStringLiteral("outside the allowed range")));
    QVERIFY(model.setText(phi1, QStringLiteral("0.7")));
    QVERIFY(model.setText(form->inputIndex("f2"), QStringLiteral("0")));
    model.evaluate();
    QVERIFY(model.evaluation().ok());
}

void TestUi::switchingLanguageRetranslates() {
    FormPanel* panel = window_->formPanel(QStringLiteral("throw-analysis"));
    window_->showEntry(QStringLiteral("throw-analysis"));
    const auto menus = window_->menuBar()->actions();
    QVERIFY(menus.size() >= 5);  // File, Edit, Case, View, Help
    QCOMPARE(menus[0]->text(), QStringLiteral("&File"));
    QVERIFY(fixture_->language().apply(QStringLiteral("zh_CN")));
    QCoreApplication::processEvents();
    QVERIFY2(menus[0]->text().contains(QStringLiteral("文件")), qPrintable(menus[0]->text()));
    QVERIFY(menus[1]->text().contains(QStringLiteral("编辑")));
    QVERIFY(menus[3]->text().contains(QStringLiteral("视图")));
    QVERIFY(menus[4]->text().contains(QStringLiteral("帮助")));
    const auto* group = window_->navigator()->topLevelItem(0);
    QVERIFY2(group->text(0).contains(QStringLiteral("行人")), qPrintable(group->text(0)));
    QVERIFY(panel->findChild<QLabel*>(QStringLiteral("title"))->text().contains(QString::fromStdString(panel->form().titleZh)));
    QVERIFY(panel->status()->text().contains(QStringLiteral("当前")));
    QVERIFY(window_->windowTitle().contains(QString::fromStdString(panel->form().titleZh)));
    // Every form title in the navigator is Chinese.
    for (const auto& form : forms()) {
        QCOMPARE(formTitle(form).isEmpty(), false);
        QVERIFY2(formTitle(form) != QString::fromUtf8(form.title) || form.titleZh.empty(), form.id.c_str());
    }
    QVERIFY(fixture_->language().apply(QStringLiteral("en")));
    QCoreApplication::processEvents();
    QCOMPARE(menus[0]->text(), QStringLiteral("&File"));
    QVERIFY(panel->status()->text().contains(QStringLiteral("Results are current")));
}

// The sheet and the charts share the panel 60 : 40 from its first layout
// (the sheet no narrower than its minimum),
// for the panel shown at start-up (built before the window is shown) and
// for a panel built later, while the window is visible.
void TestUi::sheetTakesSixtyPercentOfThePanel() {
    MainWindow fresh(fixture_->language(), fixture_->zoom());
    fresh.showEntry(QStringLiteral("throw-analysis"));
    fresh.show();
    QVERIFY(QTest::qWaitForWindowExposed(&fresh));
    fresh.showEntry(QStringLiteral("gbt-frontal"));
    QCoreApplication::processEvents();
    for (const char* id : {"throw-analysis", "gbt-frontal"}) {
        QSplitter* splitter = fresh.formPanel(QString::fromLatin1(id))->splitter();
        const QList<int> sizes = splitter->sizes();
        QCOMPARE(sizes.size(), 2);
        const int total = sizes[0] + sizes[1];
        QVERIFY2(total > 400, id);
        // 60 %, or the sheet's minimum (every unit and name whole, issue #15) when that is more.
        const int expected = std::max(total * 60 / 100, splitter->widget(0)->minimumSizeHint().width());
        QVERIFY2(std::abs(sizes[0] - expected) <= 1, qPrintable(QStringLiteral("%1: %2 of %3").arg(QLatin1String(id)).arg(sizes[0]).arg(total)));
    }
}

void TestUi::everyPanelEvaluatesItsDefaults() {
    const QStringList entries = window_->navigator()->entries();
    QVERIFY(entries.size() >= static_cast<int>(forms().size()));
    for (const auto& form : forms()) {
        const QString id = QString::fromStdString(form.id);
        QVERIFY2(window_->showEntry(id), form.id.c_str());
        auto* panel = qobject_cast<FormPanel*>(window_->currentPanel());
        QVERIFY(panel);
        QVERIFY2(panel->model().evaluation().ok(), qPrintable(id + QStringLiteral(": ") + panel->model().evaluationProblem()));
        for (const QString& text : allLabelTexts(panel)) {
            QVERIFY2(!text.contains(QStringLiteral("nan"), Qt::CaseInsensitive), qPrintable(id + text));
        }
        bool anyValue = false;
        for (std::size_t o = 0; o < form.outputs.size(); ++o) {
            anyValue = anyValue || panel->results()->valueLabel(static_cast<int>(o))->text() != missingValue();
        }
        QVERIFY2(anyValue, form.id.c_str());
    }
    for (const QString& id : entries) {
        QVERIFY2(window_->showEntry(id), qPrintable(id));
    }
}

void TestUi::panelsKeepTheirValues() {
    FormPanel* a = window_->formPanel(QStringLiteral("throw-analysis"));
    window_->showEntry(QStringLiteral("throw-analysis"));
    typeInto(a->row("vc0")->valueEdit(), QStringLiteral("60"));
    window_->showEntry(QStringLiteral("throw-searle"));
    window_->navigator()->step(-1);
    window_->showEntry(QStringLiteral("throw-analysis"));
    QCOMPARE(window_->formPanel(QStringLiteral("throw-analysis")), a);
    QCOMPARE(a->row("vc0")->valueEdit()->text(), QStringLiteral("60"));
}

void TestUi::chartsReceiveExpectedSeries() {
    FormPanel* analysis = window_->formPanel(QStringLiteral("throw-analysis"));
    window_->showEntry(QStringLiteral("throw-analysis"));
    ChartTabs* tabs = analysis->charts();
    QVERIFY(tabs->hasChart(ChartTabs::Kind::sweep));
    QVERIFY(tabs->hasChart(ChartTabs::Kind::trajectory));
    QVERIFY(tabs->hasChart(ChartTabs::Kind::grade));
    QVERIFY(tabs->hasChart(ChartTabs::Kind::angle));

    tabs->showChart(ChartTabs::Kind::trajectory);
    TrajectoryChart* trajectory = tabs->trajectoryChart();
    QVERIFY(trajectory);
    QCOMPARE(trajectory->contactSeries()->count(), 2);
    QVERIFY(trajectory->flightSeries()->count() > 20);
    QCOMPARE(trajectory->slideSeries()->count(), 2);
    // Fig. 2: s0 = 2 m, s1 = 9.90 m, rest at s_P = 16 m along the road.
    QVERIFY(trajectory->flightSeries()->name().contains(QStringLiteral("9.90")));
    QVERIFY(trajectory->slideSeries()->name().contains(QStringLiteral("4.11")));
    const double alpha = std::atan(0.08);
    QCOMPARE(qRound(trajectory->slideSeries()->at(1).x() / std::cos(alpha) * 100), 1600);

    tabs->showChart(ChartTabs::Kind::grade);
    FactorChart* grade = tabs->gradeChart();
    QVERIFY(grade);
    QCOMPARE(static_cast<std::size_t>(grade->allSeries().size()), frictionFamily().size() + 2);
    QCOMPARE(grade->currentPoint()->count(), 1);
    QCOMPARE(grade->currentPoint()->at(0).x(), 8.0);
    QVERIFY(std::abs(grade->currentPoint()->at(0).y() - (0.6 + 0.08) / (0.6 * std::sqrt(1 + 0.0064))) < 1e-9);

    tabs->showChart(ChartTabs::Kind::angle);
    FactorChart* angle = tabs->angleChart();
    QVERIFY(angle);
    QCOMPARE(angle->criticalLine()->count(), 2);
    // θ* = arctan(2μ/(1 − μ²)) = 61.93° for μ = 0.6, eq. (29).
    QVERIFY(std::abs(angle->criticalLine()->at(0).x() - std::atan(1.2 / 0.64) * 180 / M_PI) < 1e-9);
    QCOMPARE(angle->currentPoint()->at(0).x(), 16.0);

    FormPanel* searle = window_->formPanel(QStringLiteral("throw-searle"));
    window_->showEntry(QStringLiteral("throw-searle"));
    searle->charts()->showChart(ChartTabs::Kind::sweep);
    SweepChart* sweep = searle->charts()->sweepChart();
    QVERIFY(sweep);
    QCOMPARE(searle->form().inputs[static_cast<std::size_t>(sweep->selectedInput())].id, std::string("sp"));
    const auto outputs = sweep->selectedOutputs();
    QCOMPARE(outputs.size(), std::size_t(2));
    QCOMPARE(searle->form().outputs[static_cast<std::size_t>(outputs[0])].id, std::string("vc0_min"));
    QCOMPARE(searle->form().outputs[static_cast<std::size_t>(outputs[1])].id, std::string("vc0_max"));
    QVERIFY(sweep->canvas()->curves()[0]->count() > 40);
    QVERIFY(sweep->canvas()->curves()[1]->count() > 40);
    QCOMPARE(sweep->canvas()->currentPoint()->count(), 1);
    QCOMPARE(sweep->canvas()->currentPoint()->at(0).x(), 16.0);
    // The min curve lies below the max curve everywhere.
    for (int k = 0; k < sweep->canvas()->curves()[0]->count(); ++k) {
        QVERIFY(sweep->canvas()->curves()[0]->at(k).y() <= sweep->canvas()->curves()[1]->at(k).y());
    }
    // Choosing another input redraws against it.
    sweep->inputCombo()->setCurrentIndex(sweep->inputCombo()->findData(searle->form().inputIndex("mu")));
    QCOMPARE(sweep->canvas()->currentPoint()->at(0).x(), 0.6);
    // Every form has its result-against-input chart with data.
    for (const auto& form : forms()) {
        FormPanel* panel = window_->formPanel(QString::fromStdString(form.id));
        window_->showEntry(QString::fromStdString(form.id));
        panel->charts()->showChart(ChartTabs::Kind::sweep);
        QVERIFY2(panel->charts()->sweepChart()->canvas()->curves()[0]->count() > 2, form.id.c_str());
    }
}

void TestUi::chartsRedrawLive() {
    FormPanel* panel = window_->formPanel(QStringLiteral("throw-analysis"));
    window_->showEntry(QStringLiteral("throw-analysis"));
    panel->charts()->showChart(ChartTabs::Kind::angle);
    const double before = panel->charts()->angleChart()->criticalLine()->at(0).x();
    typeInto(panel->row("mu")->valueEdit(), QStringLiteral("0.7"));
    const double after = panel->charts()->angleChart()->criticalLine()->at(0).x();
    QVERIFY(after > before);
    typeInto(panel->row("mu")->valueEdit(), QStringLiteral("x"));
    QCOMPARE(panel->charts()->angleChart()->currentPoint()->count(), 0);
    panel->charts()->showChart(ChartTabs::Kind::sweep);
    QCOMPARE(panel->charts()->sweepChart()->canvas()->curves()[0]->count(), 0);
}

// Typing in the swept input moves the current point along the same curve
// while the value stays in the middle 70 % of the swept interval (a quarter
// to twice the value it was computed for); near an end, the interval is
// computed again; another input changes the curve over the same interval.
void TestUi::sweepKeepsItsIntervalWhileTyping() {
    FormPanel* panel = window_->formPanel(QStringLiteral("throw-analysis"));
    window_->showEntry(QStringLiteral("throw-analysis"));
    panel->charts()->showChart(ChartTabs::Kind::sweep);
    SweepCanvas* canvas = panel->charts()->sweepChart()->canvas();
    QLineSeries* curve = canvas->curves()[0];  // sp against vc0
    QLineEdit* vc0 = panel->row("vc0")->valueEdit();
    typeInto(vc0, QStringLiteral("40"));
    QCOMPARE(curve->at(0).x(), 10.0);  // [vc0/4, 2 vc0] for vc0 = 40 km/h
    QCOMPARE(curve->points().constLast().x(), 80.0);
    const QList<QPointF> at40 = curve->points();
    vc0->end(false);
    QTest::keyClicks(vc0, QStringLiteral(".5"));  // 40.5: inside 10 + 10.5 ... 80 - 10.5
    QCOMPARE(curve->points(), at40);
    QCOMPARE(canvas->currentPoint()->at(0).x(), 40.5);
    QCOMPARE(canvas->currentPoint()->at(0).y(), panel->model().evaluation().result.nominal.output(panel->form().outputIndex("sp")).value());
    typeInto(vc0, QStringLiteral("75"));  // past 69.5: a new interval for 75 km/h
    QCOMPARE(curve->at(0).x(), 18.75);
    QCOMPARE(curve->points().constLast().x(), 150.0);
    // Another input: the same interval, the curve of the new values (the
    // panel's own result at the interval's end).
    const auto spAt = [panel](const char* mu) {
        FormModel model(panel->form());
        for (int i = 0; i < model.inputCount(); ++i) {
            model.setText(i, panel->model().input(i).text);
        }
        model.setText(panel->form().inputIndex("vc0"), QStringLiteral("150"));
        model.setText(panel->form().inputIndex("mu"), QString::fromUtf8(mu));
        model.evaluate();
        return model.evaluation().result.nominal.output(panel->form().outputIndex("sp")).value();
    };
    typeInto(panel->row("mu")->valueEdit(), QStringLiteral("0.7"));
    QCOMPARE(curve->at(0).x(), 18.75);
    QCOMPARE(curve->points().constLast().y(), spAt("0.7"));
    typeInto(panel->row("mu")->valueEdit(), QStringLiteral("0.6"));
    QCOMPARE(curve->points().constLast().y(), spAt("0.6"));
    QVERIFY(spAt("0.6") > spAt("0.7"));  // less friction, a longer throw
}

void TestUi::everyRootIsShownWithItsStatus() {
    FormPanel* panel = window_->formPanel(QStringLiteral("throw-flight"));
    window_->showEntry(QStringLiteral("throw-flight"));
    QVERIFY(panel->solutions());
    const QString text = panel->solutions()->text();
    // Fig. 7: the flatter root tanθ = 0.2873 (θ = 16.03°) is used; the other,
    // tanθ = 3.396, is listed as extraneous, and why (ERRATA.md B17): thrown
    // at 73.59° the pedestrian would stop at landing, v_x+ = −7.38 m/s =
    // −26.58 km/h (minus the used root's 7.39 m/s of Fig. 2).
    QVERIFY2(text.contains(QStringLiteral("0.2873\troot of (39)\tused by the results")), qPrintable(text));
    QVERIFY2(text.contains(QStringLiteral("3.3961\troot of (39)\textraneous: the pedestrian would stop at landing, v_x+ = -26.58 km/h < 0")),
             qPrintable(text));
    QVERIFY2(!text.contains(QStringLiteral("admissible")), qPrintable(text));
    // The results beside no other root: theta_alt is null, so there is no
    // "other root" column, and 73.59° is not offered as a solution.
    QVERIFY2(text.contains(QStringLiteral("θ\t16.03\t°")), qPrintable(text));
    QVERIFY2(!text.contains(QStringLiteral("other root")) && !text.contains(QStringLiteral("73.59")), qPrintable(text));
    // Not current: no root and no value stays on screen.
    typeInto(panel->row("sp")->valueEdit(), QStringLiteral("x"));
    const QString stale = panel->solutions()->text();
    QVERIFY2(!stale.contains(QStringLiteral("0.2873")) && !stale.contains(QStringLiteral("16.03")), qPrintable(stale));
    QVERIFY2(stale.endsWith(missingValue()), qPrintable(stale));
    typeInto(panel->row("sp")->valueEdit(), QStringLiteral("16"));
    QCOMPARE(panel->solutions()->text(), text);
    // No warning claims two roots at Fig. 7's data.
    for (const auto& w : panel->model().evaluation().result.nominal.warnings) {
        QVERIFY2(QString::fromUtf8(w.text).indexOf(QStringLiteral("two physical roots")) < 0, w.text);
    }
    FormPanel* quartic = window_->formPanel(QStringLiteral("throw-flight-searle"));
    QVERIFY(quartic->solutions());
    const QString roots = quartic->solutions()->text();
    // Fig. 8: the four real roots of the quartic (ERRATA.md), 0.4278 used;
    // the negative ones are no friction coefficients; 1.5602 is extraneous
    // (by hand: v_x+ = −11.47 m/s = −41.28 km/h at tanθ = μ = 1.5602). And
    // the two roots of (43): 1.99 used (Fig. 8), 11.93 extraneous.
    for (const char* line : {"-2.1725\treal root of the quartic (45)\tnegative: not a friction coefficient",
                             "-0.6802\treal root of the quartic (45)\tnegative: not a friction coefficient",
                             "0.4278\treal root of the quartic (45)\tused by the results",
                             "1.5602\treal root of the quartic (45)\textraneous: the pedestrian would stop at landing, v_x+ = -41.2",
                             "1.9940\troot of (43), horizontal launch\tused by the results",
                             "11.9260\troot of (43), horizontal launch\textraneous: the pedestrian would stop at landing"}) {
        QVERIFY2(roots.contains(QString::fromUtf8(line)), qPrintable(roots + QStringLiteral("\n---\n") + QString::fromUtf8(line)));
    }
    QVERIFY2(!roots.contains(QStringLiteral("admissible")), qPrintable(roots));
    // In Chinese: the extraneous root is 增根, and why, in words.
    QVERIFY(fixture_->language().apply(QStringLiteral("zh_CN")));
    QCoreApplication::processEvents();
    const QString zh = panel->solutions()->text();
    QVERIFY2(zh.contains(QStringLiteral("0.2873\t式 (39) 的根\t结果采用此根")), qPrintable(zh));
    QVERIFY2(zh.contains(QStringLiteral("3.3961\t式 (39) 的根\t增根：行人落地时即会停止，v_x+ = -26.58 km/h < 0")), qPrintable(zh));
    QVERIFY2(!zh.contains(QStringLiteral("可接受")), qPrintable(zh));
    QVERIFY(fixture_->language().apply(QStringLiteral("en")));
    QCoreApplication::processEvents();
    QCOMPARE(panel->solutions()->text(), text);
}

void TestUi::zoomScalesTheFont() {
    const qreal base = QApplication::font().pointSizeF();
    window_->action(QStringLiteral("zoom-in"))->trigger();
    QVERIFY(QApplication::font().pointSizeF() > base);
    QVERIFY(fixture_->zoom().factor() > 1.0);
    FormPanel* panel = window_->formPanel(QStringLiteral("throw-analysis"));
    window_->showEntry(QStringLiteral("throw-analysis"));
    QCoreApplication::processEvents();
    QVERIFY(panel->row("mu")->valueEdit()->font().pointSizeF() > base);
    // The title stays 1.2 × the text, in bold; the section headings are bold at the text's size.
    const qreal zoomedPoints = QApplication::font().pointSizeF();
    auto* title = panel->findChild<QLabel*>(QStringLiteral("title"));
    QCOMPARE(title->font().pointSizeF(), zoomedPoints * 1.2);
    QVERIFY(title->font().bold());
    for (auto* heading : panel->findChildren<QLabel*>(QStringLiteral("section"))) {
        QCOMPARE(heading->font().pointSizeF(), zoomedPoints);
        QVERIFY(heading->font().bold());
    }
    // The bold cells of the solutions grow too (only their weight is their own).
    FormPanel* flight = window_->formPanel(QStringLiteral("throw-flight"));
    window_->showEntry(QStringLiteral("throw-flight"));
    QCoreApplication::processEvents();
    for (QLabel* label : flight->solutions()->findChildren<QLabel*>()) {
        QVERIFY2(label->font().pointSizeF() > base, qPrintable(label->text()));
    }
    // The toolbar's icons grow with the text (24 px in Fusion).
    auto* toolbar = window_->findChild<QToolBar*>(QStringLiteral("main-toolbar"));
    QVERIFY(toolbar != nullptr);
    const int zoomed = static_cast<int>(std::lround(24 * fixture_->zoom().factor()));
    QVERIFY(zoomed > 24);
    QCOMPARE(toolbar->iconSize(), QSize(zoomed, zoomed));
    window_->action(QStringLiteral("zoom-reset"))->trigger();
    QCOMPARE(QApplication::font().pointSizeF(), base);
    QCOMPARE(toolbar->iconSize(), QSize(24, 24));
    QCoreApplication::processEvents();  // the widgets hear of a new application font from a posted event
    QCOMPARE(title->font().pointSizeF(), base * 1.2);
    window_->action(QStringLiteral("zoom-out"))->trigger();
    QVERIFY(QApplication::font().pointSizeF() < base);
    fixture_->zoom().reset();
}

namespace {

// The colours of a pixmap's fully opaque pixels, and how many pixels are
// at least half opaque.
std::pair<QSet<QRgb>, int> inkOf(const QPixmap& pixmap) {
    const QImage image = pixmap.toImage().convertToFormat(QImage::Format_ARGB32);
    QSet<QRgb> colours;
    int inked = 0;
    for (int y = 0; y < image.height(); ++y) {
        for (int x = 0; x < image.width(); ++x) {
            const QRgb p = image.pixel(x, y);
            if (qAlpha(p) == 255) {
                colours.insert(p & 0xffffff);
            }
            if (qAlpha(p) >= 128) {
                ++inked;
            }
        }
    }
    return {colours, inked};
}

} // namespace

void TestUi::toolbarIconsAreDrawnInThePaletteAtEverySize() {
    auto* toolbar = window_->findChild<QToolBar*>(QStringLiteral("main-toolbar"));
    QVERIFY(toolbar != nullptr);
    const QPalette palette = QGuiApplication::palette();
    const QRgb normal = palette.color(QPalette::Active, QPalette::ButtonText).rgb() & 0xffffff;
    const QRgb disabled = palette.color(QPalette::Disabled, QPalette::ButtonText).rgb() & 0xffffff;
    QVERIFY(normal != disabled);
    int actions = 0;
    for (QAction* action : toolbar->actions()) {
        if (action->isSeparator() || action->icon().isNull()) {
            continue;
        }
        ++actions;
        for (const int side : {16, 24, 48, 96}) {
            const QPixmap pixmap = action->icon().pixmap(QSize(side, side));
            QCOMPARE(pixmap.size(), QSize(side, side));  // drawn at that size, not scaled from a smaller file
            // A line drawing: some pixels inked, most left clear, and the
            // solid ones in the palette's text colour (from 24 px on, where
            // a line is wider than a pixel).
            const auto [colours, inked] = inkOf(pixmap);
            QVERIFY2(inked > side / 2 && inked < side * side / 2, qPrintable(action->objectName()));
            const auto [grey, greyInked] = inkOf(action->icon().pixmap(QSize(side, side), QIcon::Disabled));
            QCOMPARE(greyInked, inked);
            if (side >= 24) {
                QCOMPARE(colours, QSet<QRgb>{normal});
                QCOMPARE(grey, QSet<QRgb>{disabled});
            }
        }
    }
    QCOMPARE(actions, 9);  // new, open, save, undo, redo, previous, next, reset, copy results
    // The style's extension buttons (a menu bar or toolbar too narrow for
    // its items) and warning icon are the application's drawings too.
    for (const QStyle::StandardPixmap which : {QStyle::SP_ToolBarHorizontalExtensionButton, QStyle::SP_ToolBarVerticalExtensionButton,
                                               QStyle::SP_MessageBoxWarning}) {
        const QPixmap pixmap = QApplication::style()->standardIcon(which).pixmap(QSize(96, 96));
        QCOMPARE(pixmap.size(), QSize(96, 96));
        const auto [colours, inked] = inkOf(pixmap);
        QVERIFY(inked > 48);
        if (which != QStyle::SP_MessageBoxWarning) {
            QCOMPARE(colours, QSet<QRgb>{normal});
        }
    }
}

void TestUi::settingsStayInTheFixture() {
    window_->showEntry(QStringLiteral("throw-searle"));
    window_->saveSettings();
    QSettings settings;
    QVERIFY2(settings.fileName().startsWith(fixture_->settingsPath()), qPrintable(settings.fileName()));
    QCOMPARE(settings.value(QStringLiteral("ui/lastEntry")).toString(), QStringLiteral("throw-searle"));
    MainWindow second(fixture_->language(), fixture_->zoom());
    second.restoreSettings();
    QCOMPARE(second.currentEntry(), QStringLiteral("throw-searle"));
}

void TestUi::screenshotsAreWritten() {
    QTemporaryDir dir;
    QString error;
    const QStringList files = renderScreenshots(*window_, dir.path(), &error);
    QVERIFY2(!files.isEmpty(), qPrintable(error));
    for (const auto& form : forms()) {
        QVERIFY(QFile::exists(dir.filePath(QString::fromStdString(form.id) + QStringLiteral(".png"))));
    }
    for (const char* chart : {"chart-sweep.png", "chart-trajectory.png", "chart-grade-factor.png", "chart-angle-factor.png",
                              "uncertainty.png"}) {
        QVERIFY2(QFile::exists(dir.filePath(QLatin1String(chart))), chart);
    }
    QImage image(dir.filePath(QStringLiteral("throw-analysis.png")));
    QVERIFY(image.width() >= 1000);
}

// The result and band labels draw plain text (cheap to repaint on every
// keystroke) and become selectable when the mouse is over them.
void TestUi::resultNumbersAreSelectableUnderTheMouse() {
    FormPanel* panel = window_->formPanel(QStringLiteral("throw-analysis"));
    window_->showEntry(QStringLiteral("throw-analysis"));
    const int v0 = panel->form().outputIndex("v0");
    for (QLabel* label : {panel->results()->valueLabel(v0), panel->results()->bandLabel(v0)}) {
        QCOMPARE(label->textInteractionFlags(), Qt::NoTextInteraction);
        QEnterEvent enter(QPointF(2, 2), QPointF(2, 2), label->mapToGlobal(QPointF(2, 2)));
        QCoreApplication::sendEvent(label, &enter);
        QVERIFY(label->textInteractionFlags().testFlag(Qt::TextSelectableByMouse));
        QEvent leave(QEvent::Leave);
        QCoreApplication::sendEvent(label, &leave);
        QCOMPARE(label->textInteractionFlags(), Qt::NoTextInteraction);
    }
    // A selection made stays selectable when the mouse leaves.
    QLabel* value = panel->results()->valueLabel(v0);
    QEnterEvent enter(QPointF(2, 2), QPointF(2, 2), value->mapToGlobal(QPointF(2, 2)));
    QCoreApplication::sendEvent(value, &enter);
    value->setSelection(0, 2);
    QEvent leave(QEvent::Leave);
    QCoreApplication::sendEvent(value, &leave);
    QVERIFY(value->hasSelectedText());
    QVERIFY(value->textInteractionFlags().testFlag(Qt::TextSelectableByMouse));
}

// A choice's core symbol is its parameter id (an English word): the panel
// shows none, as GB/T 33195's Table A.1 row 1 lists none for the crush shape.
void TestUi::choicesShowNoSymbol() {
    FormPanel* panel = window_->formPanel(QStringLiteral("gbt-frontal"));
    window_->showEntry(QStringLiteral("gbt-frontal"));
    auto* shape = panel->findChild<SymbolLabel*>(QStringLiteral("symbol-shape"));
    auto* m1 = panel->findChild<SymbolLabel*>(QStringLiteral("symbol-m1"));
    QVERIFY(shape && m1);
    QVERIFY2(shape->tex().isEmpty(), qPrintable(shape->tex()));
    // GB/T 33195 writes m₁ (issue #14, "one notation"), typeset from m_{1}.
    QCOMPARE(m1->text(), QStringLiteral("m₁"));
}

// main() sets the window icon, offers a recovery and opens the file named on
// the command line once the first frame is complete.
void TestUi::firstFrameRunsAfterThePaint() {
    window_.reset();
    int painted = 0;
    QWidget widget;
    struct Watch : QObject {
        int* count;
        explicit Watch(int* c) : count(c) {}
        bool eventFilter(QObject*, QEvent* e) override {
            *count += e->type() == QEvent::Paint ? 1 : 0;
            return false;
        }
    } watch(&painted);
    widget.installEventFilter(&watch);
    FirstFrame frame(60000);
    int runs = 0;
    int paintedWhenRun = -1;
    frame.then([&] {
        ++runs;
        paintedWhenRun = painted;
    });
    QCOMPARE(runs, 0);
    widget.resize(200, 100);
    widget.show();
    QTRY_COMPARE(runs, 1);
    QVERIFY(paintedWhenRun >= 1);  // the frame was painted before the callbacks
    widget.update();
    QTest::qWait(50);
    QCOMPARE(runs, 1);  // once only
}

void TestUi::firstFrameFallsBackWithoutPaint() {
    window_.reset();
    FirstFrame frame(30);
    bool ran = false;
    frame.then([&] { ran = true; });
    QTRY_VERIFY_WITH_TIMEOUT(ran, 2000);  // nothing is ever painted: the fallback runs them
}

QTEST_MAIN(TestUi)
#include "test_ui.moc"
