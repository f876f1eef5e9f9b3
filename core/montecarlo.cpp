#include "montecarlo.h"

#include "tr.h"

#include <Eigen/Cholesky>

#ifdef __linux__
#include <sys/mman.h>
#endif

#include <algorithm>
#include <atomic>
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
            return makeMessage(code::outOfRange, inputId,
                               CS_TR("%1: the range %2..%3 is inverted; the lower end must not "
                                     "exceed the upper end"),
                               {inputId, formatNumber(d.a), formatNumber(d.b)});
        }
        break;
    case Distribution::Kind::Triangular:
        if (!(d.a <= d.b && d.b <= d.c) || d.a == d.c) {
            return makeMessage(
                code::outOfRange, inputId,
                CS_TR("%1: a triangular distribution needs min ≤ mode ≤ max and min < max, not "
                      "%2, %3, %4"),
                {inputId, formatNumber(d.a), formatNumber(d.b), formatNumber(d.c)});
        }
        break;
    case Distribution::Kind::Normal:
        if (!std::isfinite(d.a) || !std::isfinite(d.b) || d.b <= 0) {
            return makeMessage(code::outOfRange, inputId,
                               CS_TR("%1: a normal distribution needs a finite mean and a "
                                     "positive standard deviation, not %2~%3"),
                               {inputId, formatNumber(d.a), formatNumber(d.b)});
        }
        break;
    }
    return std::nullopt;
}

namespace {

constexpr std::uint64_t kBlock = 4096; // samples per generator block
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
                                   CS_TR("%1: the normal distribution %2~%3 lies almost entirely "
                                         "outside the valid range"),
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

} // namespace

namespace {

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
    std::vector<double> out(percents.size(), 0.0);
    if (values.empty()) {
        return out;
    }
    std::vector<std::size_t> ranks;
    ranks.reserve(2 * percents.size());
    for (const double percent : percents) {
        const double rank = percent / 100.0 * static_cast<double>(values.size() - 1);
        const auto k = static_cast<std::size_t>(std::floor(rank));
        ranks.push_back(k);
        ranks.push_back(std::min(k + 1, values.size() - 1));
    }
    const std::vector<double> at = orderStatistics(values, ranks);
    for (std::size_t i = 0; i < percents.size(); ++i) {
        const double rank = percents[i] / 100.0 * static_cast<double>(values.size() - 1);
        out[i] = interpolate(at[2 * i], at[2 * i + 1], rank - std::floor(rank));
    }
    return out;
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

    const std::uint64_t blocks = (setup.samples + kBlock - 1) / kBlock;
    std::vector<BlockResult> results(blocks);
    // One array per output, indexed by sample (kNoValue where there is none):
    // the workers write their blocks in place, and the statistics read the
    // values in sample order without gathering copies. Not zeroed here: each
    // worker touches (and page-faults) its own blocks.
    SampleStorage storage(nOut * setup.samples);
    std::vector<double*> samples(nOut);
    for (std::size_t o = 0; o < nOut; ++o) {
        samples[o] = storage.data() + o * setup.samples;
    }
    std::atomic<std::uint64_t> nextBlock{0};
    std::atomic<std::uint64_t> doneBlocks{0};
    std::atomic<bool> cancelled{false};
    std::atomic<bool> exhausted{false}; // a block ran out of truncated-normal draws

