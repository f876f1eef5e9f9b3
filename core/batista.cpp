#include "batista.h"

#include <algorithm>
#include <cmath>

namespace crashspeed::batista {

double launchSpeed(double vc0, double mc, double mp, double eta) {
    return eta * vc0 / (1.0 + mp / mc);  // eqs. (3), (4)
}

namespace {

// Eqs. (5)-(20) from the cosines and sines of the launch and road angles.
Phases phases(double v0, double ct, double st, double ca, double sa, double t0, double s0, double h,
              double mu, double g) {
    Phases r{};
    // Eq. (9): flying time.
    const double vy0 = v0 * st;
    r.t1 = (vy0 + std::sqrt(vy0 * vy0 + 2.0 * g * h * ca)) / (g * ca);
    // Eq. (10) with erratum B1: the grade term is subtracted, as (8) gives.
    r.s1 = v0 * ct * r.t1 - g * sa * r.t1 * r.t1 / 2.0;
    // Eq. (7) at t1.
    r.vx = v0 * ct - g * sa * r.t1;
    r.vy = vy0 - g * ca * r.t1;
    // Eq. (12): v_x+ = v_x- + μ v_y- (v_y- < 0).
    r.vxp = r.vx + mu * r.vy;
    const double decel = g * (sa + mu * ca);
    if (r.vxp > 0) {
        r.t2 = r.vxp / decel;                    // eq. (17)
        r.s2 = r.vxp * r.vxp / (2.0 * decel);    // eq. (18)
        r.stopsAtLanding = false;
    } else {
        r.t2 = 0;
        r.s2 = 0;
        r.stopsAtLanding = true;
    }
    r.tp = t0 + r.t1 + r.t2;  // eq. (2)
    r.sp = s0 + r.s1 + r.s2;  // eq. (1)
    return r;
}

} // namespace

Phases throwPhases(double v0, double theta, double t0, double s0, double h, double p, double mu,
                   double g) {
    const double alpha = std::atan(p);
    return phases(v0, std::cos(theta), std::sin(theta), std::cos(alpha), std::sin(alpha), t0, s0, h, mu, g);
}

Phases throwPhasesTan(double v0, double tanTheta, double t0, double s0, double h, double p, double mu,
                      double g) {
    // cos(atan x) = 1/√(1 + x²), sin(atan x) = x/√(1 + x²): no trigonometry.
    const double ct = 1.0 / std::sqrt(1.0 + tanTheta * tanTheta);
    const double ca = 1.0 / std::sqrt(1.0 + p * p);
    return phases(v0, ct, tanTheta * ct, ca, p * ca, t0, s0, h, mu, g);
}

double totalTimeClosed(double v0, double theta, double t0, double p, double mu, double g) {
    const double alpha = std::atan(p);
    return t0 + v0 * (std::cos(theta) + mu * std::sin(theta)) /
                    (g * (std::sin(alpha) + mu * std::cos(alpha)));  // eq. (19)
}

double totalDistanceClosed(double v0, double theta, double s0, double h, double p, double mu,
                           double g) {
    const double alpha = std::atan(p);
    const double u = std::cos(theta) + mu * std::sin(theta);
    return s0 + mu * h +
           v0 * v0 * u * u / (2.0 * g * (std::sin(alpha) + mu * std::cos(alpha)));  // eq. (20)
}

double launchSpeedForThrow(double sp, double s0, double h, double theta, double p, double mu,
                           double g) {
    const double t = std::tan(theta);
    // Eq. (21) written with p = tan α and tanθ as in (23). The transcription of
    // (23) puts √(1 + p²) outside the root; (21) puts it under it, since
    // sinα + μ cosα = (p + μ)/√(1 + p²). Fig. 3's v0 = 11.85 m/s needs (21).
    return std::sqrt(2.0 * g * (p + mu) * (1.0 + t * t) * (sp - s0 - mu * h) / std::sqrt(1.0 + p * p)) /
           (1.0 + mu * t);
}

double gradeFactor(double mu, double p) {
    return (mu + p) / (mu * std::sqrt(1.0 + p * p));  // eq. (26)
}

double angleFactor(double mu, double theta) {
    return 1.0 / (std::cos(theta) + mu * std::sin(theta));  // eq. (28)
}

Sensitivities sensitivities(double sp, double s0, double h, double theta, double p, double mu) {
    const double d = sp - s0 - mu * h;
    const double t = std::tan(theta);
    Sensitivities f{};
    f.h = -mu * h / (2.0 * d);                                     // eq. (50)
    f.sp = sp / (2.0 * d);                                         // eq. (51)
    f.s0 = -s0 / (2.0 * d);                                        // eq. (52)
    f.p = p / 2.0 * (1.0 - mu * p) / ((1.0 + p * p) * (p + mu));   // eq. (53)
    f.theta = theta * (t - mu) / (1.0 + mu * t);                   // eq. (54)
    // Eq. (55) corrected (erratum B6): μ{[sP−s0−(2μ+p)h] − [(μ+2p)(sP−s0) − pμh] tanθ}
    // over 2(μ+p)(sP−s0−μh)(1+μ tanθ).
    const double s = sp - s0;
    f.mu = mu * ((s - (2.0 * mu + p) * h) - ((mu + 2.0 * p) * s - p * mu * h) * t) /
           (2.0 * (mu + p) * d * (1.0 + mu * t));
    return f;
}

double coefficientOfVariation(const Sensitivities& f, const Sensitivities& c) {
    auto sq = [](double x) { return x * x; };
    return std::sqrt(sq(f.h * c.h) + sq(f.sp * c.sp) + sq(f.s0 * c.s0) + sq(f.p * c.p) +
                     sq(f.theta * c.theta) + sq(f.mu * c.mu));  // eq. (49), erratum B8
}

Quadratic flightAngleQuadratic(double s1, double sp, double s0, double h, double p, double mu) {
    // Corrected (38): (s1 + p h)²(1 + μt)² = K (s1 t + h)(1 − p t), K = 4(p+μ)(sP − s0 − μh).
    const double k = 4.0 * (p + mu) * (sp - s0 - mu * h);
    const double q = (s1 + p * h) * (s1 + p * h);
    return Quadratic{-k * p * s1 - q * mu * mu, k * (s1 - p * h) - 2.0 * q * mu, k * h - q};
}

double launchSpeedForFlight(double s1, double h, double theta, double p, double g) {
    const double t = std::tan(theta);
    // Eq. (36).
    return (s1 + p * h) *
           std::sqrt(g * (1.0 + t * t) / (2.0 * (s1 * t + h) * (1.0 - p * t) * std::sqrt(1.0 + p * p)));
}

namespace {
RootCheck failed(RootCheck::Verdict verdict, RootCheck::Condition condition, double value) {
    RootCheck c;
    c.verdict = verdict;
    c.condition = condition;
    c.value = value;
    return c;
}
} // namespace

RootCheck checkFlightGeometry(double tanTheta, double s1, double h, double p, double mu) {
    using C = RootCheck::Condition;
    constexpr auto outside = RootCheck::Verdict::outsideGeometry;
    if (const double v = s1 + p * h; !(v > 0)) {
        return failed(outside, C::flightReach, v);
    }
    if (const double v = s1 * tanTheta + h; !(v > 0)) {
        return failed(outside, C::landing, v);
    }
    if (const double v = 1.0 - p * tanTheta; !(v > 0)) {
        return failed(outside, C::grade, v);
    }
    if (const double v = 1.0 + mu * tanTheta; !(v > 0)) {
        return failed(outside, C::friction, v);
    }
    return {};
}

RootCheck checkFrictionRoot(double mu, double sp, double s0, double h, double p) {
    using C = RootCheck::Condition;
    if (!(mu > 0)) {
        return failed(RootCheck::Verdict::negative, C::none, mu);
    }
    if (const double v = p + mu; !(v > 0)) {
        return failed(RootCheck::Verdict::outsideGeometry, C::stops, v);
    }
    if (const double v = sp - s0 - mu * h; !(v > 0)) {
        return failed(RootCheck::Verdict::outsideGeometry, C::throwLength, v);
    }
    return {};
}

RootCheck checkForward(double v0, double tanTheta, double s1, double sp, double s0, double h, double p,
                       double mu, double g) {
    RootCheck c;
    const Phases phases = throwPhasesTan(v0, tanTheta, 0, s0, h, p, mu, g);
    // v_x+ ≥ 0, to the rounding of v_x + μ v_y (a root where the pedestrian
    // just stops at landing, sP = s0 + s1, is not turned away by it).
    if (!(phases.vxp >= -1e-12 * std::abs(v0))) {
        c.verdict = RootCheck::Verdict::extraneous;
        c.condition = RootCheck::Condition::stopsAtLanding;
        c.value = phases.vxp;
        return c;
    }
    const auto near = [](double a, double b) { return std::abs(a - b) <= 1e-7 * std::max(1.0, std::abs(b)); };
    if (!near(phases.s1, s1) || !near(phases.sp, sp)) {
        c.verdict = RootCheck::Verdict::extraneous;
        c.condition = RootCheck::Condition::reproduces;
        c.value = phases.s1;
        c.sp = phases.sp;
    }
    return c;
}

std::vector<double> searleFlightQuartic(double s1, double sp, double s0, double h, double p) {
    // (38) corrected with tanθ = μ (erratum B5):
    // (s1 + p h)²(1 + μ²)² − 4 (p + μ)(S − μ h)(s1 μ + h)(1 − p μ) = 0, S = sP − s0.
    const double s = sp - s0;
    const double q = (s1 + p * h) * (s1 + p * h);
    // Ascending coefficients of the two quadratic factors of the right-hand side.
    const double a[3] = {p * s, s - p * h, -h};      // (p + μ)(S − μ h)
    const double b[3] = {h, s1 - p * h, -p * s1};    // (s1 μ + h)(1 − p μ)
    double rhs[5] = {0, 0, 0, 0, 0};
    for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) {
            rhs[i + j] += 4.0 * a[i] * b[j];
        }
    }
    const double lhs[5] = {q, 0, 2.0 * q, 0, q};  // q (1 + 2μ² + μ⁴)
    std::vector<double> descending(5);
    for (int i = 0; i < 5; ++i) {
        descending[static_cast<std::size_t>(4 - i)] = lhs[i] - rhs[i];
    }
    return descending;
}

std::vector<double> horizontalLaunchFriction(double s1, double sp, double s0, double h, double p) {
    const double s = sp - s0;
    const double disc = (s - s1) * (s + s1 + 2.0 * p * h);  // eq. (43)
    if (disc < 0 || h <= 0) {
        return {};
    }
    const double root = std::sqrt(disc);
    return {(s - p * h - root) / (2.0 * h), (s - p * h + root) / (2.0 * h)};
}

} // namespace crashspeed::batista
