// Sensitivity at a glance: one horizontal bar per uncertain input, from the
// output with that input at its low percentile to the output at its high
// percentile (the others at their nominal values), widest at the top.
#pragma once

#include "charts/chart_canvas.h"
#include "models/uncertainty_model.h"

class QAreaSeries;
class QCategoryAxis;

namespace crashspeed::ui {

class TornadoChart : public ChartCanvas {
    Q_OBJECT

public:
    explicit TornadoChart(QWidget* parent = nullptr);

    void setData(const FormSpec& form, const Tornado& tornado);
    const Tornado& tornado() const { return tornado_; }
    // Per bar (in the tornado's order): the part towards the output at the
    // input's low percentile, and the part towards the high one.
    const QList<QAreaSeries*>& lowBars() const { return low_; }
    const QList<QAreaSeries*>& highBars() const { return high_; }
    QLineSeries* nominalLine() const { return nominal_; }
    QCategoryAxis* inputAxis() const { return inputs_; }

protected:
    void retranslate() override;

private:
    QAreaSeries* addBar(double from, double to, double y, const QColor& color);
    void clearBars();

    const FormSpec* form_ = nullptr;
    Tornado tornado_;
    QCategoryAxis* inputs_;
    QLineSeries* nominal_;
    QList<QAreaSeries*> low_, high_;
};

} // namespace crashspeed::ui
