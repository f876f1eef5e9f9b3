#include "montecarlo.h"

#include "tr.h"

#include <Eigen/Cholesky>

#ifdef __linux__
#include <sys/mman.h>
#endif

#include <algorithm>
#include <atomic>
#include <bit>
#include <cmath>
#include <limits>
#include <memory>
#include <numeric>
#include <span>
#include <thread>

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

constexpr std::uint64_t kBlock = 4096; // samples per generator block
// Memory for the sample values of a run (MonteCarloSetup::memoryBudget = 0).
constexpr std::size_t kDefaultMemoryBudget = std::size_t{256} << 20;
constexpr int kMaxRejections = 10000;  // truncated-normal draws per sample
// Truncated-normal draws per sample on average over a block. Each normal input
// alone has at least 1e-3 of its mass inside its range (validate()), but
// together they may have almost none; without this budget every sample would
// then make kMaxRejections draws (minutes for --mc 100000).
constexpr std::uint64_t kMeanRejections = 1000;

std::uint64_t splitmix64(std::uint64_t& state) {
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
}

// xoshiro256**: fast, and the same sequence on every platform.
class Generator {
  public:
    Generator(std::uint64_t seed, std::uint64_t block) {
        std::uint64_t state = seed ^ (block * 0xD1B54A32D192ED03ULL);
        for (auto& word : s_) {
            word = splitmix64(state);
        }
    }
    std::uint64_t next() {
        const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
        const std::uint64_t t = s_[1] << 17;
        s_[2] ^= s_[0];
        s_[3] ^= s_[1];
        s_[1] ^= s_[2];
        s_[0] ^= s_[3];
        s_[2] ^= t;
        s_[3] = rotl(s_[3], 45);
        return result;
    }
    // Uniform on (0, 1), never 0 or 1.
    double uniform() { return (static_cast<double>(next() >> 11) + 0.5) * 0x1.0p-53; }
    // Standard normal by the Box–Muller transform (one value per call).
    double normal() {
        if (hasSpare_) {
            hasSpare_ = false;
            return spare_;
        }
        const double r = std::sqrt(-2.0 * std::log(uniform()));
        const double phi = 2.0 * 3.141592653589793 * uniform();
        spare_ = r * std::sin(phi);
        hasSpare_ = true;
        return r * std::cos(phi);
    }

  private:
    static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
    std::uint64_t s_[4];
    double spare_ = 0;
    bool hasSpare_ = false;
};

double triangular(double u, double lo, double mode, double hi) {
    const double f = (mode - lo) / (hi - lo);
    return u < f ? lo + std::sqrt(u * (hi - lo) * (mode - lo))
                 : hi - std::sqrt((1 - u) * (hi - lo) * (hi - mode));
}

// Probability that N(mean, sd) lies inside the parameter's range.
double massInside(const InputSpec& input, double mean, double sd) {
    auto cdf = [&](double x) { return 0.5 * std::erfc(-(x - mean) / (sd * std::sqrt(2.0))); };
    return cdf(input.max) - cdf(input.min);
}

