// Fuzzes every form's evaluate() (core/form.h) and evaluateWithBands()
// (core/band.h) with arbitrary doubles: NaN, ±inf, denormals, huge, negative,
// values at and just past each parameter's limits, and ranges of them.
// Invariants: no crash or sanitizer report; an output is finite unless the
// result is an error (and an error defines no output); every band is finite,
// min ≤ max and holds the nominal value; the band search stays within its
// budget of evaluations.
#include "fuzz_support.h"

#include "band.h"
#include "registry.h"

#include <string>

using namespace crashspeed;
using crashspeed::fuzz::Bytes;

namespace {

// At most this many inputs are ranged in one case: the band search costs
// O(4096 + outputs · dims) evaluations, which keeps each run fast.
constexpr std::size_t kMaxRangedInputs = 4;

void checkResult(const FormSpec& form, const EvalResult& r, const char* where) {
    if (!r.ok()) {
        FUZZ_CHECK(!r.error->code.empty(), where);
        FUZZ_CHECK(r.definedMask == 0, where);
        return;
    }
    FUZZ_CHECK((r.definedMask >> form.outputs.size()) == 0, "a bit beyond the outputs is set");
    for (std::size_t o = 0; o < form.outputs.size(); ++o) {
        if (const auto v = r.output(static_cast<int>(o))) {
            FUZZ_CHECK(std::isfinite(*v), (form.id + "." + form.outputs[o].id + " is not finite").c_str());
        }
    }
    for (const auto& step : r.steps) {
        FUZZ_CHECK(std::isfinite(step.value), (form.id + " step " + step.symbol + " is not finite").c_str());
    }
    for (const auto& w : r.warnings) {
        FUZZ_CHECK(!w.code.empty(), "a warning without a code");
    }
}

// The search's budget: the grid (4096 points, or 2^k when k > 12), then per
// output and sense kSweeps sweeps of k golden-section line searches of 42
// evaluations (band.cpp).
long long sampleBudget(std::size_t dims, std::size_t outputs) {
    const long long grid = std::max<long long>(4096, 1LL << dims);
    return grid + static_cast<long long>(2 * outputs * 3 * dims * 42);
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    Bytes in(data, size);
    const FormSpec& form = fuzz::formOf(in.byte());
    const std::size_t n = form.inputs.size();
    const bool steps = (in.byte() & 1U) != 0;

    // Fixed values: each input keeps its default unless the bytes say otherwise.
    std::vector<double> values = form.defaults();
    std::vector<InputValue> ranged(n);
    std::size_t rangedCount = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const InputSpec& input = form.inputs[i];
        ranged[i] = InputValue::fixed(values[i]);
        const std::uint8_t how = in.byte();
        if (input.isChoice()) {
            // A choice index, occasionally an invalid one (fraction, negative, too big).
            values[i] = how % 8 == 7 ? in.value(-1, static_cast<double>(input.choices.size()), 0)
                                     : static_cast<double>(how % input.choices.size());
            ranged[i] = InputValue::fixed(values[i]);
            continue;
        }
        switch (how % 4) {
        case 0: break;  // the default
        case 1:
        case 2:
            values[i] = in.value(input.min, input.max, input.defaultValue);
            ranged[i] = InputValue::fixed(values[i]);
            break;
        case 3:
            if (rangedCount < kMaxRangedInputs) {
                double lo = in.value(input.min, input.max, input.defaultValue);
                double hi = in.value(input.min, input.max, input.defaultValue);
                if ((how & 0x80U) != 0 && lo > hi) {
                    std::swap(lo, hi);  // mostly well-ordered; sometimes inverted
                }
                ranged[i] = InputValue::range(lo, hi);
                values[i] = ranged[i].value;
                ++rangedCount;
            }
            break;
        }
    }

    const EvalResult r = evaluate(form, values, steps);
    checkResult(form, r, "evaluate");

    const BandedResult b = evaluateWithBands(form, ranged, steps);
    checkResult(form, b.nominal, "evaluateWithBands");
    FUZZ_CHECK(b.samples >= 0 && b.failedSamples >= 0 && b.failedSamples <= b.samples, "sample counts");
    std::size_t dims = 0;
    for (const auto& v : ranged) {
        dims += v.ranged() && *v.lo < *v.hi ? 1 : 0;
    }
    FUZZ_CHECK(b.samples <= sampleBudget(dims, form.outputs.size()), "the band search exceeded its budget");
    if (!b.nominal.ok() || !b.hasBands()) {
        return 0;
    }
    FUZZ_CHECK(b.bands.size() == form.outputs.size(), "one band per output");
    for (std::size_t o = 0; o < b.bands.size(); ++o) {
        const auto& band = b.bands[o];
        const auto nominal = b.nominal.output(static_cast<int>(o));
        const std::string name = form.id + "." + form.outputs[o].id;
        if (!band) {
            FUZZ_CHECK(!nominal, (name + ": a defined output without a band").c_str());
            continue;
        }
        FUZZ_CHECK(std::isfinite(band->min) && std::isfinite(band->max), (name + ": band not finite").c_str());
        FUZZ_CHECK(band->min <= band->max, (name + ": band min > max").c_str());
        if (nominal) {
            FUZZ_CHECK(band->min <= *nominal && *nominal <= band->max,
                       (name + ": the band does not hold the nominal value").c_str());
        }
    }
    return 0;
}
