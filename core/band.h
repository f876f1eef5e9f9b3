// Bands: an input may be a range; every output then gets its true minimum and
// maximum over the box of ranged inputs. One mechanism serves every form.
#pragma once

#include "form.h"

#include <optional>
#include <vector>

namespace crashspeed {

struct InputValue {
    double value = 0;  // nominal value (display units; choice index for choices)
    std::optional<double> lo;
    std::optional<double> hi;

    bool ranged() const { return lo.has_value() && hi.has_value(); }
    static InputValue fixed(double v) { return InputValue{v, std::nullopt, std::nullopt}; }
    static InputValue range(double low, double high) {
        return InputValue{rangeMidpoint(low, high), low, high};
    }
    // (low + high)/2, written with the fewest digits that stay within a few
    // ulps of it: 0.55..0.65 gives 0.6, not 0.6000000000000001.
    static double rangeMidpoint(double low, double high);
};

struct Band {
    double min;
    double max;
};

struct BandedResult {
    EvalResult nominal;                     // at the nominal values
    std::vector<std::optional<Band>> bands;  // one per output; empty when nothing is ranged
    int samples = 0;        // evaluations made by the search
    int failedSamples = 0;  // of those, points with no physical solution

    bool hasBands() const { return !bands.empty(); }
};

// Validates the values and ranges (an inverted range or an endpoint outside
// the parameter's range is an error), evaluates the nominal case and, when any
// input is ranged, searches the box for each output's extremes: a grid over
// the box, then a golden-section refinement around the best grid points, so
// that interior extremes (non-monotonic outputs) are found. When part of the
// box has no physical solution, the result says so (warning band-partial).
BandedResult evaluateWithBands(const FormSpec& form, const std::vector<InputValue>& values,
                               bool wantSteps = false);

} // namespace crashspeed
