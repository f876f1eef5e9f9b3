#include "chart_canvas.h"

#include <QChart>
#include <QEvent>
#include <QLegendMarker>
#include <QLineSeries>
#include <QScatterSeries>
#include <QValueAxis>

namespace crashspeed::ui {

ChartCanvas::ChartCanvas(QWidget* parent)
    : QChartView(new QChart, parent), axisX_(new QValueAxis), axisY_(new QValueAxis) {
    setRenderHint(QPainter::Antialiasing);
    chart()->setAnimationOptions(QChart::NoAnimation);
    chart()->legend()->setAlignment(Qt::AlignBottom);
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

void ChartCanvas::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) {
        retranslate();
    } else if (event->type() == QEvent::FontChange) {
        applyFonts();
    }
    QChartView::changeEvent(event);
}

void ChartCanvas::applyFonts() {
    const QFont base = font();
    QFont title = base;
    title.setBold(true);
    chart()->setTitleFont(title);
    chart()->legend()->setFont(base);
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
