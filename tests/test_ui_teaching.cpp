// GUI tests (offscreen) of the teaching and verification parts: the
// uncertainty section of the panels (set-up, Monte Carlo off the GUI thread,
// Cancel, tornado), the paper verification view and the errata view.
#include "charts/cdf_chart.h"
#include "panel/chart_tabs.h"
#include "charts/histogram_chart.h"
#include "charts/tornado_chart.h"
#include "charts/verification_chart.h"
#include "shell/about.h"
#include "errata.h"
#include "teaching/errata_demo.h"
#include "teaching/errata_view.h"
#include "models/form_model.h"
#include "panel/form_panel.h"
#include "models/number_format.h"
#include "registry.h"
#include "teaching/teaching_entries.h"
#include "uncertainty/uncertainty_inputs.h"
#include "models/uncertainty_model.h"
#include "models/uncertainty_runner.h"
#include "models/case_document.h"
#include "uncertainty/uncertainty_view.h"
#include "verification.h"
#include "teaching/verification_view.h"
#include "test_support.h"

#include <QAreaSeries>
#include <QCategoryAxis>
#include <QComboBox>
#include <QDir>
#include <QLabel>
#include <QLineEdit>
#include <QLineSeries>
#include <QListWidget>
#include <QProgressBar>
#include <QPushButton>
#include <QScatterSeries>
#include <QSpinBox>
#include <QTabWidget>
#include <QTableWidget>
#include <QTextBrowser>
#include <QThread>
#include <QTimer>
#include <QRegularExpression>
#include <QtTest>

#include <cmath>

using namespace crashspeed;
using namespace crashspeed::ui;
using crashspeed::testing::formById;

namespace {

int inputOf(const FormSpec& form, const char* id) { return form.inputIndex(id); }

bool close(double a, double b, double tol) { return std::abs(a - b) <= tol; }

// Where the tests leave the pictures they take (for looking at them).
QString shotPath(const QString& name) {
    QDir dir(QStringLiteral(CRASHSPEED_BINARY_DIR));
    dir.mkpath(QStringLiteral("teaching-shots"));
    return dir.filePath(QStringLiteral("teaching-shots/") + name);
}

// Lets the charts' scenes lay out and repaint before a picture is taken.
void settle() { QTest::qWait(80); }

} // namespace

class TestUiTeaching : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void setupFollowsThePanel();
    void setupOfChoicesAndInvalidPanels();
    void runCompletesOffTheGuiThread();
    void cancelStopsALongRun();
    void cancelButtonInTheView();
    void tornadoSortedAndEqualToEvaluations();
    void everyPanelHasAnUncertaintyTab();
    void verificationRowsAndResiduals();
    void verificationChartHasFifteenPercentLines();
    void errataViewListsEveryErratum();
    void errataNumbersMatchErrataMd();
    void teachingEntries();
    void pictures();
};

void TestUiTeaching::initTestCase() {
    QLocale::setDefault(QLocale(QLocale::English, QLocale::UnitedStates));
}

