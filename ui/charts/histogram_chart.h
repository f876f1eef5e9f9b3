// The Monte Carlo histogram of one output (share of the samples per bin),
// with the 5th, 50th and 95th percentiles and the mean marked.
#pragma once

#include "charts/chart_canvas.h"
#include "montecarlo.h"

class QAreaSeries;

namespace crashspeed::ui {

class HistogramChart : public ChartCanvas {
    Q_OBJECT

public:
    explicit HistogramChart(QWidget* parent = nullptr);

    // Shows the statistics of output `out` (nullptr: nothing); percents are
    // the set-up's percentiles, parallel to stats->percentiles.
    void setData(const OutputSpec* out, const OutputStatistics* stats, const std::vector<double>& percents);
    QAreaSeries* bars() const { return bars_; }
    QLineSeries* outline() const { return outline_; }
    // The marked lines: 5th, 50th, 95th percentile, mean.
    const QList<QLineSeries*>& markers() const { return markers_; }

protected:
    void retranslate() override;

private:
    QLineSeries* outline_;
    QAreaSeries* bars_;
    QList<QLineSeries*> markers_;
    QList<double> markerValues_;
    QString outputName_;
    std::string unit_;
};

// The label of an output for an axis: "vc0 (km/h)".
QString outputAxisLabel(const OutputSpec& out);
// A result with its unit: "45.12 km/h".
QString valueWithUnit(double value, const std::string& unit);
// Percent as an ordinal label: "5th", "97.5th".
QString percentileName(double percent);

} // namespace crashspeed::ui
