// Fuzzes runMonteCarlo (core/montecarlo.h) with small sample counts (≤ 200)
// and arbitrary distributions, correlations and percentiles. Invariants: no
// crash or sanitizer report; an invalid set-up is an error, never a result;
// otherwise every statistic is finite and consistent (used + failed = samples,
// min ≤ percentiles, mean ≤ max, sd ≥ 0, histogram counts sum to used).
#include "fuzz_support.h"

#include "montecarlo.h"
#include "registry.h"

#include <numeric>
#include <string>

using namespace crashspeed;
using crashspeed::fuzz::Bytes;

namespace {

Distribution distribution(Bytes& in, const InputSpec& input) {
    if (input.isChoice()) {
        // Choices are fixed; now and then something else, which must be refused.
        const std::uint8_t how = in.byte();
        if (how % 16 == 15) {
            return Distribution::uniform(0, static_cast<double>(input.choices.size() - 1));
        }
        return Distribution::fixed(static_cast<double>(how % input.choices.size()));
    }
    auto v = [&] { return in.value(input.min, input.max, input.defaultValue); };
    switch (in.byte() % 5) {
    case 1: {
        const double lo = v();
        return Distribution::uniform(lo, v());
    }
    case 2: {
        const double mean = v();
        // The spread: a fraction of the range, or anything at all.
        const double sd = in.byte() % 4 == 0 ? in.raw() : (input.max - input.min) * in.unit() * 0.5;
        return Distribution::normal(mean, sd);
    }
    case 3: {
        const double a = v();
        const double b = v();
        return Distribution::triangular(a, b, v());
    }
    case 4: return Distribution::fixed(v());
    default: return Distribution::fixed(input.defaultValue);
    }
}

bool close(double a, double b) {
    return std::abs(a - b) <= 1e-9 * std::max(std::abs(a), std::abs(b)) + 1e-300;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    Bytes in(data, size);
    const FormSpec& form = fuzz::formOf(in.byte());
    const std::size_t n = form.inputs.size();

    MonteCarloSetup setup;
    setup.samples = 1 + in.below(200);
    setup.seed = static_cast<std::uint64_t>(in.byte()) << 8 | in.byte();
    setup.threads = 1 + static_cast<int>(in.below(2));
    setup.histogramBins = static_cast<int>(in.byte()) - 8;  // ≤ 0 means one bin
    for (std::size_t i = 0; i < n; ++i) {
        setup.inputs.push_back(distribution(in, form.inputs[i]));
    }
    for (std::size_t c = in.below(4); c > 0; --c) {
        const int first = static_cast<int>(in.byte()) - 1;  // −1: invalid
        const int second = static_cast<int>(in.byte()) - 1;
        const double r = in.byte() % 4 == 0 ? in.raw() : in.unit() * 2 - 1;
        setup.correlations.push_back({first % static_cast<int>(n + 1), second % static_cast<int>(n + 1), r});
    }
    if (in.byte() % 4 == 0) {
        setup.percentiles.push_back(in.byte() % 8 == 0 ? in.raw() : in.unit() * 100);
    }

    const MonteCarloResult result = runMonteCarlo(form, setup);
    if (result.error) {
        FUZZ_CHECK(!result.error->code.empty(), "an error without a code");
        FUZZ_CHECK(result.outputs.empty(), "an error with statistics");
        return 0;
    }
    FUZZ_CHECK(!result.cancelled, "cancelled without a progress callback");
    FUZZ_CHECK(result.samples == setup.samples, "sample count");
    FUZZ_CHECK(result.failedSamples <= result.samples, "more failures than samples");
    FUZZ_CHECK(result.outputs.size() == form.outputs.size(), "one statistic per output");
    for (std::size_t o = 0; o < result.outputs.size(); ++o) {
        const auto& st = result.outputs[o];
        if (!st) {
            continue;
        }
        const std::string name = form.id + "." + form.outputs[o].id;
        const char* what = name.c_str();
        FUZZ_CHECK(st->used > 0 && st->used + st->failed == setup.samples, what);
        FUZZ_CHECK(st->failed >= result.failedSamples, what);
        for (double x : {st->mean, st->sd, st->min, st->max, st->histogram.low, st->histogram.high}) {
            FUZZ_CHECK(std::isfinite(x), (name + ": a statistic is not finite").c_str());
        }
        FUZZ_CHECK(st->sd >= 0 && st->min <= st->max, what);
        FUZZ_CHECK((st->min <= st->mean || close(st->min, st->mean)) &&
                       (st->mean <= st->max || close(st->mean, st->max)),
                   (name + ": mean outside [min, max]").c_str());
        FUZZ_CHECK(st->percentiles.size() == setup.percentiles.size(), what);
        for (double p : st->percentiles) {
            FUZZ_CHECK(std::isfinite(p) && st->min <= p && p <= st->max,
                       (name + ": percentile not finite or outside [min, max]").c_str());
        }
        const auto counted = std::accumulate(st->histogram.counts.begin(), st->histogram.counts.end(),
                                             std::uint64_t{0});
        FUZZ_CHECK(counted == st->used, (name + ": histogram counts do not sum to the samples used").c_str());
    }
    return 0;
}
