#include "chain.h"

#include "band_search.h"
#include "tr.h"

#include <algorithm>
#include <limits>
#include <string>
#include <variant>

namespace crashspeed {
namespace {

// The calculation's number in messages: its own (ChainStep::number), or its place.
std::string calculationNumber(const std::vector<ChainStep>& steps, int step) {
    const bool known = step >= 0 && static_cast<std::size_t>(step) < steps.size() && steps[static_cast<std::size_t>(step)].number > 0;
    return std::to_string(known ? steps[static_cast<std::size_t>(step)].number : step + 1);
}

Message linkProblem(const char* text, std::vector<std::string> args, std::string parameter = {}) {
    return makeMessage(code::invalidLink, std::move(parameter), text, std::move(args));
}

// A flat view of one point of the chain: the outputs of every step, step by
// step, as the band search reads them (band_search.h).
struct ChainPoint {
    const std::vector<std::size_t>* firstOutput = nullptr;  // per step: its first flat index
    std::vector<EvalResult> results;                        // per step
    std::vector<int> stepOf;                                // flat index -> step

    bool ok() const { return true; }  // a step without a solution has no outputs (failures are counted)
    std::optional<double> output(int flat) const {
        const auto step = static_cast<std::size_t>(stepOf[static_cast<std::size_t>(flat)]);
        const auto o = static_cast<std::size_t>(flat) - (*firstOutput)[step];
        return results[step].ok() ? results[step].output(static_cast<int>(o)) : std::nullopt;
    }
};

// Evaluates every step, in chain order, at values whose links are resolved
// from the upstream results of the same point. A step whose upstream has no
// value for a link fails.
void evaluateInOrder(const std::vector<ChainStep>& steps, const std::vector<int>& order,
                     std::vector<std::vector<double>>& points, std::vector<EvalResult>& results, bool wantSteps,
                     bool quiet) {
    for (const int s : order) {
        const auto su = static_cast<std::size_t>(s);
        const ChainStep& step = steps[su];
        std::optional<Message> missing;
        for (std::size_t i = 0; i < step.form->inputs.size(); ++i) {
            const auto& link = step.link(i);
            if (!link) {
                continue;
            }
            const EvalResult& upstream = results[static_cast<std::size_t>(link->from)];
            const auto value = upstream.ok() ? upstream.output(link->output) : std::nullopt;
            if (!value) {
                const FormSpec& from = *steps[static_cast<std::size_t>(link->from)].form;
                missing = makeMessage(code::noSolution, step.form->inputs[i].id,
                                      CS_TR("%1 takes its value from %2 of calculation %3, which has no value"),
                                      {step.form->inputs[i].id, from.outputs[static_cast<std::size_t>(link->output)].id,
                                       calculationNumber(steps, link->from)});
                break;
            }
            points[su][i] = *value;
        }
        if (missing) {
            results[su] = EvalResult{};
            results[su].fail(std::move(*missing));
            continue;
        }
        results[su] = evaluate(*step.form, points[su], wantSteps, quiet);
    }
}

// Whether a step or anything upstream of it has a ranged primary input.
std::vector<bool> rangedUpstream(const std::vector<ChainStep>& steps, const std::vector<int>& order) {
    std::vector<bool> ranged(steps.size(), false);
    for (const int s : order) {
        const ChainStep& step = steps[static_cast<std::size_t>(s)];
        bool any = false;
        for (std::size_t i = 0; i < step.values.size(); ++i) {
            const auto& link = step.link(i);
            any = any || (link ? ranged[static_cast<std::size_t>(link->from)] : step.values[i].ranged());
        }
        ranged[static_cast<std::size_t>(s)] = any;
    }
    return ranged;
}

} // namespace

const std::optional<ChainLink>& ChainStep::link(std::size_t input) const {
    static const std::optional<ChainLink> none;
    return input < links.size() ? links[input] : none;
}

std::variant<std::vector<int>, Message> chainOrder(const std::vector<ChainStep>& steps) {
    const int n = static_cast<int>(steps.size());
    std::vector<int> pending(steps.size(), 0);  // links still to be satisfied
    for (int s = 0; s < n; ++s) {
        const ChainStep& step = steps[static_cast<std::size_t>(s)];
        for (std::size_t i = 0; i < step.links.size(); ++i) {
            const auto& link = step.links[i];
            if (!link) {
                continue;
            }
            const std::string& inputId = i < step.form->inputs.size() ? step.form->inputs[i].id : std::string("?");
            if (i >= step.form->inputs.size() || step.form->inputs[i].isChoice()) {
                return linkProblem(CS_TR("calculation %1: %2 is not a numeric input and cannot be linked"),
                                   {calculationNumber(steps, s), inputId}, inputId);
            }
            if (link->from < 0 || link->from >= n || link->from == s) {
                return linkProblem(CS_TR("calculation %1: %2 is linked to calculation %3, which is not another calculation of this case"),
                                   {calculationNumber(steps, s), inputId, calculationNumber(steps, link->from)}, inputId);
            }
            const FormSpec& from = *steps[static_cast<std::size_t>(link->from)].form;
            if (link->output < 0 || static_cast<std::size_t>(link->output) >= from.outputs.size()) {
                return linkProblem(CS_TR("calculation %1: %2 is linked to an output that calculation %3 does not have"),
                                   {calculationNumber(steps, s), inputId, calculationNumber(steps, link->from)}, inputId);
            }
            const OutputSpec& output = from.outputs[static_cast<std::size_t>(link->output)];
            const InputSpec& input = step.form->inputs[i];
            if (output.unit != input.unit) {
                return linkProblem(CS_TR("calculation %1: %2 is in %3 but %4 of calculation %5 is in %6; a link joins quantities of the same unit"),
                                   {calculationNumber(steps, s), input.id, input.unit.empty() ? "1" : input.unit, output.id,
                                    calculationNumber(steps, link->from), output.unit.empty() ? "1" : output.unit},
                                   inputId);
            }
            ++pending[static_cast<std::size_t>(s)];
        }
    }
    // Kahn's algorithm, taking the lowest ready index first (stable order).
    std::vector<int> order;
    std::vector<bool> done(steps.size(), false);
    while (static_cast<int>(order.size()) < n) {
        int next = -1;
        for (int s = 0; s < n && next < 0; ++s) {
            if (!done[static_cast<std::size_t>(s)] && pending[static_cast<std::size_t>(s)] == 0) {
                next = s;
            }
        }
        if (next < 0) {
            int inCycle = 0;
            while (done[static_cast<std::size_t>(inCycle)]) {
                ++inCycle;
            }
            return linkProblem(CS_TR("the links of calculation %1 form a cycle: a calculation cannot take its input from its own result"),
                               {calculationNumber(steps, inCycle)});
        }
        done[static_cast<std::size_t>(next)] = true;
        order.push_back(next);
        for (int s = 0; s < n; ++s) {
            for (const auto& link : steps[static_cast<std::size_t>(s)].links) {
                if (link && link->from == next) {
                    --pending[static_cast<std::size_t>(s)];
                }
            }
        }
    }
    return order;
}

ChainResult evaluateChain(const std::vector<ChainStep>& steps, bool wantSteps) {
    ChainResult out;
    auto ordered = chainOrder(steps);
    if (auto* problem = std::get_if<Message>(&ordered)) {
        out.error = std::move(*problem);
        return out;
    }
    out.order = std::get<std::vector<int>>(std::move(ordered));
    const std::size_t n = steps.size();
    out.results.resize(n);
    out.inputs.resize(n);

    // The primary box: every ranged input that is not linked, step by step.
    bandsearch::Box box;
    std::vector<std::pair<int, int>> dims;  // (step, input) per coordinate
    std::vector<std::vector<double>> nominal(n);
    for (std::size_t s = 0; s < n; ++s) {
        const ChainStep& step = steps[s];
        std::vector<InputValue> primary = step.values;
        for (std::size_t i = 0; i < primary.size(); ++i) {
            if (step.link(i)) {
                primary[i] = InputValue::fixed(step.form->inputs[i].defaultValue);
            }
            nominal[s].push_back(primary[i].value);
        }
        if (primary.size() != step.form->inputs.size()) {
            out.results[s].nominal.fail(makeMessage(code::unknownParameter, "", CS_TR("%1 expects %2 inputs, got %3"),
                                                    {step.form->id, std::to_string(step.form->inputs.size()),
                                                     std::to_string(primary.size())}));
            continue;
        }
        std::vector<int> stepDims;
        if (auto problem = bandsearch::rangedBox(*step.form, primary, box, stepDims)) {
            out.results[s].nominal.fail(std::move(*problem));
        }
        for (const int i : stepDims) {
            dims.emplace_back(static_cast<int>(s), i);
        }
    }
    if (dims.size() > static_cast<std::size_t>(kMaxJointRanges)) {
        for (auto& r : out.results) {
            r.nominal.fail(makeMessage(code::outOfRange, "", CS_TR("the chain has %1 ranged inputs; at most %2 can be searched jointly (give some of them as single values)"),
                                       {std::to_string(dims.size()), std::to_string(kMaxJointRanges)}));
        }
    }
    for (const auto& r : out.results) {
        if (!r.nominal.ok()) {
            return out;  // a malformed range, or too many: nothing is evaluated
        }
    }

    // The nominal chain.
    std::vector<EvalResult> results(n);
    std::vector<std::vector<double>> points = nominal;
    evaluateInOrder(steps, out.order, points, results, wantSteps, false);
    for (std::size_t s = 0; s < n; ++s) {
        out.results[s].nominal = std::move(results[s]);
        out.inputs[s] = steps[s].values;
        for (std::size_t i = 0; i < out.inputs[s].size(); ++i) {
            if (steps[s].link(i)) {
                out.inputs[s][i] = InputValue::fixed(points[s][i]);
            }
        }
    }
    if (dims.empty() && std::none_of(steps.begin(), steps.end(), [](const ChainStep& st) {
            return std::any_of(st.values.begin(), st.values.end(), [](const InputValue& v) { return v.ranged(); });
        })) {
        return out;
    }

    // The joint search over the primary box, every output at once.
    std::vector<std::size_t> firstOutput(n);
    std::vector<std::optional<Band>> bands;
    ChainPoint point;
    for (std::size_t s = 0; s < n; ++s) {
        firstOutput[s] = bands.size();
        for (std::size_t o = 0; o < steps[s].form->outputs.size(); ++o) {
            const auto v = out.results[s].nominal.ok() ? out.results[s].nominal.output(static_cast<int>(o)) : std::nullopt;
            bands.push_back(v ? std::optional<Band>(Band{*v, *v}) : std::nullopt);
            point.stepOf.push_back(static_cast<int>(s));
        }
    }
    point.firstOutput = &firstOutput;
    point.results.resize(n);
    std::vector<int> failedPerStep(n, 0);
    auto at = [&](const std::vector<double>& coords) -> const ChainPoint& {
        std::vector<std::vector<double>> p = nominal;
        for (std::size_t k = 0; k < coords.size(); ++k) {
            p[static_cast<std::size_t>(dims[k].first)][static_cast<std::size_t>(dims[k].second)] = coords[k];
        }
        evaluateInOrder(steps, out.order, p, point.results, false, true);
        ++out.samples;
        bool failed = false;
        for (std::size_t s = 0; s < n; ++s) {
            if (!point.results[s].ok()) {
                ++failedPerStep[s];
                failed = true;
            }
        }
        out.failedSamples += failed ? 1 : 0;
        return point;
    };
    if (!dims.empty()) {
        bandsearch::search(at, box, bands);
    }
    const std::vector<bool> ranged = rangedUpstream(steps, out.order);
    for (std::size_t s = 0; s < n; ++s) {
        BandedResult& r = out.results[s];
        if (!ranged[s] || !r.nominal.ok()) {
            continue;
        }
        r.bands.assign(bands.begin() + static_cast<std::ptrdiff_t>(firstOutput[s]),
                       bands.begin() + static_cast<std::ptrdiff_t>(firstOutput[s] + steps[s].form->outputs.size()));
        r.samples = out.samples;
        r.failedSamples = failedPerStep[s];
        if (r.failedSamples > 0) {
            r.nominal.warn(bandsearch::partialWarning(r.failedSamples, r.samples));
        }
        // A linked input shows the upstream output's band as its range.
        for (std::size_t i = 0; i < out.inputs[s].size(); ++i) {
            if (const auto& link = steps[s].link(i); link) {
                const BandedResult& up = out.results[static_cast<std::size_t>(link->from)];
                const auto o = static_cast<std::size_t>(link->output);
                if (up.hasBands() && up.bands[o]) {
                    out.inputs[s][i].lo = up.bands[o]->min;
                    out.inputs[s][i].hi = up.bands[o]->max;
                }
            }
        }
    }
    return out;
}

SampledModel chainModel(const std::vector<ChainStep>& steps, std::vector<int> order) {
    SampledModel model;
    for (const auto& step : steps) {
        model.id += (model.id.empty() ? "" : " → ") + step.form->id;
        for (const auto& input : step.form->inputs) {
            model.inputs.push_back(&input);
        }
        model.outputs += step.form->outputs.size();
    }
    model.evaluate = [&steps, order = std::move(order)](const std::vector<double>& values, double* outputs) {
        std::vector<std::vector<double>> points(steps.size());
        auto value = values.begin();
        for (std::size_t s = 0; s < steps.size(); ++s) {
            const auto count = static_cast<std::ptrdiff_t>(steps[s].form->inputs.size());
            points[s].assign(value, value + count);
            value += count;
        }
        std::vector<EvalResult> results(steps.size());
        evaluateInOrder(steps, order, points, results, false, true);
        for (std::size_t s = 0; s < steps.size(); ++s) {
            for (std::size_t o = 0; o < steps[s].form->outputs.size(); ++o) {
                const auto v = results[s].ok() ? results[s].output(static_cast<int>(o)) : std::nullopt;
                *outputs++ = v.value_or(std::numeric_limits<double>::quiet_NaN());
            }
        }
        return true;
    };
    return model;
}

std::size_t chainInputIndex(const std::vector<ChainStep>& steps, std::size_t step, std::size_t input) {
    std::size_t at = input;
    for (std::size_t s = 0; s < step; ++s) {
        at += steps[s].form->inputs.size();
    }
    return at;
}

std::size_t chainOutputIndex(const std::vector<ChainStep>& steps, std::size_t step, std::size_t output) {
    std::size_t at = output;
    for (std::size_t s = 0; s < step; ++s) {
        at += steps[s].form->outputs.size();
    }
    return at;
}

} // namespace crashspeed
