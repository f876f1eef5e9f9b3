// Chart-series builders: the points of every chart, computed through the
// core, with no widgets (the tests check them directly).
#pragma once

#include "form.h"

#include <QList>
#include <QPointF>

#include <optional>
#include <vector>

namespace crashspeed::ui {

struct Curve {
    double parameter = 0;  // the family parameter (μ) of the curve
    QList<QPointF> points;
};

// The μ values of the Fig. 4 and Fig. 5 families.
std::vector<double> frictionFamily();

// Paper Fig. 4: u_α(μ, p) against the road grade p in percent, eq. (26);
// only where the pedestrian can stop (μ + p > 0).
Curve gradeFactorCurve(double mu, double pMinPercent, double pMaxPercent, int samples);
std::optional<double> gradeFactorAt(double mu, double pPercent);

// Paper Fig. 5: u_θ(μ, θ) against the launch angle in degrees, eq. (28).
Curve angleFactorCurve(double mu, double thetaMaxDeg, int samples);
std::optional<double> angleFactorAt(double mu, double thetaDeg);
std::optional<double> criticalAngleDeg(double mu);  // eq. (29)

// The throw of the analysis form on the graded road, in world coordinates
// (x horizontal, y up, m), with the phases of eqs. (5)-(18).
struct Trajectory {
    bool valid = false;
    QList<QPointF> road;     // the road surface through the first contact point
    QList<QPointF> contact;  // first contact to launch (s0, carried at height h)
    QList<QPointF> flight;   // launch to first ground impact
    QList<QPointF> slide;    // first ground impact to rest
    double s0 = 0, s1 = 0, s2 = 0, sp = 0;  // distances along the road
    double h = 0;
};

// Values in the form's display units, in the order of its inputs; needs the
// inputs vc0, mc, mp, eta, theta, t0, s0, h, p, mu, g.
bool formHasTrajectory(const FormSpec& form);
Trajectory throwTrajectory(const FormSpec& form, const std::vector<double>& values, int samples = 60);

// A result against one input, the others held at their values.
struct Sweep {
    int input = -1;
    std::vector<int> outputs;
    double lo = 0, hi = 0;  // the swept interval of the input
    std::vector<QList<QPointF>> curves;  // one per output; gaps where undefined
    int failed = 0;  // sample points without a solution
};

// The interval a sweep covers for a current value: from a quarter to twice
// the value, inside the input's valid range.
std::pair<double, double> sweepInterval(const InputSpec& input, double current);
// Over `interval` when given, else over sweepInterval() of the input's value.
inline constexpr int kSweepSamples = 80;
Sweep sweepForm(const FormSpec& form, const std::vector<double>& values, int input,
                const std::vector<int>& outputs, int samples = kSweepSamples,
                std::optional<std::pair<double, double>> interval = std::nullopt);

// The default curves of the result-against-input chart: the speed outputs
// "X_min" and "X_max" for the Searle forms (no nominal speed), else the
// vehicle speed (vc0, v1 or v), else the throw distance sp, else the first
// output in km/h.
std::vector<int> defaultSweepOutputs(const FormSpec& form);
// The numeric inputs that can be swept.
std::vector<int> sweepableInputs(const FormSpec& form);
int defaultSweepInput(const FormSpec& form);

} // namespace crashspeed::ui
