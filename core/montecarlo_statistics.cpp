// Monte Carlo: the statistics of every sample in memory, and the percentiles of a range.
#include "montecarlo_internal.h"

#include <algorithm>
#include <cmath>
#include <span>

namespace crashspeed::monteCarlo {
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
    if (values.empty()) {
        return std::vector<double>(percents.size(), 0.0);
    }
    const std::vector<double> at = orderStatistics(values, percentileRanks(values.size(), percents));
    return percentilesFrom(values.size(), percents, at);
}

} // namespace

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

} // namespace crashspeed::monteCarlo

namespace crashspeed {

std::vector<double> percentilesOf(std::vector<double>& values,
                                  const std::vector<double>& percents) {
    return monteCarlo::percentilesOfRange(values, percents);
}

double percentileOf(std::vector<double>& values, double percent) {
    return percentilesOf(values, {percent}).front();
}

} // namespace crashspeed
