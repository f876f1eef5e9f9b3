#include "shell/zoom.h"

#include <QApplication>

#include <algorithm>
#include <array>
#include <cmath>

namespace crashspeed::ui {
namespace {

constexpr std::array kSteps{0.8, 0.9, 1.0, 1.15, 1.3, 1.5, 1.75, 2.0, 2.5, 3.0};

} // namespace

Zoom::Zoom(QObject* parent) : QObject(parent), base_(QApplication::font()) {}

double Zoom::minimum() { return kSteps.front(); }
double Zoom::maximum() { return kSteps.back(); }

void Zoom::setFactor(double factor) {
    if (!std::isfinite(factor)) {
        factor = 1.0;
    }
    factor = std::clamp(factor, minimum(), maximum());
    if (std::abs(factor - factor_) < 1e-9) {
        return;
    }
    factor_ = factor;
    QFont font = base_;
    if (base_.pointSizeF() > 0) {
        font.setPointSizeF(base_.pointSizeF() * factor);
    } else {
        font.setPixelSize(std::max(6, static_cast<int>(std::lround(base_.pixelSize() * factor))));
    }
    QApplication::setFont(font);
    emit changed(factor_);
}

void Zoom::zoomIn() {
    const auto next = std::upper_bound(kSteps.begin(), kSteps.end(), factor_ + 1e-9);
    setFactor(next == kSteps.end() ? kSteps.back() : *next);
}

void Zoom::zoomOut() {
    const auto next = std::lower_bound(kSteps.begin(), kSteps.end(), factor_ - 1e-9);
    setFactor(next == kSteps.begin() ? kSteps.front() : *(next - 1));
}

} // namespace crashspeed::ui
