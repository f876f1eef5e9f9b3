// The pedestrian throw model of Batista (2008): pure functions over SI values
// (m, s, m/s, rad; road grade p = tan α as a fraction).
#pragma once

#include <cmath>
#include <optional>
#include <vector>

namespace crashspeed::batista {

// Eq. (3)-(4): pedestrian launch speed from the vehicle impact speed.
double launchSpeed(double vc0, double mc, double mp, double eta);
// Eq. (24): vehicle impact speed from the pedestrian launch speed.
// (The one-line formulas are inline: the forms call them on every evaluation.)
inline double impactSpeed(double v0, double mc, double mp, double eta) {
    return (1.0 + mp / mc) * v0 / eta;
}

struct Phases {
    double t1, s1;        // flying time and distance, eqs. (9), (10) with erratum B1
    double vx, vy;        // velocity at ground impact, eq. (7); vy signed (negative = down)
    double vxp;           // horizontal velocity after ground impact, eq. (12)
    double t2, s2;        // sliding time and distance, eqs. (17), (18)
    double tp, sp;        // totals, eqs. (1), (2)
    bool stopsAtLanding;  // eq. (12) gave v_x+ <= 0: no sliding phase
};

// Eqs. (5)-(20): the three phases for a launch speed v0 and angle theta.
// Requires sinα + μ cosα > 0 (the pedestrian can come to rest).
Phases throwPhases(double v0, double theta, double t0, double s0, double h, double p, double mu,
                   double g);
// The same with the launch angle given by tanθ (the roots of (39), (43), (45)).
Phases throwPhasesTan(double v0, double tanTheta, double t0, double s0, double h, double p, double mu,
                      double g);

// Eq. (19) and (20): closed forms of the total throw time and distance.
double totalTimeClosed(double v0, double theta, double t0, double p, double mu, double g);
double totalDistanceClosed(double v0, double theta, double s0, double h, double p, double mu,
                           double g);

// Eq. (21) (in the variables of (23), see erratum B16): launch speed that
// reaches the total throw distance sp.
// Requires (p + μ)(sp − s0 − μh) > 0 and 1 + μ tanθ > 0.
double launchSpeedForThrow(double sp, double s0, double h, double theta, double p, double mu,
                           double g);

double gradeFactor(double mu, double p);         // u_α, eq. (26)
double angleFactor(double mu, double theta);     // u_θ, eq. (28)
// θ*, eq. (29); none when μ ≥ 1.
inline std::optional<double> criticalAngle(double mu) {
    if (mu >= 1.0) {
        return std::nullopt;
    }
    return std::atan(2.0 * mu / (1.0 - mu * mu));
}

// Eq. (34): Searle minimum launch speed (tanθ = μ).
inline double searleMinLaunchSpeed(double sp, double s0, double h, double p, double mu, double g) {
    return std::sqrt(2.0 * g * (mu + p) * (sp - s0 - mu * h) /
                     ((1.0 + mu * mu) * std::sqrt(1.0 + p * p)));
}
// Eq. (30): Searle maximum launch speed (θ = 0, or θ = θ*).
inline double searleMaxLaunchSpeed(double sp, double s0, double h, double p, double mu, double g) {
    return std::sqrt(2.0 * g * (mu + p) / std::sqrt(1.0 + p * p) * (sp - s0 - mu * h));
}

// Relative sensitivity coefficients f_k = (ξ_k / f) ∂f/∂ξ_k of eq. (23),
// eqs. (50)-(55) with the corrected f_μ of erratum B6.
struct Sensitivities {
    double h, sp, s0, p, theta, mu;
};
Sensitivities sensitivities(double sp, double s0, double h, double theta, double p, double mu);

// Eq. (49) with erratum B8: c_v = sqrt(Σ (f_k c_k)²).
double coefficientOfVariation(const Sensitivities& f, const Sensitivities& c);

// Quadratic (39) in tanθ, coefficients from the corrected compatibility
// equation (38) (erratum B3): A t² + B t + C = 0.
struct Quadratic {
    double a, b, c;
    double discriminant() const { return b * b - 4 * a * c; }
};
Quadratic flightAngleQuadratic(double s1, double sp, double s0, double h, double p, double mu);

// Eq. (36): launch speed from the flying distance s1 and the launch angle.
double launchSpeedForFlight(double s1, double h, double theta, double p, double g);

// Whether a root of (39), (43) or (45) is a solution (ERRATA.md B17,
// INTERFACE.md "throw-flight"). (38) equates the launch speed of (36) with
// that of (21) squared, and the closed form behind (21) squares v_x+ of
// eq. (12): a root of the squared relation is a solution only when the
// forward analysis of Fig. 2, from the launch speed and angle reported,
// gives back s0 + s1 and sP. One rule for every root the forms use:
//   1. the geometry of (36) and (21): s1 + p h > 0, s1 tanθ + h > 0,
//      1 − p tanθ > 0, 1 + μ tanθ > 0 (and, for a root μ, μ > 0, p + μ > 0,
//      sP − s0 − μh > 0: checkFrictionRoot);
//   2. the pedestrian still slides at landing: v_x+ ≥ 0 in eq. (12);
//   3. the forward analysis gives back s0 + s1 and sP (to 1e-7 relative;
//      a guard: 1 and 2 imply it).
struct RootCheck {
    enum class Verdict {
        physical,         // a solution: reproduces s0 + s1 and sP
        negative,         // a root μ ≤ 0: not a friction coefficient
        outsideGeometry,  // a condition of step 1 fails (condition, value)
        extraneous,       // v_x+ < 0 (value = v_x+, m/s), or not reproduced
    };
    enum class Condition {
        none,
        flightReach,   // s1 + p h > 0 (m)
        landing,       // s1 tanθ + h > 0 (m)
        grade,         // 1 − p tanθ > 0
        friction,      // 1 + μ tanθ > 0
        stops,         // p + μ > 0 (a root μ)
        throwLength,   // sP − s0 − μh > 0 (m, a root μ)
        stopsAtLanding,  // v_x+ ≥ 0 (m/s)
        reproduces,      // the forward analysis gives back s0 + s1 and sP
    };
    Verdict verdict = Verdict::physical;
    Condition condition = Condition::none;
    double value = 0;  // the quantity of the failing condition (reproduces: s1 of the forward analysis)
    double sp = 0;     // reproduces: sP of the forward analysis

    bool physical() const { return verdict == Verdict::physical; }
};

// Step 1 for a root tanθ (of (39), or tanθ = μ of (45), or θ = 0 of (43)).
RootCheck checkFlightGeometry(double tanTheta, double s1, double h, double p, double mu);
// Step 1 for a root μ of (45) or (43): its sign and the domain of (30)/(34).
RootCheck checkFrictionRoot(double mu, double sp, double s0, double h, double p);
// Steps 2 and 3: the forward analysis from the launch speed v0 reported for
// the root; s1 is the flying distance the root must give back.
RootCheck checkForward(double v0, double tanTheta, double s1, double sp, double s0, double h, double p,
                       double mu, double g);

// Quartic (45) in μ, from (38) corrected with tanθ = μ (errata B3, B5).
// Coefficients in descending powers: a0 μ⁴ + a1 μ³ + a2 μ² + a3 μ + a4.
std::vector<double> searleFlightQuartic(double s1, double sp, double s0, double h, double p);

// Eq. (43): the roots μ of (38) at θ = 0, ascending; empty when none is real.
std::vector<double> horizontalLaunchFriction(double s1, double sp, double s0, double h, double p);

} // namespace crashspeed::batista
