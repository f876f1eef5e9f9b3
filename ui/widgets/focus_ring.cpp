#include "widgets/focus_ring.h"

#include <QApplication>
#include <QEvent>
#include <QPainter>
#include <QPainterPath>

namespace crashspeed::ui {

FocusRing::FocusRing(QWidget* area) : QWidget(area), area_(area) {
    setObjectName(QStringLiteral("focus-ring"));
    setAttribute(Qt::WA_TransparentForMouseEvents);
    setAttribute(Qt::WA_NoSystemBackground);
    setFocusPolicy(Qt::NoFocus);
    hide();
    connect(qApp, &QApplication::focusChanged, this, [this](QWidget*, QWidget* now) { follow(now); });
}

int FocusRing::thickness() { return 2; }

void FocusRing::follow(QWidget* focused) {
    QWidget* inside = focused != nullptr && area_->isAncestorOf(focused) ? focused : nullptr;
    if (inside == target_) {
        return;
    }
    if (QWidget* old = target_.data()) {
        old->removeEventFilter(this);
    }
    target_ = inside;
    if (inside == nullptr) {
        hide();
        return;
    }
    inside->installEventFilter(this);
    place();
}

void FocusRing::place() {
    QWidget* target = target_.data();
    if (target == nullptr || !target->isVisible()) {
        hide();
        return;
    }
    const int t = thickness();
    const QRect r(target->mapTo(area_, QPoint(0, 0)), target->size());
    setGeometry(r.adjusted(-t, -t, t, t));
    raise();
    show();
    update();
}

bool FocusRing::eventFilter(QObject* watched, QEvent* event) {
    if (watched == target_) {
        switch (event->type()) {
        case QEvent::Move:
        case QEvent::Resize:
        case QEvent::Show:
        case QEvent::Hide:
            place();
            break;
        default:
            break;
        }
    }
    return QWidget::eventFilter(watched, event);
}

void FocusRing::paintEvent(QPaintEvent*) {
    QPainter painter(this);
    painter.setRenderHint(QPainter::Antialiasing);
    const qreal t = thickness();
    painter.setPen(QPen(palette().color(QPalette::Active, QPalette::Highlight), t));
    painter.setBrush(Qt::NoBrush);
    painter.drawRoundedRect(QRectF(rect()).adjusted(t / 2, t / 2, -t / 2, -t / 2), 3, 3);
}

} // namespace crashspeed::ui