void TestUiTeaching::setupFollowsThePanel() {
    const FormSpec& form = formById("throw-reconstruction");
    FormModel panel(form);
    const int mu = inputOf(form, "mu"), sp = inputOf(form, "sp"), theta = inputOf(form, "theta"), s0 = inputOf(form, "s0");
    QVERIFY(panel.setRanged(mu, true));
    QVERIFY(panel.setRangeText(mu, QStringLiteral("0.5"), QStringLiteral("0.7")));
    panel.evaluate();
    UncertaintyModel model(form);
    model.samples = 1234;
    model.seed = 77;
    auto built = model.build(panel);
    QVERIFY2(built.setup.has_value(), qPrintable(built.problem));
    const MonteCarloSetup& s = *built.setup;
    QCOMPARE(s.inputs.size(), form.inputs.size());
    QCOMPARE(s.samples, std::uint64_t(1234));
    QCOMPARE(s.seed, std::uint64_t(77));
    // A range of the panel is uniform on it; the other inputs are fixed at the panel's values.
    QCOMPARE(s.inputs[mu].kind, Distribution::Kind::Uniform);
    QCOMPARE(s.inputs[mu].a, 0.5);
    QCOMPARE(s.inputs[mu].b, 0.7);
    const auto values = panel.nominalValues();
    for (std::size_t i = 0; i < form.inputs.size(); ++i) {
        if (static_cast<int>(i) != mu) {
            QCOMPARE(s.inputs[i].kind, Distribution::Kind::Fixed);
            QCOMPARE(s.inputs[i].a, values[i]);
        }
    }
    // A kind chosen without parameters is centred on the panel's value and follows it.
    model.setKind(theta, Distribution::Kind::Triangular);
    model.setKind(s0, Distribution::Kind::Normal);
    model.setCustom(sp, Distribution::normal(16, 0.4));
    model.correlations.push_back({sp, s0, 0.3});
    built = model.build(panel);
    QVERIFY(built.setup);
    QCOMPARE(built.setup->inputs[theta].kind, Distribution::Kind::Triangular);
    QVERIFY(close(built.setup->inputs[theta].a, 16 * 0.9, 1e-12));
    QCOMPARE(built.setup->inputs[theta].b, 16.0);
    QVERIFY(close(built.setup->inputs[theta].c, 16 * 1.1, 1e-12));
    QCOMPARE(built.setup->inputs[s0].kind, Distribution::Kind::Normal);
    QCOMPARE(built.setup->inputs[s0].a, 2.0);
    QVERIFY(close(built.setup->inputs[s0].b, 0.1, 1e-12));
    QCOMPARE(built.setup->inputs[sp].a, 16.0);
    QCOMPARE(built.setup->inputs[sp].b, 0.4);
    QCOMPARE(built.setup->correlations.size(), std::size_t(1));
    QCOMPARE(built.setup->correlations[0].first, sp);
    QCOMPARE(built.setup->correlations[0].r, 0.3);
    QCOMPARE(built.setup->percentiles, UncertaintyModel::defaultPercentiles());
    panel.setText(theta, QStringLiteral("20"));
    panel.evaluate();
    built = model.build(panel);
    QCOMPARE(built.setup->inputs[theta].b, 20.0);  // follows the panel
    QCOMPARE(built.setup->inputs[sp].a, 16.0);     // typed: kept
    // The editor shows the same and edits the model.
    UncertaintyInputs editor(model, panel);
    const auto* row = editor.row("sp");
    QVERIFY(row != nullptr);
    QCOMPARE(row->kind->currentData().toInt(), static_cast<int>(Distribution::Kind::Normal));
    QCOMPARE(row->fields[1]->text(), QStringLiteral("0.4"));
    row->fields[1]->setText(QStringLiteral("0.6"));
    emit row->fields[1]->editingFinished();
    QCOMPARE(model.build(panel).setup->inputs[sp].b, 0.6);
    QVERIFY(runMonteCarlo(form, *model.build(panel).setup).error == std::nullopt);
}

void TestUiTeaching::setupOfChoicesAndInvalidPanels() {
    const FormSpec& form = formById("gbt-fall");
    FormModel panel(form);
    const int reading = inputOf(form, "reading");
    panel.setChoice(reading, 1);
    panel.evaluate();
    UncertaintyModel model(form);
    QVERIFY(!model.eligible(reading));
    auto built = model.build(panel);
    QVERIFY(built.setup);
    QCOMPARE(built.setup->inputs[reading].kind, Distribution::Kind::Fixed);
    QCOMPARE(built.setup->inputs[reading].a, 1.0);
    panel.setText(inputOf(form, "f"), QStringLiteral("abc"));
    built = model.build(panel);
    QVERIFY(!built.setup);
    QVERIFY(!built.problem.isEmpty());
}

