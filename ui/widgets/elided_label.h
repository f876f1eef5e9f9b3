// One line of plain text that gives way: it asks for its whole width but
// takes what the layout leaves, eliding the end ("measured: tape, 3 rea…"),
// with the whole text in its tooltip and accessible name. For a sheet's
// bases, whose rows must keep one line's height whatever is recorded.
#pragma once

#include <QWidget>

namespace crashspeed::ui {

class ElidedLabel : public QWidget {
    Q_OBJECT

public:
    explicit ElidedLabel(QWidget* parent = nullptr);

    void setText(const QString& text);
    QString text() const { return text_; }
    // What is painted at the current width.
    QString shownText() const;
    bool isElided() const { return shownText() != text_; }
    void setTextColor(const QColor& color);

    QSize sizeHint() const override;
    QSize minimumSizeHint() const override;

protected:
    void paintEvent(QPaintEvent* event) override;
    void changeEvent(QEvent* event) override;

private:
    QString text_;
};

} // namespace crashspeed::ui
