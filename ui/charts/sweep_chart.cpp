#include "charts/sweep_chart.h"

#include "charts/chart_series.h"
#include "charts/chart_style.h"
#include "models/core_text.h"
#include "models/number_format.h"

#include <QChart>
#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLegend>
#include <QLegendMarker>
#include <QLineSeries>
#include <QScatterSeries>
#include <QVBoxLayout>
#include <QValueAxis>

#include <algorithm>
#include <cmath>

namespace crashspeed::ui {
namespace {

constexpr int kMaxCurves = 3;

QString outputLabel(const OutputSpec& out) {
    return out.unit.empty() ? displaySymbol(out)
                            : QStringLiteral("%1 (%2)").arg(displaySymbol(out), unitText(out.unit));
}

// Rounds an axis range outwards to "nice" numbers.
std::pair<double, double> niceRange(double lo, double hi) {
    if (!(hi > lo)) {
        const double pad = std::max(1.0, std::abs(lo) * 0.1);
        return {lo - pad, hi + pad};
    }
    const double span = hi - lo;
    const double step = std::pow(10.0, std::floor(std::log10(span / 5)));
    return {std::floor(lo / step) * step, std::ceil(hi / step) * step};
}

} // namespace

SweepCanvas::SweepCanvas(QWidget* parent) : ChartCanvas(parent) {
    setObjectName(QStringLiteral("chart-sweep"));
    for (int c = 0; c < kMaxCurves; ++c) {
        curves_.append(addLine(chartstyle::kSeries[static_cast<std::size_t>(c)], c == 0 ? 2.5 : 2.0,
                               c == 0 ? Qt::SolidLine : Qt::DashLine));
    }
    QColor rangeColor = chartstyle::kSkyBlue;
    rangeColor.setAlpha(200);
    QColor bandColor = chartstyle::kReddishPurple;
    bandColor.setAlpha(200);
    range_ = addLine(rangeColor, 6.0);
    band_ = addLine(bandColor, 6.0);
    point_ = addPoints(chartstyle::current(), 11);
    point_->setBorderColor(Qt::white);
    axisX()->setLabelFormat(QStringLiteral("%.3g"));
    axisY()->setLabelFormat(QStringLiteral("%.4g"));
}

void SweepCanvas::setData(const FormModel& model, int input, const std::vector<int>& outputs) {
    model_ = &model;
    input_ = input;
    outputs_ = outputs;
    if (outputs_.size() > kMaxCurves) {
        outputs_.resize(kMaxCurves);
    }
    const auto& evaluation = model.evaluation();
    current_ = evaluation.ok() && input >= 0;
    if (!current_) {
        for (QLineSeries* s : curves_) {
            s->clear();
        }
        point_->clear();
        band_->clear();
        range_->clear();
        sweep_.reset();  // the curves are gone: the next sweep draws them again
        retranslate();
        return;
    }
    const FormSpec& form = model.form();
    const std::vector<double> values = model.nominalValues();
    std::vector<double> others = values;
    const double value = values[static_cast<std::size_t>(input)];
    others[static_cast<std::size_t>(input)] = 0;
    // The interval stays while the value keeps 15 % of it away from either
    // end; the curves stay while the other inputs are unchanged too.
    const bool sameSweep = sweep_ && sweep_->input == input && sweep_->outputs == outputs_;
    const double margin = sameSweep ? 0.15 * (sweep_->hi - sweep_->lo) : 0;
    const bool keepInterval = sameSweep && value >= sweep_->lo + margin && value <= sweep_->hi - margin;
    const bool sameCurves = keepInterval && others == sweptWith_;
    if (!sameCurves) {
        sweep_ = sweepForm(form, values, input, outputs_, kSweepSamples,
                           keepInterval ? std::optional(std::pair(sweep_->lo, sweep_->hi)) : std::nullopt);
        sweptWith_ = others;
    }
    const Sweep& sweep = *sweep_;
    double yLo = 0, yHi = 0;
    bool any = false;
    auto extend = [&](double y) {
        yLo = any ? std::min(yLo, y) : y;
        yHi = any ? std::max(yHi, y) : y;
        any = true;
    };
    for (int c = 0; c < kMaxCurves; ++c) {
        const auto index = static_cast<std::size_t>(c);
        if (index < sweep.curves.size()) {
            if (!sameCurves) {
                curves_[c]->replace(sweep.curves[index]);
            }
            for (const QPointF& p : sweep.curves[index]) {
                extend(p.y());
            }
        } else {
            curves_[c]->clear();
        }
        curves_[c]->setVisible(index < sweep.curves.size());
    }
    const InputState& state = model.input(input);
    const double x = state.value.value;
    const auto y = outputs_.empty() ? std::nullopt : evaluation.result.nominal.output(outputs_.front());
    point_->replace(y ? QList<QPointF>{{x, *y}} : QList<QPointF>{});
    std::optional<Band> band;
    if (y && evaluation.result.hasBands()) {
        band = evaluation.result.bands[static_cast<std::size_t>(outputs_.front())];
    }
    band_->replace(band ? QList<QPointF>{{x, band->min}, {x, band->max}} : QList<QPointF>{});
    if (band) {
        extend(band->min);
        extend(band->max);
    }
    range_->replace(y && state.value.ranged() ? QList<QPointF>{{*state.value.lo, *y}, {*state.value.hi, *y}}
                                              : QList<QPointF>{});
    double xLo = sweep.lo, xHi = sweep.hi;
    if (state.value.ranged()) {
        xLo = std::min(xLo, *state.value.lo);
        xHi = std::max(xHi, *state.value.hi);
    }
    setNiceRange(axisX(), xLo, xHi, 6, true);
    if (any) {
        const auto [lo, hi] = niceRange(yLo, yHi);
        setNiceRange(axisY(), lo, hi, 6, true);
    }
    retranslate();
}

void SweepCanvas::retranslate() {
    if (model_ == nullptr || input_ < 0) {
        setTitle(tr("Result against an input"));
        return;
    }
    const FormSpec& form = model_->form();
    const InputSpec& in = form.inputs[static_cast<std::size_t>(input_)];
    const QString xSymbol = chartstyle::symbolHtml(in.texSymbol());
    axisX()->setTitleText(QStringLiteral("%1 — %2").arg(coreText(in.name).toHtmlEscaped(),
                                                        chartstyle::quantityHtml(in.texSymbol(), in.unit)));
    QStringList names;
    for (std::size_t c = 0; c < static_cast<std::size_t>(kMaxCurves); ++c) {
        if (c < outputs_.size()) {
            const OutputSpec& out = form.outputs[static_cast<std::size_t>(outputs_[c])];
            curves_[static_cast<int>(c)]->setName(chartstyle::quantityHtml(out.texSymbol(), out.unit));
            names << chartstyle::symbolHtml(out.texSymbol());
        } else {
            curves_[static_cast<int>(c)]->setName(QString());
        }
    }
    if (!outputs_.empty()) {
        const OutputSpec& first = form.outputs[static_cast<std::size_t>(outputs_.front())];
        axisY()->setTitleText(first.unit.empty() ? names.join(QStringLiteral(", "))
                                                 : QStringLiteral("%1 (%2)").arg(names.join(QStringLiteral(", ")),
                                                                                 unitText(first.unit).toHtmlEscaped()));
    }
    point_->setName(tr("current case"));
    band_->setName(tr("band of %1").arg(names.value(0)));
    range_->setName(tr("range of %1").arg(xSymbol));
    setTitle(current_ ? tr("%1 against %2").arg(names.join(QStringLiteral(", ")), xSymbol)
                      : tr("Results are not current"));
    // Empty series stay out of the legend.
    const auto markers = chart()->legend()->markers();
    for (auto* marker : markers) {
        auto* series = qobject_cast<QXYSeries*>(marker->series());
        marker->setVisible(series != nullptr && series->count() > 0 && !series->name().isEmpty());
    }
}

SweepChart::SweepChart(const FormModel& model, QWidget* parent)
    : Retranslating(parent), model_(model), inputLabel_(new QLabel(this)), outputLabel_(new QLabel(this)),
      inputs_(new QComboBox(this)), outputs_(new QComboBox(this)), canvas_(new SweepCanvas(this)) {
    setObjectName(QStringLiteral("sweep"));
    inputs_->setObjectName(QStringLiteral("sweep-input"));
    outputs_->setObjectName(QStringLiteral("sweep-output"));
    const FormSpec& form = model.form();
    for (int i : sweepableInputs(form)) {
        inputs_->addItem(QString(), i);
    }
    inputs_->setCurrentIndex(std::max(0, inputs_->findData(defaultSweepInput(form))));
    outputs_->addItem(QString(), -1);  // the default set of curves
    for (std::size_t o = 0; o < form.outputs.size(); ++o) {
        outputs_->addItem(QString(), static_cast<int>(o));
    }
    // The choices are long ("x11 — 车辆塑性变形量最大值"): the boxes shrink
    // with the chart and elide, their lists show every item whole, so that
    // the chart never needs more width than the panel leaves it.
    for (QComboBox* box : {inputs_, outputs_}) {
        box->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
        box->setMinimumContentsLength(8);
    }
    inputLabel_->setBuddy(inputs_);
    outputLabel_->setBuddy(outputs_);
    auto* bar = new QHBoxLayout;
    bar->addWidget(outputLabel_);
    bar->addWidget(outputs_, 1);
    bar->addWidget(inputLabel_);
    bar->addWidget(inputs_, 1);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addLayout(bar);
    layout->addWidget(canvas_, 1);
    connect(inputs_, &QComboBox::currentIndexChanged, this, &SweepChart::refresh);
    connect(outputs_, &QComboBox::currentIndexChanged, this, &SweepChart::refresh);
    retranslate();
}

int SweepChart::selectedInput() const { return inputs_->currentData().toInt(); }

std::vector<int> SweepChart::selectedOutputs() const {
    const int o = outputs_->currentData().toInt();
    return o < 0 ? defaultSweepOutputs(model_.form()) : std::vector<int>{o};
}

void SweepChart::refresh() { canvas_->setData(model_, inputs_->count() > 0 ? selectedInput() : -1, selectedOutputs()); }

void SweepChart::retranslate() {
    const FormSpec& form = model_.form();
    inputLabel_->setText(tr("&Against:"));
    outputLabel_->setText(tr("&Plot:"));
    for (int k = 0; k < inputs_->count(); ++k) {
        const InputSpec& in = form.inputs[static_cast<std::size_t>(inputs_->itemData(k).toInt())];
        inputs_->setItemText(k, QStringLiteral("%1 — %2").arg(displaySymbol(in), coreText(in.name)));
    }
    QStringList defaults;
    for (int o : defaultSweepOutputs(form)) {
        defaults << displaySymbol(form.outputs[static_cast<std::size_t>(o)]);
    }
    outputs_->setItemText(0, tr("%1 (default)").arg(defaults.join(QStringLiteral(", "))));
    for (int k = 1; k < outputs_->count(); ++k) {
        const OutputSpec& out = form.outputs[static_cast<std::size_t>(outputs_->itemData(k).toInt())];
        outputs_->setItemText(k, QStringLiteral("%1 — %2").arg(outputLabel(out), coreText(out.name)));
    }
    inputs_->setToolTip(tr("The input swept along the horizontal axis; the other inputs keep their values."));
    outputs_->setToolTip(tr("The result drawn on the vertical axis."));
}

} // namespace crashspeed::ui
