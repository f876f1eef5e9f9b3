// Paper Fig. 4 (grade factor u_α against the road grade) and Fig. 5 (launch
// angle factor u_θ against the launch angle), for a family of μ, with the
// current case marked and, in Fig. 5, the critical angle θ*.
#pragma once

#include "charts/chart_canvas.h"

#include <optional>

namespace crashspeed::ui {

class FactorChart : public ChartCanvas {
    Q_OBJECT

public:
    enum class Kind { grade, angle };
    explicit FactorChart(Kind kind, QWidget* parent = nullptr);

    Kind kind() const { return kind_; }
    // The current case: μ and the abscissa (p in % or θ in degrees);
    // nothing is marked for an absent value.
    void setCase(std::optional<double> mu, std::optional<double> x);
    QLineSeries* currentCurve() const { return current_; }
    QScatterSeries* currentPoint() const { return point_; }
    QLineSeries* criticalLine() const { return critical_; }

protected:
    void retranslate() override;

private:
    QList<QPointF> clipped(const QList<QPointF>& points) const;

    Kind kind_;
    QList<QLineSeries*> family_;
    QLineSeries* current_;
    QScatterSeries* point_;
    QLineSeries* critical_ = nullptr;
    std::optional<double> mu_, x_;
};

} // namespace crashspeed::ui
