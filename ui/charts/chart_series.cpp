#include "charts/chart_series.h"

#include "batista.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace crashspeed::ui {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

double valueOf(const FormSpec& form, const std::vector<double>& values, const char* id) {
    const int i = form.inputIndex(id);
    return values[static_cast<std::size_t>(i)] * form.inputs[static_cast<std::size_t>(i)].toSI();
}

} // namespace

std::vector<double> frictionFamily() { return {0.2, 0.4, 0.6, 0.8, 1.0, 1.5}; }

std::optional<double> gradeFactorAt(double mu, double pPercent) {
    const double p = pPercent / 100.0;
    if (!(mu > 0) || !(mu + p > 0)) {
        return std::nullopt;
    }
    const double u = batista::gradeFactor(mu, p);
    return std::isfinite(u) ? std::optional<double>(u) : std::nullopt;
}

Curve gradeFactorCurve(double mu, double pMinPercent, double pMaxPercent, int samples) {
    Curve curve{mu, {}};
    curve.points.reserve(samples);
    for (int k = 0; k < samples; ++k) {
        const double p = pMinPercent + (pMaxPercent - pMinPercent) * k / (samples - 1);
        if (const auto u = gradeFactorAt(mu, p)) {
            curve.points.append(QPointF(p, *u));
        }
    }
    return curve;
}

std::optional<double> angleFactorAt(double mu, double thetaDeg) {
    if (thetaDeg < 0 || thetaDeg >= 90 || !(mu > 0)) {
        return std::nullopt;
    }
    const double u = batista::angleFactor(mu, thetaDeg * kDeg);
    return std::isfinite(u) ? std::optional<double>(u) : std::nullopt;
}

Curve angleFactorCurve(double mu, double thetaMaxDeg, int samples) {
    Curve curve{mu, {}};
    curve.points.reserve(samples);
    for (int k = 0; k < samples; ++k) {
        const double theta = thetaMaxDeg * k / (samples - 1);
        if (const auto u = angleFactorAt(mu, theta)) {
            curve.points.append(QPointF(theta, *u));
        }
    }
    return curve;
}

std::optional<double> criticalAngleDeg(double mu) {
    if (const auto c = batista::criticalAngle(mu)) {
        return *c / kDeg;
    }
    return std::nullopt;
}

bool formHasTrajectory(const FormSpec& form) {
    for (const char* id : {"vc0", "mc", "mp", "eta", "theta", "t0", "s0", "h", "p", "mu", "g"}) {
        if (form.inputIndex(id) < 0) {
            return false;
        }
    }
    return true;
}

Trajectory throwTrajectory(const FormSpec& form, const std::vector<double>& values, int samples) {
    Trajectory out;
    if (!formHasTrajectory(form) || values.size() != form.inputs.size()) {
        return out;
    }
    const double vc0 = valueOf(form, values, "vc0");
    const double theta = valueOf(form, values, "theta");
    const double t0 = valueOf(form, values, "t0");
    const double s0 = valueOf(form, values, "s0");
    const double h = valueOf(form, values, "h");
    const double p = valueOf(form, values, "p");
    const double mu = valueOf(form, values, "mu");
    const double g = valueOf(form, values, "g");
    if (!(p + mu > 0)) {
        return out;
    }
    const double v0 = batista::launchSpeed(vc0, valueOf(form, values, "mc"), valueOf(form, values, "mp"),
                                           valueOf(form, values, "eta"));
    const auto phases = batista::throwPhases(v0, theta, t0, s0, h, p, mu, g);
    if (!std::isfinite(phases.t1) || !std::isfinite(phases.s2) || !std::isfinite(phases.sp)) {
        return out;
    }
    const double alpha = std::atan(p);
    const double ca = std::cos(alpha);
    const double sa = std::sin(alpha);
    // Road frame (ξ along the road, η normal to it) to world frame.
    auto world = [&](double xi, double eta) { return QPointF(xi * ca - eta * sa, xi * sa + eta * ca); };
    out.s0 = s0;
    out.s1 = phases.s1;
    out.s2 = phases.s2;
    out.sp = phases.sp;
    out.h = h;
    const double roadEnd = std::max(phases.sp, s0 + phases.s1) * 1.08 + 1.0;
    out.road = {world(-1.0, 0), world(roadEnd, 0)};
    out.contact = {world(0, h), world(s0, h)};
    // Eq. (8) in the road frame: the motion of the mass point during flight.
    for (int k = 0; k <= samples; ++k) {
        const double t = phases.t1 * k / samples;
        const double xi = s0 + v0 * std::cos(theta) * t - g * sa * t * t / 2;
        const double eta = h + v0 * std::sin(theta) * t - g * ca * t * t / 2;
        out.flight.append(world(xi, std::max(eta, 0.0)));
    }
    out.slide = {world(s0 + phases.s1, 0), world(phases.sp, 0)};
    out.valid = true;
    return out;
}

