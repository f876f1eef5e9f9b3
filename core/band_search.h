// The band search of band.h, for any evaluator: a grid over the box of
// ranged coordinates, then a golden-section refinement around each output's
// best grid points, so that interior extremes (non-monotonic outputs) are
// found. One mechanism for a form (band.cpp) and a chain of forms (chain.cpp).
#pragma once

#include "band.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

namespace crashspeed::bandsearch {

inline constexpr int kGridBudget = 4096;       // evaluations of the initial grid at most
inline constexpr int kMaxGridPoints = 129;     // per dimension
inline constexpr int kGoldenIterations = 40;   // per coordinate line search
inline constexpr int kSweeps = 3;              // coordinate sweeps per extreme

// The ranged coordinates: their lower and upper ends (lo < hi).
struct Box {
    std::vector<double> lo, hi;
};

// The box of the ranged inputs among values (one per input of form): their
// indices in dims, their ends in box. An inverted range, a range on a choice
// or an end outside the parameter's valid range is the message returned.
std::optional<Message> rangedBox(const FormSpec& form, const std::vector<InputValue>& values, Box& box,
                                 std::vector<int>& dims);

// The warning of a search that found points with no physical solution.
Message partialWarning(int failed, int samples);

// Number of grid points per ranged dimension.
inline int gridPoints(std::size_t dims) {
    int n = 2;
    while (n < kMaxGridPoints && std::pow(n + 1, static_cast<double>(dims)) <= kGridBudget) {
        ++n;
    }
    return n;
}

// Widens bands[o] (one per output, set at the nominal point where defined)
// to each output's minimum and maximum over the box. at(coords) evaluates at a
// point given by its ranged coordinates and returns a result r with r.ok() and
// r.output(int) -> std::optional<double>; it is called a few thousand times.
template <class At>
void search(At&& at, const Box& box, std::vector<std::optional<Band>>& bands) {
    const std::size_t k = box.lo.size();
    const std::size_t nOut = bands.size();
    struct Sample {
        std::vector<double> coords;
    };
    // 1. The grid (endpoints included, so every corner is evaluated).
    const int n = gridPoints(k);
    std::vector<int> index(k, 0);
    std::vector<Sample> bestMin(nOut), bestMax(nOut);
    std::vector<double> bestMinValue(nOut, std::numeric_limits<double>::infinity());
    std::vector<double> bestMaxValue(nOut, -std::numeric_limits<double>::infinity());
    std::vector<double> coords(k);
    std::vector<double> step(k);
    for (std::size_t d = 0; d < k; ++d) {
        step[d] = (box.hi[d] - box.lo[d]) / (n - 1);
    }
    auto consider = [&](const std::vector<double>& c, const auto& r) {
        if (!r.ok()) {
            return;
        }
        for (std::size_t o = 0; o < nOut; ++o) {
            auto v = r.output(static_cast<int>(o));
            if (!v) {
                continue;
            }
            auto& band = bands[o];
            band = band ? Band{std::min(band->min, *v), std::max(band->max, *v)} : Band{*v, *v};
            if (*v < bestMinValue[o]) {
                bestMinValue[o] = *v;
                bestMin[o].coords = c;
            }
            if (*v > bestMaxValue[o]) {
                bestMaxValue[o] = *v;
                bestMax[o].coords = c;
            }
        }
    };
    while (true) {
        for (std::size_t d = 0; d < k; ++d) {
            coords[d] = index[d] == n - 1 ? box.hi[d] : box.lo[d] + step[d] * index[d];
        }
        consider(coords, at(coords));
        std::size_t d = 0;
        while (d < k && ++index[d] == n) {
            index[d] = 0;
            ++d;
        }
        if (d == k) {
            break;
        }
    }
    // 2. Refinement: coordinate-wise golden-section search within one grid
    //    cell of the best grid point, for each output's minimum and maximum.
    const double ratio = (std::sqrt(5.0) - 1.0) / 2.0;
    for (std::size_t o = 0; o < nOut; ++o) {
        for (int sense : {-1, +1}) {
            std::vector<double> c = sense < 0 ? bestMin[o].coords : bestMax[o].coords;
            if (c.empty()) {
                continue;
            }
            // Objective to maximise: sense · output; failures are −∞.
            auto objective = [&](const std::vector<double>& p) {
                const auto& r = at(p);
                if (!r.ok()) {
                    return -std::numeric_limits<double>::infinity();
                }
                auto v = r.output(static_cast<int>(o));
                if (!v) {
                    return -std::numeric_limits<double>::infinity();
                }
                consider(p, r);
                return sense * *v;
            };
            double best = sense < 0 ? -bestMinValue[o] : bestMaxValue[o];
            for (int sweep = 0; sweep < kSweeps; ++sweep) {
                const double before = best;
                for (std::size_t d = 0; d < k; ++d) {
                    double a = std::max(box.lo[d], c[d] - step[d]);
                    double b = std::min(box.hi[d], c[d] + step[d]);
                    std::vector<double> p = c;
                    p[d] = b - ratio * (b - a);
                    double f1 = objective(p);
                    const double x1 = p[d];
                    p[d] = a + ratio * (b - a);
                    double f2 = objective(p);
                    double lo1 = x1, lo2 = p[d];
                    for (int it = 0; it < kGoldenIterations; ++it) {
                        if (f1 < f2) {
                            a = lo1;
                            lo1 = lo2;
                            f1 = f2;
                            lo2 = a + ratio * (b - a);
                            p[d] = lo2;
                            f2 = objective(p);
                        } else {
                            b = lo2;
                            lo2 = lo1;
                            f2 = f1;
                            lo1 = b - ratio * (b - a);
                            p[d] = lo1;
                            f1 = objective(p);
                        }
                    }
                    const double fBest = std::max(f1, f2);
                    if (fBest > best) {
                        best = fBest;
                        c[d] = f1 > f2 ? lo1 : lo2;
                    }
                }
                if (best <= before) {
                    break;
                }
            }
        }
    }
}

} // namespace crashspeed::bandsearch
