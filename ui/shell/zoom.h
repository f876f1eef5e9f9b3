// The presentation zoom (View ▸ Zoom, Ctrl+Plus / Ctrl+Minus / Ctrl+0):
// scales the application font, and with it text, fields and charts, for a
// projector.
#pragma once

#include <QFont>
#include <QObject>

namespace crashspeed::ui {

class Zoom : public QObject {
    Q_OBJECT

public:
    explicit Zoom(QObject* parent = nullptr);

    double factor() const { return factor_; }
    static double minimum();
    static double maximum();
    // Clamps to [minimum, maximum]; applies the scaled font to the application.
    void setFactor(double factor);
    void zoomIn();
    void zoomOut();
    void reset() { setFactor(1.0); }

signals:
    void changed(double factor);

private:
    QFont base_;
    double factor_ = 1.0;
};

} // namespace crashspeed::ui