void TestUiTeaching::runCompletesOffTheGuiThread() {
    const FormSpec& form = formById("throw-reconstruction");
    CaseDocument document;  // the view edits a document's set-up
    FormModel& panel = document.panel(QString::fromStdString(form.id))->model;
    panel.evaluate();
    UncertaintyView view(panel, document, QString::fromStdString(form.id));
    view.model().setKind(inputOf(form, "mu"), Distribution::Kind::Uniform);
    view.model().setKind(inputOf(form, "sp"), Distribution::Kind::Normal);
    view.model().setKind(inputOf(form, "theta"), Distribution::Kind::Triangular);
    view.samplesBox()->setValue(400000);
    view.seedBox()->setValue(11);
    view.refresh();
    const MonteCarloSetup expectedSetup = *view.model().build(panel).setup;

    int ticks = 0;
    QTimer timer;
    connect(&timer, &QTimer::timeout, this, [&ticks] { ++ticks; });
    timer.start(1);
    QSignalSpy finished(view.runner(), &UncertaintyRunner::finished);
    QSignalSpy progressed(view.runner(), &UncertaintyRunner::progressed);
    QVERIFY(view.run());
    QVERIFY(view.runner()->running());  // run() returned before the run ended
    QVERIFY(!view.runButton()->isEnabled());
    QVERIFY(view.cancelButton()->isEnabled());
    QVERIFY(finished.wait(60000));
    QVERIFY2(ticks > 0, "the GUI event loop did not run during the Monte Carlo run");
    QVERIFY(progressed.count() > 0);
    QCOMPARE(view.progressBar()->value(), view.progressBar()->maximum());
    QVERIFY(view.runButton()->isEnabled());
    QVERIFY(!view.cancelButton()->isEnabled());

    // The same set-up and seed give the same digits in the core.
    const MonteCarloResult direct = runMonteCarlo(form, expectedSetup);
    const int vc0 = form.outputIndex("vc0");
    view.outputCombo()->setCurrentIndex(view.outputCombo()->findData(vc0));
    const OutputStatistics& st = *direct.outputs[static_cast<std::size_t>(vc0)];
    QTableWidget* table = view.statistics();
    QVERIFY(table->rowCount() >= static_cast<int>(st.percentiles.size()) + 4);
    QCOMPARE(table->item(0, 1)->data(Qt::UserRole).toDouble(), st.mean);
    QCOMPARE(table->item(1, 1)->data(Qt::UserRole).toDouble(), st.sd);
    for (std::size_t k = 0; k < st.percentiles.size(); ++k) {
        QTableWidgetItem* item = table->item(static_cast<int>(k) + 2, 1);
        QCOMPARE(item->data(Qt::UserRole).toDouble(), st.percentiles[k]);
        QCOMPARE(item->text(), formatResult(st.percentiles[k], "km/h") + QStringLiteral(" km/h"));
    }
    QVERIFY(view.summary()->text().contains(formatResult(st.percentiles[3], "km/h")));  // the median
    // The charts show that output's histogram and its percentiles.
    QCOMPARE(view.histogram()->outline()->count(), static_cast<int>(st.histogram.counts.size()) * 2 + 2);
    QCOMPARE(view.cdf()->percentilePoints()->count(), static_cast<int>(st.percentiles.size()));
    QCOMPARE(view.cdf()->percentilePoints()->at(3).x(), st.percentiles[3]);
    QCOMPARE(view.cdf()->curve()->points().constLast().y(), 100.0);
    // Changing the panel marks the run as old.
    panel.setText(inputOf(form, "h"), QStringLiteral("1.1"));
    panel.evaluate();
    view.refresh();
    QVERIFY(view.status()->text().contains(QStringLiteral("run again")));
}

void TestUiTeaching::cancelStopsALongRun() {
    const FormSpec& form = formById("throw-flight-searle");
    MonteCarloSetup setup;
    for (const auto& in : form.inputs) {
        setup.inputs.push_back(Distribution::fixed(in.defaultValue));
    }
    setup.inputs[static_cast<std::size_t>(form.inputIndex("sp"))] = Distribution::normal(16, 0.3);
    setup.samples = 50'000'000;  // minutes, if not cancelled
    setup.threads = 2;
    UncertaintyRunner runner;
    QSignalSpy progressed(&runner, &UncertaintyRunner::progressed);
    QSignalSpy finished(&runner, &UncertaintyRunner::finished);
    QVERIFY(runner.start(form, setup));
    QVERIFY(!runner.start(form, setup));  // one run at a time
    QVERIFY(progressed.wait(30000));
    QElapsedTimer clock;
    clock.start();
    runner.cancel();
    QVERIFY(finished.wait(30000));
    QVERIFY(clock.elapsed() < 10000);
    QVERIFY(!runner.running());
    QVERIFY(runner.result().cancelled);
    QVERIFY(runner.result().outputs.empty());
    // A runner destroyed while running cancels and waits.
    auto other = std::make_unique<UncertaintyRunner>();
    QVERIFY(other->start(form, setup));
    other.reset();
}

