// A result against one input that the user chooses (default: the form's
// main measured quantity), the other inputs held at their values, with the
// current point and its band. For the Searle forms: the min and max curves.
#pragma once

#include "charts/chart_canvas.h"
#include "charts/chart_series.h"
#include "models/form_model.h"
#include "widgets/retranslating.h"

#include <QWidget>

class QComboBox;
class QLabel;

namespace crashspeed::ui {

class SweepCanvas : public ChartCanvas {
    Q_OBJECT

public:
    explicit SweepCanvas(QWidget* parent = nullptr);
    void setData(const FormModel& model, int input, const std::vector<int>& outputs);
    const QList<QLineSeries*>& curves() const { return curves_; }
    QScatterSeries* currentPoint() const { return point_; }
    QLineSeries* bandLine() const { return band_; }
    QLineSeries* rangeLine() const { return range_; }

protected:
    void retranslate() override;

private:
    const FormModel* model_ = nullptr;
    int input_ = -1;
    std::vector<int> outputs_;
    QList<QLineSeries*> curves_;
    QScatterSeries* point_;
    QLineSeries* band_;
    QLineSeries* range_;
    bool current_ = false;
    // The last sweep, and the values it was computed with (the swept
    // input's own value left out): typing in the swept input keeps the
    // interval and the curves while the value stays in the interval's middle.
    std::optional<Sweep> sweep_;
    std::vector<double> sweptWith_;
};

class SweepChart : public Retranslating<QWidget> {
    Q_OBJECT

public:
    explicit SweepChart(const FormModel& model, QWidget* parent = nullptr);

    void refresh();
    SweepCanvas* canvas() const { return canvas_; }
    QComboBox* inputCombo() const { return inputs_; }
    QComboBox* outputCombo() const { return outputs_; }
    int selectedInput() const;
    std::vector<int> selectedOutputs() const;

private:
    void retranslate() override;

    const FormModel& model_;
    QLabel* inputLabel_;
    QLabel* outputLabel_;
    QComboBox* inputs_;
    QComboBox* outputs_;
    SweepCanvas* canvas_;
};

} // namespace crashspeed::ui
