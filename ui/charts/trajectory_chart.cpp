#include "charts/trajectory_chart.h"

#include <QScopedValueRollback>

#include "charts/chart_style.h"
#include "models/number_format.h"

#include <QChart>
#include <QLineSeries>
#include <QScatterSeries>
#include <QValueAxis>

#include <algorithm>
#include <cmath>

namespace crashspeed::ui {
namespace {

// Ticks at whole multiples of a 1-2-5 step, anchored at 0: the to-scale
// ranges start anywhere, and ticks counted from the range's start gave
// labels such as "-0.0". The step is never finer than the labels show.
void setTicks(QValueAxis* axis, double span, double finest) {
    double step = finest;
    if (span > 0 && std::isfinite(span)) {
        const double raw = span / 5;
        const double decade = std::pow(10.0, std::floor(std::log10(raw)));
        const double f = raw / decade;
        step = std::max(finest, (f < 1.5 ? 1.0 : f < 3.5 ? 2.0 : f < 7.5 ? 5.0 : 10.0) * decade);
    }
    axis->setTickType(QValueAxis::TicksDynamic);
    axis->setTickAnchor(0);
    axis->setTickInterval(step);
}

} // namespace

TrajectoryChart::TrajectoryChart(QWidget* parent) : ChartCanvas(parent) {
    setObjectName(QStringLiteral("chart-trajectory"));
    road_ = addLine(chartstyle::kGrey, 3.0);
    contact_ = addLine(chartstyle::kOrange, 3.0);
    flight_ = addLine(chartstyle::kBlue, 2.5);
    slide_ = addLine(chartstyle::kBluishGreen, 4.0);
    marks_ = addPoints(chartstyle::current(), 8);
    axisX()->setLabelFormat(QStringLiteral("%.0f"));
    axisY()->setLabelFormat(QStringLiteral("%.1f"));
    connect(chart(), &QChart::plotAreaChanged, this, [this] { fitToScale(); });
    retranslate();
}

void TrajectoryChart::setTrajectory(const Trajectory& trajectory) {
    trajectory_ = trajectory;
    if (!trajectory.valid) {
        for (QLineSeries* s : {road_, contact_, flight_, slide_}) {
            s->clear();
        }
        marks_->clear();
    } else {
        road_->replace(trajectory.road);
        contact_->replace(trajectory.contact);
        flight_->replace(trajectory.flight);
        slide_->replace(trajectory.slide);
        QList<QPointF> marks;
        if (!trajectory.flight.isEmpty()) {
            marks << trajectory.flight.constFirst() << trajectory.flight.constLast();
        }
        if (!trajectory.slide.isEmpty()) {
            marks << trajectory.slide.constLast();
        }
        marks_->replace(marks);
    }
    retranslate();
    fitToScale();
}

void TrajectoryChart::resizeEvent(QResizeEvent* event) {
    ChartCanvas::resizeEvent(event);
    fitToScale();
}

// Equal metres per pixel on both axes, so that the grade and the launch
// angle are seen as they are.
void TrajectoryChart::fitToScale() {
    // New ranges change the axis labels' widths, hence the plot area, whose
    // plotAreaChanged calls this again: without the guard the two sizes can
    // alternate for ever (a stack overflow, seen with the zh_CN texts).
    if (fitting_) {
        return;
    }
    const QScopedValueRollback<bool> guard(fitting_, true);
    if (!trajectory_.valid) {
        axisX()->setRange(0, 20);
        axisY()->setRange(-1, 3);
        setTicks(axisX(), 20, 1.0);
        setTicks(axisY(), 4, 0.1);
        return;
    }
    double xMin = 0, xMax = 0, yMin = 0, yMax = 0;
    bool first = true;
    for (const auto* list : {&trajectory_.road, &trajectory_.contact, &trajectory_.flight, &trajectory_.slide}) {
        for (const QPointF& p : *list) {
            xMin = first ? p.x() : std::min(xMin, p.x());
            xMax = first ? p.x() : std::max(xMax, p.x());
            yMin = first ? p.y() : std::min(yMin, p.y());
            yMax = first ? p.y() : std::max(yMax, p.y());
            first = false;
        }
    }
    yMax += 0.5;
    yMin -= 0.5;
    const QRectF plot = chart()->plotArea();
    if (plot.width() < 10 || plot.height() < 10) {
        axisX()->setRange(xMin, xMax);
        axisY()->setRange(yMin, yMax);
        setTicks(axisX(), xMax - xMin, 1.0);
        setTicks(axisY(), yMax - yMin, 0.1);
        return;
    }
    // The same plot area and a throw that still fills most of the axes in
    // its limiting direction: the axes stay (a digit typed and erased does
    // not make the whole chart lay itself out again).
    if (plot == fittedPlot_ && inside(axisX(), xMin, xMax) && inside(axisY(), yMin, yMax) &&
        (fills(axisX(), xMin, xMax) || fills(axisY(), yMin, yMax))) {
        return;
    }
    fittedPlot_ = plot;
    const double perPixel = std::max((xMax - xMin) / plot.width(), (yMax - yMin) / plot.height());
    const double xMid = (xMin + xMax) / 2;
    const double yMid = (yMin + yMax) / 2;
    const double halfW = perPixel * plot.width() / 2;
    const double halfH = perPixel * plot.height() / 2;
    axisX()->setRange(xMid - halfW, xMid + halfW);
    axisY()->setRange(yMid - halfH, yMid + halfH);
    setTicks(axisX(), 2 * halfW, 1.0);   // labels "%.0f"
    setTicks(axisY(), 2 * halfH, 0.1);   // labels "%.1f"
}

void TrajectoryChart::retranslate() {
    setTitle(tr("Pedestrian throw on the graded road (to scale), Batista (2008) Fig. 1"));
    axisX()->setTitleText(tr("horizontal distance from first contact (m)"));
    axisY()->setTitleText(tr("height (m)"));
    road_->setName(tr("road"));
    marks_->setName(tr("launch, first ground impact, rest"));
    if (trajectory_.valid) {
        // Eqs. (1), (15), (18): the symbols as the paper writes them.
        //: %1 is the symbol s0 (with its subscript), %2 the distance.
        contact_->setName(tr("contact %1 = %2 m").arg(chartstyle::symbolHtml("s_{0}"), formatResult(trajectory_.s0, "m")));
        //: %1 is the symbol s1 (with its subscript), %2 the distance.
        flight_->setName(tr("flight %1 = %2 m").arg(chartstyle::symbolHtml("s_{1}"), formatResult(trajectory_.s1, "m")));
        //: %1 is the symbol s2 (with its subscript), %2 the distance.
        slide_->setName(tr("slide %1 = %2 m").arg(chartstyle::symbolHtml("s_{2}"), formatResult(trajectory_.s2, "m")));
    } else {
        contact_->setName(tr("contact"));
        flight_->setName(tr("flight"));
        slide_->setName(tr("slide"));
    }
}

} // namespace crashspeed::ui