void TestUiTeaching::cancelButtonInTheView() {
    const FormSpec& form = formById("throw-flight-searle");
    CaseDocument document;  // the view edits a document's set-up
    FormModel& panel = document.panel(QString::fromStdString(form.id))->model;
    panel.evaluate();
    UncertaintyView view(panel, document, QString::fromStdString(form.id));
    view.model().threads = 1;
    view.model().setKind(inputOf(form, "sp"), Distribution::Kind::Normal);
    view.model().setKind(inputOf(form, "h"), Distribution::Kind::Uniform);
    view.samplesBox()->setValue(view.samplesBox()->maximum());
    QSignalSpy progressed(view.runner(), &UncertaintyRunner::progressed);
    QSignalSpy finished(view.runner(), &UncertaintyRunner::finished);
    QTest::mouseClick(view.runButton(), Qt::LeftButton);
    QVERIFY(view.runner()->running());
    QVERIFY(progressed.wait(30000));
    QTest::mouseClick(view.cancelButton(), Qt::LeftButton);
    QVERIFY(finished.wait(30000));
    QVERIFY(view.runner()->result().cancelled);
    QVERIFY(view.status()->text().contains(QStringLiteral("Cancelled")));
    QVERIFY(view.runButton()->isEnabled());
    QCOMPARE(view.statistics()->rowCount(), 0);
}

void TestUiTeaching::tornadoSortedAndEqualToEvaluations() {
    const FormSpec& form = formById("throw-reconstruction");
    CaseDocument document;  // the view edits a document's set-up
    FormModel& panel = document.panel(QString::fromStdString(form.id))->model;
    const int mu = inputOf(form, "mu");
    panel.setRanged(mu, true);
    panel.setRangeText(mu, QStringLiteral("0.5"), QStringLiteral("0.7"));
    panel.evaluate();
    UncertaintyView view(panel, document, QString::fromStdString(form.id));
    view.model().setCustom(inputOf(form, "sp"), Distribution::normal(16, 0.5));
    view.model().setKind(inputOf(form, "theta"), Distribution::Kind::Triangular);
    view.model().setKind(inputOf(form, "h"), Distribution::Kind::Uniform);
    view.refresh();
    const int vc0 = form.outputIndex("vc0");
    view.outputCombo()->setCurrentIndex(view.outputCombo()->findData(vc0));
    const Tornado& t = view.tornado()->tornado();
    QCOMPARE(t.output, vc0);
    QCOMPARE(t.bars.size(), std::size_t(4));
    for (std::size_t k = 1; k < t.bars.size(); ++k) {
        QVERIFY(t.bars[k - 1].width() >= t.bars[k].width());
    }
    // The ends: each input at its 5th and 95th percentile, the others nominal.
    const MonteCarloSetup setup = *view.model().build(panel).setup;
    std::vector<double> nominal;
    for (const auto& d : setup.inputs) {
        nominal.push_back(d.nominal());
    }
    QCOMPARE(*t.nominal, *evaluate(form, nominal).output(vc0));
    for (std::size_t k = 0; k < t.bars.size(); ++k) {
        const TornadoBar& b = t.bars[k];
        const Distribution& d = setup.inputs[static_cast<std::size_t>(b.input)];
        if (d.kind == Distribution::Kind::Uniform) {
            QVERIFY(close(b.low, d.a + 0.05 * (d.b - d.a), 1e-12));
            QVERIFY(close(b.high, d.a + 0.95 * (d.b - d.a), 1e-12));
        } else if (d.kind == Distribution::Kind::Normal) {
            // sp ~ N(16, 0.5) lies far inside 0 < sp ≤ 500: the normal's own quantiles.
            QVERIFY(close(b.low, 16 - 1.6448536269514722 * 0.5, 1e-6));
            QVERIFY(close(b.high, 16 + 1.6448536269514722 * 0.5, 1e-6));
        } else {
            // Triangular (14.4, 16, 17.6): symmetric, F(x) = (x − a)²/((c − a)(m − a)) below the mode.
            QVERIFY(close(b.low, 14.4 + std::sqrt(0.05 * 3.2 * 1.6), 1e-9));
        }
        std::vector<double> values = nominal;
        values[static_cast<std::size_t>(b.input)] = b.low;
        QCOMPARE(*b.atLow, *evaluate(form, values).output(vc0));
        values[static_cast<std::size_t>(b.input)] = b.high;
        QCOMPARE(*b.atHigh, *evaluate(form, values).output(vc0));
        // The chart's bars end there.
        const auto lowPts = view.tornado()->lowBars()[static_cast<int>(k)]->upperSeries()->points();
        const auto highPts = view.tornado()->highBars()[static_cast<int>(k)]->upperSeries()->points();
        QCOMPARE(lowPts.constLast().x(), *b.atLow);
        QCOMPARE(highPts.constLast().x(), *b.atHigh);
        QCOMPARE(lowPts.constFirst().x(), *t.nominal);
    }
    // μ dominates the speed (sensitivity f_μ ≈ 0.27 over a ±17 % range).
    QCOMPARE(form.inputs[static_cast<std::size_t>(t.bars.front().input)].id, std::string("mu"));
    QCOMPARE(view.tornado()->inputAxis()->count(), 4);
}

