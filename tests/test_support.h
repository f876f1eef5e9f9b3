// Helpers shared by the core test suites: evaluate a form by parameter ids.
#pragma once

#include "band.h"
#include "form.h"
#include "registry.h"

#include <QtTest>

#include <cmath>
#include <functional>
#include <initializer_list>
#include <map>
#include <string>
#include <utility>

namespace crashspeed::testing {

using Overrides = std::map<std::string, double>;

inline const FormSpec& formById(const char* id) {
    const FormSpec* form = findForm(id);
    if (form == nullptr) {
        qFatal("form %s missing from the registry", id);
    }
    return *form;
}

// The form's defaults with some inputs replaced (display units).
inline std::vector<double> inputsWith(const FormSpec& form, const Overrides& overrides) {
    std::vector<double> values = form.defaults();
    for (const auto& [id, value] : overrides) {
        const int index = form.inputIndex(id);
        if (index < 0) {
            qFatal("form %s has no input %s", form.id.c_str(), id.c_str());
        }
        values[static_cast<std::size_t>(index)] = value;
    }
    return values;
}

inline EvalResult run(const char* formId, const Overrides& overrides = {}, bool steps = false) {
    const FormSpec& form = formById(formId);
    return evaluate(form, inputsWith(form, overrides), steps);
}

// The value of an output; fails the test when it is undefined.
inline double outputOf(const char* formId, const EvalResult& result, const char* outputId) {
    const int index = formById(formId).outputIndex(outputId);
    if (index < 0) {
        qFatal("form %s has no output %s", formId, outputId);
    }
    const auto value = result.output(index);
    return value ? *value : std::numeric_limits<double>::quiet_NaN();
}

inline QString describe(const EvalResult& result) {
    return result.error ? QString::fromStdString(result.error->english()) : QStringLiteral("ok");
}

// Eq. (34) of Batista (2008) written out, in km/h, with the defaults of
// throw-searle (mu 0.6, s0 2 m, h 1 m, p 8 %, g 9.81): the minimum launch
// speed v0_min = sqrt(2 g (mu + p)(sp - s0 - mu h) / ((1 + mu²) sqrt(1 + p²))).
inline double searleV0MinKmh(double sp, double mu = 0.6, double s0 = 2, double h = 1, double p = 0.08, double g = 9.81) {
    return 3.6 * std::sqrt(2 * g * (mu + p) * (sp - s0 - mu * h) / ((1 + mu * mu) * std::sqrt(1 + p * p)));
}

// Four standard errors of the sample q-quantile of f(X), X uniform on
// [lo, hi], from n samples, f increasing: sqrt(q (1 − q) / n) × (hi − lo) ×
// f′ at the quantile.
inline double quantileTolerance(const std::function<double(double)>& f, double lo, double hi, double q, double n) {
    const double x = lo + (hi - lo) * q;
    return 4 * std::sqrt(q * (1 - q) / n) * (hi - lo) * (f(x + 1e-4) - f(x - 1e-4)) / 2e-4;
}

} // namespace crashspeed::testing
