// Benchmark (prints figures; asserts nothing): core evaluations per second on
// one core, each beside a reference measured in the same run.
#include "band.h"
#include "montecarlo.h"
#include "registry.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

using namespace crashspeed;
using Clock = std::chrono::steady_clock;

namespace {

volatile double sink = 0;

// Evaluations per second of a form at its defaults, with sp varied a little
// so that nothing is constant-folded.
double evalsPerSecond(const FormSpec& form, double seconds, bool quiet) {
    std::vector<double> values = form.defaults();
    const int sp = form.inputIndex(form.mainInput);
    const double base = values[static_cast<std::size_t>(sp)];
    std::uint64_t n = 0;
    const auto start = Clock::now();
    auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - start).count(); };
    while (elapsed() < seconds) {
        for (int k = 0; k < 1000; ++k) {
            values[static_cast<std::size_t>(sp)] = base + 1e-6 * (k & 63);
            const EvalResult r = evaluate(form, values, false, quiet);
            sink = sink + r.values[0];
        }
        n += 1000;
    }
    return static_cast<double>(n) / elapsed();
}

// Reference: eq. (34) and (24) written inline, no descriptor, no validation.
double referencePerSecond(double seconds) {
    std::uint64_t n = 0;
    const auto start = Clock::now();
    auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - start).count(); };
    while (elapsed() < seconds) {
        for (int k = 0; k < 1000; ++k) {
            const double sp = 16 + 1e-6 * (k & 63), mu = 0.6, p = 0.08;
            const double v = std::sqrt(2 * 9.81 * (mu + p) * (sp - 2 - mu) / ((1 + mu * mu) * std::sqrt(1 + p * p)));
            sink = sink + v * 3.6 * (1 + 80.0 / 1460) / 0.9;
        }
        n += 1000;
    }
    return static_cast<double>(n) / elapsed();
}

} // namespace

int main() {
    const double seconds = 1.0;
    std::printf("core evaluations per second, one core (target: throw-searle >= 1e7, throw-flight-searle >= 1e6)\n");
    const double reference = referencePerSecond(seconds);
    std::printf("  reference (eq. (34) inline, no descriptor): %12.0f /s\n", reference);
    for (const char* id : {"throw-searle", "throw-flight-searle", "throw-reconstruction", "throw-analysis", "throw-flight"}) {
        if (const FormSpec* form = findForm(id)) {
            const double rate = evalsPerSecond(*form, seconds, false);
            const double quiet = evalsPerSecond(*form, seconds, true);
            std::printf("  %-22s %12.0f /s with warnings, %12.0f /s without (batch, bands, Monte Carlo)\n", id, rate, quiet);
        }
    }
    // Bands: one ranged input, one evaluation with its band search.
    const FormSpec& searle = *findForm("throw-searle");
    std::vector<InputValue> values;
    for (double v : searle.defaults()) {
        values.push_back(InputValue::fixed(v));
    }
    values[static_cast<std::size_t>(searle.inputIndex("mu"))] = InputValue::range(0.55, 0.65);
    values[static_cast<std::size_t>(searle.inputIndex("sp"))] = InputValue::range(15, 17);
    const auto start = Clock::now();
    int runs = 0, samples = 0;
    while (std::chrono::duration<double>(Clock::now() - start).count() < seconds) {
        samples = evaluateWithBands(searle, values).samples;
        ++runs;
    }
    std::printf("  band search, throw-searle with 2 ranges: %.3f ms each (%d evaluations)\n",
                1e3 * std::chrono::duration<double>(Clock::now() - start).count() / runs, samples);
    // Monte Carlo in process: 1,000,000 samples, six uncertain inputs.
    const FormSpec& rec = *findForm("throw-reconstruction");
    MonteCarloSetup mc;
    for (double v : rec.defaults()) {
        mc.inputs.push_back(Distribution::fixed(v));
    }
    auto set = [&](const char* id, Distribution d) { mc.inputs[static_cast<std::size_t>(rec.inputIndex(id))] = d; };
    set("h", Distribution::uniform(0.9, 1.1));
    set("sp", Distribution::normal(16, 0.5));
    set("s0", Distribution::uniform(1.5, 2.5));
    set("p", Distribution::uniform(7, 9));
    set("theta", Distribution::triangular(10, 16, 25));
    set("mu", Distribution::normal(0.6, 0.05));
    mc.samples = 1000000;
    for (int threads : {1, 2}) {
        mc.threads = threads;
        const auto t0 = Clock::now();
        const auto r = runMonteCarlo(rec, mc);
        std::printf("  Monte Carlo throw-reconstruction, 1e6 samples, 6 inputs, %d thread(s): %.3f s (failed %llu)\n", threads,
                    std::chrono::duration<double>(Clock::now() - t0).count(), static_cast<unsigned long long>(r.failedSamples));
    }
    return sink == 12345.678 ? 1 : 0;
}