void TestUiTeaching::everyPanelHasAnUncertaintyTab() {
    for (const auto& form : forms()) {
        FormPanel panel(form);
        QVERIFY2(panel.charts()->hasChart(ChartTabs::Kind::uncertainty), form.id.c_str());
        auto* view = qobject_cast<UncertaintyView*>(panel.charts()->showChart(ChartTabs::Kind::uncertainty));
        QVERIFY(view != nullptr);
        QCOMPARE(panel.charts()->uncertaintyView(), view);
        // Every numeric used input has its row.
        QCOMPARE(view->inputs()->rows().size(), view->model().eligibleInputs().size());
    }
}

void TestUiTeaching::verificationRowsAndResiduals() {
    VerificationView view;
    const auto& tables = paperTables();
    QCOMPARE(view.tableCount(), static_cast<int>(tables.size()));
    int compared = 0, differing = 0;
    for (int t = 0; t < view.tableCount(); ++t) {
        const PaperTable& pt = tables[static_cast<std::size_t>(t)];
        QTableWidget* table = view.table(t);
        QCOMPARE(table->rowCount(), static_cast<int>(pt.rows.size()));
        for (int r = 0; r < table->rowCount(); ++r) {
            const PaperRow& row = pt.rows[static_cast<std::size_t>(r)];
            QCOMPARE(table->item(r, 0)->text(), QString::fromStdString(row.label));
            const ComputedRow c = computePaperRow(pt, row);
            int column = 0;
            QString noteText;
            for (int x = 0; x < table->columnCount(); ++x) {
                QTableWidgetItem* item = table->item(r, x);
                const int kind = item->data(VerificationView::kindRole).toInt();
                if (kind == VerificationView::note) {
                    noteText = item->text();
                }
                if (kind != VerificationView::residual) {
                    continue;
                }
                const auto k = static_cast<std::size_t>(column++);
                QVERIFY(c.values[k] && row.printed[k]);
                const double residual = item->data(VerificationView::valueRole).toDouble();
                QCOMPARE(residual, std::abs(*c.values[k] - *row.printed[k]));
                QCOMPARE(table->item(r, x - 1)->data(VerificationView::valueRole).toDouble(), *c.values[k]);
                QCOMPARE(table->item(r, x - 2)->data(VerificationView::valueRole).toDouble(), *row.printed[k]);
                const bool erratumRow = pt.id == "table8" && row.label == "30";  // B13
                if (erratumRow) {
                    QVERIFY(residual > 0.005);
                    ++differing;
                } else {
                    QVERIFY2(residual <= 0.005 + 1e-9, qPrintable(QStringLiteral("%1 row %2: %3")
                                                                  .arg(QString::fromStdString(pt.id), QString::fromStdString(row.label))
                                                                  .arg(residual)));
                    ++compared;
                }
            }
            QCOMPARE(column, static_cast<int>(pt.columns.size()));
            if (pt.id == "table8" && row.label == "30") {
                QVERIFY(noteText.contains(QStringLiteral("B13")));
            }
        }
    }
    QCOMPARE(compared, 5 * 2 + 6 * 4 + 5 * 2 + 5 * 1 + 4 * 3);
    QCOMPARE(differing, 3);
}

