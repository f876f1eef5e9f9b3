// What the report shows, computed before its HTML is written (report_builder.h).
#include "report/report_builder.h"

#include "registry.h"

#include <QBuffer>
#include <QImageReader>

namespace crashspeed::report::detail {

bool Builder::cancelled() const { return progress != nullptr && progress->cancelled(); }

bool Builder::evaluate(bool withCharts) {
    outcomes.reserve(c.calculations.size());
    for (std::size_t i = 0; i < c.calculations.size(); ++i) {
        if (cancelled()) {
            return false;
        }
        outcomes.push_back(casefile::evaluateInCase(c, static_cast<int>(i)));
        const casefile::CalculationOutcome& outcome = outcomes.back();
        derivations.emplace_back();
        if (outcome.ok()) {
            std::vector<double> nominal;
            for (const InputValue& v : outcome.values) {
                nominal.push_back(v.value);
            }
            derivations.back() = derive(*outcome.form, nominal);
        }
        if (progress != nullptr) {
            progress->step(kCalculationUnits);
        }
        if (withCharts) {
            charts.push_back(chartData(outcomes.back()));
            if (progress != nullptr) {
                progress->step(kChartUnits);
            }
        }
    }
    return !cancelled();
}

namespace {

// The statistics of the chain's last calculation alone, from the chain's run.
std::optional<MonteCarloResult> ownStatistics(const casefile::Case& c, const std::optional<casefile::ChainUncertainty>& chain) {
    if (!chain) {
        return std::nullopt;
    }
    MonteCarloResult own = chain->result;
    own.outputs.clear();
    const std::size_t last = chain->calculations.size() - 1;
    const auto& calc = c.calculations[static_cast<std::size_t>(chain->calculations[last])];
    const FormSpec* form = findForm(calc.formId.toStdString());
    for (std::size_t o = 0; form != nullptr && !chain->result.outputs.empty() && o < form->outputs.size(); ++o) {
        own.outputs.push_back(chain->output(c, last, o));
    }
    return own;
}

} // namespace

bool Builder::runUncertainty() {
    for (std::size_t i = 0; i < c.calculations.size(); ++i) {
        if (cancelled()) {
            return false;
        }
        const double units = monteCarloUnits(c.calculations[i]);
        std::function<bool(double)> report;
        if (progress != nullptr) {
            report = [this, units](double f) { return progress->part(units, f); };
        }
        chainMc.emplace_back();
        if (casefile::upstreamOf(c, static_cast<int>(i)).size() > 1) {
            // One run through the chain gives every output of the chain; this
            // calculation's own are the last calculation's of it.
            chainMc.back() = casefile::runChainUncertainty(c, static_cast<int>(i), 0, report);
            mc.push_back(ownStatistics(c, chainMc.back()));
        } else {
            mc.push_back(casefile::runUncertainty(c, static_cast<int>(i), 0, report));
        }
        if ((mc.back() && mc.back()->cancelled) || cancelled()) {
            return false;
        }
        if (progress != nullptr) {
            progress->step(units);
        }
        const auto& r = mc.back();
        int k = -1;
        if (r && !r->error && outcomes[i].form != nullptr) {
            k = distributionOutput(*outcomes[i].form, *r);
        }
        mcCharts.push_back(k);
    }
    return true;
}

void Builder::readImageSizes() {
    for (const auto& a : c.attachments) {
        QSize size;
        if (a.mimeType.startsWith(QLatin1String("image/"))) {
            QBuffer buffer;
            buffer.setData(a.data);
            buffer.open(QIODevice::ReadOnly);
            QImageReader reader(&buffer);
            if (reader.canRead()) {
                size = reader.size();
            }
        }
        imageSizes.push_back(size.isValid() && !size.isEmpty() ? size : QSize());
    }
}

QImage Builder::image(const QString& name, QSize pixels) const {
    const QString prefix = QStringLiteral("report://");
    if (!name.startsWith(prefix)) {
        return {};
    }
    const QStringList parts = name.mid(prefix.size()).split(QLatin1Char('/'));
    bool ok = false;
    const qsizetype i = parts.size() == 2 ? parts[1].toLongLong(&ok) : -1;
    if (!ok || i < 0) {
        return {};
    }
    const auto at = static_cast<std::size_t>(i);
    if (parts[0] == QLatin1String("attachment") && at < c.attachments.size()) {
        QBuffer buffer;
        buffer.setData(c.attachments[at].data);
        buffer.open(QIODevice::ReadOnly);
        QImageReader reader(&buffer);
        const QSize full = reader.size();
        // Decoded once, at the size printed (never larger than the image).
        if (full.isValid() && (pixels.width() < full.width() || pixels.height() < full.height())) {
            reader.setScaledSize(full.scaled(pixels, Qt::KeepAspectRatio));
        }
        return reader.read();
    }
    if (parts[0] == QLatin1String("chart") && at < charts.size() && charts[at].valid()) {
        return drawChart(charts[at], *outcomes[at].form, lang, kChartPixels);
    }
    if (parts[0] == QLatin1String("mc") && at < mcCharts.size() && mcCharts[at] >= 0 && mc[at]) {
        const FormSpec& form = *outcomes[at].form;
        const auto k = static_cast<std::size_t>(mcCharts[at]);
        const OutputStatistics& st = *mc[at]->outputs[k];
        return drawDistribution(st, form.outputs[k], percentileMarks(c.calculations[at].uncertainty->percentiles, st), lang,
                                kDistributionPixels);
    }
    return {};
}

std::vector<std::pair<double, double>> Builder::percentileMarks(const std::vector<double>& percents, const OutputStatistics& st) {
    std::vector<std::pair<double, double>> all, main;
    for (std::size_t k = 0; k < percents.size() && k < st.percentiles.size(); ++k) {
        all.emplace_back(percents[k], st.percentiles[k]);
        if (percents[k] == 5 || percents[k] == 50 || percents[k] == 95) {
            main.emplace_back(percents[k], st.percentiles[k]);
        }
    }
    return main.size() == 3 ? main : all;
}

} // namespace crashspeed::report::detail
