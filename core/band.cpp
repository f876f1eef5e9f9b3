#include "band.h"

#include "band_search.h"

#include "tr.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>

namespace crashspeed {
namespace {

// Evaluates the form at points of the box of its ranged inputs, counting the
// evaluations and the points with no physical solution.
class Searcher {
public:
    Searcher(const FormSpec& form, std::vector<double> base, std::vector<int> dims)
        : form_(form), point_(std::move(base)), dims_(std::move(dims)) {}

    // Evaluates at a point of the box given by its ranged coordinates.
    const EvalResult& operator()(const std::vector<double>& coords) {
        for (std::size_t k = 0; k < coords.size(); ++k) {
            point_[static_cast<std::size_t>(dims_[k])] = coords[k];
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
    std::vector<int> dims_;
    EvalResult last_;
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

std::optional<Message> bandsearch::rangedBox(const FormSpec& form, const std::vector<InputValue>& values,
                                             Box& box, std::vector<int>& dims) {
    for (std::size_t i = 0; i < values.size(); ++i) {
        const InputSpec& input = form.inputs[i];
        const InputValue& v = values[i];
        if (!v.ranged()) {
            continue;
        }
        if (input.isChoice()) {
            return makeMessage(code::invalidChoice, input.id, CS_TR("%1 is a choice and cannot be a range"), {input.id});
        }
        if (*v.lo > *v.hi) {  // malformed, before the ends are checked against the valid range
            return invertedRange(input.id, *v.lo, *v.hi);
        }
        for (double endpoint : {*v.lo, *v.hi}) {
            if (auto problem = validateInput(input, endpoint)) {
                return problem;
            }
        }
        if (*v.lo < *v.hi) {
            dims.push_back(static_cast<int>(i));
            box.lo.push_back(*v.lo);
            box.hi.push_back(*v.hi);
        }
    }
    return std::nullopt;
}

Message bandsearch::partialWarning(int failed, int samples) {
    return makeMessage(code::bandPartial, "",
                       CS_TR("Part of the input ranges has no physical solution (%1 of %2 points searched): the bands cover only the part that has one"),
                       {std::to_string(failed), std::to_string(samples)});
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
    for (std::size_t i = 0; i < values.size(); ++i) {
        nominal[i] = values[i].value;
    }
    bandsearch::Box box;
    std::vector<int> dims;  // the ranged inputs
    if (auto problem = bandsearch::rangedBox(form, values, box, dims)) {
        out.nominal.fail(std::move(*problem));
        return out;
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
    if (dims.empty()) {
        return out;  // every range is a single point
    }

    Searcher searcher(form, nominal, dims);
    bandsearch::search(searcher, box, out.bands);
    out.samples = searcher.samples;
    out.failedSamples = searcher.failed;
    if (out.failedSamples > 0) {
        out.nominal.warn(bandsearch::partialWarning(out.failedSamples, out.samples));
    }
    return out;
}

} // namespace crashspeed
