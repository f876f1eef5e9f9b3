// Monte Carlo in bounded memory: the samples drawn again in passes, for exact order statistics.
#include "montecarlo_internal.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <optional>
#include <span>

namespace crashspeed::monteCarlo {
namespace {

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

void statisticsBounded(BoundedRun& run, const std::function<bool()>& firstPassDone, MonteCarloResult& out) {
    const MonteCarloSetup& setup = run.sampler.setup;
    const std::size_t nOut = run.columns.size();
    RunControl& control = run.control;
    std::vector<StreamedOutput> streamed(nOut);
    // One pass over every sample: chunk by chunk, each chunk's values in
    // sample order handed to consume(o, values of output o).
    auto pass = [&](bool first, const auto& consume) {
        for (std::uint64_t b = 0; b < run.blocks && !control.stopped(); b += run.chunkBlocks) {
            const std::uint64_t last = std::min(run.blocks, b + run.chunkBlocks);
            drawBlocks(run.sampler, b, last, run.columns, first ? &run.results : nullptr, run.threads, control);
            if (control.stopped()) {
                return;
            }
            const auto count = static_cast<std::size_t>(std::min(setup.samples, last * kBlock) - b * kBlock);
            forEachOutput(nOut, run.threads, [&](std::size_t o) { consume(o, std::span<const double>(run.columns[o], count)); });
        }
    };
    pass(true, [&](std::size_t o, std::span<const double> values) { streamed[o].first(values); });
    if (!firstPassDone()) {
        return;
    }
    std::vector<bool> has(nOut, false);
    for (std::size_t o = 0; o < nOut; ++o) {
        has[o] = streamed[o].plan(setup);
    }
    // (At least a few thousand values whatever the budget: a tiny budget,
    // as the tests give, then counts finer more often.)
    const std::size_t gatherValues = std::max<std::size_t>(run.budget / 4 / sizeof(double), 1024);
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
            return;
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
        for (const auto& block : run.results) {
            undefined += block.undefined[o];
        }
        out.outputs[o] = streamed[o].statistics(setup, undefined);
    }
}

} // namespace crashspeed::monteCarlo
