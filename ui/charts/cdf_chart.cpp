#include "charts/cdf_chart.h"

#include "charts/chart_style.h"
#include "charts/histogram_chart.h"

#include <QChart>
#include <QLegend>
#include <QLegendMarker>
#include <QLineSeries>
#include <QScatterSeries>
#include <QValueAxis>

#include <algorithm>
#include <cmath>

namespace crashspeed::ui {

CdfChart::CdfChart(QWidget* parent) : ChartCanvas(parent) {
    setObjectName(QStringLiteral("chart-cdf"));
    curve_ = addLine(chartstyle::kBlue, 2.5);
    points_ = addPoints(chartstyle::current(), 9);
    axisX()->setLabelFormat(QStringLiteral("%.4g"));
    axisY()->setRange(0, 100);
    axisY()->setTickCount(6);
    axisY()->setLabelFormat(QStringLiteral("%.0f"));
    retranslate();
}

void CdfChart::setData(const OutputSpec* out, const OutputStatistics* stats, const std::vector<double>& percents) {
    QList<QPointF> curve, marks;
    if (out != nullptr && stats != nullptr && !stats->histogram.counts.empty() && stats->used > 0) {
        const auto& h = stats->histogram;
        const double width = (h.high - h.low) / static_cast<double>(h.counts.size());
        const double total = static_cast<double>(stats->used);
        std::uint64_t below = 0;
        curve.append({h.low, 0.0});
        for (std::size_t b = 0; b < h.counts.size(); ++b) {
            below += h.counts[b];
            curve.append({h.low + width * static_cast<double>(b + 1), 100.0 * static_cast<double>(below) / total});
        }
        for (std::size_t k = 0; k < percents.size() && k < stats->percentiles.size(); ++k) {
            marks.append({stats->percentiles[k], percents[k]});
        }
        setNiceRange(axisX(), h.low, h.high, 7);
    }
    curve_->replace(curve);
    points_->replace(marks);
    outputName_ = out != nullptr ? chartstyle::quantityHtml(out->texSymbol(), out->unit) : QString();
    retranslate();
}

void CdfChart::retranslate() {
    setTitle(outputName_.isEmpty() ? tr("Cumulative distribution (no run yet)")
                                   : tr("Cumulative distribution of %1").arg(outputName_));
    axisX()->setTitleText(outputName_);
    axisY()->setTitleText(tr("samples at or below (%)"));
    curve_->setName(tr("cumulative share (from the histogram)"));
    points_->setName(tr("percentiles (from the samples)"));
    const auto markers = chart()->legend()->markers();
    for (auto* marker : markers) {
        auto* series = qobject_cast<QXYSeries*>(marker->series());
        marker->setVisible(series != nullptr && series->count() > 0);
    }
}

} // namespace crashspeed::ui
