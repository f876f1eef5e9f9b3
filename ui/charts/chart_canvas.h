// The common base of the charts: a QChartView whose chart fonts follow the
// widget font (presentation zoom), whose texts follow the language, and
// whose legend (ChartLegend, below the plot) takes as many lines as its
// entries need.
#pragma once

#include "widgets/retranslating.h"

#include <QChartView>

class QAbstractAxis;
class QLineSeries;
class QScatterSeries;
class QValueAxis;

namespace crashspeed::ui {

class ChartLegend;

class ChartCanvas : public Retranslating<QChartView> {
    Q_OBJECT

public:
    explicit ChartCanvas(QWidget* parent = nullptr);

    QValueAxis* axisX() const { return axisX_; }
    QValueAxis* axisY() const { return axisY_; }
    // Every series of the chart, for the tests.
    QList<QAbstractSeries*> allSeries() const;
    QSize sizeHint() const override;
    QSize minimumSizeHint() const override;
    ChartLegend* legend() const { return legend_; }
    // Takes the entries from the series' names (rich text) and lays the
    // legend out; runs by itself after a change is painted.
    void refreshLegend();

protected:
    void changeEvent(QEvent* event) override;
    void paintEvent(QPaintEvent* event) override;
    void resizeEvent(QResizeEvent* event) override;

    QLineSeries* addLine(const QColor& color, qreal width, Qt::PenStyle style = Qt::SolidLine);
    // Sets the axis to [lo, hi] widened to "nice" ticks (steps of 1, 2 or 5
    // × 10ⁿ, about `ticks` of them), as QValueAxis::applyNiceNumbers() does,
    // but in one step and only when the range or the tick count changes: each
    // change makes Qt Charts lay the axis labels out again (most of a
    // keystroke's time in a panel). A single value (lo = hi) gets a small
    // interval around it. With `sticky` (curves that follow the typing), a
    // range set before stays while [lo, hi] fits in it and fills at least
    // 60 % of it: a value typed and erased does not make the axis jump.
    static void setNiceRange(QValueAxis* axis, double lo, double hi, int ticks, bool sticky = false);
    // The rule of a range that stays: [lo, hi] lies inside the axis's range
    // and fills at least 60 % of it.
    static bool inside(const QValueAxis* axis, double lo, double hi);
    static bool fills(const QValueAxis* axis, double lo, double hi);
    QScatterSeries* addPoints(const QColor& color, qreal size);
    // Sets the chart's title when it changes: QChart::setTitle() lays the
    // whole chart out again (axes, labels) even for the same text, which was
    // a fifth of a keystroke's repaint.
    void setTitle(const QString& title);
    void applyFonts();

private:
    void placeLegend();
    void scheduleLegend();

    ChartLegend* legend_;
    bool legendPending_ = false;
    QValueAxis* axisX_;
    QValueAxis* axisY_;
};

} // namespace crashspeed::ui
