// Paper Fig. 4 (grade factor u_α against the road grade) and Fig. 5 (launch
// angle factor u_θ against the launch angle), for a family of μ, with the
// current case marked and, in Fig. 5, the critical angle θ*.
//
// As in the paper, each μ curve is labelled at its end ("μ = 0.4"), in its
// colour; the legend holds the current case only. The current μ's curve is
// dashed, thinner and on top, so that it hides no curve of the family.
#pragma once

#include "charts/chart_canvas.h"

#include <optional>

class QGraphicsSimpleTextItem;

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
    const QList<QLineSeries*>& family() const { return family_; }
    // The labels at the curves' ends, one per curve of the family.
    const QList<QGraphicsSimpleTextItem*>& curveLabels() const { return labels_; }

protected:
    void retranslate() override;

private:
    QList<QPointF> clipped(const QList<QPointF>& points) const;
    // Places each label at its curve's last point inside the plot, moved
    // apart where two would overlap.
    void placeLabels();

    Kind kind_;
    QList<QLineSeries*> family_;
    QList<QGraphicsSimpleTextItem*> labels_;
    QLineSeries* current_;
    QScatterSeries* point_;
    QLineSeries* critical_ = nullptr;
    std::optional<double> mu_, x_;
};

} // namespace crashspeed::ui
