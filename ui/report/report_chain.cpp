// Chained calculations in the report (issue #17): a calculation that takes
// inputs from others says so under its heading and in its principle, its
// inputs table names the output each linked input is taken from, and its
// 推论过程 (GB/T 33195-2016 4.2.6 b) begins with one step per linked input,
// the upstream output's value and band carried into this calculation.
#include "report/report_builder.h"

#include "report/report_labels.h"
#include "report/report_symbol.h"
#include "report/report_text.h"

#include "casefile/derivation_text.h"

#include <set>

namespace crashspeed::report::detail {

using casefile::Language;

std::optional<Builder::Upstream> Builder::upstreamOutput(const casefile::InputLink& link) const {
    if (link.calculation < 0 || static_cast<std::size_t>(link.calculation) >= outcomes.size()) {
        return std::nullopt;
    }
    const casefile::CalculationOutcome& up = outcomes[static_cast<std::size_t>(link.calculation)];
    const int o = up.form != nullptr ? up.form->outputIndex(link.output.toStdString()) : -1;
    if (o < 0) {
        return std::nullopt;
    }
    const auto k = static_cast<std::size_t>(o);
    Upstream out{&up.form->outputs[k], up.result.nominal.output(o), std::nullopt};
    if (k < up.result.bands.size() && up.result.bands[k]) {
        // A band whose ends round alike is the value itself (as in the results table).
        const Band& b = *up.result.bands[k];
        if (casefile::roundedResult(b.min, out.spec->unit) != casefile::roundedResult(b.max, out.spec->unit)) {
            out.band = b;
        }
    }
    return out;
}

QString Builder::upstreamAmount(const Upstream& up, bool withUnit) const {
    if (!up.value) {
        return L("none");
    }
    const std::string& unit = up.spec->unit;
    const QString u = withUnit && !unit.empty() ? QStringLiteral(" ") + casefile::unitText(unit) : QString();
    QString text = casefile::roundedResult(*up.value, unit) + u;
    if (up.band) {
        const QString band = withUnit ? casefile::bandText(*up.band, unit, lang)
                                      : casefile::rangeText(casefile::roundedResult(up.band->min, unit),
                                                            casefile::roundedResult(up.band->max, unit), lang);
        text += lang == Language::Chinese ? QStringLiteral("（%1）").arg(band) : QStringLiteral(" (%1)").arg(band);
    }
    return text;
}

std::vector<int> Builder::linkedFrom(std::size_t i) const {
    std::set<int> from;
    for (const casefile::InputEntry& e : c.calculations[i].inputs) {
        if (e.link) {
            from.insert(e.link->calculation);
        }
    }
    return {from.begin(), from.end()};
}

QString Builder::calculationsText(const std::vector<int>& calculations) const {
    QStringList numbers;
    for (const int k : calculations) {
        numbers << QString::number(k + 1);
    }
    const QString list = numbers.join(lang == Language::Chinese ? QStringLiteral("、") : QStringLiteral(", "));
    return (calculations.size() == 1 ? L("calcRef") : L("calcRefs")).arg(list);
}

void Builder::chainLine(QString& h, std::size_t i) const {
    const std::vector<int> from = linkedFrom(i);
    if (!from.empty()) {
        h += QStringLiteral("<p><i>%1</i></p>").arg(esc(L("chain.from").arg(calculationsText(from))));
    }
}

void Builder::chainPrinciple(QString& h, std::size_t i) const {
    const std::vector<int> chain = casefile::upstreamOf(c, static_cast<int>(i));
    if (chain.size() > 1) {
        h += QStringLiteral("<p>%1</p>").arg(esc(L("chain.principle").arg(calculationsText(chain))));
    }
}

void Builder::chainSteps(QString& h, std::size_t i, int& step) const {
    const FormSpec& form = *outcomes[i].form;
    for (const InputSpec& spec : form.inputs) {
        const casefile::InputEntry* e = c.calculations[i].input(qs(spec.id));
        if (e == nullptr || !e->link || !inputShown(i, spec)) {
            continue;
        }
        const auto up = upstreamOutput(*e->link);
        if (!up) {
            continue;  // never for a validated case
        }
        // "由计算 1 得 v = 42.36 km/h（41.44～43.26 km/h），作为计算 2 的制动结束时车速 v_e"
        const QString text = L("chain.step").arg(QString::number(e->link->calculation + 1), symbolHtml(*up->spec),
                                                 esc(upstreamAmount(*up, true)), QString::number(i + 1),
                                                 esc(casefile::coreText(spec.name, lang)), symbolHtml(spec));
        h += QStringLiteral("<p class=\"step\">%1. %2</p>").arg(++step).arg(text);
    }
}

QString Builder::linkedBasis(const casefile::InputEntry& e) const {
    const auto up = upstreamOutput(*e.link);
    QString basis = L("chain.basis").arg(QString::number(e.link->calculation + 1),
                                         up ? symbolHtml(*up->spec) : esc(e.link->output));
    if (e.basis.kind != casefile::Basis::Kind::None) {
        basis += (lang == Language::Chinese ? QStringLiteral("；") : QStringLiteral("; ")) + para(casefile::basisText(e, lang));
    }
    return basis;
}

QString Builder::linkedValue(const casefile::InputEntry& e) const {
    const auto up = upstreamOutput(*e.link);
    return up ? esc(upstreamAmount(*up, false)) : esc(L("none"));
}

} // namespace crashspeed::report::detail