std::optional<Message> validate(const FormSpec& form, const MonteCarloSetup& setup) {
    if (setup.inputs.size() != form.inputs.size()) {
        return makeMessage(code::unknownParameter, "", CS_TR("%1 expects %2 inputs"),
                           {form.id, std::to_string(form.inputs.size())});
    }
    if (setup.samples == 0 || setup.samples > 100'000'000) {
        return makeMessage(code::outOfRange, "mc",
                           CS_TR("the number of samples must be 1 to 100000000, not %1"),
                           {std::to_string(setup.samples)});
    }
    for (std::size_t i = 0; i < form.inputs.size(); ++i) {
        const InputSpec& input = form.inputs[i];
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
            if (d.a > d.b)  // an inverted range is malformed, whatever its ends
                return invertedRange(input.id, d.a, d.b);
            if (auto m = check(d.a))
                return m;
            if (auto m = check(d.b))
                return m;
            if (auto m = shapeProblem(d, input.id))
                return m;
            break;
        case K::Triangular:
            if (auto m = check(d.a))
                return m;
            if (auto m = check(d.c))
                return m;
            if (auto m = shapeProblem(d, input.id))
                return m;
            break;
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
        const auto n = static_cast<int>(form.inputs.size());
        if (c.first < 0 || c.second < 0 || c.first >= n || c.second >= n || c.first == c.second) {
            return makeMessage(code::unknownParameter, "",
                               CS_TR("a correlation must name two different inputs"));
        }
        const auto& id1 = form.inputs[static_cast<std::size_t>(c.first)].id;
        const auto& id2 = form.inputs[static_cast<std::size_t>(c.second)].id;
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

struct BlockResult {
    std::vector<std::uint64_t> undefined; // per output
    std::uint64_t failed = 0;
};

// Uninitialised storage for the per-output sample arrays. A million samples
// of eleven outputs is 88 MB: touched in 4 KiB pages that is 22,000 page
// faults, which cost more than the sampling itself on a virtual machine. On
// Linux the storage asks for transparent huge pages (2 MiB), when the system
// allows them on request; elsewhere, or without them, it is ordinary memory.
class SampleStorage {
  public:
    explicit SampleStorage(std::size_t count) {
        const std::size_t bytes = std::max<std::size_t>(count, 1) * sizeof(double);
#ifdef __linux__
        constexpr std::size_t kHuge = std::size_t{1} << 21;
        if (bytes >= kHuge) {
            bytes_ = (bytes + kHuge - 1) / kHuge * kHuge;
            void* p = mmap(nullptr, bytes_, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
            if (p != MAP_FAILED) {
                madvise(p, bytes_, MADV_HUGEPAGE);  // advice only: failure is harmless
                data_ = static_cast<double*>(p);
                return;
            }
        }
        bytes_ = 0;
#endif
        heap_.reset(new double[bytes / sizeof(double)]);  // NOLINT(cppcoreguidelines-owning-memory)
        data_ = heap_.get();
    }
    ~SampleStorage() {
#ifdef __linux__
        if (bytes_ > 0) {
            munmap(data_, bytes_);
        }
#endif
    }
    SampleStorage(const SampleStorage&) = delete;
    SampleStorage& operator=(const SampleStorage&) = delete;
    double* data() const { return data_; }

  private:
    double* data_ = nullptr;
    std::size_t bytes_ = 0;  // mmap'ed size, 0 when on the heap
    std::unique_ptr<double[]> heap_;
};

// Marks a sample without a value in the per-output arrays: evaluate() never
// returns a non-finite output, so NaN cannot be a real value.
constexpr double kNoValue = std::numeric_limits<double>::quiet_NaN();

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

namespace {

// Interpolates between the order statistics low (rank k) and high (k + 1).
double interpolate(double low, double high, double fraction) {
    if (!std::isfinite(high - low)) {
        // The order statistics are finite but so far apart that their
        // difference overflows: the same interpolation, written without it.
        return (1 - fraction) * low + fraction * high;
    }
    return low + fraction * (high - low);
}

// The 0-based ranks whose order statistics give the percentiles of n values:
// floor(rank) and the next one, two per percentile (Hyndman–Fan type 7).
std::vector<std::size_t> percentileRanks(std::size_t n, const std::vector<double>& percents) {
    std::vector<std::size_t> ranks;
    ranks.reserve(2 * percents.size());
    for (const double percent : percents) {
        const double rank = percent / 100.0 * static_cast<double>(n - 1);
        const auto k = static_cast<std::size_t>(std::floor(rank));
        ranks.push_back(k);
        ranks.push_back(std::min(k + 1, n - 1));
    }
    return ranks;
}

// The percentiles from the order statistics `at` at percentileRanks(n, percents).
std::vector<double> percentilesFrom(std::size_t n, const std::vector<double>& percents, const std::vector<double>& at) {
    std::vector<double> out(percents.size(), 0.0);
    for (std::size_t i = 0; i < percents.size(); ++i) {
        const double rank = percents[i] / 100.0 * static_cast<double>(n - 1);
        out[i] = interpolate(at[2 * i], at[2 * i + 1], rank - std::floor(rank));
    }
    return out;
}

// The values at 0-based positions `ranks` of the sorted order, without
// sorting. A large range is cut into 4096 bins between its minimum and
// maximum: the bin of a value is monotone in the value, so one counting pass
// tells which bin holds each rank; a second pass gathers the values of those
// bins only, and nth_element picks within them. The same order statistics,
// so the same values, as nth_element over the whole range, in two passes.
std::vector<double> orderStatistics(std::span<double> values, const std::vector<std::size_t>& ranks) {
    std::vector<double> out(ranks.size(), 0.0);
    constexpr std::size_t kBins = 4096;
    const auto [minIt, maxIt] = std::minmax_element(values.begin(), values.end());
    const double lo = *minIt;
    const double hi = *maxIt;
    const double scale = static_cast<double>(kBins) / (hi - lo);
    if (values.size() < 4 * kBins || !(hi > lo) || !std::isfinite(scale) || !(scale > 0)) {
        // Small, constant, or spread beyond what the bins resolve: select directly.
        for (std::size_t i = 0; i < ranks.size(); ++i) {
            const auto kth = values.begin() + static_cast<std::ptrdiff_t>(ranks[i]);
            std::nth_element(values.begin(), kth, values.end());
            out[i] = *kth;
        }
        return out;
    }
    const auto binOf = [lo, scale](double v) {
        const double position = (v - lo) * scale;
        return position >= static_cast<double>(kBins - 1) ? kBins - 1 : static_cast<std::size_t>(position);
    };
    std::vector<std::size_t> count(kBins, 0);
    for (const double v : values) {
        ++count[binOf(v)];
    }
    std::vector<std::size_t> first(kBins, 0);  // the rank of each bin's smallest value
    for (std::size_t b = 1; b < kBins; ++b) {
        first[b] = first[b - 1] + count[b - 1];
    }
    std::vector<std::size_t> binOfRank(ranks.size());
    std::vector<std::vector<double>> gathered(kBins);
    std::vector<char> wanted(kBins, 0);
    for (std::size_t i = 0; i < ranks.size(); ++i) {
        const auto b = static_cast<std::size_t>(std::upper_bound(first.begin(), first.end(), ranks[i]) - first.begin()) - 1;
        binOfRank[i] = b;
        if (!wanted[b]) {
            wanted[b] = 1;
            gathered[b].reserve(count[b]);
        }
    }
    for (const double v : values) {
        const std::size_t b = binOf(v);
        if (wanted[b]) {
            gathered[b].push_back(v);
        }
    }
    for (std::size_t i = 0; i < ranks.size(); ++i) {
        std::vector<double>& bin = gathered[binOfRank[i]];
        const auto kth = bin.begin() + static_cast<std::ptrdiff_t>(ranks[i] - first[binOfRank[i]]);
        std::nth_element(bin.begin(), kth, bin.end());
        out[i] = *kth;
    }
    return out;
}

// percentilesOf() on any contiguous range (the Monte Carlo sample arrays):
// each percentile interpolates between the order statistics at floor(rank)
// and the next one.
std::vector<double> percentilesOfRange(std::span<double> values,
                                       const std::vector<double>& percents) {
    if (values.empty()) {
        return std::vector<double>(percents.size(), 0.0);
    }
    const std::vector<double> at = orderStatistics(values, percentileRanks(values.size(), percents));
    return percentilesFrom(values.size(), percents, at);
}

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
    double halfWidth;  // halves where max − min overflows (max/2 − min/2 cannot)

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

// Draws the samples of one generator block and evaluates the form on them.
struct Sampler {
    const FormSpec& form;
    const MonteCarloSetup& setup;
    const std::vector<std::size_t>& normals;  // the normal inputs
    const Eigen::MatrixXd& lower;             // Cholesky factor of their correlations

    // Writes the outputs of block b's samples to columns[o][offset + s]
    // (kNoValue where there is none) and counts what failed in `block`.
    // False when the block ran out of truncated-normal draws.
    bool draw(std::uint64_t b, const std::vector<double*>& columns, std::size_t offset, BlockResult& block,
              const std::atomic<bool>& exhausted) const {
        const std::size_t nIn = form.inputs.size();
        const std::size_t nOut = form.outputs.size();
        const auto m = static_cast<Eigen::Index>(normals.size());
        std::vector<double> values(nIn);
        Eigen::VectorXd z(m), x(m);
        Generator rng(setup.seed, b);
        block.undefined.assign(nOut, 0);
        block.failed = 0;
        const std::uint64_t first = b * kBlock;
        const std::uint64_t count = std::min(kBlock, setup.samples - first);
        std::uint64_t budget = kMaxRejections + kMeanRejections * count;
        for (std::uint64_t s = 0; s < count && !exhausted.load(std::memory_order_relaxed); ++s) {
            bool drawn = true;
            for (std::size_t i = 0; i < nIn; ++i) {
                const Distribution& d = setup.inputs[i];
                switch (d.kind) {
                case Distribution::Kind::Fixed:
                    values[i] = d.a;
                    break;
                case Distribution::Kind::Uniform:
                    values[i] = d.a + (d.b - d.a) * rng.uniform();
                    break;
                case Distribution::Kind::Triangular:
                    values[i] = triangular(rng.uniform(), d.a, d.b, d.c);
                    break;
                case Distribution::Kind::Normal:
                    break; // below, jointly
                }
            }
            if (m > 0) {
                // Truncation by rejection of the whole correlated vector.
                drawn = false;
                for (int attempt = 0; attempt < kMaxRejections && !drawn; ++attempt) {
                    if (budget == 0) {
                        return false;
                    }
                    --budget;
                    for (Eigen::Index k = 0; k < m; ++k) {
                        z(k) = rng.normal();
                    }
                    x.noalias() = lower * z;
                    drawn = true;
                    for (Eigen::Index k = 0; k < m; ++k) {
                        const std::size_t i = normals[static_cast<std::size_t>(k)];
                        values[i] = setup.inputs[i].a + setup.inputs[i].b * x(k);
                        drawn = drawn && form.inputs[i].contains(values[i]);
                    }
                }
            }
            const std::size_t at = offset + static_cast<std::size_t>(s);
            const EvalResult r = drawn ? evaluate(form, values, false, true) : EvalResult();
            if (!drawn || !r.ok()) {
                ++block.failed;
                for (std::size_t o = 0; o < nOut; ++o) {
                    ++block.undefined[o];
                    columns[o][at] = kNoValue;
                }
                continue;
            }
            for (std::size_t o = 0; o < nOut; ++o) {
                if (r.defined(static_cast<int>(o))) {
                    columns[o][at] = r.values[o];
                } else {
                    ++block.undefined[o];
                    columns[o][at] = kNoValue;
                }
            }
        }
        return true;
    }
};

// What a run shares between its threads: cancellation, the end of the
// truncated-normal budget, and progress over all the passes of a run.
struct RunControl {
    const std::function<bool(double)>& progress;
    std::uint64_t blocks;  // per pass
    int passes;            // expected passes over the samples (1 or 2)
    std::atomic<bool> cancelled{false};
    std::atomic<bool> exhausted{false};
    std::atomic<std::uint64_t> done{0};  // blocks drawn, over all passes

    void blockDone() {
        const std::uint64_t d = done.fetch_add(1) + 1;
        if (!progress) {
            return;
        }
        const double total = static_cast<double>(blocks) * passes;
        if (!progress(std::min(1.0, static_cast<double>(d) / total))) {
            cancelled = true;
        }
    }
    bool stopped() const {
        return cancelled.load(std::memory_order_relaxed) || exhausted.load(std::memory_order_relaxed);
    }
};

unsigned workerThreads(const MonteCarloSetup& setup, std::uint64_t blocks) {
    const unsigned threads = setup.threads > 0 ? static_cast<unsigned>(setup.threads)
                                               : std::thread::hardware_concurrency();
    return std::clamp(threads, 1U, static_cast<unsigned>(std::min<std::uint64_t>(blocks, 64)));
}

// Runs work() on `threads` threads (the calling one among them).
template <typename Work>
void onThreads(unsigned threads, Work&& work) {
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
void drawBlocks(const Sampler& sampler, std::uint64_t first, std::uint64_t last, const std::vector<double*>& columns,
                std::vector<BlockResult>* results, unsigned threads, RunControl& control) {
    std::atomic<std::uint64_t> next{first};
    onThreads(std::clamp(threads, 1U, static_cast<unsigned>(std::max<std::uint64_t>(last - first, 1))), [&] {
        BlockResult scratch;
        while (!control.stopped()) {
            const std::uint64_t b = next.fetch_add(1);
            if (b >= last) {
                return;
            }
            BlockResult& block = results != nullptr ? (*results)[b] : scratch;
            if (!sampler.draw(b, columns, static_cast<std::size_t>((b - first) * kBlock), block, control.exhausted)) {
                control.exhausted = true;
                return;
            }
            control.blockDone();
        }
    });
}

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

// ---- every sample in memory ----------------------------------------------------

// The statistics of each output are independent: one output per worker,
// each gathered in block order, so the digits do not depend on threads.
void statisticsInMemory(const MonteCarloSetup& setup, const std::vector<double*>& samples,
                        const std::vector<BlockResult>& results, unsigned threads, MonteCarloResult& out) {
    forEachOutput(samples.size(), threads, [&](std::size_t o) {
        std::uint64_t undefined = 0;
        for (const auto& block : results) {
            undefined += block.undefined[o];
        }
        // The defined values in sample order (independent of threads),
        // moved to the front of the output's array.
        double* const column = samples[o];
        const std::span<double> all(
            column, std::remove_if(column, column + setup.samples, [](double v) { return std::isnan(v); }));
        if (all.empty()) {
            return;
        }
        OutputStatistics st;
        st.used = all.size();
        st.failed = undefined;
        st.min = *std::min_element(all.begin(), all.end());
        st.max = *std::max_element(all.begin(), all.end());
        auto welford = [all](double scale) {
            Welford w;
            w.scale = scale;
            for (const double value : all) {
                w.add(value);
            }
            return w;
        };
        Welford w = welford(1.0);
        st.mean = w.mean();
        st.sd = w.sd();
        if (!std::isfinite(st.mean) || !std::isfinite(st.sd)) {
            // Finite outputs beyond about 1e154 overflow the squared deviations:
            // the same sums over the values scaled into [−1, 1].
            w = welford(std::max(std::abs(st.min), std::abs(st.max)));
            st.mean = w.mean();
            st.sd = w.sd();
            if (!std::isfinite(st.sd)) {
                return; // a spread beyond the largest double: no statistics
            }
        }
        const HistogramBins bins(st.min, st.max, setup.histogramBins);
        st.histogram.low = st.min;
        st.histogram.high = st.max;
        st.histogram.counts.assign(static_cast<std::size_t>(bins.bins), 0);
        for (const double v : all) {
            ++st.histogram.counts[bins.of(v)];
        }
        // All percentiles in one pass over ascending ranks: the same order
        // statistics, so the same values, as one percentileOf() each.
        st.percentiles = percentilesOfRange(all, setup.percentiles);
        out.outputs[o] = std::move(st);
    });
}

// ---- bounded memory: the samples drawn again ---------------------------------------
//
// When every sample does not fit the memory budget, the run draws the samples
// block by block into a buffer of a few blocks, several times: the generator
// is counter-based (each block from its own seed), so every pass sees the
// same values in the same order. The first pass gives what a running sum
// gives (count, minimum, maximum, Welford's mean and standard deviation in
// sample order, so the same digits) and a histogram of the values' order
// keys; the second the output histogram (which needs the minimum and the
// maximum) and the values of the key bins that hold the wanted order
// statistics, or a finer histogram of a bin too full to gather. The order
// statistics are exact, so the percentiles have the digits of the run with
// every sample in memory.

// An order-preserving key of a double (NaN excluded): the keys of a < b
// compare a < b as integers. −0 has the key of +0, as they compare equal.
std::uint64_t orderKey(double v) {
    const auto bits = std::bit_cast<std::uint64_t>(v == 0 ? 0.0 : v);
    constexpr std::uint64_t kSign = std::uint64_t{1} << 63;
    return (bits & kSign) != 0 ? ~bits : bits | kSign;
}
double fromOrderKey(std::uint64_t key) {
    constexpr std::uint64_t kSign = std::uint64_t{1} << 63;
    return std::bit_cast<double>((key & kSign) != 0 ? key & ~kSign : ~key);
}

constexpr std::size_t kKeyBins = std::size_t{1} << 16;

// Counts of values in kKeyBins equal ranges of keys [lo, hi].
struct KeyHistogram {
    std::uint64_t lo = 0, hi = 0, width = 1;
    std::vector<std::uint32_t> counts;  // at most 1e8 samples: 32 bits suffice

    void reset(std::uint64_t low, std::uint64_t high) {
        lo = low;
        hi = high;
        width = (high - low) / kKeyBins + 1;
        counts.assign(kKeyBins, 0);
    }
    bool contains(std::uint64_t key) const { return key >= lo && key <= hi; }
    void add(std::uint64_t key) { ++counts[static_cast<std::size_t>((key - lo) / width)]; }
    std::uint64_t binLow(std::size_t j) const { return lo + j * width; }
    std::uint64_t binHigh(std::size_t j) const {
        const std::uint64_t low = binLow(j);
        return hi - low < width ? hi : low + width - 1;
    }
};

// An interval of keys that holds one or more wanted order statistics.
struct KeyInterval {
    std::uint64_t lo, hi;
    std::uint64_t before;  // values with a smaller key
    std::uint64_t count;   // values in [lo, hi]
    bool gather = false;   // this pass: gather the values, or count them finer
    std::vector<double> values;
    KeyHistogram finer;
};

struct WantedRank {
    std::uint64_t rank;
    std::size_t interval;  // index into StreamedOutput::intervals while unresolved
    std::optional<double> value;
};

class StreamedOutput {
  public:
    // Pass 1.
    void first(std::span<const double> chunk) {
        if (!firstKeys_) {
            // The key histogram spans the first chunk's values; later values
            // outside it are counted below or above it.
            double lo = std::numeric_limits<double>::infinity(), hi = -lo;
            for (const double v : chunk) {
                if (!std::isnan(v)) {
                    lo = std::min(lo, v);
                    hi = std::max(hi, v);
                }
            }
            if (!(lo <= hi)) {
                return;  // no value in this chunk
            }
            firstKeys_.emplace();
            firstKeys_->reset(orderKey(lo), orderKey(hi));
        }
        for (const double v : chunk) {
            if (std::isnan(v)) {
                continue;
            }
            if (used_ == 0) {
                min_ = max_ = v;
            } else {
                min_ = v < min_ ? v : min_;  // the first of equal values, as min_element
                max_ = max_ < v ? v : max_;
            }
            ++used_;
            welford_.add(v);
            const std::uint64_t key = orderKey(v);
            if (key < firstKeys_->lo) {
                ++below_;
            } else if (key > firstKeys_->hi) {
                ++above_;
            } else {
                firstKeys_->add(key);
            }
        }
    }

    // After pass 1: whether there are statistics to compute; the intervals
    // that hold the wanted order statistics.
    bool plan(const MonteCarloSetup& setup) {
        if (used_ == 0) {
            return false;
        }
        mean_ = welford_.mean();
        sd_ = welford_.sd();
        if (!std::isfinite(mean_) || !std::isfinite(sd_)) {
            scaled_.emplace();
            scaled_->scale = std::max(std::abs(min_), std::abs(max_));
        }
        bins_.emplace(min_, max_, setup.histogramBins);
        counts_.assign(static_cast<std::size_t>(bins_->bins), 0);
        const std::vector<std::size_t> ranks = percentileRanks(static_cast<std::size_t>(used_), setup.percentiles);
        for (const std::size_t rank : ranks) {
            WantedRank wanted{rank, 0, std::nullopt};
            if (rank == 0) {
                wanted.value = min_;
            } else if (rank + 1 == used_) {
                wanted.value = max_;
            } else {
                wanted.interval = locate(rank);
            }
            wanted_.push_back(wanted);
        }
        firstKeys_.reset();
        settleSingleKeys();
        planned_ = true;
        return true;
    }

    bool pending() const { return planned_ && (scaled_.has_value() || !counted_ || unresolved()); }

    // The intervals of this pass that want their values gathered, by count.
    std::vector<KeyInterval*> intervals() {
        std::vector<KeyInterval*> out;
        for (auto& interval : intervals_) {
            if (interval.count > 0) {
                out.push_back(&interval);
            }
        }
        return out;
    }

    // Passes 2, 3, ...
    void again(std::span<const double> chunk) {
        for (const double v : chunk) {
            if (std::isnan(v)) {
                continue;
            }
            if (!counted_) {
                ++counts_[bins_->of(v)];
            }
            if (scaled_) {
                scaled_->add(v);
            }
            if (intervals_.empty()) {
                continue;
            }
            const std::uint64_t key = orderKey(v);
            for (auto& interval : intervals_) {
                if (key >= interval.lo && key <= interval.hi) {
                    if (interval.gather) {
                        interval.values.push_back(v);
                    } else {
                        interval.finer.add(key);
                    }
                    break;  // the intervals are disjoint
                }
            }
        }
    }

    // After passes 2, 3, ...: the gathered order statistics, finer intervals
    // for the others.
    void settle() {
        counted_ = true;
        if (scaled_) {
            mean_ = scaled_->mean();
            sd_ = scaled_->sd();
            scaled_.reset();
            scaledDone_ = true;
        }
        std::vector<KeyInterval> next;
        for (auto& wanted : wanted_) {
            if (wanted.value) {
                continue;
            }
            KeyInterval& interval = intervals_[wanted.interval];
            const std::uint64_t within = wanted.rank - interval.before;
            if (interval.gather) {
                const auto kth = interval.values.begin() + static_cast<std::ptrdiff_t>(within);
                std::nth_element(interval.values.begin(), kth, interval.values.end());
                wanted.value = *kth;
                continue;
            }
            std::uint64_t before = interval.before;
            std::size_t j = 0;
            for (; j + 1 < kKeyBins && before + interval.finer.counts[j] <= wanted.rank; ++j) {
                before += interval.finer.counts[j];
            }
            const std::uint64_t lo = interval.finer.binLow(j), hi = interval.finer.binHigh(j);
            auto same = std::find_if(next.begin(), next.end(), [&](const KeyInterval& k) { return k.lo == lo && k.hi == hi; });
            if (same == next.end()) {
                next.push_back(KeyInterval{lo, hi, before, interval.finer.counts[j]});
                same = next.end() - 1;
            }
            wanted.interval = static_cast<std::size_t>(same - next.begin());
        }
        intervals_ = std::move(next);
        settleSingleKeys();
    }

    // The statistics, as statisticsInMemory() computes them.
    std::optional<OutputStatistics> statistics(const MonteCarloSetup& setup, std::uint64_t undefined) const {
        if (scaledDone_ && !std::isfinite(sd_)) {
            return std::nullopt;  // a spread beyond the largest double: no statistics
        }
        OutputStatistics st;
        st.used = used_;
        st.failed = undefined;
        st.min = min_;
        st.max = max_;
        st.mean = mean_;
        st.sd = sd_;
        st.histogram.low = min_;
        st.histogram.high = max_;
        st.histogram.counts = counts_;
        std::vector<double> at;
        at.reserve(wanted_.size());
        for (const auto& wanted : wanted_) {
            at.push_back(*wanted.value);
        }
        st.percentiles = percentilesFrom(static_cast<std::size_t>(used_), setup.percentiles, at);
        return st;
    }

  private:
    bool unresolved() const {
        return std::any_of(wanted_.begin(), wanted_.end(), [](const WantedRank& w) { return !w.value; });
    }

    // The interval of pass 1's key histogram (or below or above it) that
    // holds the value of this rank.
    std::size_t locate(std::uint64_t rank) {
        std::uint64_t lo = 0, hi = 0, before = 0, count = 0;
        const KeyHistogram& keys = *firstKeys_;
        if (rank < below_) {
            lo = orderKey(min_);
            hi = keys.lo - 1;
            count = below_;
        } else {
            before = below_;
            std::size_t j = 0;
            for (; j < kKeyBins && before + keys.counts[j] <= rank; ++j) {
                before += keys.counts[j];
            }
            if (j < kKeyBins) {
                lo = keys.binLow(j);
                hi = keys.binHigh(j);
                count = keys.counts[j];
            } else {
                lo = keys.hi + 1;
                hi = orderKey(max_);
                count = above_;
            }
        }
        for (std::size_t i = 0; i < intervals_.size(); ++i) {
            if (intervals_[i].lo == lo && intervals_[i].hi == hi) {
                return i;
            }
        }
        intervals_.push_back(KeyInterval{lo, hi, before, count});
        return intervals_.size() - 1;
    }

    // A rank whose interval holds one key has that key's value; the others
    // are prepared for the next pass.
    void settleSingleKeys() {
        for (auto& wanted : wanted_) {
            if (!wanted.value && intervals_[wanted.interval].lo == intervals_[wanted.interval].hi) {
                wanted.value = fromOrderKey(intervals_[wanted.interval].lo);
            }
        }
        std::vector<bool> needed(intervals_.size(), false);
        for (const auto& wanted : wanted_) {
            if (!wanted.value) {
                needed[wanted.interval] = true;
            }
        }
        for (std::size_t i = 0; i < intervals_.size(); ++i) {
            if (!needed[i]) {
                intervals_[i].count = 0;  // nothing to gather or count
                intervals_[i].lo = 1;
                intervals_[i].hi = 0;     // empty: no key falls in it
            }
        }
    }

    std::uint64_t used_ = 0;
    double min_ = 0, max_ = 0, mean_ = 0, sd_ = 0;
    Welford welford_;
    std::optional<KeyHistogram> firstKeys_;
    std::uint64_t below_ = 0, above_ = 0;
    std::optional<Welford> scaled_;
    bool scaledDone_ = false;
    std::optional<HistogramBins> bins_;
    std::vector<std::uint64_t> counts_;
    bool counted_ = false;
    bool planned_ = false;
    std::vector<KeyInterval> intervals_;
    std::vector<WantedRank> wanted_;
};

// Decides for this pass which intervals gather their values (the smallest
// first, within the budget of values) and which count finer.
void chooseGathers(std::vector<StreamedOutput>& outputs, std::size_t budgetValues) {
    std::vector<KeyInterval*> all;
    for (auto& output : outputs) {
        for (KeyInterval* interval : output.intervals()) {
            all.push_back(interval);
        }
    }
    std::stable_sort(all.begin(), all.end(), [](const KeyInterval* a, const KeyInterval* b) { return a->count < b->count; });
    std::size_t used = 0;
    for (KeyInterval* interval : all) {
        interval->gather = interval->count <= budgetValues - used;
        if (interval->gather) {
            used += static_cast<std::size_t>(interval->count);
            interval->values.reserve(static_cast<std::size_t>(interval->count));
        } else {
            interval->finer.reset(interval->lo, interval->hi);
        }
    }
}

} // namespace

std::vector<double> percentilesOf(std::vector<double>& values,
                                  const std::vector<double>& percents) {
    return percentilesOfRange(values, percents);
}

double percentileOf(std::vector<double>& values, double percent) {
    return percentilesOf(values, {percent}).front();
}

MonteCarloResult runMonteCarlo(const FormSpec& form, const MonteCarloSetup& setup,
                               const std::function<bool(double)>& progress) {
    MonteCarloResult out;
    if (auto problem = validate(form, setup)) {
        out.error = std::move(problem);
        return out;
    }
    const std::size_t nIn = form.inputs.size();
    const std::size_t nOut = form.outputs.size();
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
    const Sampler sampler{form, setup, normals, lower};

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
    std::vector<StreamedOutput> streamed(inMemory ? 0 : nOut);
    // One pass over every sample: chunk by chunk, each chunk's values in
    // sample order handed to consume(o, values of output o).
    auto pass = [&](bool first, const auto& consume) {
        for (std::uint64_t b = 0; b < blocks && !control.stopped(); b += chunkBlocks) {
            const std::uint64_t last = std::min(blocks, b + chunkBlocks);
            drawBlocks(sampler, b, last, columns, first ? &results : nullptr, threads, control);
            if (control.stopped()) {
                return;
            }
            const auto count = static_cast<std::size_t>(std::min(setup.samples, last * kBlock) - b * kBlock);
            forEachOutput(nOut, threads, [&](std::size_t o) { consume(o, std::span<const double>(columns[o], count)); });
        }
    };
    if (inMemory) {
        drawBlocks(sampler, 0, blocks, columns, &results, threads, control);
    } else {
        pass(true, [&](std::size_t o, std::span<const double> values) { streamed[o].first(values); });
    }
    if (control.exhausted) {
        out.error =
            makeMessage(code::outOfRange, "",
                        CS_TR("the normal distributions together lie almost entirely outside the valid ranges: almost no sample falls inside all of them"));
        return out;
    }
    out.samples = setup.samples;
    if (control.cancelled) {
        out.cancelled = true;
        return out;
    }
    out.outputs.assign(nOut, std::nullopt);
    for (const auto& block : results) {
        out.failedSamples += block.failed;
    }
    if (inMemory) {
        statisticsInMemory(setup, columns, results, threads, out);
        return out;
    }
    std::vector<bool> has(nOut, false);
    for (std::size_t o = 0; o < nOut; ++o) {
        has[o] = streamed[o].plan(setup);
    }
    // (At least a few thousand values whatever the budget: a tiny budget,
    // as the tests give, then counts finer more often.)
    const std::size_t gatherValues = std::max<std::size_t>(budget / 4 / sizeof(double), 1024);
    while (std::any_of(streamed.begin(), streamed.end(), [](const StreamedOutput& s) { return s.pending(); })) {
        chooseGathers(streamed, gatherValues);
        pass(false, [&](std::size_t o, std::span<const double> values) {
            if (has[o]) {
                streamed[o].again(values);
            }
        });
        if (control.cancelled) {
            out.outputs.clear();
            out.cancelled = true;
            return out;
        }
        for (std::size_t o = 0; o < nOut; ++o) {
            if (has[o]) {
                streamed[o].settle();
            }
        }
    }
    for (std::size_t o = 0; o < nOut; ++o) {
        if (!has[o]) {
            continue;
        }
        std::uint64_t undefined = 0;
        for (const auto& block : results) {
            undefined += block.undefined[o];
        }
        out.outputs[o] = streamed[o].statistics(setup, undefined);
    }
    return out;
}

} // namespace crashspeed
