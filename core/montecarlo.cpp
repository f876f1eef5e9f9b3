// Monte Carlo (montecarlo.h): the set-up checked, and the run; its parts in montecarlo_*.cpp.
#include "montecarlo.h"

#include "montecarlo_internal.h"
#include "tr.h"

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>

namespace crashspeed {

std::optional<Message> percentileProblem(double percent) {
    if (!(percent >= 0 && percent <= 100)) {
        return makeMessage(code::outOfRange, "", CS_TR("a percentile must be 0 to 100, not %1"),
                           {formatNumber(percent)});
    }
    return std::nullopt;
}

std::optional<Message> shapeProblem(const Distribution& d, const std::string& inputId) {
    switch (d.kind) {
    case Distribution::Kind::Fixed:
        break;
    case Distribution::Kind::Uniform:
        if (!(d.a <= d.b)) {
            return invertedRange(inputId, d.a, d.b);
        }
        break;
    case Distribution::Kind::Triangular:
        if (!(d.a <= d.b && d.b <= d.c) || d.a == d.c) {
            return makeMessage(
                code::outOfRange, inputId,
                CS_TR("%1: a triangular distribution needs min ≤ mode ≤ max and min < max, not %2, %3, %4"),
                {inputId, formatNumber(d.a), formatNumber(d.b), formatNumber(d.c)});
        }
        break;
    case Distribution::Kind::Normal:
        if (!std::isfinite(d.a) || !std::isfinite(d.b) || d.b <= 0) {
            return makeMessage(code::outOfRange, inputId,
                               CS_TR("%1: a normal distribution needs a finite mean and a positive standard deviation, not %2~%3"),
                               {inputId, formatNumber(d.a), formatNumber(d.b)});
        }
        break;
    }
    return std::nullopt;
}

namespace {

// Memory for the sample values of a run (MonteCarloSetup::memoryBudget = 0).
constexpr std::size_t kDefaultMemoryBudget = std::size_t{256} << 20;

// Probability that N(mean, sd) lies inside the parameter's range.
double massInside(const InputSpec& input, double mean, double sd) {
    auto cdf = [&](double x) { return 0.5 * std::erfc(-(x - mean) / (sd * std::sqrt(2.0))); };
    return cdf(input.max) - cdf(input.min);
}

std::optional<Message> validate(const SampledModel& model, const MonteCarloSetup& setup) {
    if (setup.inputs.size() != model.inputs.size()) {
        return makeMessage(code::unknownParameter, "", CS_TR("%1 expects %2 inputs"),
                           {model.id, std::to_string(model.inputs.size())});
    }
    if (setup.samples == 0 || setup.samples > 100'000'000) {
        return makeMessage(code::outOfRange, "mc",
                           CS_TR("the number of samples must be 1 to 100000000, not %1"),
                           {std::to_string(setup.samples)});
    }
    for (std::size_t i = 0; i < model.inputs.size(); ++i) {
        const InputSpec& input = *model.inputs[i];
        const Distribution& d = setup.inputs[i];
        auto check = [&](double v) { return validateInput(input, v); };
        using K = Distribution::Kind;
        if (input.isChoice() && d.kind != K::Fixed) {
            return makeMessage(code::invalidChoice, input.id,
                               CS_TR("%1 is a choice and cannot be uncertain"), {input.id});
        }
        switch (d.kind) {
        case K::Fixed:
            if (auto m = check(d.a))
                return m;
            break;
        case K::Uniform:
        case K::Triangular: {
            // Both ends (uniform a..b, triangular a..c) are values of the input; then the shape.
            if (d.kind == K::Uniform && d.a > d.b)  // an inverted range is malformed, whatever its ends
                return invertedRange(input.id, d.a, d.b);
            for (const double end : {d.a, d.kind == K::Uniform ? d.b : d.c}) {
                if (auto m = check(end))
                    return m;
            }
            if (auto m = shapeProblem(d, input.id))
                return m;
            break;
        }
        case K::Normal:
            if (auto m = shapeProblem(d, input.id))
                return m;
            if (massInside(input, d.a, d.b) < 1e-3) {
                return makeMessage(code::outOfRange, input.id,
                                   CS_TR("%1: the normal distribution %2~%3 lies almost entirely outside the valid range"),
                                   {input.id, formatNumber(d.a), formatNumber(d.b)});
            }
            break;
        }
    }
    for (const auto& c : setup.correlations) {
        const auto n = static_cast<int>(model.inputs.size());
        if (c.first < 0 || c.second < 0 || c.first >= n || c.second >= n || c.first == c.second) {
            return makeMessage(code::unknownParameter, "",
                               CS_TR("a correlation must name two different inputs"));
        }
        const auto& id1 = model.inputs[static_cast<std::size_t>(c.first)]->id;
        const auto& id2 = model.inputs[static_cast<std::size_t>(c.second)]->id;
        if (setup.inputs[static_cast<std::size_t>(c.first)].kind != Distribution::Kind::Normal ||
            setup.inputs[static_cast<std::size_t>(c.second)].kind != Distribution::Kind::Normal) {
            return makeMessage(
                code::invalidNumber, id1,
                CS_TR("the correlation %1,%2 needs both inputs to be normal (MEAN~SD)"),
                {id1, id2});
        }
        if (!(c.r > -1 && c.r < 1)) {
            return makeMessage(
                code::outOfRange, id1,
                CS_TR("the correlation %1,%2 = %3 must lie strictly between −1 and 1"),
                {id1, id2, formatNumber(c.r)});
        }
    }
    for (double p : setup.percentiles) {
        if (auto m = percentileProblem(p)) {
            return m;
        }
    }
    return std::nullopt;
}

} // namespace

double Distribution::nominal() const {
    switch (kind) {
    case Kind::Uniform:
        return (a + b) / 2;
    case Kind::Triangular:
        return b;
    case Kind::Fixed:
    case Kind::Normal:
        break;
    }
    return a;
}

SampledModel modelOf(const FormSpec& form) {
    SampledModel model{form.id, {}, form.outputs.size(), {}};
    for (const auto& input : form.inputs) {
        model.inputs.push_back(&input);
    }
    model.evaluate = [&form](const std::vector<double>& values, double* outputs) {
        const EvalResult r = evaluate(form, values, false, true);
        if (!r.ok()) {
            return false;
        }
        for (std::size_t o = 0; o < form.outputs.size(); ++o) {
            outputs[o] = r.defined(static_cast<int>(o)) ? r.values[o] : monteCarlo::kNoValue;
        }
        return true;
    };
    return model;
}

MonteCarloResult runMonteCarlo(const FormSpec& form, const MonteCarloSetup& setup,
                               const std::function<bool(double)>& progress) {
    return runMonteCarlo(modelOf(form), setup, progress);
}

MonteCarloResult runMonteCarlo(const SampledModel& model, const MonteCarloSetup& setup,
                               const std::function<bool(double)>& progress) {
    using namespace monteCarlo;
    MonteCarloResult out;
    if (auto problem = validate(model, setup)) {
        out.error = std::move(problem);
        return out;
    }
    const std::size_t nIn = model.inputs.size();
    const std::size_t nOut = model.outputs;
    // The normal inputs and the Cholesky factor of their correlation matrix.
    std::vector<std::size_t> normals;
    for (std::size_t i = 0; i < nIn; ++i) {
        if (setup.inputs[i].kind == Distribution::Kind::Normal) {
            normals.push_back(i);
        }
    }
    const auto m = static_cast<Eigen::Index>(normals.size());
    Eigen::MatrixXd corr = Eigen::MatrixXd::Identity(m, m);
    for (const auto& c : setup.correlations) {
        const auto p = static_cast<Eigen::Index>(
            std::find(normals.begin(), normals.end(), static_cast<std::size_t>(c.first)) -
            normals.begin());
        const auto q = static_cast<Eigen::Index>(
            std::find(normals.begin(), normals.end(), static_cast<std::size_t>(c.second)) -
            normals.begin());
        corr(p, q) = corr(q, p) = c.r;
    }
    Eigen::LLT<Eigen::MatrixXd> llt(corr);
    if (llt.info() != Eigen::Success) {
        out.error = makeMessage(code::outOfRange, "",
                                CS_TR("the correlation matrix is not positive definite"));
        return out;
    }
    const Eigen::MatrixXd lower = llt.matrixL();
    const Sampler sampler{model, setup, normals, lower};

    const std::uint64_t blocks = (setup.samples + kBlock - 1) / kBlock;
    const unsigned threads = workerThreads(setup, blocks);
    const std::size_t budget = setup.memoryBudget > 0 ? setup.memoryBudget : kDefaultMemoryBudget;
    const std::size_t perSample = std::max<std::size_t>(nOut, 1) * sizeof(double);
    const bool inMemory = setup.samples <= budget / perSample;
    // Bounded memory: half the budget for the buffer of drawn blocks, a
    // quarter for the gathered values around the order statistics.
    const std::uint64_t chunkBlocks =
        inMemory ? blocks : std::max<std::uint64_t>(1, budget / 2 / (perSample * kBlock));
    const std::uint64_t chunkSamples = std::min<std::uint64_t>(setup.samples, chunkBlocks * kBlock);
    RunControl control{progress, blocks, inMemory ? 1 : 2};
    std::vector<BlockResult> results(blocks);
    // One array per output, indexed by sample (kNoValue where there is none):
    // the workers write their blocks in place, and the statistics read the
    // values in sample order without gathering copies. Not zeroed here: each
    // worker touches (and page-faults) its own blocks.
    SampleStorage storage(nOut * static_cast<std::size_t>(chunkSamples));
    std::vector<double*> columns(nOut);
    for (std::size_t o = 0; o < nOut; ++o) {
        columns[o] = storage.data() + o * chunkSamples;
    }
    // After the first pass over the samples: the run's error or its
    // cancellation, else its failed samples; false when there are no
    // statistics to compute.
    const auto firstPassDone = [&] {
        if (control.exhausted) {
            out.error =
                makeMessage(code::outOfRange, "",
                            CS_TR("the normal distributions together lie almost entirely outside the valid ranges: almost no sample falls inside all of them"));
            return false;
        }
        out.samples = setup.samples;
        if (control.cancelled) {
            out.cancelled = true;
            return false;
        }
        out.outputs.assign(nOut, std::nullopt);
        for (const auto& block : results) {
            out.failedSamples += block.failed;
        }
        return true;
    };
    if (inMemory) {
        drawBlocks(sampler, 0, blocks, columns, &results, threads, control);
        if (firstPassDone()) {
            statisticsInMemory(setup, columns, results, threads, out);
        }
    } else {
        BoundedRun run{sampler, blocks, chunkBlocks, columns, results, threads, budget, control};
        statisticsBounded(run, firstPassDone, out);
    }
    return out;
}

} // namespace crashspeed
