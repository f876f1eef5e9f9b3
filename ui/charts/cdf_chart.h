// The cumulative distribution of one Monte Carlo output: the share of the
// samples at or below each value (from the histogram), with the percentiles
// that the core computed from the samples marked on it.
#pragma once

#include "charts/chart_canvas.h"
#include "montecarlo.h"

namespace crashspeed::ui {

class CdfChart : public ChartCanvas {
    Q_OBJECT

public:
    explicit CdfChart(QWidget* parent = nullptr);

    void setData(const OutputSpec* out, const OutputStatistics* stats, const std::vector<double>& percents);
    QLineSeries* curve() const { return curve_; }
    QScatterSeries* percentilePoints() const { return points_; }

protected:
    void retranslate() override;

private:
    QLineSeries* curve_;
    QScatterSeries* points_;
    QString outputName_;
};

} // namespace crashspeed::ui