    auto worker = [&] {
        std::vector<double> values(nIn);
        Eigen::VectorXd z(m), x(m);
        while (!cancelled.load(std::memory_order_relaxed) &&
               !exhausted.load(std::memory_order_relaxed)) {
            const std::uint64_t b = nextBlock.fetch_add(1);
            if (b >= blocks) {
                return;
            }
            Generator rng(setup.seed, b);
            BlockResult& block = results[b];
            block.undefined.assign(nOut, 0);
            const std::uint64_t first = b * kBlock;
            const std::uint64_t count = std::min(kBlock, setup.samples - first);
            std::uint64_t budget = kMaxRejections + kMeanRejections * count;
            for (std::uint64_t s = 0; s < count && !exhausted.load(std::memory_order_relaxed);
                 ++s) {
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
                            exhausted = true;
                            break;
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
                const EvalResult r = drawn ? evaluate(form, values, false, true) : EvalResult();
                if (!drawn || !r.ok()) {
                    ++block.failed;
                    for (std::size_t o = 0; o < nOut; ++o) {
                        ++block.undefined[o];
                        samples[o][first + s] = kNoValue;
                    }
                    continue;
                }
                for (std::size_t o = 0; o < nOut; ++o) {
                    if (r.defined(static_cast<int>(o))) {
                        samples[o][first + s] = r.values[o];
                    } else {
                        ++block.undefined[o];
                        samples[o][first + s] = kNoValue;
                    }
                }
            }
            const std::uint64_t done = doneBlocks.fetch_add(1) + 1;
            if (progress && !progress(static_cast<double>(done) / static_cast<double>(blocks))) {
                cancelled = true;
            }
        }
    };
    unsigned threads = setup.threads > 0 ? static_cast<unsigned>(setup.threads)
                                         : std::thread::hardware_concurrency();
    threads = std::clamp(threads, 1U, static_cast<unsigned>(std::min<std::uint64_t>(blocks, 64)));
    std::vector<std::thread> pool;
    for (unsigned t = 1; t < threads; ++t) {
        pool.emplace_back(worker);
    }
    worker();
    for (auto& t : pool) {
        t.join();
    }
    if (exhausted) {
        out.error =
            makeMessage(code::outOfRange, "",
                        CS_TR("the normal distributions together lie almost entirely outside the "
                              "valid ranges: almost no sample falls inside all of them"));
        return out;
    }
    out.samples = setup.samples;
    if (cancelled) {
        out.cancelled = true;
        return out;
    }
    out.outputs.assign(nOut, std::nullopt);
    for (const auto& block : results) {
        out.failedSamples += block.failed;
    }
    // The statistics of each output are independent: one output per worker,
    // each gathered in block order, so the digits do not depend on threads.
    std::atomic<std::size_t> nextOutput{0};
    auto statistics = [&] {
        for (std::size_t o = nextOutput.fetch_add(1); o < nOut; o = nextOutput.fetch_add(1)) {
            std::uint64_t undefined = 0;
            for (const auto& block : results) {
                undefined += block.undefined[o];
            }
            // The defined values in sample order (independent of threads),
            // moved to the front of the output's array.
            double* const column = samples[o];
            const std::span<double> all(
                column, std::remove_if(column, column + setup.samples,
                                       [](double v) { return std::isnan(v); }));
            if (all.empty()) {
                continue;
            }
            OutputStatistics st;
            st.used = all.size();
            st.failed = undefined;
            st.min = *std::min_element(all.begin(), all.end());
            st.max = *std::max_element(all.begin(), all.end());
            // Mean and standard deviation by Welford's method, in sample order.
            auto welford = [all](double scale, double& mean, double& sd) {
                double running = 0, m2 = 0;
                std::uint64_t k = 0;
                for (double value : all) {
                    const double v = value / scale;
                    ++k;
                    const double delta = v - running;
                    running += delta / static_cast<double>(k);
                    m2 += delta * (v - running);
                }
                mean = running * scale;
                sd = k > 1 ? std::sqrt(m2 / static_cast<double>(k - 1)) * scale : 0.0;
            };
            welford(1.0, st.mean, st.sd);
            if (!std::isfinite(st.mean) || !std::isfinite(st.sd)) {
                // Finite outputs beyond about 1e154 overflow the squared deviations:
                // the same sums over the values scaled into [−1, 1].
                welford(std::max(std::abs(st.min), std::abs(st.max)), st.mean, st.sd);
                if (!std::isfinite(st.sd)) {
                    continue; // a spread beyond the largest double: no statistics
                }
            }
            const int bins = std::max(1, setup.histogramBins);
            st.histogram.low = st.min;
            st.histogram.high = st.max;
            st.histogram.counts.assign(static_cast<std::size_t>(bins), 0);
            const double width = (st.max - st.min) / bins;
            // Halves where max − min overflows (max/2 − min/2 cannot).
            const double halfWidth = std::isfinite(width) ? 0.0 : (st.max / 2 - st.min / 2) / bins;
            for (double v : all) {
                const double position = halfWidth > 0 ? (v / 2 - st.min / 2) / halfWidth
                                        : width > 0   ? (v - st.min) / width
                                                      : 0.0;
                const auto bin =
                    static_cast<std::size_t>(std::min(position, static_cast<double>(bins - 1)));
                ++st.histogram.counts[bin];
            }
            // All percentiles in one pass over ascending ranks: the same order
            // statistics, so the same values, as one percentileOf() each.
            st.percentiles = percentilesOfRange(all, setup.percentiles);
            out.outputs[o] = std::move(st);
        }
    };
    pool.clear();
    const unsigned statThreads =
        std::clamp(threads, 1U, static_cast<unsigned>(std::max<std::size_t>(nOut, 1)));
    for (unsigned t = 1; t < statThreads; ++t) {
        pool.emplace_back(statistics);
    }
    statistics();
    for (auto& t : pool) {
        t.join();
    }
    return out;
}

} // namespace crashspeed
