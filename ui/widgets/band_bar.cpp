#include "widgets/band_bar.h"

#include <QPainter>

#include <algorithm>
#include <cmath>

namespace crashspeed::ui {

BandBar::BandBar(QWidget* parent) : QWidget(parent) {
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
}

void BandBar::setBand(std::optional<double> nominal, std::optional<double> min, std::optional<double> max) {
    const bool usable = nominal && min && max && std::isfinite(*nominal) && std::isfinite(*min) &&
                        std::isfinite(*max);
    if (!usable) {
        nominal = min = max = std::nullopt;
    }
    if (nominal == nominal_ && min == min_ && max == max_) {
        return;
    }
    nominal_ = nominal;
    min_ = min;
    max_ = max;
    update();
}

QSize BandBar::sizeHint() const { return {fontMetrics().height() * 6, fontMetrics().height()}; }
QSize BandBar::minimumSizeHint() const { return {fontMetrics().height() * 3, fontMetrics().height()}; }

void BandBar::paintEvent(QPaintEvent*) {
    if (!min_ || !max_ || !nominal_) {
        return;
    }
    QPainter painter(this);
    painter.setRenderHint(QPainter::Antialiasing);
    // The scale is symmetric about the nominal value, so that an asymmetric
    // band is seen as such; it leaves a margin of a fifth on each side.
    const double reach = std::max({std::abs(*min_ - *nominal_), std::abs(*max_ - *nominal_),
                                   1e-12 * std::max(1.0, std::abs(*nominal_))});
    const double lo = *nominal_ - 1.25 * reach;
    const double hi = *nominal_ + 1.25 * reach;
    const QRectF area = QRectF(rect()).adjusted(2, 3, -2, -3);
    auto x = [&](double v) { return area.left() + (v - lo) / (hi - lo) * area.width(); };
    painter.setPen(QPen(palette().color(QPalette::Mid), 1));
    painter.drawLine(QPointF(area.left(), area.center().y()), QPointF(area.right(), area.center().y()));
    const QRectF bar(QPointF(x(*min_), area.top()), QPointF(x(*max_), area.bottom()));
    painter.setPen(QPen(QColor(0x15, 0x65, 0xc0), 1));
    painter.setBrush(QColor(0x90, 0xca, 0xf9));
    painter.drawRect(bar.width() < 2 ? bar.adjusted(-1, 0, 1, 0) : bar);
    painter.setPen(QPen(QColor(0x0d, 0x47, 0xa1), 2));
    painter.drawLine(QPointF(x(*nominal_), area.top() - 2), QPointF(x(*nominal_), area.bottom() + 2));
}

} // namespace crashspeed::ui
