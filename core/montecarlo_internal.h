// Internal to montecarlo*.cpp: the sampling pass, its threads, what both statistics share.
#pragma once

#include "montecarlo.h"

#include <Eigen/Core>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <thread>
#include <vector>

namespace crashspeed::monteCarlo {

inline constexpr std::uint64_t kBlock = 4096; // samples per generator block

// Marks a sample without a value in the per-output arrays: evaluate() never
// returns a non-finite output, so NaN cannot be a real value.
inline constexpr double kNoValue = std::numeric_limits<double>::quiet_NaN();

struct BlockResult {
    std::vector<std::uint64_t> undefined; // per output
    std::uint64_t failed = 0;
};

// ---- drawing the samples (montecarlo_sampling.cpp) --------------------------------

// Uninitialised storage for the per-output sample arrays. A million samples
// of eleven outputs is 88 MB: touched in 4 KiB pages that is 22,000 page
// faults, which cost more than the sampling itself on a virtual machine. On
// Linux the storage asks for transparent huge pages (2 MiB), when the system
// allows them on request; elsewhere, or without them, it is ordinary memory.
class SampleStorage {
  public:
    explicit SampleStorage(std::size_t count);
    ~SampleStorage();
    SampleStorage(const SampleStorage&) = delete;
    SampleStorage& operator=(const SampleStorage&) = delete;
    double* data() const { return data_; }

  private:
    double* data_ = nullptr;
    std::size_t bytes_ = 0; // mmap'ed size, 0 when on the heap
    std::unique_ptr<double[]> heap_;
};

// Draws the samples of one generator block and evaluates the form on them.
struct Sampler {
    const SampledModel& model;
    const MonteCarloSetup& setup;
    const std::vector<std::size_t>& normals; // the normal inputs
    const Eigen::MatrixXd& lower;            // Cholesky factor of their correlations

    // Writes the outputs of block b's samples to columns[o][offset + s]
    // (kNoValue where there is none) and counts what failed in `block`.
    // False when the block ran out of truncated-normal draws.
    bool draw(std::uint64_t b, const std::vector<double*>& columns, std::size_t offset,
              BlockResult& block, const std::atomic<bool>& exhausted) const;
};

// What a run shares between its threads: cancellation, the end of the
// truncated-normal budget, and progress over all the passes of a run.
struct RunControl {
    const std::function<bool(double)>& progress;
    std::uint64_t blocks; // per pass
    int passes;           // expected passes over the samples (1 or 2)
    std::atomic<bool> cancelled{false};
    std::atomic<bool> exhausted{false};
    std::atomic<std::uint64_t> done{0}; // blocks drawn, over all passes

    void blockDone();
    bool stopped() const {
        return cancelled.load(std::memory_order_relaxed) ||
               exhausted.load(std::memory_order_relaxed);
    }
};

unsigned workerThreads(const MonteCarloSetup& setup, std::uint64_t blocks);

// Runs work() on `threads` threads (the calling one among them).
template <typename Work> void onThreads(unsigned threads, Work&& work) {
    std::vector<std::thread> pool;
    for (unsigned t = 1; t < threads; ++t) {
        pool.emplace_back(work);
    }
    work();
    for (auto& t : pool) {
        t.join();
    }
}

// Draws blocks [first, last) in parallel; block b's samples go to
// columns[o][(b − first)·kBlock + s]. results (when given) gets each block's counts.
void drawBlocks(const Sampler& sampler, std::uint64_t first, std::uint64_t last,
                const std::vector<double*>& columns, std::vector<BlockResult>* results,
                unsigned threads, RunControl& control);

// Runs statistic(o) for every output o, one output per thread at a time.
template <typename Statistic>
void forEachOutput(std::size_t nOut, unsigned threads, Statistic&& statistic) {
    std::atomic<std::size_t> next{0};
    onThreads(std::clamp(threads, 1U, static_cast<unsigned>(std::max<std::size_t>(nOut, 1))), [&] {
        for (std::size_t o = next.fetch_add(1); o < nOut; o = next.fetch_add(1)) {
            statistic(o);
        }
    });
}

// ---- what both ways of the statistics share (montecarlo_statistics.cpp) -----------

// The 0-based ranks whose order statistics give the percentiles of n values:
// floor(rank) and the next one, two per percentile (Hyndman–Fan type 7).
std::vector<std::size_t> percentileRanks(std::size_t n, const std::vector<double>& percents);

// The percentiles from the order statistics `at` at percentileRanks(n, percents).
std::vector<double> percentilesFrom(std::size_t n, const std::vector<double>& percents,
                                    const std::vector<double>& at);

// Mean and standard deviation by Welford's method, in sample order, over the
// values divided by `scale` (1, or the largest magnitude when the squared
// deviations of finite outputs beyond about 1e154 overflow).
struct Welford {
    double scale = 1.0;
    double running = 0, m2 = 0;
    std::uint64_t k = 0;

    void add(double value) {
        const double v = value / scale;
        ++k;
        const double delta = v - running;
        running += delta / static_cast<double>(k);
        m2 += delta * (v - running);
    }
    double mean() const { return running * scale; }
    double sd() const { return k > 1 ? std::sqrt(m2 / static_cast<double>(k - 1)) * scale : 0.0; }
};

// The bins of an output's histogram: `bins` equal bins from min to max.
struct HistogramBins {
    double min;
    int bins;
    double width;
    double halfWidth; // halves where max − min overflows (max/2 − min/2 cannot)

    HistogramBins(double lo, double hi, int count)
        : min(lo), bins(std::max(1, count)), width((hi - lo) / bins),
          halfWidth(std::isfinite(width) ? 0.0 : (hi / 2 - lo / 2) / bins) {}
    std::size_t of(double v) const {
        const double position = halfWidth > 0 ? (v / 2 - min / 2) / halfWidth
                                : width > 0   ? (v - min) / width
                                              : 0.0;
        return static_cast<std::size_t>(std::min(position, static_cast<double>(bins - 1)));
    }
};

// ---- every sample in memory (montecarlo_statistics.cpp) ---------------------------

// The statistics of each output from its array of every sample (kNoValue
// where there is none), into out.outputs; reorders the arrays.
void statisticsInMemory(const MonteCarloSetup& setup, const std::vector<double*>& samples,
                        const std::vector<BlockResult>& results, unsigned threads,
                        MonteCarloResult& out);

// ---- bounded memory: the samples drawn again (montecarlo_bounded.cpp) -------------

// A run whose samples do not fit its memory budget: what its passes share.
struct BoundedRun {
    const Sampler& sampler;
    std::uint64_t blocks;                // generator blocks of the run
    std::uint64_t chunkBlocks;           // blocks the buffer holds
    const std::vector<double*>& columns; // the buffer, one array per output
    std::vector<BlockResult>& results;   // each block's counts, from the first pass
    unsigned threads;
    std::size_t budget; // bytes
    RunControl& control;
};

// Draws the samples in passes; after the first calls firstPassDone() and,
// when it returns true, computes the statistics of every output into out
// with the digits of statisticsInMemory().
void statisticsBounded(BoundedRun& run, const std::function<bool()>& firstPassDone,
                       MonteCarloResult& out);

} // namespace crashspeed::monteCarlo