void TestUiTeaching::verificationChartHasFifteenPercentLines() {
    VerificationView view;
    VerificationChart* chart = view.chart();
    const auto upper = chart->upperLine()->points();
    const auto lower = chart->lowerLine()->points();
    QCOMPARE(upper.size(), 2);
    QCOMPARE(lower.size(), 2);
    QVERIFY(close(upper[1].y() / upper[1].x(), 1.15, 1e-12));
    QVERIFY(close(lower[1].y() / lower[1].x(), 0.85, 1e-12));
    QCOMPARE(chart->upperLine()->name(), QStringLiteral("±15 %"));
    int points = 0;
    for (QScatterSeries* s : chart->tablePoints()) {
        points += s->count();
    }
    QCOMPARE(points, 5 + 6 + 5 + 5 + 5);
    // Table 6, 30 km/h: mean of 26.03 and 30.36.
    QVERIFY(close(chart->tablePoints()[2]->at(0).y(), (26.03 + 30.36) / 2, 0.01));
}

void TestUiTeaching::errataViewListsEveryErratum() {
    ErrataView view;
    QCOMPARE(view.list()->count(), static_cast<int>(errata().size()));
    const QString text = view.browser()->toPlainText();
    for (const auto& e : errata()) {
        QVERIFY2(text.contains(QString::fromUtf8(e.id) + QStringLiteral(" — ")), e.id);
        QVERIFY2(text.contains(QString::fromUtf8(e.applied).left(30)), e.id);  // the formula texts of errata.h
        QVERIFY2(text.contains(QString::fromUtf8(e.printed).left(20)), e.id);
    }
    for (const char* shown : {"10.52 m", "9.90 m", "0.117", "0.272", "11.83 m/s", "11.85 m/s", "−19.79", "-19.79 km/h"}) {
        if (QString::fromUtf8(shown).startsWith(QChar(0x2212))) {
            continue;  // the locale writes a hyphen-minus
        }
        QVERIFY2(text.contains(QString::fromUtf8(shown)), shown);
    }
    QVERIFY(view.showErratum(QStringLiteral("B6")));
    QVERIFY(view.showErratum(QStringLiteral("B16")));
    QVERIFY(view.showErratum(QStringLiteral("B17")));
    QVERIFY(!view.showErratum(QStringLiteral("B99")));
    // B17's computation: the other root of (39) at Fig. 7's data ends the throw at 11.90 m.
    QVERIFY2(text.contains(QStringLiteral("11.90 m")), qPrintable(text));
    // The About box lists the errata of the registry, B16 and B17 among them.
    const QString about = aboutText();
    for (const auto& e : errata()) {
        QVERIFY2(about.contains(QRegularExpression(QStringLiteral("\\b%1\\b").arg(QString::fromUtf8(e.id)))), e.id);
    }
    QVERIFY(!about.contains(QStringLiteral("B1–B15")));
}

