#include "uncertainty/uncertainty_view.h"

#include "models/case_document.h"

#include "casefile/case_model.h"
#include "charts/cdf_chart.h"
#include "charts/chart_series.h"
#include "charts/histogram_chart.h"
#include "charts/tornado_chart.h"
#include "models/core_text.h"
#include "models/number_format.h"
#include "uncertainty/uncertainty_inputs.h"
#include "models/uncertainty_runner.h"

#include <QCheckBox>
#include <QComboBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollArea>
#include <QSpinBox>
#include <QSplitter>
#include <QTabWidget>
#include <QTableWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <functional>
#include <optional>

namespace crashspeed::ui {
namespace {

bool sameSetup(const MonteCarloSetup& a, const MonteCarloSetup& b) {
    auto sameDistribution = [](const Distribution& x, const Distribution& y) {
        return x.kind == y.kind && x.a == y.a && x.b == y.b && x.c == y.c;
    };
    auto sameCorrelation = [](const Correlation& x, const Correlation& y) {
        return x.first == y.first && x.second == y.second && x.r == y.r;
    };
    return a.samples == b.samples && a.seed == b.seed && a.percentiles == b.percentiles &&
           std::equal(a.inputs.begin(), a.inputs.end(), b.inputs.begin(), b.inputs.end(), sameDistribution) &&
           std::equal(a.correlations.begin(), a.correlations.end(), b.correlations.begin(), b.correlations.end(),
                      sameCorrelation);
}

constexpr int kMaxSamples = 1'000'000;  // the GUI's limit (the CLI allows more)

} // namespace

UncertaintyView::UncertaintyView(const FormModel& panel, CaseDocument& document, const QString& formId, QWidget* parent)
    : Retranslating(parent), panel_(panel), document_(document), formId_(formId), shared_(document.panel(formId)->uncertainty),
      model_(shared_), runner_(new UncertaintyRunner(this)),
      inputs_(new UncertaintyInputs(model_, panel, this)), samplesLabel_(new QLabel(this)), samples_(new QSpinBox(this)),
      seedLabel_(new QLabel(this)), seed_(new QSpinBox(this)), run_(new QPushButton(this)),
      cancel_(new QPushButton(this)), keep_(new QCheckBox(this)), progress_(new QProgressBar(this)), outputLabel_(new QLabel(this)),
      output_(new QComboBox(this)), percentilesLabel_(new QLabel(this)), percentiles_(new QLineEdit(this)), status_(new QLabel(this)), summary_(new QLabel(this)), tabs_(new QTabWidget(this)),
      histogram_(new HistogramChart(this)), cdf_(new CdfChart(this)), tornado_(new TornadoChart(this)),
      stats_(new QTableWidget(this)) {
    setObjectName(QStringLiteral("uncertainty"));
    samples_->setObjectName(QStringLiteral("mc-samples"));
    samples_->setRange(100, kMaxSamples);
    samples_->setSingleStep(10000);
    samples_->setValue(static_cast<int>(model_.samples));
    samples_->setGroupSeparatorShown(true);
    seed_->setObjectName(QStringLiteral("mc-seed"));
    seed_->setRange(1, 999'999'999);
    seed_->setValue(static_cast<int>(model_.seed));
    run_->setObjectName(QStringLiteral("mc-run"));
    cancel_->setObjectName(QStringLiteral("mc-cancel"));
    cancel_->setEnabled(false);
    keep_->setObjectName(QStringLiteral("mc-keep"));
    keep_->setChecked(model_.kept);
    progress_->setObjectName(QStringLiteral("mc-progress"));
    progress_->setRange(0, 1000);
    progress_->setValue(0);
    progress_->setTextVisible(false);
    output_->setObjectName(QStringLiteral("mc-output"));
    const FormSpec& form = panel.form();
    for (std::size_t o = 0; o < form.outputs.size(); ++o) {
        output_->addItem(QString(), static_cast<int>(o));
    }
    const auto defaults = defaultSweepOutputs(form);
    output_->setCurrentIndex(std::max(0, output_->findData(defaults.empty() ? 0 : defaults.front())));
    percentiles_->setObjectName(QStringLiteral("mc-percentiles"));
    percentiles_->setText(percentilesText(model_.percentiles));
    percentilesLabel_->setBuddy(percentiles_);
    // The labels name their fields (for a screen reader as on the screen).
    samplesLabel_->setBuddy(samples_);
    seedLabel_->setBuddy(seed_);
    outputLabel_->setBuddy(output_);
    status_->setObjectName(QStringLiteral("mc-status"));
    status_->setWordWrap(true);
    summary_->setObjectName(QStringLiteral("mc-summary"));
    summary_->setWordWrap(true);
    summary_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    stats_->setObjectName(QStringLiteral("mc-statistics"));
    stats_->setColumnCount(2);
    stats_->horizontalHeader()->setStretchLastSection(true);
    stats_->verticalHeader()->setVisible(false);
    stats_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    tabs_->setObjectName(QStringLiteral("mc-tabs"));
    tabs_->setDocumentMode(true);
    tabs_->addTab(histogram_, QString());
    tabs_->addTab(cdf_, QString());
    tabs_->addTab(tornado_, QString());
    tabs_->addTab(stats_, QString());

    auto* scroll = new QScrollArea(this);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setWidget(inputs_);
    auto* controls = new QHBoxLayout;
    controls->addWidget(samplesLabel_);
    controls->addWidget(samples_);
    controls->addWidget(seedLabel_);
    controls->addWidget(seed_);
    controls->addWidget(run_);
    controls->addWidget(cancel_);
    controls->addWidget(progress_, 1);
    controls->addWidget(keep_);
    auto* outputs = new QHBoxLayout;
    outputs->addWidget(outputLabel_);
    outputs->addWidget(output_, 1);
    outputs->addWidget(percentilesLabel_);
    outputs->addWidget(percentiles_, 1);
    auto* results = new QWidget(this);
    auto* resultsLayout = new QVBoxLayout(results);
    resultsLayout->setContentsMargins(0, 0, 0, 0);
    resultsLayout->addLayout(controls);
    resultsLayout->addWidget(status_);
    resultsLayout->addLayout(outputs);
    resultsLayout->addWidget(summary_);
    resultsLayout->addWidget(tabs_, 1);
    auto* split = new QSplitter(Qt::Vertical, this);
    split->setChildrenCollapsible(false);
    split->addWidget(scroll);
    split->addWidget(results);
    split->setStretchFactor(0, 2);
    split->setStretchFactor(1, 3);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(split);

    connect(inputs_, &UncertaintyInputs::changed, this, [this] {
        userEdited(QString());
        setupChanged();
    });
    connect(samples_, &QSpinBox::valueChanged, this, [this](int n) {
        model_.samples = static_cast<std::uint64_t>(n);
        userEdited(QStringLiteral("samples"));
        setupChanged();
    });
    connect(seed_, &QSpinBox::valueChanged, this, [this](int s) {
        model_.seed = static_cast<std::uint64_t>(s);
        userEdited(QStringLiteral("seed"));
        setupChanged();
    });
    // The percentiles: marked while typed, taken when the field is left.
    connect(percentiles_, &QLineEdit::textEdited, this, [this](const QString& text) { markPercentiles(parsePercentiles(text)); });
    connect(percentiles_, &QLineEdit::editingFinished, this, [this] {
        const ParsedPercentiles parsed = parsePercentiles(percentiles_->text());
        if (!parsed.problem.isEmpty()) {
            markPercentiles(parsed);  // kept as typed, marked: the set-up keeps its list
            return;
        }
        if (parsed.values != model_.percentiles) {
            model_.percentiles = parsed.values;
            userEdited(QString());  // a list left is one step of its own
            setupChanged();
        }
        percentiles_->setText(percentilesText(model_.percentiles));  // as taken: "5,5" reads 5.5
        markPercentiles(parsed);
    });
    connect(keep_, &QCheckBox::toggled, this, [this](bool on) {
        if (on != model_.kept) {
            model_.kept = on;
            document_.editUncertainty(formId_, model_.state(), QString());
        }
    });
    connect(run_, &QPushButton::clicked, this, &UncertaintyView::run);
    connect(cancel_, &QPushButton::clicked, this, &UncertaintyView::cancel);
    connect(output_, &QComboBox::currentIndexChanged, this, [this] {
        showResult();
        updateTornado();
    });
    connect(runner_, &UncertaintyRunner::progressed, this,
            [this](double f) { progress_->setValue(static_cast<int>(f * progress_->maximum())); });
    connect(runner_, &UncertaintyRunner::finished, this, &UncertaintyView::finished);
    // An edit of another calculation (its inputs or its set-up): the shown
    // run is stale if that calculation is upstream.
    const auto upstreamMayHaveChanged = [this] {
        if (runner_->form() != nullptr && !runner_->running()) {
            setupChanged();
        }
    };
    connect(&document_, &CaseDocument::uncertaintyChanged, this, [this, upstreamMayHaveChanged](const QString& id) {
        if (id == formId_) {
            follow();
        } else {
            upstreamMayHaveChanged();
        }
    });
    connect(&document_, &CaseDocument::calculationEdited, this, upstreamMayHaveChanged);
    connect(&document_, &CaseDocument::calculationsChanged, this, upstreamMayHaveChanged);
    retranslate();
    refresh();
}

UncertaintyView::~UncertaintyView() = default;

void UncertaintyView::userEdited(const QString& what) {
    if (model_.state() == shared_.state()) {
        return;
    }
    model_.kept = true;  // set up on purpose: kept with the calculation until unchecked
    keep_->setChecked(true);
    document_.editUncertainty(formId_, model_.state(), what);
}

void UncertaintyView::follow() {
    // After the view's own edit the draft is the document's already.
    if (!(model_.state() == shared_.state())) {
        model_.setState(shared_.state());
        reload();
    }
}

void UncertaintyView::reload() {
    const QSignalBlocker s(samples_), t(seed_), k(keep_);
    samples_->setValue(static_cast<int>(model_.samples));
    seed_->setValue(static_cast<int>(model_.seed));
    keep_->setChecked(model_.kept);
    percentiles_->setText(percentilesText(model_.percentiles));
    markPercentiles({});
    inputs_->reload();
    setupChanged();
}

void UncertaintyView::markPercentiles(const ParsedPercentiles& parsed) {
    const bool bad = !parsed.problem.isEmpty();
    markSetupField(percentiles_, bad);
    percentiles_->setToolTip(bad ? tr("%1 Not taken: the set-up reports %2.").arg(parsed.problem, percentilesText(model_.percentiles))
                                 : tr("The percentiles reported for every output, in percent, separated by spaces or semicolons (1 to %1, each 0 to 100)")
                                       .arg(casefile::limits::kMaxPercentiles));
}

int UncertaintyView::selectedOutput() const { return output_->currentData().toInt(); }

void UncertaintyView::refresh() {
    inputs_->refresh();
    setupChanged();
}

void UncertaintyView::setupChanged() {
    const auto built = model_.build(panel_);
    const bool ran = runner_->form() != nullptr && !runner_->result().error && !runner_->result().cancelled;
    // Stale too when a calculation it takes inputs from changed since (a
    // chained run drew their inputs as they were then).
    stale_ = ran && (!built.setup || !sameSetup(*built.setup, runner_->setup()) ||
                     document_.upstreamState(formId_) != upstreamAtRun_);
    if (!runner_->running()) {
        status_->setText(!built.setup ? built.problem
                         : stale_     ? tr("The values or the set-up changed since this run: run again to update it.")
                                      : runText_);
    }
    updateTornado();
}

bool UncertaintyView::run() {
    if (runner_->running()) {
        return false;
    }
    auto built = model_.build(panel_);
    if (!built.setup) {
        status_->setText(built.problem);
        return false;
    }
    progress_->setValue(0);
    // A calculation taking linked inputs runs through its chain (each sample
    // of the upstream inputs pushed through): the statistics of the CLI.
    auto chain = document_.chainRun(formId_, model_);
    const QByteArray upstream = document_.upstreamState(formId_);
    const bool started = chain ? runner_->startChain(panel_.form(), std::move(*built.setup), std::move(chain->c), chain->index)
                               : runner_->start(panel_.form(), std::move(*built.setup));
    if (!started) {
        return false;
    }
    upstreamAtRun_ = upstream;
    if (!model_.kept) {
        keep_->setChecked(true);  // a run is meant for the case: kept (the check box undoes it)
    }
    run_->setEnabled(false);
    cancel_->setEnabled(true);
    status_->setText(tr("Running %1 samples…").arg(QLocale().toString(static_cast<qulonglong>(model_.samples))));
    return true;
}

void UncertaintyView::cancel() {
    if (runner_->running()) {
        runner_->cancel();
        status_->setText(tr("Cancelling…"));
    }
}

void UncertaintyView::finished() {
    run_->setEnabled(true);
    cancel_->setEnabled(false);
    const MonteCarloResult& r = runner_->result();
    stale_ = false;
    if (r.error) {
        runText_ = tr("The run did not start: %1").arg(messageText(*r.error, &panel_.form()));
    } else if (r.cancelled) {
        runText_ = tr("Cancelled: run again for results.");
    } else {
        progress_->setValue(progress_->maximum());
        runText_ = (tr("%1 samples, seed %2; %3 without a physical solution.")
                             .arg(QLocale().toString(static_cast<qulonglong>(r.samples)),
                                  QLocale().toString(static_cast<qulonglong>(runner_->setup().seed)),
                                  QLocale().toString(static_cast<qulonglong>(r.failedSamples))));
    }
    status_->setText(runText_);
    showResult();
    emit runFinished();
}

void UncertaintyView::showResult() {
    const MonteCarloResult& r = runner_->result();
    const FormSpec& form = panel_.form();
    const int o = selectedOutput();
    const OutputSpec* out = o >= 0 && o < static_cast<int>(form.outputs.size()) ? &form.outputs[static_cast<std::size_t>(o)] : nullptr;
    const OutputStatistics* st = nullptr;
    if (runner_->form() == &form && !r.error && !r.cancelled && out != nullptr &&
        static_cast<std::size_t>(o) < r.outputs.size() && r.outputs[static_cast<std::size_t>(o)]) {
        st = &*r.outputs[static_cast<std::size_t>(o)];
    }
    const std::vector<double>& percents = runner_->setup().percentiles;
    histogram_->setData(st != nullptr ? out : nullptr, st, percents);
    cdf_->setData(st != nullptr ? out : nullptr, st, percents);
    stats_->setRowCount(0);
    if (st == nullptr) {
        summary_->setText(runner_->form() == nullptr || out == nullptr ? QString()
                                                                       : tr("%1: no sample gave a value.").arg(displaySymbol(*out)));
        return;
    }
    std::vector<std::pair<QString, double>> rows = {{tr("mean"), st->mean}, {tr("standard deviation"), st->sd}};
    for (std::size_t k = 0; k < percents.size() && k < st->percentiles.size(); ++k) {
        rows.emplace_back(tr("%1 percentile").arg(percentileName(percents[k])), st->percentiles[k]);
    }
    rows.emplace_back(tr("minimum"), st->min);
    rows.emplace_back(tr("maximum"), st->max);
    stats_->setRowCount(static_cast<int>(rows.size()) + 1);
    for (std::size_t k = 0; k < rows.size(); ++k) {
        auto* value = new QTableWidgetItem(valueWithUnit(rows[k].second, out->unit));
        value->setData(Qt::UserRole, rows[k].second);
        stats_->setItem(static_cast<int>(k), 0, new QTableWidgetItem(rows[k].first));
        stats_->setItem(static_cast<int>(k), 1, value);
    }
    stats_->setItem(static_cast<int>(rows.size()), 0, new QTableWidgetItem(tr("samples used / without a value")));
    stats_->setItem(static_cast<int>(rows.size()), 1,
                    new QTableWidgetItem(QStringLiteral("%1 / %2").arg(QLocale().toString(static_cast<qulonglong>(st->used)),
                                                                       QLocale().toString(static_cast<qulonglong>(st->failed)))));
    stats_->resizeColumnToContents(0);
    // The median and each central interval the reported percentiles give
    // (P2.5 and P97.5: the 95 % interval), narrowest first.
    const auto at = [&](double p) -> std::optional<double> {
        const auto it = std::find(percents.begin(), percents.end(), p);
        const auto k = static_cast<std::size_t>(it - percents.begin());
        return it != percents.end() && k < st->percentiles.size() ? std::optional<double>(st->percentiles[k]) : std::nullopt;
    };
    QString summary = tr("%1: mean %2, sd %3").arg(displaySymbol(*out), formatResult(st->mean, out->unit), formatResult(st->sd, out->unit));
    if (const auto median = at(50)) {
        summary += tr("; median %1").arg(formatResult(*median, out->unit));
    }
    std::vector<double> lows;
    for (double p : percents) {
        if (p < 50 && at(100 - p) && std::find(lows.begin(), lows.end(), p) == lows.end()) {
            lows.push_back(p);
        }
    }
    std::sort(lows.begin(), lows.end(), std::greater<>());
    for (double p : lows) {
        summary += tr("; %1 % interval %2 … %3")
                       .arg(QLocale().toString(100 - 2 * p, 'g', 4), formatResult(*at(p), out->unit), formatResult(*at(100 - p), out->unit));
    }
    summary_->setText(summary + QLatin1Char(' ') + unitText(out->unit));
}

void UncertaintyView::updateTornado() {
    const auto built = model_.build(panel_);
    Tornado t;
    if (built.setup) {
        t = computeTornado(panel_.form(), *built.setup, selectedOutput());
    }
    t.output = selectedOutput();
    tornado_->setData(panel_.form(), t);
}

void UncertaintyView::retranslate() {
    samplesLabel_->setText(tr("Samples N:"));
    seedLabel_->setText(tr("Seed:"));
    samples_->setToolTip(tr("Number of Monte Carlo samples (up to %1 here)").arg(QLocale().toString(kMaxSamples)));
    seed_->setToolTip(tr("The same N, seed and set-up give the same digits on every computer"));
    run_->setText(tr("&Run"));
    cancel_->setText(tr("Cancel"));
    keep_->setText(tr("&Keep in the case and report"));
    keep_->setToolTip(tr("Save this set-up (distributions, N, seed, correlations) with the panel's calculation in the case file, "
                         "and print it with its statistics and charts in the report"));
    outputLabel_->setText(tr("Output:"));
    percentilesLabel_->setText(tr("&Percentiles (%):"));
    markPercentiles(parsePercentiles(percentiles_->text()));
    const FormSpec& form = panel_.form();
    for (int k = 0; k < output_->count(); ++k) {
        const OutputSpec& out = form.outputs[static_cast<std::size_t>(output_->itemData(k).toInt())];
        output_->setItemText(k, QStringLiteral("%1 — %2").arg(outputAxisLabel(out), coreText(out.name)));
    }
    tabs_->setTabText(0, tr("Histogram"));
    tabs_->setTabText(1, tr("Cumulative"));
    tabs_->setTabText(2, tr("Tornado"));
    tabs_->setTabText(3, tr("Statistics"));
    stats_->setHorizontalHeaderLabels({tr("Statistic"), tr("Value")});
    if (!runner_->running() && runner_->form() != nullptr) {
        showResult();
    }
}

} // namespace crashspeed::ui
