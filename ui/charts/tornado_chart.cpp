#include "charts/tornado_chart.h"

#include "charts/chart_style.h"
#include "models/core_text.h"
#include "charts/histogram_chart.h"
#include "models/number_format.h"

#include <QAreaSeries>
#include <QCategoryAxis>
#include <QChart>
#include <QLegend>
#include <QLegendMarker>
#include <QLineSeries>
#include <QValueAxis>

#include <algorithm>
#include <cmath>

namespace crashspeed::ui {
namespace {

constexpr double kHalfHeight = 0.34;
const QColor& kLowColor = chartstyle::kBlue;
const QColor& kHighColor = chartstyle::kOrange;

} // namespace

TornadoChart::TornadoChart(QWidget* parent) : ChartCanvas(parent), inputs_(new QCategoryAxis) {
    setObjectName(QStringLiteral("chart-tornado"));
    axisY()->setVisible(false);
    inputs_->setLabelsPosition(QCategoryAxis::AxisLabelsPositionCenter);
    inputs_->setGridLineVisible(false);
    chart()->addAxis(inputs_, Qt::AlignLeft);
    QFont small = font();
    small.setPointSizeF(small.pointSizeF() * 0.9);
    inputs_->setLabelsFont(small);
    inputs_->setTitleFont(font());
    nominal_ = addLine(chartstyle::current(), 1.5, Qt::DashLine);
    nominal_->detachAxis(axisY());
    nominal_->attachAxis(inputs_);
    axisX()->setLabelFormat(QStringLiteral("%.4g"));
    retranslate();
}

void TornadoChart::clearBars() {
    for (QAreaSeries* s : low_ + high_) {
        chart()->removeSeries(s);
        delete s;
    }
    low_.clear();
    high_.clear();
    const QStringList labels = inputs_->categoriesLabels();
    for (const QString& label : labels) {
        inputs_->remove(label);
    }
}

QAreaSeries* TornadoChart::addBar(double from, double to, double y, const QColor& color) {
    auto* upper = new QLineSeries;
    auto* lower = new QLineSeries;
    upper->append({{from, y + kHalfHeight}, {to, y + kHalfHeight}});
    lower->append({{from, y - kHalfHeight}, {to, y - kHalfHeight}});
    auto* bar = new QAreaSeries(upper, lower);
    upper->setParent(bar);
    lower->setParent(bar);
    bar->setPen(QPen(color.darker(130), 1.0));
    bar->setBrush(color);
    chart()->addSeries(bar);
    bar->attachAxis(axisX());
    bar->attachAxis(inputs_);
    return bar;
}

void TornadoChart::setData(const FormSpec& form, const Tornado& tornado) {
    clearBars();
    form_ = &form;
    tornado_ = tornado;
    const auto n = static_cast<int>(tornado.bars.size());
    const double nominal = tornado.nominal.value_or(0.0);
    double lo = nominal, hi = nominal;
    inputs_->setStartValue(-0.5);
    for (int k = 0; k < n; ++k) {
        const TornadoBar& b = tornado.bars[static_cast<std::size_t>(k)];
        const double y = n - 1 - k;  // widest at the top
        const double atLow = b.atLow.value_or(nominal);
        const double atHigh = b.atHigh.value_or(nominal);
        low_.append(addBar(nominal, atLow, y, kLowColor));
        high_.append(addBar(nominal, atHigh, y, kHighColor));
        lo = std::min({lo, atLow, atHigh});
        hi = std::max({hi, atLow, atHigh});
    }
    // Category labels are added bottom-up; they are filled in by retranslate().
    for (int k = n - 1; k >= 0; --k) {
        inputs_->append(QStringLiteral("#%1").arg(k), n - k - 0.5);
    }
    inputs_->setRange(-0.5, std::max(0.5, n - 0.5));
    nominal_->replace(tornado.nominal && n > 0 ? QList<QPointF>{{nominal, -0.5}, {nominal, n - 0.5}} : QList<QPointF>{});
    if (!(hi > lo)) {
        const double pad = std::max(std::abs(lo) * 0.01, 1e-6);
        lo -= pad;
        hi += pad;
    }
    const double pad = (hi - lo) * 0.05;
    axisX()->setRange(lo - pad, hi + pad);
    axisX()->applyNiceNumbers();
    axisY()->setRange(-0.5, std::max(0.5, n - 0.5));
    retranslate();
}

void TornadoChart::retranslate() {
    QString outName;
    std::string unit;
    if (form_ != nullptr && tornado_.output >= 0) {
        const OutputSpec& out = form_->outputs[static_cast<std::size_t>(tornado_.output)];
        outName = chartstyle::quantityHtml(out.texSymbol(), out.unit);
        unit = out.unit;
    }
    // The input labels, in the axis' order (bottom-up).
    const QStringList old = inputs_->categoriesLabels();
    const auto n = static_cast<int>(tornado_.bars.size());
    for (int j = 0; j < old.size() && j < n && form_ != nullptr; ++j) {
        const TornadoBar& b = tornado_.bars[static_cast<std::size_t>(n - 1 - j)];
        const InputSpec& in = form_->inputs[static_cast<std::size_t>(b.input)];
        QString label = QStringLiteral("%1 %2 … %3").arg(displaySymbol(in), QLocale().toString(b.low, 'g', 4),
                                                         QLocale().toString(b.high, 'g', 4));
        while (inputs_->categoriesLabels().contains(label) && label != old[j]) {
            label += QLatin1Char(' ');  // category labels must be unique
        }
        inputs_->replaceLabel(old[j], label);
    }
    setTitle(outName.isEmpty() ? tr("Tornado: no uncertain input")
                               : tr("Effect of each uncertain input on %1").arg(outName));
    axisX()->setTitleText(outName);
    inputs_->setTitleText(tr("input at its %1 … %2 percentile")
                              .arg(percentileName(tornado_.lowPercent), percentileName(tornado_.highPercent)));
    nominal_->setName(tornado_.nominal ? tr("nominal %1").arg(valueWithUnit(*tornado_.nominal, unit)) : tr("nominal"));
    for (QAreaSeries* s : low_) {
        s->setName(tr("input at its %1 percentile").arg(percentileName(tornado_.lowPercent)));
    }
    for (QAreaSeries* s : high_) {
        s->setName(tr("input at its %1 percentile").arg(percentileName(tornado_.highPercent)));
    }
    // One legend entry per colour.
    const auto markers = chart()->legend()->markers();
    for (auto* marker : markers) {
        const bool first = (!low_.isEmpty() && marker->series() == low_.front()) ||
                           (!high_.isEmpty() && marker->series() == high_.front());
        marker->setVisible(marker->series() == nominal_ ? nominal_->count() > 0 : first);
    }
}

} // namespace crashspeed::ui