void TestUiTeaching::errataNumbersMatchErrataMd() {
    using Role = DemoLine::Role;
    auto value = [](const char* id, Role role, const char* label = "") {
        const auto demo = ErrataDemos::compute(id);
        const DemoLine* line = demo ? demo->find(role, QString::fromUtf8(label)) : nullptr;
        return line != nullptr ? line->value : std::nan("");
    };
    // ERRATA.md B1: Fig. 2 prints s1 = 9.90 m; the "+" gives 10.52 m.
    QVERIFY(close(value("B1", Role::printed), 10.52, 0.005));
    QVERIFY(close(value("B1", Role::applied), 9.90, 0.005));
    // B2: vy = −5.498 m/s = −19.79 km/h; vxp = 7.39 m/s needs it.
    QVERIFY(close(value("B2", Role::applied, "vy ="), -19.79, 0.005));
    QVERIFY(close(value("B2", Role::applied, "vy in"), -5.498, 0.0005));
    QVERIFY(close(value("B2", Role::check), 7.39, 0.005));
    QVERIFY(std::abs(value("B2", Role::printed) - 7.39) > 1);
    // B3: the printed (38) is off by a factor of about 30; the corrected one holds.
    QVERIFY(close(value("B3", Role::applied, "corrected"), 1.0, 1e-9));
    QVERIFY(close(value("B3", Role::printed), 30, 3));
    QVERIFY(close(value("B3", Role::applied, "tan"), 0.2873, 0.00005));
    // B5: Fig. 8's a0..a4.
    const auto b5 = ErrataDemos::compute("B5");
    QVERIFY(b5);
    const double a[5] = {96.432, 83.379, -340.03, -99.674, 95.12};
    for (int k = 0; k < 5; ++k) {
        QVERIFY(close(b5->lines[static_cast<std::size_t>(k)].value, a[k], 0.01));
    }
    QVERIFY(close(value("B5", Role::applied, "its smallest"), 0.4278, 0.00005));
    // B6: (55) as printed 0.117, corrected 0.272 = the finite-difference derivative 0.2720.
    QVERIFY(close(value("B6", Role::printed), 0.117, 0.0005));
    QVERIFY(close(value("B6", Role::applied), 0.272, 0.0005));
    QVERIFY(close(value("B6", Role::check), 0.2720, 0.00005));
    QVERIFY(close(value("B6", Role::check), value("B6", Role::applied), 1e-6));
    // B7: c_v = 0.0667, vc0 min/max 46.66 / 53.33 km/h.
    QVERIFY(close(value("B7", Role::applied, "c_v"), 0.0667, 0.00005));
    QVERIFY(close(value("B7", Role::applied, "vc0 min"), 46.66, 0.005));
    QVERIFY(close(value("B7", Role::applied, "vc0 max"), 53.33, 0.005));
    // B9-B12: the printed captions do not reproduce the tables; the corrected ones do.
    for (const char* id : {"B9", "B10", "B12"}) {
        QVERIFY2(value(id, Role::printed) > 0.05, id);
        QVERIFY2(value(id, Role::applied) <= 0.005 + 1e-9, id);
    }
    QVERIFY(value("B11", Role::applied) <= 0.005 + 1e-9);
    // B13: μ = 0.359, 22.68 / 24.10 km/h.
    QVERIFY(close(value("B13", Role::applied, "μ computed"), 0.359, 0.0005));
    QVERIFY(close(value("B13", Role::applied, "v_C0 min computed"), 22.68, 0.005));
    QVERIFY(close(value("B13", Role::applied, "v_C0 max computed"), 24.10, 0.005));
    // B14: vc0 max 48.99 km/h = 13.61 m/s.
    QVERIFY(close(value("B14", Role::applied, "vc0 max"), 48.99, 0.005));
    QVERIFY(close(value("B14", Role::applied, "the same"), 13.61, 0.005));
    // B16: eq. (23) as transcribed 11.83 m/s, eq. (21) 11.85 m/s.
    QVERIFY(close(value("B16", Role::printed), 11.83, 0.005));
    QVERIFY(close(value("B16", Role::applied), 11.85, 0.005));
    // B17: at Fig. 7's data the root used, tanθ = 0.2873, gives back sP = 16 m
    // with v_x+ ≈ 7.39 m/s (Fig. 2 prints 7.39 m/s at θ = 16°, vc0 = 50 km/h;
    // Fig. 7's root is θ = 16.03°, vc0 = 49.99 km/h); the other, tanθ = 3.396,
    // has the pedestrian stop at landing and ends the throw at 11.90 m. Both
    // roots satisfy the squared relation (38) with the same sP, so by hand the
    // other root's v_x+ is exactly minus the used root's.
    QVERIFY(close(value("B17", Role::applied, "tan"), 0.2873, 0.00005));
    QVERIFY(close(value("B17", Role::applied, "v_x+"), 7.39 * 3.6, 0.01 * 3.6));
    QVERIFY(close(value("B17", Role::check), 16.00, 0.005));
    QVERIFY(close(value("B17", Role::printed, "tan"), 3.396, 0.0005));
    QVERIFY(close(value("B17", Role::printed, "v_x+"), -value("B17", Role::applied, "v_x+"), 1e-9));
    QVERIFY(close(value("B17", Role::printed, "sP"), 11.90, 0.005));
    // G1: the printed rider term exceeds the consistent one by 1/√μp.
    const FormSpec& centroid = formById("gbt-two-wheeler-centroid");
    const double mup = centroid.inputs[static_cast<std::size_t>(centroid.inputIndex("mup"))].defaultValue;
    QVERIFY(close(value("G1", Role::check), 1 / std::sqrt(mup), 1e-9));
    QVERIFY(value("G1", Role::printed, "v1") > value("G1", Role::applied, "v1"));
    // G2: the consistent reading is row 9's formula with f; the printed one changes with the length unit.
    const FormSpec& fall = formById("gbt-fall");
    auto def = [&fall](const char* id) { return fall.inputs[static_cast<std::size_t>(fall.inputIndex(id))].defaultValue; };
    const double f = def("f"), x = def("x"), h = def("h"), g = def("g");
    QVERIFY(close(value("G2", Role::applied, "v, consistent reading"), std::sqrt(2 * g) * f * (std::sqrt(h + x / f) - std::sqrt(h)) * 3.6, 1e-9));
    QVERIFY(close(value("G2", Role::printed, "v, printed reading"), std::sqrt(2 * g * f * (std::sqrt(h + x / f) - std::sqrt(h))) * 3.6, 1e-9));
    QVERIFY(close(value("G2", Role::applied, "v, consistent reading, computed in cm"), value("G2", Role::applied, "v, consistent reading"), 1e-9));
    QVERIFY(std::abs(value("G2", Role::printed, "v, printed reading, computed in cm") - value("G2", Role::printed, "v, printed reading")) > 1);
    // G5: 11.27 = 3.6·√9.8.
    QVERIFY(close(value("G5", Role::applied), 11.27, 0.005));
    // Errata without numbers have no computation.
    QVERIFY(!ErrataDemos::compute("G8"));
}

