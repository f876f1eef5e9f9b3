#include "charts/factor_chart.h"

#include "charts/chart_series.h"

#include <QChart>
#include <QLegend>
#include <QLegendMarker>
#include <QLineSeries>
#include <QLocale>
#include <QScatterSeries>
#include <QValueAxis>

namespace crashspeed::ui {
namespace {

constexpr int kSamples = 121;
constexpr double kGradeMin = -30;  // % (roads stay within about ±30 %, paper §3.1)
constexpr double kGradeMax = 30;
constexpr double kAngleMax = 89;   // degrees
constexpr double kYMax = 2.5;

const QColor kFamily[] = {QColor(0x90, 0xa4, 0xae), QColor(0x4d, 0xb6, 0xac), QColor(0x81, 0xc7, 0x84),
                          QColor(0xff, 0xb7, 0x4d), QColor(0xba, 0x68, 0xc8), QColor(0x64, 0xb5, 0xf6)};

} // namespace

FactorChart::FactorChart(Kind kind, QWidget* parent) : ChartCanvas(parent), kind_(kind) {
    setObjectName(kind == Kind::grade ? QStringLiteral("chart-grade-factor") : QStringLiteral("chart-angle-factor"));
    const auto mus = frictionFamily();
    for (std::size_t k = 0; k < mus.size(); ++k) {
        QLineSeries* s = addLine(kFamily[k % std::size(kFamily)], 1.6);
        const Curve c = kind == Kind::grade ? gradeFactorCurve(mus[k], kGradeMin, kGradeMax, kSamples)
                                            : angleFactorCurve(mus[k], kAngleMax, kSamples);
        s->replace(clipped(c.points));
        family_.append(s);
    }
    current_ = addLine(QColor(0xc6, 0x28, 0x28), 3.0);
    if (kind == Kind::angle) {
        critical_ = addLine(QColor(0xc6, 0x28, 0x28), 1.5, Qt::DashLine);
    }
    point_ = addPoints(QColor(0xc6, 0x28, 0x28), 11);
    if (kind == Kind::grade) {
        axisX()->setRange(kGradeMin, kGradeMax);
        axisX()->setTickCount(7);
    } else {
        axisX()->setRange(0, 90);
        axisX()->setTickCount(10);
    }
    axisX()->setLabelFormat(QStringLiteral("%.0f"));
    axisY()->setRange(0, kYMax);
    axisY()->setTickCount(6);
    axisY()->setLabelFormat(QStringLiteral("%.1f"));
    retranslate();
}

QList<QPointF> FactorChart::clipped(const QList<QPointF>& points) const {
    QList<QPointF> out;
    out.reserve(points.size());
    for (const QPointF& p : points) {
        if (p.y() <= kYMax * 1.02 && p.y() >= 0) {
            out.append(p);
        }
    }
    return out;
}

void FactorChart::setCase(std::optional<double> mu, std::optional<double> x) {
    if (mu != mu_) {
        mu_ = mu;
        if (mu) {
            const Curve c = kind_ == Kind::grade ? gradeFactorCurve(*mu, kGradeMin, kGradeMax, kSamples)
                                                 : angleFactorCurve(*mu, kAngleMax, kSamples);
            current_->replace(clipped(c.points));
        } else {
            current_->clear();
        }
        if (critical_ != nullptr) {
            const auto theta = mu ? criticalAngleDeg(*mu) : std::nullopt;
            critical_->replace(theta ? QList<QPointF>{{*theta, 0.0}, {*theta, 1.0}} : QList<QPointF>{});
        }
        retranslate();
    }
    x_ = x;
    std::optional<double> y;
    if (mu && x) {
        y = kind_ == Kind::grade ? gradeFactorAt(*mu, *x) : angleFactorAt(*mu, *x);
    }
    point_->replace(y ? QList<QPointF>{{*x, *y}} : QList<QPointF>{});
}

void FactorChart::retranslate() {
    const QLocale locale;
    const auto mus = frictionFamily();
    for (int k = 0; k < family_.size(); ++k) {
        family_[k]->setName(tr("μ = %1").arg(locale.toString(mus[static_cast<std::size_t>(k)], 'f', 1)));
    }
    current_->setName(mu_ ? tr("current μ = %1").arg(locale.toString(*mu_, 'f', 3)) : tr("current μ"));
    point_->setName(tr("current case"));
    if (kind_ == Kind::grade) {
        setTitle(tr("Grade factor u_α(μ, p), eq. (26), Batista (2008) Fig. 4"));
        axisX()->setTitleText(tr("road grade p (%)"));
        axisY()->setTitleText(tr("u_α = v_P0(α, θ) / v_P0(0, θ)"));
    } else {
        setTitle(tr("Launch angle factor u_θ(μ, θ), eq. (28), Batista (2008) Fig. 5"));
        axisX()->setTitleText(tr("launch angle θ (°)"));
        axisY()->setTitleText(tr("u_θ = v_P0(α, θ) / v_P0(α, 0)"));
        const auto theta = mu_ ? criticalAngleDeg(*mu_) : std::nullopt;
        critical_->setName(theta ? tr("critical angle θ* = %1°").arg(locale.toString(*theta, 'f', 1))
                                 : tr("critical angle θ* (none for μ ≥ 1)"));
    }
}

} // namespace crashspeed::ui
