// A small bar that draws the min–max band of a result around its nominal value.
#pragma once

#include <QWidget>

#include <optional>

namespace crashspeed::ui {

class BandBar : public QWidget {
    Q_OBJECT

public:
    explicit BandBar(QWidget* parent = nullptr);

    // Shows nothing when band is absent or the nominal value is missing.
    void setBand(std::optional<double> nominal, std::optional<double> min, std::optional<double> max);
    bool hasBand() const { return min_.has_value(); }
    double bandMin() const { return min_.value_or(0); }
    double bandMax() const { return max_.value_or(0); }

    QSize sizeHint() const override;
    QSize minimumSizeHint() const override;

protected:
    void paintEvent(QPaintEvent* event) override;

private:
    std::optional<double> nominal_, min_, max_;
};

} // namespace crashspeed::ui