void TestUiTeaching::teachingEntries() {
    QCOMPARE(TeachingEntries::all().size(), 2);
    for (const QString& id : TeachingEntries::all()) {
        QVERIFY(TeachingEntries::contains(id));
        QVERIFY(!TeachingEntries::title(id).isEmpty());
        std::unique_ptr<QWidget> view(TeachingEntries::create(id, nullptr));
        QVERIFY(view != nullptr);
    }
    QVERIFY(qobject_cast<VerificationView*>(std::unique_ptr<QWidget>(TeachingEntries::create(TeachingEntries::verification(), nullptr)).get()));
    QVERIFY(!TeachingEntries::contains(QStringLiteral("throw-analysis")));
    QVERIFY(TeachingEntries::create(QStringLiteral("teaching:none"), nullptr) == nullptr);
}

void TestUiTeaching::pictures() {
    // The views as a user sees them (written for looking at, under build/).
    {
        FormPanel panel(formById("throw-reconstruction"));
        panel.resize(1500, 950);
        panel.show();
        auto* view = qobject_cast<UncertaintyView*>(panel.charts()->showChart(ChartTabs::Kind::uncertainty));
        view->model().setKind(inputOf(panel.form(), "mu"), Distribution::Kind::Uniform);
        view->model().setKind(inputOf(panel.form(), "sp"), Distribution::Kind::Normal);
        view->model().setKind(inputOf(panel.form(), "theta"), Distribution::Kind::Triangular);
        view->model().setKind(inputOf(panel.form(), "h"), Distribution::Kind::Uniform);
        view->refresh();
        QSignalSpy finished(view->runner(), &UncertaintyRunner::finished);
        QVERIFY(view->run());
        QVERIFY(finished.wait(60000));
        settle();
        QVERIFY(panel.grab().save(shotPath(QStringLiteral("uncertainty-histogram.png"))));
        view->resultTabs()->setCurrentIndex(1);
        settle();
        QVERIFY(view->grab().save(shotPath(QStringLiteral("uncertainty-cdf.png"))));
        view->resultTabs()->setCurrentIndex(2);
        settle();
        QVERIFY(view->grab().save(shotPath(QStringLiteral("uncertainty-tornado.png"))));
        view->resultTabs()->setCurrentIndex(3);
        settle();
        QVERIFY(view->grab().save(shotPath(QStringLiteral("uncertainty-statistics.png"))));
    }
    {
        VerificationView view;
        view.resize(1300, 950);
        view.show();
        settle();
        QVERIFY(view.grab().save(shotPath(QStringLiteral("verification.png"))));
        view.tabs()->setCurrentIndex(4);
        settle();
        QVERIFY(view.grab().save(shotPath(QStringLiteral("verification-table8.png"))));
    }
    {
        ErrataView view;
        view.resize(1200, 900);
        view.show();
        settle();
        QVERIFY(view.grab().save(shotPath(QStringLiteral("errata.png"))));
        view.showErratum(QStringLiteral("B6"));
        settle();
        QVERIFY(view.grab().save(shotPath(QStringLiteral("errata-b6.png"))));
    }
}

QTEST_MAIN(TestUiTeaching)
#include "test_ui_teaching.moc"
