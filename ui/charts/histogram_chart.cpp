#include "charts/histogram_chart.h"

#include "charts/chart_style.h"
#include "models/core_text.h"
#include "models/number_format.h"

#include <QAreaSeries>
#include <QChart>
#include <QLegend>
#include <QLegendMarker>
#include <QLocale>
#include <QLineSeries>
#include <QValueAxis>

#include <algorithm>
#include <cmath>
#include <limits>

namespace crashspeed::ui {
namespace {

// The percentiles marked on the charts (the median and the 90 % interval).
constexpr double kMarked[] = {5, 50, 95};
// P5 and P95, the bounds of one interval, share a colour.
const QColor kMarkerColor[] = {chartstyle::kOrange, chartstyle::kVermillion, chartstyle::kOrange,
                               chartstyle::kBluishGreen};

} // namespace

QString outputAxisLabel(const OutputSpec& out) {
    return out.unit.empty() ? displaySymbol(out)
                            : QStringLiteral("%1 (%2)").arg(displaySymbol(out), unitText(out.unit));
}

QString valueWithUnit(double value, const std::string& unit) {
    const QString v = formatResult(value, unit);
    return unit.empty() ? v : QStringLiteral("%1 %2").arg(v, unitText(unit));
}

QString percentileName(double percent) {
    const QString number = QLocale().toString(percent, 'g', 4);
    // English ordinals: 1st, 2nd, 3rd, 11th–13th, 21st …; a fraction reads "2.5th".
    const double whole = std::round(percent);
    const int n = whole == percent && std::abs(whole) < 1e6 ? static_cast<int>(whole) : -1;
    if (n >= 0 && (n % 100 < 11 || n % 100 > 13)) {
        switch (n % 10) {
        case 1:
            //: An ordinal percentile ending in 1 (not 11), e.g. "1st" or "91st" percentile.
            return HistogramChart::tr("%1st").arg(number);
        case 2:
            //: An ordinal percentile ending in 2 (not 12), e.g. "2nd" percentile.
            return HistogramChart::tr("%1nd").arg(number);
        case 3:
            //: An ordinal percentile ending in 3 (not 13), e.g. "3rd" percentile.
            return HistogramChart::tr("%1rd").arg(number);
        default:
            break;
        }
    }
    //: An ordinal percentile, e.g. "5th" or "97.5th" percentile.
    return HistogramChart::tr("%1th").arg(number);
}

HistogramChart::HistogramChart(QWidget* parent) : ChartCanvas(parent), outline_(new QLineSeries) {
    setObjectName(QStringLiteral("chart-histogram"));
    outline_->setPen(QPen(chartstyle::kBlue, 1.2));
    bars_ = new QAreaSeries(outline_);
    outline_->setParent(bars_);  // a QAreaSeries does not own its boundary series
    bars_->setPen(QPen(chartstyle::kBlue, 1.2));
    QColor fill = chartstyle::kSkyBlue;
    fill.setAlpha(150);
    bars_->setBrush(fill);
    chart()->addSeries(bars_);
    bars_->attachAxis(axisX());
    bars_->attachAxis(axisY());
    for (std::size_t k = 0; k < std::size(kMarkerColor); ++k) {
        markers_.append(addLine(kMarkerColor[k], 2.0, k == 1 ? Qt::SolidLine : (k == 3 ? Qt::DotLine : Qt::DashLine)));
    }
    axisX()->setLabelFormat(QStringLiteral("%.4g"));
    axisY()->setLabelFormat(QStringLiteral("%.3g"));
    retranslate();
}

void HistogramChart::setData(const OutputSpec* out, const OutputStatistics* stats, const std::vector<double>& percents) {
    markerValues_.clear();
    QList<QPointF> points;
    double top = 0;
    if (out != nullptr && stats != nullptr && !stats->histogram.counts.empty() && stats->used > 0) {
        const auto& h = stats->histogram;
        const auto bins = static_cast<double>(h.counts.size());
        const double width = (h.high - h.low) / bins;
        const double total = static_cast<double>(stats->used);
        points.append({h.low, 0.0});
        for (std::size_t b = 0; b < h.counts.size(); ++b) {
            const double share = 100.0 * static_cast<double>(h.counts[b]) / total;
            const double x0 = h.low + width * static_cast<double>(b);
            points.append({x0, share});
            points.append({x0 + width, share});
            top = std::max(top, share);
        }
        points.append({h.high, 0.0});
        for (double p : kMarked) {
            const auto at = std::find(percents.begin(), percents.end(), p);
            const auto k = static_cast<std::size_t>(at - percents.begin());
            markerValues_.append(at != percents.end() && k < stats->percentiles.size() ? stats->percentiles[k] : std::numeric_limits<double>::quiet_NaN());
        }
        markerValues_.append(stats->mean);
        setNiceRange(axisX(), h.low, h.high, 7);
        setNiceRange(axisY(), 0, std::max(1.0, top * 1.1), 6);
    }
    outline_->replace(points);
    for (int k = 0; k < markers_.size(); ++k) {
        const double x = k < markerValues_.size() ? markerValues_[k] : std::numeric_limits<double>::quiet_NaN();
        markers_[k]->replace(std::isfinite(x) ? QList<QPointF>{{x, 0.0}, {x, top * 1.05}} : QList<QPointF>{});
    }
    outputName_ = out != nullptr ? chartstyle::quantityHtml(out->texSymbol(), out->unit) : QString();
    unit_ = out != nullptr ? out->unit : std::string();
    retranslate();
}

void HistogramChart::retranslate() {
    setTitle(outputName_.isEmpty() ? tr("Histogram (no run yet)") : tr("Histogram of %1").arg(outputName_));
    axisX()->setTitleText(outputName_);
    axisY()->setTitleText(tr("share of the samples (%)"));
    bars_->setName(tr("samples"));
    for (int k = 0; k < markers_.size(); ++k) {
        const double x = k < markerValues_.size() ? markerValues_[k] : std::numeric_limits<double>::quiet_NaN();
        const QString value = std::isfinite(x) ? valueWithUnit(x, unit_) : missingValue();
        markers_[k]->setName(k < static_cast<int>(std::size(kMarked))
                                 //: The legend of a percentile line, compact: "P5 47.16 km/h".
                                 ? tr("P%1 %2").arg(QLocale().toString(kMarked[k]), value)
                                 : tr("mean %1").arg(value));
    }
    chart()->legend()->setShowToolTips(true);  // a label cut short by a narrow chart shows in full
    const auto legendMarkers = chart()->legend()->markers();
    for (auto* marker : legendMarkers) {
        auto* series = qobject_cast<QXYSeries*>(marker->series());
        marker->setVisible(series == nullptr || series->count() > 0);
    }
}

} // namespace crashspeed::ui
