// A visible focus ring (issue #15: "the focus ring is barely visible"): a
// 2 px rounded frame in the palette's highlight colour around whichever
// widget inside `area` has the keyboard focus, drawn over the area by a
// widget that takes no mouse events. Works alike for fields, choices and
// tool buttons, without a style sheet (which would take over the fields'
// drawing and their invalid-state palette).
#pragma once

#include <QPointer>
#include <QWidget>

namespace crashspeed::ui {

class FocusRing : public QWidget {
    Q_OBJECT

public:
    // A child of `area`, shown while the focus is on a widget inside it.
    explicit FocusRing(QWidget* area);

    QWidget* target() const { return target_; }
    static int thickness();

protected:
    void paintEvent(QPaintEvent* event) override;
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    void follow(QWidget* focused);
    void place();

    QWidget* area_;
    QPointer<QWidget> target_;
};

} // namespace crashspeed::ui
