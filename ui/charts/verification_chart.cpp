#include "charts/verification_chart.h"

#include "charts/chart_style.h"
#include "models/core_text.h"
#include "verification.h"

#include <QChart>
#include <QLegend>
#include <QLegendMarker>
#include <QLineSeries>
#include <QScatterSeries>
#include <QValueAxis>

#include <algorithm>
#include <cmath>

namespace crashspeed::ui {
namespace {


} // namespace

VerificationChart::VerificationChart(QWidget* parent) : ChartCanvas(parent) {
    setObjectName(QStringLiteral("chart-verification"));
    equal_ = addLine(chartstyle::kBlack, 1.5);
    upper_ = addLine(chartstyle::kGrey, 1.2, Qt::DashLine);
    lower_ = addLine(chartstyle::kGrey, 1.2, Qt::DashLine);
    const auto& tables = paperTables();
    for (std::size_t t = 0; t < tables.size(); ++t) {
        points_.append(addPoints(chartstyle::kSeries[t % chartstyle::kSeries.size()], 10));
    }
    axisX()->setLabelFormat(QStringLiteral("%.0f"));
    axisY()->setLabelFormat(QStringLiteral("%.0f"));
    rebuild();
}

void VerificationChart::rebuild() {
    for (QLineSeries* s : ranges_) {
        chart()->removeSeries(s);
        delete s;
    }
    ranges_.clear();
    double top = 0;
    const auto& tables = paperTables();
    for (std::size_t t = 0; t < tables.size() && t < static_cast<std::size_t>(points_.size()); ++t) {
        QList<QPointF> pts;
        for (const auto& row : tables[t].rows) {
            const ComputedRow c = computePaperRow(tables[t], row);
            if (!c.mean) {
                continue;
            }
            pts.append({row.reference, *c.mean});
            top = std::max({top, row.reference, *c.mean});
            // The computed bounds (v_C0 min … max) as a vertical bar.
            std::vector<double> speeds;
            for (std::size_t k = 0; k < c.values.size(); ++k) {
                if (c.values[k] && tables[t].columns[k].output.rfind("vc0", 0) == 0) {
                    speeds.push_back(*c.values[k]);
                }
            }
            if (speeds.size() > 1) {
                const auto [lo, hi] = std::minmax_element(speeds.begin(), speeds.end());
                QLineSeries* bar = addLine(chartstyle::kSeries[t % chartstyle::kSeries.size()], 2.0);
                bar->replace({{row.reference, *lo}, {row.reference, *hi}});
                ranges_.append(bar);
                top = std::max(top, *hi);
            }
        }
        points_[static_cast<int>(t)]->replace(pts);
    }
    const double axisTop = std::ceil(top * 1.02 / 20) * 20;
    equal_->replace({{0, 0}, {axisTop, axisTop}});
    upper_->replace({{0, 0}, {axisTop / (1 + kBand), axisTop}});
    lower_->replace({{0, 0}, {axisTop, axisTop * (1 - kBand)}});
    axisX()->setRange(0, axisTop);
    axisY()->setRange(0, axisTop);
    axisX()->setTickCount(static_cast<int>(axisTop / 20) + 1);  // labels that stay apart at 200 %
    axisY()->setTickCount(static_cast<int>(axisTop / 20) + 1);
    retranslate();
}

void VerificationChart::retranslate() {
    setTitle(tr("Computed against measured or simulated impact speed, Batista (2008) Tables 1, 2, 6, 7, 8"));
    axisX()->setTitleText(tr("measured or simulated impact speed (km/h)"));
    //: %1 is the symbol v_C0 with its subscript.
    axisY()->setTitleText(tr("computed %1 (km/h)").arg(chartstyle::symbolHtml("v_{C0}")));
    equal_->setName(tr("computed = reference"));
    upper_->setName(tr("±15 %"));
    lower_->setName(QString());
    const auto& tables = paperTables();
    for (int t = 0; t < points_.size(); ++t) {
        QString caption = coreText(tables[static_cast<std::size_t>(t)].caption);
        points_[t]->setName(caption.section(QStringLiteral(" – "), 0, 0));
    }
    const auto markers = chart()->legend()->markers();
    for (auto* marker : markers) {
        auto* line = qobject_cast<QLineSeries*>(marker->series());
        marker->setVisible(!(line != nullptr && (ranges_.contains(line) || line == lower_)));
    }
}

} // namespace crashspeed::ui