std::pair<double, double> sweepInterval(const InputSpec& input, double current) {
    double lo = 0;
    double hi = 0;
    if (current > 0) {
        lo = 0.25 * current;
        hi = 2.0 * current;
    } else if (current < 0) {
        lo = 2.0 * current;
        hi = 0.25 * current;
    } else {
        lo = -1.0;
        hi = 1.0;
    }
    const double span = input.max - input.min;
    const double inset = 1e-6 * (span > 0 ? span : 1.0);
    lo = std::max(lo, input.min + (input.minOpen ? inset : 0.0));
    hi = std::min(hi, input.max - (input.maxOpen ? inset : 0.0));
    if (!(lo < hi)) {
        lo = input.min + (input.minOpen ? inset : 0.0);
        hi = input.max - (input.maxOpen ? inset : 0.0);
    }
    return {lo, hi};
}

Sweep sweepForm(const FormSpec& form, const std::vector<double>& values, int input,
                const std::vector<int>& outputs, int samples, std::optional<std::pair<double, double>> interval) {
    Sweep sweep;
    sweep.input = input;
    sweep.outputs = outputs;
    sweep.curves.resize(outputs.size());
    if (input < 0 || input >= static_cast<int>(form.inputs.size()) || values.size() != form.inputs.size()) {
        return sweep;
    }
    const InputSpec& spec = form.inputs[static_cast<std::size_t>(input)];
    std::tie(sweep.lo, sweep.hi) = interval ? *interval : sweepInterval(spec, values[static_cast<std::size_t>(input)]);
    std::vector<double> point = values;
    for (auto& curve : sweep.curves) {
        curve.reserve(samples);
    }
    for (int k = 0; k < samples; ++k) {
        const double x = sweep.lo + (sweep.hi - sweep.lo) * k / (samples - 1);
        point[static_cast<std::size_t>(input)] = x;
        const EvalResult r = evaluate(form, point);
        if (!r.ok()) {
            ++sweep.failed;
            continue;
        }
        for (std::size_t c = 0; c < outputs.size(); ++c) {
            if (const auto y = r.output(outputs[c])) {
                sweep.curves[c].append(QPointF(x, *y));
            }
        }
    }
    return sweep;
}

std::vector<int> defaultSweepOutputs(const FormSpec& form) {
    for (const char* base : {"vc0", "v1", "v"}) {
        std::vector<int> out;
        const std::string b = base;
        for (const std::string& id : {b, b + "_min", b + "_max"}) {
            if (const int o = form.outputIndex(id); o >= 0) {
                out.push_back(o);
            }
        }
        if (!out.empty()) {
            return out;
        }
    }
    // The analysis form computes the throw distance from the speed.
    if (const int sp = form.outputIndex("sp"); sp >= 0) {
        return {sp};
    }
    for (std::size_t o = 0; o < form.outputs.size(); ++o) {
        if (form.outputs[o].unit == "km/h") {
            return {static_cast<int>(o)};
        }
    }
    return form.outputs.empty() ? std::vector<int>{} : std::vector<int>{0};
}

std::vector<int> sweepableInputs(const FormSpec& form) {
    std::vector<int> out;
    for (std::size_t i = 0; i < form.inputs.size(); ++i) {
        if (!form.inputs[i].isChoice() && form.inputs[i].used && form.inputs[i].max > form.inputs[i].min) {
            out.push_back(static_cast<int>(i));
        }
    }
    return out;
}

int defaultSweepInput(const FormSpec& form) {
    const auto candidates = sweepableInputs(form);
    const int main = form.inputIndex(form.mainInput);
    if (std::find(candidates.begin(), candidates.end(), main) != candidates.end()) {
        return main;
    }
    return candidates.empty() ? -1 : candidates.front();
}

} // namespace crashspeed::ui
