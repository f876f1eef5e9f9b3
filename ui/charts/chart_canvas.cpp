#include "charts/chart_canvas.h"

#include "charts/chart_legend.h"

#include <QChart>
#include <QEvent>
#include <QGraphicsItem>
#include <QLegendMarker>
#include <QLineSeries>
#include <QScatterSeries>
#include <QTimer>
#include <QValueAxis>

#include <algorithm>
#include <cmath>

namespace crashspeed::ui {

namespace {

// The "nice number" of Heckbert's graph labelling (Graphics Gems, 1990):
// 1, 2, 5 or 10 × 10ⁿ, the next above x (up) or the nearest (!up).
double niceNumber(double x, bool up) {
    const double power = std::pow(10.0, std::floor(std::log10(x)));
    const double f = x / power;
    double nice = 10;
    if (up) {
        nice = f <= 1 ? 1 : f <= 2 ? 2 : f <= 5 ? 5 : 10;
    } else {
        nice = f < 1.5 ? 1 : f < 3 ? 2 : f < 7 ? 5 : 10;
    }
    return nice * power;
}

} // namespace

bool ChartCanvas::inside(const QValueAxis* axis, double lo, double hi) { return lo >= axis->min() && hi <= axis->max(); }

bool ChartCanvas::fills(const QValueAxis* axis, double lo, double hi) {
    return hi - lo >= 0.6 * (axis->max() - axis->min());
}

void ChartCanvas::setNiceRange(QValueAxis* axis, double lo, double hi, int ticks, bool sticky) {
    if (!(hi > lo)) {  // a single value: a small interval around it
        const double pad = std::max(std::abs(lo) * 0.01, 1e-6);
        lo -= pad;
        hi += pad;
    }
    static const char* const kNice = "crashspeed-nice-range";
    if (sticky && axis->property(kNice).toBool() && inside(axis, lo, hi) && fills(axis, lo, hi)) {
        return;
    }
    axis->setProperty(kNice, true);
    double min = lo;
    double max = hi;
    int count = ticks;
    if (hi > lo && std::isfinite(hi - lo) && ticks > 1) {
        const double step = niceNumber(niceNumber(hi - lo, true) / (ticks - 1), false);
        const double first = std::floor(lo / step);
        const double last = std::ceil(hi / step);
        min = first * step;
        max = last * step;
        count = static_cast<int>(last - first) + 1;
    }
    if (axis->tickCount() != count) {
        axis->setTickCount(count);
    }
    if (axis->min() != min || axis->max() != max) {
        axis->setRange(min, max);
    }
}

ChartCanvas::ChartCanvas(QWidget* parent)
    : Retranslating(new QChart, parent), legend_(new ChartLegend(this)), axisX_(new QValueAxis), axisY_(new QValueAxis) {
    setRenderHint(QPainter::Antialiasing);
    chart()->setAnimationOptions(QChart::NoAnimation);
    // Qt Charts' legend is not shown but stays "visible" (detached, fully
    // transparent, taking no room): the charts hide an entry through its
    // marker, and a hidden legend's markers all read as hidden.
    chart()->legend()->detachFromChart();
    chart()->legend()->setGeometry(QRectF(0, 0, 1, 1));
    chart()->legend()->setOpacity(0);
    chart()->setMargins(QMargins(4, 4, 4, 4));
    chart()->addAxis(axisX_, Qt::AlignBottom);
    chart()->addAxis(axisY_, Qt::AlignLeft);
    axisX_->setTickCount(7);
    axisY_->setTickCount(6);
    applyFonts();
}

QSize ChartCanvas::sizeHint() const { return {fontMetrics().height() * 28, fontMetrics().height() * 20}; }
QSize ChartCanvas::minimumSizeHint() const { return {fontMetrics().height() * 14, fontMetrics().height() * 11}; }

QList<QAbstractSeries*> ChartCanvas::allSeries() const { return chart()->series(); }

void ChartCanvas::refreshLegend() {
    legendPending_ = false;
    legend_->setEntries(ChartLegend::entriesOf(*chart()));
    placeLegend();
}

void ChartCanvas::scheduleLegend() {
    if (!legendPending_) {
        legendPending_ = true;
        QTimer::singleShot(0, this, &ChartCanvas::refreshLegend);
    }
}

// The legend below the viewport, in the bottom margin it needs.
void ChartCanvas::placeLegend() {
    const int pad = fontMetrics().height() / 4;
    const int width = std::max(1, this->width() - 2 * pad);
    const int height = legend_->layOut(width);
    const int margin = height > 0 ? height + pad : 0;
    if (viewportMargins().bottom() != margin) {
        setViewportMargins(0, 0, 0, margin);
    }
    legend_->setGeometry(pad, this->height() - margin, width, height);
    legend_->setVisible(height > 0);
}

void ChartCanvas::resizeEvent(QResizeEvent* event) {
    placeLegend();
    QChartView::resizeEvent(event);
    // QChartView sizes the chart to the whole widget; it gets the viewport,
    // above the legend's margin.
    chart()->resize(viewport()->size());
    setSceneRect(chart()->geometry());
}

void ChartCanvas::paintEvent(QPaintEvent* event) {
    QChartView::paintEvent(event);
    // The series' names and markers change with the data: the legend
    // follows after the paint (not inside it: it changes the viewport).
    if (!legendPending_ && ChartLegend::entriesOf(*chart()) != legend_->entries()) {
        scheduleLegend();
    }
    // From the next paint on, the series' items keep their pixels until they
    // change: the moving current point then repaints without stroking every
    // curve again (a factor chart's repaint 3.1 -> 1.2 ms). Not for the
    // first frame, which would only pay for the pixmaps. Only the series'
    // items (Qt Charts' own item type, at its series z-value 4): its axis
    // labels and titles do not tell a cache when they change, and were left
    // blank.
    constexpr qreal kSeriesZ = 4;
    for (QGraphicsItem* item : scene()->items()) {
        if (item->type() == QGraphicsItem::UserType && item->zValue() == kSeriesZ &&
            item->cacheMode() == QGraphicsItem::NoCache) {
            item->setCacheMode(QGraphicsItem::DeviceCoordinateCache);
        }
    }
}

void ChartCanvas::changeEvent(QEvent* event) {
    if (event->type() == QEvent::FontChange) {
        applyFonts();
        legend_->setEntries({});  // measured in the old font
        scheduleLegend();
    }
    Retranslating::changeEvent(event);
}

void ChartCanvas::applyFonts() {
    const QFont base = font();
    QFont title = base;
    title.setBold(true);
    chart()->setTitleFont(title);
    QFont small = base;
    small.setPointSizeF(base.pointSizeF() * 0.9);
    for (QValueAxis* axis : {axisX_, axisY_}) {
        axis->setLabelsFont(small);
        axis->setTitleFont(base);
    }
}

QLineSeries* ChartCanvas::addLine(const QColor& color, qreal width, Qt::PenStyle style) {
    auto* series = new QLineSeries;
    QPen pen(color, width, style);
    pen.setCapStyle(Qt::RoundCap);
    series->setPen(pen);
    chart()->addSeries(series);
    series->attachAxis(axisX_);
    series->attachAxis(axisY_);
    return series;
}

void ChartCanvas::setTitle(const QString& title) {
    if (chart()->title() != title) {
        chart()->setTitle(title);
    }
}

QScatterSeries* ChartCanvas::addPoints(const QColor& color, qreal size) {
    auto* series = new QScatterSeries;
    series->setColor(color);
    series->setBorderColor(color.darker(140));
    series->setMarkerSize(size);
    chart()->addSeries(series);
    series->attachAxis(axisX_);
    series->attachAxis(axisY_);
    return series;
}

} // namespace crashspeed::ui
