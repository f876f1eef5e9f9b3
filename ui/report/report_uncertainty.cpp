// The Monte Carlo part of a calculation in the report: the kept set-up
// (distributions, correlations, N, seed), the statistics of every output and
// the distribution of the main one. A calculation that takes inputs from
// others runs through its chain (casefile::runChainUncertainty): each sample
// draws the uncertain inputs of every calculation of the chain once and
// pushes them through it, and the report gives the statistics of every
// output of the chain (issue #17).
#include "report/report_builder.h"

#include "report/report_labels.h"
#include "report/report_symbol.h"
#include "report/report_text.h"

#include "casefile/case_text.h"

#include <QLocale>

namespace crashspeed::report::detail {

using casefile::Language;

QString Builder::uncertainInputRows(std::size_t calc, bool numbered) const {
    const FormSpec& form = *outcomes[calc].form;
    QString rows;
    for (const auto& in : c.calculations[calc].uncertainty->inputs) {
        const InputSpec& spec = form.inputs[static_cast<std::size_t>(form.inputIndex(in.parameter.toStdString()))];
        QString kind, params;
        switch (in.kind) {
        case Distribution::Kind::Fixed: break;
        case Distribution::Kind::Uniform:
            kind = L("mc.uniform");
            params = L("mc.uniformParams").arg(number(in.a), number(in.b));
            break;
        case Distribution::Kind::Normal:
            kind = L("mc.normal");
            params = L("mc.normalParams").arg(number(in.a), number(in.b));
            break;
        case Distribution::Kind::Triangular:
            kind = L("mc.triangular");
            params = L("mc.triangularParams").arg(number(in.a), number(in.b), number(in.c));
            break;
        }
        rows += QStringLiteral("<tr>");
        if (numbered) {
            rows += QStringLiteral("<td>%1</td>").arg(calc + 1);
        }
        rows += QStringLiteral("<td>%1</td><td>%2</td><td>%3</td><td>%4</td><td>%5</td></tr>")
                    .arg(symbolHtml(spec), esc(casefile::coreText(spec.name, lang)), esc(kind), esc(params),
                         esc(casefile::unitText(spec.unit)));
    }
    return rows;
}

QString Builder::correlationsText(std::size_t calc) const {
    const FormSpec& form = *outcomes[calc].form;
    QStringList pairs;
    for (const auto& cor : c.calculations[calc].uncertainty->correlations) {
        const auto symbol = [&](const QString& id) {
            return symbolHtml(form.inputs[static_cast<std::size_t>(form.inputIndex(id.toStdString()))]);
        };
        pairs << QStringLiteral("r(%1, %2) = %3").arg(symbol(cor.first), symbol(cor.second), esc(number(cor.r)));
    }
    return pairs.join(QStringLiteral("; "));
}

QString Builder::statisticsCells(const std::optional<OutputStatistics>& st, const OutputSpec& o, std::size_t percentiles) const {
    QString cells;
    if (!st) {
        cells = QStringLiteral("<td colspan=\"%1\">%2</td>").arg(static_cast<int>(percentiles) + 2).arg(esc(L("mc.noValue")));
    } else {
        const auto cell = [&](double v) {
            const QString text = casefile::roundedResult(v, o.unit);
            return QStringLiteral("<td align=\"right\">%1</td>").arg(o.unit == "km/h" ? QStringLiteral("<b>%1</b>").arg(text) : text);
        };
        cells += cell(st->mean) + cell(st->sd);
        for (const double v : st->percentiles) {
            cells += cell(v);
        }
    }
    return cells + QStringLiteral("<td>%1</td>").arg(esc(casefile::unitText(o.unit)));
}

void Builder::uncertaintySection(QString& h, std::size_t i, int& figure) const {
    const casefile::Uncertainty& u = *c.calculations[i].uncertainty;
    const auto& chain = i < chainMc.size() ? chainMc[i] : std::nullopt;
    // The calculations whose inputs are drawn: this one, or its whole chain.
    std::vector<std::size_t> drawn{i};
    if (chain) {
        drawn.assign(chain->calculations.begin(), chain->calculations.end());
    }
    h += QStringLiteral("<h4>%1</h4>").arg(esc(L("mc.title")));
    const QString samples = QLocale(lang == Language::Chinese ? QLocale::Chinese : QLocale::English).toString(u.samples);
    h += QStringLiteral("<p>%1</p>").arg(esc(chain ? L("mc.chainIntro").arg(samples, QString::number(u.seed),
                                                                         calculationsText(chain->calculations))
                                                   : L("mc.intro").arg(samples, QString::number(u.seed))));
    QString rows;
    for (const std::size_t k : drawn) {
        if (c.calculations[k].uncertainty && outcomes[k].form != nullptr) {
            rows += uncertainInputRows(k, chain.has_value());
        }
    }
    if (rows.isEmpty()) {
        h += QStringLiteral("<p>%1</p>").arg(esc(L("mc.noInputs")));
    } else {
        QStringList head{L("symbol"), L("quantity"), L("mc.distribution"), L("mc.parameters"), L("unit")};
        std::vector<int> widths{11, 30, 24, 27, 8};
        if (chain) {
            head.prepend(L("mc.calculation"));
            widths = {8, 10, 28, 22, 25, 7};
        }
        h += tableStart() + headerRow(head, widths) + rows + QStringLiteral("</table>");
    }
    for (const std::size_t k : drawn) {
        const QString pairs = c.calculations[k].uncertainty && outcomes[k].form != nullptr ? correlationsText(k) : QString();
        if (!pairs.isEmpty()) {
            const QString which = chain ? QStringLiteral(" (%1)").arg(esc(calculationsText({static_cast<int>(k)}))) : QString();
            h += QStringLiteral("<p><b>%1%2:</b> %3</p>").arg(esc(L("mc.correlations")), which, pairs);
        }
    }
    const auto& r = mc[i];
    if (!r) {
        return;
    }
    if (r->error) {
        h += QStringLiteral("<p><b>%1</b></p>").arg(esc(L("mc.error").arg(casefile::messageText(*r->error, outcomes[i].form, lang))));
        return;
    }
    h += QStringLiteral("<h4>%1</h4>").arg(esc(L(chain ? "mc.chainStatistics" : "mc.statistics")));
    QStringList head{L("symbol"), L("mc.mean"), L("mc.sd")};
    for (double p : u.percentiles) {
        head << L("mc.percentile").arg(QLocale::c().toString(p, 'g', 6));
    }
    head << L("unit");
    if (chain) {
        head.prepend(L("mc.calculation"));
    }
    h += tableStart() + headerRow(head);
    for (std::size_t step = 0; step < drawn.size(); ++step) {
        const std::size_t k = drawn[step];
        const FormSpec& form = *outcomes[k].form;
        for (std::size_t o = 0; o < form.outputs.size(); ++o) {
            h += QStringLiteral("<tr>");
            if (chain) {
                h += QStringLiteral("<td>%1</td>").arg(k + 1);
            }
            const auto& st = chain ? chain->output(c, step, o) : (o < r->outputs.size() ? r->outputs[o] : std::nullopt);
            h += QStringLiteral("<td>%1</td>").arg(symbolHtml(form.outputs[o])) + statisticsCells(st, form.outputs[o], u.percentiles.size()) +
                 QStringLiteral("</tr>");
        }
    }
    h += QStringLiteral("</table>");
    h += QStringLiteral("<p><small>%1</small></p>")
             .arg(esc(r->failedSamples == 0 ? L("mc.allOk")
                                            : L("mc.failed").arg(QString::number(r->failedSamples), QString::number(r->samples))));
    distributionFigure(h, i, figure);
}

void Builder::distributionFigure(QString& h, std::size_t i, int& figure) const {
    if (i >= mcCharts.size() || mcCharts[i] < 0) {
        return;
    }
    ++figure;
    const auto k = static_cast<std::size_t>(mcCharts[i]);
    const auto marks = percentileMarks(c.calculations[i].uncertainty->percentiles, *mc[i]->outputs[k]);
    QStringList names;
    for (const auto& m : marks) {
        names << QLocale::c().toString(m.first, 'g', 6);
    }
    h += QStringLiteral("<p align=\"center\">%1<br/><small>%2</small></p>")
             .arg(img(QStringLiteral("report://mc/%1").arg(i), bodyWidth * 0.8, kDistributionPixels))
             .arg(esc(L("mc.chart")).arg(QString::number(figure), symbolHtml(outcomes[i].form->outputs[k]), names.join(QStringLiteral(", "))));
}

} // namespace crashspeed::report::detail
