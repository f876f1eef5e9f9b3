#include "casefile/case_chain.h"

#include "chain.h"
#include "registry.h"
#include "tr.h"

#include <algorithm>
#include <set>

namespace crashspeed::casefile {
namespace {

// The core's chain steps of calculations `calcs` (indices into the case), a
// link's `from` counted in `calcs`. A link to a calculation outside `calcs`
// or to an unknown output gets an index the core refuses (chain.h).
std::vector<ChainStep> stepsOf(const Case& c, const std::vector<int>& calcs) {
    std::vector<ChainStep> steps;
    steps.reserve(calcs.size());
    for (const int index : calcs) {
        const Calculation& calc = c.calculations[static_cast<std::size_t>(index)];
        ChainStep step;
        step.form = findForm(calc.formId.toStdString());
        step.values = inputValues(calc, *step.form);
        step.number = index + 1;
        for (const auto& spec : step.form->inputs) {
            const InputEntry* e = calc.input(QString::fromStdString(spec.id));
            std::optional<ChainLink> link;
            if (e != nullptr && e->link) {
                const auto at = std::find(calcs.begin(), calcs.end(), e->link->calculation);
                const int from = at == calcs.end() ? -1 : static_cast<int>(at - calcs.begin());
                const FormSpec* upstream =
                    e->link->calculation >= 0 && e->link->calculation < static_cast<int>(c.calculations.size())
                        ? findForm(c.calculations[static_cast<std::size_t>(e->link->calculation)].formId.toStdString())
                        : nullptr;
                link = ChainLink{from, upstream != nullptr ? upstream->outputIndex(e->link->output.toStdString()) : -1};
            }
            step.links.push_back(link);
        }
        steps.push_back(std::move(step));
    }
    return steps;
}

bool formsKnown(const Case& c) {
    return std::all_of(c.calculations.begin(), c.calculations.end(),
                       [](const Calculation& calc) { return findForm(calc.formId.toStdString()) != nullptr; });
}

std::vector<int> allOf(const Case& c) {
    std::vector<int> all(c.calculations.size());
    for (std::size_t i = 0; i < all.size(); ++i) {
        all[i] = static_cast<int>(i);
    }
    return all;
}

// The calculations `index` takes inputs from, directly or not, and itself.
void collectUpstream(const Case& c, int index, std::set<int>& into) {
    if (index < 0 || index >= static_cast<int>(c.calculations.size()) || !into.insert(index).second) {
        return;
    }
    for (const auto& e : c.calculations[static_cast<std::size_t>(index)].inputs) {
        if (e.link) {
            collectUpstream(c, e.link->calculation, into);
        }
    }
}

} // namespace

std::optional<Message> linkProblem(const Case& c) {
    if (!formsKnown(c)) {
        return std::nullopt;  // the unknown form is validateCase's to say
    }
    auto order = crashspeed::chainOrder(stepsOf(c, allOf(c)));
    if (auto* problem = std::get_if<Message>(&order)) {
        return *problem;
    }
    return std::nullopt;
}

std::vector<int> chainOrder(const Case& c) {
    if (!formsKnown(c)) {
        return allOf(c);
    }
    auto order = crashspeed::chainOrder(stepsOf(c, allOf(c)));
    if (auto* ok = std::get_if<std::vector<int>>(&order)) {
        return *ok;
    }
    return allOf(c);
}

std::vector<int> upstreamOf(const Case& c, int index) {
    std::set<int> upstream;
    collectUpstream(c, index, upstream);
    std::vector<int> ordered;
    for (const int i : chainOrder(c)) {
        if (upstream.count(i) > 0) {
            ordered.push_back(i);
        }
    }
    return ordered;
}

bool mayLink(const Case& c, int downstream, int upstream) {
    std::set<int> above;
    collectUpstream(c, upstream, above);
    if (downstream == upstream || above.count(downstream) > 0) {
        return false;  // a cycle
    }
    // No chain longer than limits::kMaxChain: the case with the new link
    // (on an entry of its own: which input does not matter here).
    Case linked = c;
    linked.calculations[static_cast<std::size_t>(downstream)].inputs.push_back(InputEntry::linked({}, upstream, {}));
    for (std::size_t i = 0; i < linked.calculations.size(); ++i) {
        std::set<int> chain;
        collectUpstream(linked, static_cast<int>(i), chain);
        if (static_cast<int>(chain.size()) > limits::kMaxChain) {
            return false;
        }
    }
    return true;
}

namespace {

// Calculation `index` in its chain, with the outcomes of the calculations
// upstream kept in `memo` (each evaluated once).
const CalculationOutcome& outcomeOf(const Case& c, int index, bool wantSteps,
                                    std::vector<std::optional<CalculationOutcome>>& memo) {
    auto& slot = memo[static_cast<std::size_t>(index)];
    if (slot) {
        return *slot;
    }
    const Calculation& calc = c.calculations[static_cast<std::size_t>(index)];
    std::set<int> upstream;
    collectUpstream(c, index, upstream);
    if (upstream.size() == 1 || !formsKnown(c)) {
        slot = evaluateCalculation(calc, wantSteps);
        return *slot;
    }
    CalculationOutcome out;
    out.form = findForm(calc.formId.toStdString());
    out.values = inputValues(calc, *out.form);
    std::optional<Message> problem = linkProblem(c);
    const std::vector<int> calcs = problem ? std::vector<int>{} : upstreamOf(c, index);
    if (!problem && static_cast<int>(calcs.size()) > limits::kMaxChain) {
        problem = makeMessage(code::invalidLink, "", QT_TRANSLATE_NOOP("core", "calculation %1 takes its inputs through a chain of %2 calculations; at most %3 can be chained"),
                              {std::to_string(index + 1), std::to_string(calcs.size()), std::to_string(limits::kMaxChain)});
    }
    if (problem) {
        out.result.nominal.fail(*problem);
        slot = std::move(out);
        return *slot;
    }
    ChainResult chain = evaluateChain(stepsOf(c, calcs), wantSteps);
    if (chain.error) {
        out.result.nominal.fail(*chain.error);
        slot = std::move(out);
        return *slot;
    }
    const std::size_t last = calcs.size() - 1;  // index is the last in chain order
    out.values = std::move(chain.inputs[last]);
    out.result = std::move(chain.results[last]);
    // A linked input shows the upstream calculation's own value and band,
    // the ones printed for that output (a joint search over more inputs
    // could differ in the last digits).
    for (std::size_t i = 0; i < out.form->inputs.size() && i < out.values.size(); ++i) {
        const InputEntry* e = calc.input(QString::fromStdString(out.form->inputs[i].id));
        if (e == nullptr || !e->link) {
            continue;
        }
        const CalculationOutcome& up = outcomeOf(c, e->link->calculation, false, memo);
        const int o = up.form != nullptr ? up.form->outputIndex(e->link->output.toStdString()) : -1;
        if (!up.ok() || o < 0 || !up.result.nominal.output(o)) {
            continue;
        }
        out.values[i] = InputValue::fixed(*up.result.nominal.output(o));
        if (up.result.hasBands() && up.result.bands[static_cast<std::size_t>(o)]) {
            out.values[i].lo = up.result.bands[static_cast<std::size_t>(o)]->min;
            out.values[i].hi = up.result.bands[static_cast<std::size_t>(o)]->max;
        }
    }
    slot = std::move(out);
    return *slot;
}

} // namespace

CalculationOutcome evaluateInCase(const Case& c, int index, bool wantSteps) {
    std::vector<std::optional<CalculationOutcome>> memo(c.calculations.size());
    for (const int up : upstreamOf(c, index)) {
        if (up != index) {
            outcomeOf(c, up, false, memo);
        }
    }
    return outcomeOf(c, index, wantSteps, memo);
}

std::vector<CalculationOutcome> evaluateCase(const Case& c, bool wantSteps) {
    std::vector<std::optional<CalculationOutcome>> memo(c.calculations.size());
    for (const int i : chainOrder(c)) {
        outcomeOf(c, i, wantSteps, memo);
    }
    std::vector<CalculationOutcome> all;
    all.reserve(memo.size());
    for (auto& m : memo) {
        all.push_back(std::move(*m));
    }
    return all;
}

void resolveLinks(Case& c) {
    for (const int index : chainOrder(c)) {
        Calculation& calc = c.calculations[static_cast<std::size_t>(index)];
        if (std::none_of(calc.inputs.begin(), calc.inputs.end(), [](const InputEntry& e) { return e.link.has_value(); })) {
            continue;
        }
        const CalculationOutcome out = evaluateInCase(c, index);
        if (out.form == nullptr) {
            continue;
        }
        for (std::size_t i = 0; i < out.form->inputs.size() && i < out.values.size(); ++i) {
            InputEntry* e = calc.input(QString::fromStdString(out.form->inputs[i].id));
            if (e == nullptr || !e->link) {
                continue;
            }
            const InputValue& v = out.values[i];
            e->kind = InputEntry::Kind::Value;
            e->value = v.value;
            e->min = v.ranged() ? *v.lo : v.value;
            e->max = v.ranged() ? *v.hi : v.value;
        }
    }
}

const std::optional<OutputStatistics>& ChainUncertainty::output(const Case& c, std::size_t k, std::size_t output) const {
    std::size_t at = output;
    for (std::size_t s = 0; s < k; ++s) {
        at += findForm(c.calculations[static_cast<std::size_t>(calculations[s])].formId.toStdString())->outputs.size();
    }
    return result.outputs[at];
}

std::optional<ChainUncertainty> runChainUncertainty(const Case& c, int index, int threads,
                                                    const std::function<bool(double)>& progress) {
    const Calculation& calc = c.calculations[static_cast<std::size_t>(index)];
    if (!calc.uncertainty || !formsKnown(c) || linkProblem(c)) {
        return std::nullopt;
    }
    ChainUncertainty out;
    out.calculations = upstreamOf(c, index);
    const std::vector<ChainStep> steps = stepsOf(c, out.calculations);
    std::vector<int> order(steps.size());
    for (std::size_t k = 0; k < order.size(); ++k) {
        order[k] = static_cast<int>(k);  // upstreamOf lists them in chain order
    }
    // Each calculation's set-up for its own inputs, laid side by side.
    MonteCarloSetup setup = monteCarloSetup(*calc.uncertainty, *steps.back().form, steps.back().values, threads);
    setup.inputs.clear();
    setup.correlations.clear();
    for (std::size_t k = 0; k < steps.size(); ++k) {
        const Calculation& step = c.calculations[static_cast<std::size_t>(out.calculations[k])];
        const MonteCarloSetup own = monteCarloSetup(step.uncertainty.value_or(Uncertainty{}), *steps[k].form,
                                                    steps[k].values, threads);
        const auto offset = static_cast<int>(chainInputIndex(steps, k, 0));
        setup.inputs.insert(setup.inputs.end(), own.inputs.begin(), own.inputs.end());
        for (std::size_t i = 0; i < steps[k].links.size(); ++i) {
            if (steps[k].links[i]) {
                // Ignored by the chain (the upstream output of the sample);
                // fixed inside the input's valid range.
                setup.inputs[static_cast<std::size_t>(offset) + i] = Distribution::fixed(steps[k].form->inputs[i].defaultValue);
            }
        }
        for (const auto& r : own.correlations) {
            setup.correlations.push_back({r.first + offset, r.second + offset, r.r});
        }
    }
    out.result = runMonteCarlo(chainModel(steps, order), setup, progress);
    return out;
}

std::optional<MonteCarloResult> runUncertainty(const Case& c, int index, int threads,
                                               const std::function<bool(double)>& progress) {
    const Calculation& calc = c.calculations[static_cast<std::size_t>(index)];
    if (upstreamOf(c, index).size() <= 1) {
        return runUncertainty(calc, threads, progress);
    }
    auto chain = runChainUncertainty(c, index, threads, progress);
    if (!chain) {
        return std::nullopt;
    }
    MonteCarloResult own = chain->result;
    const std::size_t last = chain->calculations.size() - 1;
    const FormSpec* form = findForm(calc.formId.toStdString());
    own.outputs.clear();
    if (!chain->result.outputs.empty()) {
        for (std::size_t o = 0; o < form->outputs.size(); ++o) {
            own.outputs.push_back(chain->output(c, last, o));
        }
    }
    return own;
}

} // namespace crashspeed::casefile
