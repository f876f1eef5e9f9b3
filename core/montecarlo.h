// Monte Carlo uncertainty for any form: each numeric input fixed, uniform,
// normal (truncated to its valid range, optionally correlated) or triangular.
// Reproducible: the same setup and seed give the same digits whatever the
// number of threads and the memory budget (samples are drawn in fixed blocks,
// each block from its own generator, and gathered in block order).
//
// Bounded memory: a run whose sample values (N × outputs × 8 bytes) fit the
// memory budget keeps them all; a larger one draws them again, block by
// block, in two passes or more (the first for the moments and a histogram of
// the values, the next for the exact order statistics and the histogram), so
// that it needs about the budget whatever N, with the same digits.
#pragma once

#include "form.h"

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace crashspeed {

struct Distribution {
    enum class Kind { Fixed, Uniform, Normal, Triangular };
    Kind kind = Kind::Fixed;
    double a = 0;  // Fixed: value; Uniform: low; Normal: mean; Triangular: min
    double b = 0;  // Uniform: high; Normal: standard deviation; Triangular: mode
    double c = 0;  // Triangular: max

    static Distribution fixed(double v) { return {Kind::Fixed, v, 0, 0}; }
    static Distribution uniform(double lo, double hi) { return {Kind::Uniform, lo, hi, 0}; }
    static Distribution normal(double mean, double sd) { return {Kind::Normal, mean, sd, 0}; }
    static Distribution triangular(double lo, double mode, double hi) { return {Kind::Triangular, lo, mode, hi}; }
    double nominal() const;
};

struct Correlation {
    int first;   // input indices; both must be normal
    int second;
    double r;    // in (−1, 1)
};

struct MonteCarloSetup {
    std::vector<Distribution> inputs;  // one per form input (display units)
    std::vector<Correlation> correlations;
    std::uint64_t samples = 10000;
    std::uint64_t seed = 1;
    std::vector<double> percentiles = {5, 50, 95};  // in percent
    int histogramBins = 40;
    int threads = 0;  // 0: std::thread::hardware_concurrency()
    // Bytes for the sample values; 0: 256 MiB. Larger runs draw the samples
    // again rather than keep them (the same results, in more time).
    std::size_t memoryBudget = 0;
};

struct Histogram {
    double low = 0, high = 0;
    std::vector<std::uint64_t> counts;
};

struct OutputStatistics {
    std::uint64_t used = 0;    // samples in the statistics
    std::uint64_t failed = 0;  // samples left out: no physical solution, or undefined output
    double mean = 0, sd = 0, min = 0, max = 0;
    std::vector<double> percentiles;  // parallel to MonteCarloSetup::percentiles
    Histogram histogram;
};

struct MonteCarloResult {
    std::optional<Message> error;                       // invalid setup
    std::uint64_t samples = 0;
    std::uint64_t failedSamples = 0;                    // evaluations with no physical solution
    std::vector<std::optional<OutputStatistics>> outputs;  // nullopt: no valid sample
    bool cancelled = false;
};

// Whether the parameters make a distribution, whatever the input's valid
// range: a uniform's ends in order, a normal's finite mean and positive
// standard deviation, a triangular's min ≤ mode ≤ max with min < max. The
// one rule for the Monte Carlo run, case files and the GUI's fields.
std::optional<Message> shapeProblem(const Distribution& d, const std::string& inputId);

// Whether a percentile to report is one: 0 to 100 (in percent). The rule of
// the run and of the GUI's percentile field.
std::optional<Message> percentileProblem(double percent);

// What a run samples: the inputs (their valid ranges check the set-up and
// truncate the normals), the number of outputs, and the evaluation of one
// sample, which writes every output (NaN where undefined) and returns false
// where the sample has no physical solution. It is called from several
// threads at once. A form is one (modelOf); a chain of forms another
// (chain.h, chainModel).
struct SampledModel {
    std::string id;  // for messages
    std::vector<const InputSpec*> inputs;
    std::size_t outputs = 0;
    std::function<bool(const std::vector<double>& values, double* outputs)> evaluate;
};

SampledModel modelOf(const FormSpec& form);

// progress(fraction) is called from worker threads now and then; returning
// false cancels the run (the result then says cancelled).
MonteCarloResult runMonteCarlo(const SampledModel& model, const MonteCarloSetup& setup,
                               const std::function<bool(double)>& progress = {});
MonteCarloResult runMonteCarlo(const FormSpec& form, const MonteCarloSetup& setup,
                               const std::function<bool(double)>& progress = {});

// Percentile (0..100) of sorted-or-not values by linear interpolation between
// order statistics (Hyndman–Fan type 7); reorders the vector.
double percentileOf(std::vector<double>& values, double percent);
// Several percentiles at once (in the order given); reorders the vector.
std::vector<double> percentilesOf(std::vector<double>& values, const std::vector<double>& percents);

} // namespace crashspeed
