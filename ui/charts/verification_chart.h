// Computed against measured or simulated impact speed for the paper's
// verification tables, with the line of equality and the ±15 % lines that
// Batista (2008) uses to judge the method.
#pragma once

#include "charts/chart_canvas.h"

namespace crashspeed::ui {

class VerificationChart : public ChartCanvas {
    Q_OBJECT

public:
    explicit VerificationChart(QWidget* parent = nullptr);

    // Recomputes every table row through the core and redraws.
    void rebuild();
    QLineSeries* equalityLine() const { return equal_; }
    QLineSeries* upperLine() const { return upper_; }  // +15 %
    QLineSeries* lowerLine() const { return lower_; }  // −15 %
    // One scatter series per table: (reference, mean of the computed bounds).
    const QList<QScatterSeries*>& tablePoints() const { return points_; }
    static constexpr double kBand = 0.15;

protected:
    void retranslate() override;

private:
    QLineSeries* equal_;
    QLineSeries* upper_;
    QLineSeries* lower_;
    QList<QScatterSeries*> points_;
    QList<QLineSeries*> ranges_;
};

} // namespace crashspeed::ui
