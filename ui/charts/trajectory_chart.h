// The throw of the analysis form drawn to scale on the graded road: contact,
// flight and slide phases, each with its distance in the legend.
#pragma once

#include "charts/chart_canvas.h"

#include <QRectF>
#include "charts/chart_series.h"

namespace crashspeed::ui {

class TrajectoryChart : public ChartCanvas {
    Q_OBJECT

public:
    explicit TrajectoryChart(QWidget* parent = nullptr);

    void setTrajectory(const Trajectory& trajectory);
    QLineSeries* roadSeries() const { return road_; }
    QLineSeries* contactSeries() const { return contact_; }
    QLineSeries* flightSeries() const { return flight_; }
    QLineSeries* slideSeries() const { return slide_; }

protected:
    void retranslate() override;
    void resizeEvent(QResizeEvent* event) override;

private:
    void fitToScale();
    bool fitting_ = false;  // fitToScale() changes the plot area, which calls it again
    QRectF fittedPlot_;     // the plot area the axes were last fitted to

    QLineSeries* road_;
    QLineSeries* contact_;
    QLineSeries* flight_;
    QLineSeries* slide_;
    QScatterSeries* marks_;
    Trajectory trajectory_;
};

} // namespace crashspeed::ui
