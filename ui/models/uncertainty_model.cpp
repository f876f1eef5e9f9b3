#include "models/uncertainty_model.h"

#include "casefile/case_eval.h"
#include "casefile/case_model.h"
#include "models/core_text.h"
#include "models/number_format.h"
#include "models/number_parse.h"

#include <QRegularExpression>

#include <algorithm>
#include <cmath>

namespace crashspeed::ui {
namespace {

// A value moved inside the input's valid range (an open end is approached
// half-way from the value, never reached).
double inside(const InputSpec& spec, double x, double value) {
    if (x < spec.min || (spec.minOpen && x <= spec.min)) {
        x = spec.minOpen ? (spec.min + std::max(value, spec.min)) / 2 : spec.min;
    }
    if (x > spec.max || (spec.maxOpen && x >= spec.max)) {
        x = spec.maxOpen ? (spec.max + std::min(value, spec.max)) / 2 : spec.max;
    }
    return x;
}

// Half the width of the interval suggested around a single value.
double spread(const InputSpec& spec, double value, double fraction) {
    const double s = std::abs(value) * fraction;
    return s > 0 ? s : (spec.max - spec.min) * fraction / 10;
}

// A suggested parameter without the binary noise of the arithmetic (0.66,
// not 0.6599999999999999): 12 significant digits.
double tidy(double x) {
    if (x == 0 || !std::isfinite(x)) {
        return x;
    }
    const double scale = std::pow(10.0, 11 - std::floor(std::log10(std::abs(x))));
    return std::round(x * scale) / scale;
}

double normalCdf(double x, double mean, double sd) { return 0.5 * std::erfc(-(x - mean) / (sd * std::sqrt(2.0))); }

} // namespace

bool operator==(const InputUncertainty& a, const InputUncertainty& b) {
    const auto same = [](const Distribution& x, const Distribution& y) {
        return x.kind == y.kind && x.a == y.a && x.b == y.b && x.c == y.c;
    };
    return a.kind == b.kind && a.custom.has_value() == b.custom.has_value() && (!a.custom || same(*a.custom, *b.custom));
}

void UncertaintyModel::setState(const State& s) {
    if (s.inputs.size() == inputs_.size()) {
        inputs_ = s.inputs;
    }
    correlations = s.correlations;
    samples = s.samples;
    seed = s.seed;
    kept = s.kept;
    percentiles = s.percentiles;
}

UncertaintyModel::UncertaintyModel(const FormSpec& form) : form_(&form), inputs_(form.inputs.size()) {}

bool UncertaintyModel::eligible(int i) const {
    const InputSpec& spec = form_->inputs[static_cast<std::size_t>(i)];
    return !spec.isChoice() && spec.used;
}

std::vector<int> UncertaintyModel::eligibleInputs() const {
    std::vector<int> out;
    for (int i = 0; i < static_cast<int>(inputs_.size()); ++i) {
        if (eligible(i)) {
            out.push_back(i);
        }
    }
    return out;
}

DistributionKind UncertaintyModel::kind(int i, const InputValue& panel) const {
    if (!eligible(i)) {
        return DistributionKind::Fixed;
    }
    const InputUncertainty& u = input(i);
    if (u.custom) {
        return u.custom->kind;
    }
    if (u.kind) {
        return *u.kind;
    }
    return panel.ranged() ? DistributionKind::Uniform : DistributionKind::Fixed;
}

void UncertaintyModel::setKind(int i, DistributionKind kind) {
    InputUncertainty& u = inputs_[static_cast<std::size_t>(i)];
    u.kind = kind;
    u.custom.reset();
}

void UncertaintyModel::setCustom(int i, const Distribution& d) {
    InputUncertainty& u = inputs_[static_cast<std::size_t>(i)];
    u.kind = d.kind;
    u.custom = d;
}

void UncertaintyModel::resetInput(int i) { inputs_[static_cast<std::size_t>(i)] = {}; }

void UncertaintyModel::resetAll() {
    for (auto& u : inputs_) {
        u = {};
    }
    correlations.clear();
}

Distribution UncertaintyModel::suggested(DistributionKind kind, const InputSpec& spec, const InputValue& panel) {
    Distribution d = suggestedRaw(kind, spec, panel);
    d.a = tidy(d.a);
    d.b = tidy(d.b);
    d.c = tidy(d.c);
    return d;
}

Distribution UncertaintyModel::suggestedRaw(DistributionKind kind, const InputSpec& spec, const InputValue& panel) {
    const double v = panel.value;
    const bool ranged = panel.ranged();
    switch (kind) {
    case DistributionKind::Fixed:
        return Distribution::fixed(v);
    case DistributionKind::Uniform:
        if (ranged) {
            return Distribution::uniform(*panel.lo, *panel.hi);
        }
        return Distribution::uniform(inside(spec, v - spread(spec, v, 0.1), v), inside(spec, v + spread(spec, v, 0.1), v));
    case DistributionKind::Normal:
        return Distribution::normal(v, ranged && *panel.hi > *panel.lo ? (*panel.hi - *panel.lo) / 4 : spread(spec, v, 0.05));
    case DistributionKind::Triangular:
        if (ranged && *panel.hi > *panel.lo) {
            return Distribution::triangular(*panel.lo, std::clamp(v, *panel.lo, *panel.hi), *panel.hi);
        }
        return Distribution::triangular(inside(spec, v - spread(spec, v, 0.1), v), v,
                                        inside(spec, v + spread(spec, v, 0.1), v));
    }
    return Distribution::fixed(v);
}

Distribution UncertaintyModel::distribution(int i, const InputValue& panel) const {
    if (!eligible(i)) {
        return Distribution::fixed(panel.value);
    }
    const InputUncertainty& u = input(i);
    if (u.custom) {
        return *u.custom;
    }
    return suggested(kind(i, panel), form_->inputs[static_cast<std::size_t>(i)], panel);
}

std::vector<double> UncertaintyModel::defaultPercentiles() { return {2.5, 5, 25, 50, 75, 95, 97.5}; }

UncertaintyModel::Built UncertaintyModel::build(const FormModel& panel) const {
    Built out;
    if (&panel.form() != form_) {
        out.problem = tr("The uncertainty set-up belongs to another form.");
        return out;
    }
    if (const int bad = panel.firstInvalid(); bad >= 0) {
        out.problem = tr("Correct %1 first: %2").arg(displaySymbol(panel.spec(bad)), panel.problemMessage(bad));
        return out;
    }
    const std::vector<InputValue> values = panel.values();
    MonteCarloSetup setup;
    setup.inputs.reserve(values.size());
    for (std::size_t i = 0; i < values.size(); ++i) {
        // A linked input follows its upstream calculation sample by sample
        // (the chain's run): never a distribution of its own.
        const bool linked = panel.input(static_cast<int>(i)).link.has_value();
        setup.inputs.push_back(linked ? Distribution::fixed(values[i].value) : distribution(static_cast<int>(i), values[i]));
    }
    for (const Pair& c : correlations) {
        if (c.first >= 0 && c.second >= 0 && c.r != 0) {
            setup.correlations.push_back({c.first, c.second, c.r});
        }
    }
    setup.samples = samples;
    setup.seed = seed;
    setup.threads = threads;
    setup.percentiles = percentiles;
    setup.histogramBins = 40;
    out.setup = std::move(setup);
    return out;
}

double distributionPercentile(const Distribution& d, const InputSpec& spec, double percent) {
    const double q = std::clamp(percent / 100.0, 0.0, 1.0);
    switch (d.kind) {
    case DistributionKind::Fixed:
        return d.a;
    case DistributionKind::Uniform:
        return d.a + q * (d.b - d.a);
    case DistributionKind::Triangular: {
        const double span = d.c - d.a;
        if (!(span > 0)) {
            return d.a;
        }
        const double f = (d.b - d.a) / span;
        return q < f ? d.a + std::sqrt(q * span * (d.b - d.a)) : d.c - std::sqrt((1 - q) * span * (d.c - d.b));
    }
    case DistributionKind::Normal: {
        // The quantile of the normal truncated to [min, max], by bisection on its CDF.
        double lo = std::max(spec.min, d.a - 12 * d.b);
        double hi = std::min(spec.max, d.a + 12 * d.b);
        const double cLo = normalCdf(lo, d.a, d.b);
        const double target = cLo + q * (normalCdf(hi, d.a, d.b) - cLo);
        for (int k = 0; k < 200 && hi - lo > 1e-13 * std::max(1.0, std::abs(hi)); ++k) {
            const double mid = (lo + hi) / 2;
            (normalCdf(mid, d.a, d.b) < target ? lo : hi) = mid;
        }
        return (lo + hi) / 2;
    }
    }
    return d.a;
}

double TornadoBar::width() const { return atLow && atHigh ? std::abs(*atHigh - *atLow) : 0.0; }

Tornado computeTornado(const FormSpec& form, const MonteCarloSetup& setup, int output, double lowPercent,
                       double highPercent) {
    Tornado t;
    t.output = output;
    t.lowPercent = lowPercent;
    t.highPercent = highPercent;
    if (output < 0 || setup.inputs.size() != form.inputs.size()) {
        return t;
    }
    std::vector<double> nominal;
    nominal.reserve(setup.inputs.size());
    for (const Distribution& d : setup.inputs) {
        nominal.push_back(d.nominal());
    }
    auto at = [&](const std::vector<double>& values) -> std::optional<double> {
        const EvalResult r = evaluate(form, values);
        return r.ok() ? r.output(output) : std::nullopt;
    };
    t.nominal = at(nominal);
    for (std::size_t i = 0; i < setup.inputs.size(); ++i) {
        const Distribution& d = setup.inputs[i];
        if (d.kind == DistributionKind::Fixed) {
            continue;
        }
        TornadoBar bar;
        bar.input = static_cast<int>(i);
        bar.low = distributionPercentile(d, form.inputs[i], lowPercent);
        bar.high = distributionPercentile(d, form.inputs[i], highPercent);
        std::vector<double> values = nominal;
        values[i] = bar.low;
        bar.atLow = at(values);
        values[i] = bar.high;
        bar.atHigh = at(values);
        t.bars.push_back(bar);
    }
    std::stable_sort(t.bars.begin(), t.bars.end(),
                     [](const TornadoBar& a, const TornadoBar& b) { return a.width() > b.width(); });
    return t;
}

} // namespace crashspeed::ui

