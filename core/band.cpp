#include "band.h"

#include "tr.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>

namespace crashspeed {
namespace {

constexpr int kGridBudget = 4096;       // evaluations of the initial grid at most
constexpr int kMaxGridPoints = 129;     // per dimension
constexpr int kGoldenIterations = 40;   // per coordinate line search
constexpr int kSweeps = 3;              // coordinate sweeps per extreme

struct Box {
    std::vector<int> dims;  // indices of the ranged inputs
    std::vector<double> lo, hi;
};

class Searcher {
public:
    Searcher(const FormSpec& form, std::vector<double> base, Box box)
        : form_(form), point_(std::move(base)), box_(std::move(box)) {}

    // Evaluates at a point of the box given by its ranged coordinates.
    const EvalResult& at(const std::vector<double>& coords) {
        for (std::size_t k = 0; k < coords.size(); ++k) {
            point_[static_cast<std::size_t>(box_.dims[k])] = coords[k];
        }
        last_ = evaluate(form_, point_, false, true);
        ++samples;
        if (!last_.ok()) {
            ++failed;
        }
        return last_;
    }

    int samples = 0;
    int failed = 0;

private:
    const FormSpec& form_;
    std::vector<double> point_;
    Box box_;
    EvalResult last_;
};

// Number of grid points per ranged dimension.
int gridPoints(std::size_t dims) {
    int n = 2;
    while (n < kMaxGridPoints && std::pow(n + 1, static_cast<double>(dims)) <= kGridBudget) {
        ++n;
    }
    return n;
}

struct Sample {
    std::vector<double> coords;
    EvalResult result;
};

} // namespace

double InputValue::rangeMidpoint(double low, double high) {
    const double mid = low / 2.0 + high / 2.0;
    if (!std::isfinite(mid)) {
        return mid;
    }
    const double tolerance = 4 * std::numeric_limits<double>::epsilon() * std::abs(mid);
    char buffer[64];
    for (int digits = 1; digits <= 17; ++digits) {
        const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, mid, std::chars_format::general, digits);
        double shorter = 0;
        if (ec == std::errc() && std::from_chars(buffer, end, shorter).ec == std::errc() &&
            std::abs(shorter - mid) <= tolerance && shorter >= low && shorter <= high) {
            return shorter;
        }
    }
    return mid;
}

BandedResult evaluateWithBands(const FormSpec& form, const std::vector<InputValue>& values,
                               bool wantSteps) {
    BandedResult out;
    if (values.size() != form.inputs.size()) {
        out.nominal.fail(makeMessage(code::unknownParameter, "", CS_TR("%1 expects %2 inputs, got %3"),
                                     {form.id, std::to_string(form.inputs.size()),
                                      std::to_string(values.size())}));
        return out;
    }
    std::vector<double> nominal(values.size());
    Box box;
    for (std::size_t i = 0; i < values.size(); ++i) {
        const InputSpec& input = form.inputs[i];
        const InputValue& v = values[i];
        nominal[i] = v.value;
        if (!v.ranged()) {
            continue;
        }
        if (input.isChoice()) {
            out.nominal.fail(makeMessage(code::invalidChoice, input.id,
                                         CS_TR("%1 is a choice and cannot be a range"), {input.id}));
            return out;
        }
        if (*v.lo > *v.hi) {  // malformed, before the ends are checked against the valid range
            out.nominal.fail(invertedRange(input.id, *v.lo, *v.hi));
            return out;
        }
        for (double endpoint : {*v.lo, *v.hi}) {
            if (auto problem = validateInput(input, endpoint)) {
                out.nominal.fail(std::move(*problem));
                return out;
            }
        }
        if (*v.lo < *v.hi) {
            box.dims.push_back(static_cast<int>(i));
            box.lo.push_back(*v.lo);
            box.hi.push_back(*v.hi);
        }
    }
    out.nominal = evaluate(form, nominal, wantSteps);
    bool anyRanged = std::any_of(values.begin(), values.end(), [](const auto& v) { return v.ranged(); });
    if (!anyRanged || !out.nominal.ok()) {
        return out;
    }
    const std::size_t nOut = form.outputs.size();
    out.bands.assign(nOut, std::nullopt);
    for (std::size_t o = 0; o < nOut; ++o) {
        if (auto v = out.nominal.output(static_cast<int>(o))) {
            out.bands[o] = Band{*v, *v};
        }
    }
    const std::size_t k = box.dims.size();
    if (k == 0) {
        return out;  // every range is a single point
    }

    Searcher searcher(form, nominal, box);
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
    auto consider = [&](const std::vector<double>& c, const EvalResult& r) {
        if (!r.ok()) {
            return;
        }
        for (std::size_t o = 0; o < nOut; ++o) {
            auto v = r.output(static_cast<int>(o));
            if (!v) {
                continue;
            }
            auto& band = out.bands[o];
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
        consider(coords, searcher.at(coords));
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
                const EvalResult& r = searcher.at(p);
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
    out.samples = searcher.samples;
    out.failedSamples = searcher.failed;
    if (out.failedSamples > 0) {
        out.nominal.warn(makeMessage(code::bandPartial, "",
                                     CS_TR("Part of the input ranges has no physical solution (%1 of %2 points searched): the bands cover only the part that has one"),
                                     {std::to_string(out.failedSamples), std::to_string(out.samples)}));
    }
    return out;
}

} // namespace crashspeed
