// GB/T 33195-2016 Table A.1 rows 1-14 (see gbt.h for the formulas).
#include "gbt.h"

#include "units.h"

#include <cmath>

namespace crashspeed::gbt {

double slideSpeed(double phi, double k, double s, double g) {
    return std::sqrt(2.0 * g * phi * k * s) * kKmh;
}

// The difference of square roots is evaluated without cancellation:
// μ·(√(h + x/μ) − √h) = x/(√(h + x/μ) + √h), exact algebra, finite for every
// μ > 0 (also when x/μ overflows) and 0 for x = 0.
double throwSpeed(double mu, double x, double h, double g) {
    if (x == 0) {
        return 0;
    }
    return std::sqrt(2.0 * g) * x / (std::sqrt(h + x / mu) + std::sqrt(h)) * kKmh;
}

// Row 11 as printed: √(2gμ·X) with μ·X = x/(√(h + x/μ) + √h) as above.
double throwSpeedPrintedRow11(double mu, double x, double h, double g) {
    if (x == 0) {
        return 0;
    }
    return std::sqrt(2.0 * g * x / (std::sqrt(h + x / mu) + std::sqrt(h))) * kKmh;
}

// Row 6's rider term as printed: √(2gμ)·X with √μ·X = x/(√(μh + x) + √(μh)).
double throwSpeedPrintedRow6(double mu, double x, double h, double g) {
    if (x == 0) {
        return 0;
    }
    return std::sqrt(2.0 * g) * x / (std::sqrt(mu * h + x) + std::sqrt(mu * h)) * kKmh;
}

// Row 1, Fig. A.1.
double crushFigA1(double x10, double x11, double y10, double y11) {
    return y10 / y11 * (x10 + x11) / 2.0;
}

// Row 1, Fig. A.2.
double crushFigA2(double x10, double x11) { return (x10 + x11) / 2.0; }

// Row 1: car-to-car frontal collision.
Frontal frontal(double m1, double m2, double phi1, double phi2, double k1, double k2, double s1,
                double s2, double x1, bool car2WithCar1, double g) {
    Frontal r{};
    r.u1 = slideSpeed(phi1, k1, s1, g);
    r.u2 = slideSpeed(phi2, k2, s2, g);
    const double sign = car2WithCar1 ? 1.0 : -1.0;  // note 2
    r.common = (m1 * r.u1 + sign * m2 * r.u2) / (m1 + m2);
    r.dv1 = 105.3 * x1;
    r.dv2 = 105.3 * x1 * m1 / m2;
    r.v1 = r.dv1 + r.common;
    r.v2 = r.dv2 - r.common;
    return r;
}

// Row 2: car-to-car rear-end collision.
RearEnd rearEnd(double m1, double m2, double phi1, double k1, double s1, double s2, double f2,
                double x2, double g) {
    RearEnd r{};
    r.common = std::sqrt(2.0 * g * (phi1 * m1 * s1 * k1 + f2 * m2 * s2) / (m1 + m2)) * kKmh;
    r.dv1 = m2 * (2.0 * 17.9 * x2 / (m1 + m2) + 4.6 / m1);
    r.dv2 = 2.0 * 17.9 * m1 * x2 / (m1 + m2) + 4.6;
    r.v1 = r.common + r.dv1;
    r.v2 = r.common - r.dv2;
    return r;
}

// Row 3: vehicle-to-vehicle right-angle side collision.
TwoSpeeds rightAngle(double m1, double m2, double phi1, double phi2, double k1, double k2,
                     double s1, double s2, double alpha, double beta, double g) {
    const double u1 = slideSpeed(phi1, k1, s1, g);
    const double u2 = slideSpeed(phi2, k2, s2, g);
    return {u1 * units::cosDeg(alpha) + m2 / m1 * u2 * units::sinDeg(beta),
            m1 / m2 * u1 * units::sinDeg(alpha) + u2 * units::cosDeg(beta)};
}

// Row 4: motorcycle strikes car side, car's lateral motion changed.
TwoSpeeds motorcycleSide(double m1, double m2, double mp, double phi, double k, double s,
                         double theta, bool riderOverRoof, double g) {
    const double u = slideSpeed(phi, k, s, g);
    const double carried = riderOverRoof ? m2 : m2 + mp;
    return {u * units::cosDeg(theta), (1.0 + m1 / carried) * u * units::sinDeg(theta)};
}

// Row 5: motorcycle strikes car side, wheelbase reduced (empirical).
double motorcycleWheelbase(double m1, double m2, double d) {
    return (1.0 + m1 / m2) / (1.0 + m1 / 1950.0) * (150.0 * d + 12.0);
}

// Row 6: car strikes a two-wheeler's side at its centre of mass.
TwoWheelerCentroid twoWheelerCentroid(double m1, double m2, double mp, double mu1, double s1,
                                      double theta1, double mup, double sp, double thetap,
                                      double h, double phi2, double k2, double s2, bool printed,
                                      double g) {
    TwoWheelerCentroid r{};
    r.u1 = slideSpeed(mu1, 1.0, s1, g);
    r.up = printed ? throwSpeedPrintedRow6(mup, sp, h, g) : throwSpeed(mup, sp, h, g);
    r.u2 = slideSpeed(phi2, k2, s2, g);
    r.v1 = (m1 * units::cosDeg(theta1) * r.u1 + mp * units::cosDeg(thetap) * r.up) / (m1 + mp);
    r.v2 = (m1 * units::sinDeg(theta1) * r.u1 + mp * units::sinDeg(thetap) * r.up + m2 * r.u2) / m2;
    return r;
}

// Row 7: car strikes a two-wheeler's side forward of its centre of mass.
TwoSpeeds twoWheelerFrontSide(double phi, double k, double s, double theta, double g) {
    const double u = slideSpeed(phi, k, s, g);
    return {u * units::sinDeg(theta), u * units::cosDeg(theta)};
}

// Row 8: car rear-ends a bicycle.
double bicycleRearEnd(double m1, double m2, double mp, double phi, double k, double s1, double g) {
    return (m2 + m1 + mp) / m1 * slideSpeed(phi, k, s1, g);
}

// Row 9: vehicle strikes a pedestrian, pedestrian thrown.
double pedestrian(double mup, double x, double h, double g) { return throwSpeed(mup, x, h, g); }

// Row 10: radius of the arc mark from chord C and chord height L.
double arcRadius(double chord, double chordHeight) {
    return chord * chord / (8.0 * chordHeight) + chordHeight / 2.0;
}

// Row 10: critical rollover speed on a level road.
double rolloverCritical(double r, double d, double h, double g) {
    return std::sqrt(g * r * d / (2.0 * h)) * kKmh;
}

// Row 11: run-off-road fall, first landing at the foot of the slope.
double fall(double f, double x, double h, bool printed, double g) {
    return printed ? throwSpeedPrintedRow11(f, x, h, g) : throwSpeed(f, x, h, g);
}

// Row 12: car strikes a fixed object (empirical).
double fixedObject(double l) { return 67.0 * l; }

// Row 13: body slides on the road after rollover.
double rolloverSlide(double mu, double i, double s, double g) {
    return std::sqrt(2.0 * g * (mu + i) * s) * kKmh;
}

// Row 14: rollover or vault after striking an obstacle.
double vault(double s, double h, double g) {
    return kKmh * std::sqrt(g) * s / std::sqrt(s + h);
}

} // namespace crashspeed::gbt