namespace crashspeed::ui {

ParsedPercentiles parsePercentiles(const QString& text) {
    // ';' and '；' (typed with a Chinese input method) separate, like spaces.
    static const QRegularExpression separators(QStringLiteral("[;\\x{FF1B}\\s]+"));
    ParsedPercentiles parsed;
    for (const QString& part : text.split(separators, Qt::SkipEmptyParts)) {
        const ParsedNumber number = parseNumberText(part);
        if (!number.value) {
            parsed.problem = UncertaintyModel::tr("Percentiles: “%1” is not a number; separate the percentiles with spaces or semicolons (a comma is a decimal sign).")
                                 .arg(part);
            parsed.values.clear();
            return parsed;
        }
        parsed.values.push_back(*number.value);
    }
    // The case file's rule: what the field takes can always be saved.
    if (const QString problem = casefile::percentilesProblem(parsed.values); !problem.isEmpty()) {
        parsed.problem = UncertaintyModel::tr("Percentiles: %1.").arg(problem);
        parsed.values.clear();
    }
    return parsed;
}

QString percentilesText(const std::vector<double>& values) {
    QStringList parts;
    for (double p : values) {
        parts << formatInput(p);
    }
    return parts.join(QStringLiteral("; "));
}

} // namespace crashspeed::ui
