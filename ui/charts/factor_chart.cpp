#include "charts/factor_chart.h"

#include "charts/chart_series.h"
#include "charts/chart_style.h"

#include <QChart>
#include <QGraphicsSimpleTextItem>
#include <QLegend>
#include <QLegendMarker>
#include <QLineSeries>
#include <QLocale>
#include <QScatterSeries>
#include <QValueAxis>

#include <algorithm>
#include <vector>

namespace crashspeed::ui {
namespace {

constexpr int kSamples = 121;
constexpr double kGradeMin = -30;  // % (roads stay within about ±30 %, paper §3.1)
constexpr double kGradeMax = 30;
constexpr double kAngleMax = 89;   // degrees
constexpr double kYMax = 2.5;


} // namespace

FactorChart::FactorChart(Kind kind, QWidget* parent) : ChartCanvas(parent), kind_(kind) {
    setObjectName(kind == Kind::grade ? QStringLiteral("chart-grade-factor") : QStringLiteral("chart-angle-factor"));
    const auto mus = frictionFamily();
    for (std::size_t k = 0; k < mus.size(); ++k) {
        const QColor& color = chartstyle::kSeries[k % chartstyle::kSeries.size()];
        QLineSeries* s = addLine(color, 2.2);
        const Curve c = kind == Kind::grade ? gradeFactorCurve(mus[k], kGradeMin, kGradeMax, kSamples)
                                            : angleFactorCurve(mus[k], kAngleMax, kSamples);
        s->replace(clipped(c.points));
        family_.append(s);
        auto* label = new QGraphicsSimpleTextItem(chart());
        label->setBrush(color.darker(115));
        label->setZValue(10);  // above the series (Qt Charts draws them at 4)
        labels_.append(label);
    }
    // The current case after the family, hence on top of it.
    current_ = addLine(chartstyle::current(), 1.4, Qt::DashLine);
    if (kind == Kind::angle) {
        critical_ = addLine(chartstyle::kGrey, 1.4, Qt::DotLine);
    }
    point_ = addPoints(chartstyle::current(), 10);
    point_->setBorderColor(Qt::white);
    connect(chart(), &QChart::plotAreaChanged, this, [this] { placeLabels(); });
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

void FactorChart::placeLabels() {
    const QRectF plot = chart()->plotArea();
    struct Placed {
        QGraphicsSimpleTextItem* label;
        QPointF at;  // the curve's end, in chart coordinates
    };
    std::vector<Placed> placed;
    for (int k = 0; k < family_.size(); ++k) {
        QGraphicsSimpleTextItem* label = labels_[k];
        if (label->font() != font()) {
            label->setFont(font());  // follows the presentation zoom
        }
        const QList<QPointF> points = family_[k]->points();
        label->setVisible(!points.isEmpty() && plot.width() > 10);
        if (label->isVisible()) {
            placed.push_back({label, chart()->mapToPosition(points.constLast(), family_[k])});
        }
    }
    // Right-aligned at the end, centred on it vertically, inside the plot;
    // then, from the top down, each label at least its height below the last.
    std::sort(placed.begin(), placed.end(), [](const Placed& a, const Placed& b) { return a.at.y() < b.at.y(); });
    // Then, from the bottom up, none below the plot (nor over the one below).
    qreal nextTop = plot.top();
    for (const Placed& p : placed) {
        const QSizeF size = p.label->boundingRect().size();
        const qreal x = std::max(plot.left() + 2, std::min(p.at.x() - size.width() - 4, plot.right() - size.width() - 2));
        const qreal y = std::max(nextTop, p.at.y() - size.height() / 2);
        p.label->setPos(x, y);
        nextTop = y + size.height();
    }
    qreal nextBottom = plot.bottom();
    for (auto it = placed.rbegin(); it != placed.rend(); ++it) {
        const qreal height = it->label->boundingRect().height();
        const qreal y = std::min(it->label->y(), nextBottom - height);
        it->label->setY(y);
        nextBottom = y;
    }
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
    const QString mu = QStringLiteral("μ");
    for (int k = 0; k < family_.size(); ++k) {
        const QString value = locale.toString(mus[static_cast<std::size_t>(k)], 'f', 1);
        labels_[k]->setText(QStringLiteral("μ = %1").arg(value));
        family_[k]->setName(QStringLiteral("%1 = %2").arg(mu, value));
    }
    // The family is labelled on the curves: its legend entries are hidden.
    const auto markers = chart()->legend()->markers();
    for (QLegendMarker* marker : markers) {
        marker->setVisible(!family_.contains(qobject_cast<QLineSeries*>(marker->series())));
    }
    current_->setName(mu_ ? tr("current %1 = %2").arg(mu, locale.toString(*mu_, 'f', 3)) : tr("current %1").arg(mu));
    point_->setName(tr("current case"));
    const QString grade = chartstyle::symbolHtml(QStringLiteral("u_α"));
    const QString angle = chartstyle::symbolHtml(QStringLiteral("u_θ"));
    if (kind_ == Kind::grade) {
        //: %1 is the symbol u_α with its subscript.
        setTitle(tr("Grade factor %1(μ, p), eq. (26), Batista (2008) Fig. 4").arg(grade));
        axisX()->setTitleText(tr("road grade %1 (%)").arg(QStringLiteral("p")));
        axisY()->setTitleText(grade);
    } else {
        //: %1 is the symbol u_θ with its subscript.
        setTitle(tr("Launch angle factor %1(μ, θ), eq. (28), Batista (2008) Fig. 5").arg(angle));
        axisX()->setTitleText(tr("launch angle %1 (°)").arg(QStringLiteral("θ")));
        axisY()->setTitleText(angle);
        const QString star = chartstyle::symbolHtml(QStringLiteral("θ^{*}"));
        const auto theta = mu_ ? criticalAngleDeg(*mu_) : std::nullopt;
        critical_->setName(theta ? tr("critical angle %1 = %2°").arg(star, locale.toString(*theta, 'f', 1))
                                 : tr("critical angle %1 (none for μ ≥ 1)").arg(star));
    }
    placeLabels();
}

} // namespace crashspeed::ui
