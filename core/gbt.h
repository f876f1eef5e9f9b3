// GB/T 33195-2016 Annex A, Table A.1: the 14 typical accident forms as pure
// functions. Inputs are SI (kg, m, grade as a fraction, g in m/s²) except
// angles, in degrees as the forms enter them (erratum G3), whose sines and
// cosines are exact at 0° and 90° (units::sinDeg, units::cosDeg); every
// speed returned is in km/h, as the standard writes it (the "× 3.6" of the
// rows). Preconditions (positive masses, s + h > 0, ...) are checked by the
// form descriptors in forms_gbt_*.cpp; here they are only documented.
#pragma once

namespace crashspeed::gbt {

// The standard's conversion factor from m/s to km/h ("3.6 —— 单位换算产生的系数").
inline constexpr double kKmh = 3.6;

// 5.2.1/5.2.2: speed at the start of a slide of length s that ends at rest,
// with deceleration a = φ g k: sqrt(2 g φ k s), in km/h. φ k s ≥ 0.
double slideSpeed(double phi, double k, double s, double g);

// Rows 6, 9, 11: speed of a body launched horizontally from height h that then
// slides on the ground with friction μ to rest at horizontal distance x from
// the launch point: sqrt(2g)·μ·(sqrt(h + x/μ) − sqrt(h)), in km/h. μ > 0, h ≥ 0, x ≥ 0.
double throwSpeed(double mu, double x, double h, double g);
// The same term as printed in rows 6 and 11 (errata G1, G2):
// sqrt(2 g μ (sqrt(h + x/μ) − sqrt(h))) for row 11 and sqrt(2 g μ)·(sqrt(h + x/μ) − sqrt(h))
// for row 6's rider. Both in km/h (the "× 3.6" applied), μ > 0.
double throwSpeedPrintedRow11(double mu, double x, double h, double g);
double throwSpeedPrintedRow6(double mu, double x, double h, double g);

// ---- Row 1: car-to-car frontal collision (轿车与轿车正面碰撞) --------------

// Plastic deformation x1 of Fig. A.1: y10/y11 · (x10 + x11)/2. y11 > 0.
double crushFigA1(double x10, double x11, double y10, double y11);
// Plastic deformation x1 of Fig. A.2: (x10 + x11)/2.
double crushFigA2(double x10, double x11);

struct Frontal {
    double v1;      // car 1 speed at impact, km/h
    double v2;      // car 2 speed at impact, km/h (may come out negative: inconsistent inputs)
    double u1;      // sqrt(2 φ1 g s1 k1), km/h
    double u2;      // sqrt(2 φ2 g s2 k2), km/h
    double common;  // (m1 u1 ± m2 u2)/(m1 + m2), km/h
    double dv1;     // 105.3 x1, km/h (effective collision speed of car 1)
    double dv2;     // 105.3 x1 m1/m2, km/h (effective collision speed of car 2)
};
// Row 1: v1 = 105.3 x1 + (m1 u1 ± m2 u2)/(m1 + m2) × 3.6,
//        v2 = 105.3 x1 m1/m2 − (m1 u1 ± m2 u2)/(m1 + m2) × 3.6.
// car2WithCar1: the "+" sign of note 2 (car 2 carried along in car 1's
// direction); otherwise "−" (car 2 keeps its own direction). x1 in m.
Frontal frontal(double m1, double m2, double phi1, double phi2, double k1, double k2, double s1,
                double s2, double x1, bool car2WithCar1, double g);

// ---- Row 2: car-to-car rear-end collision (轿车与轿车追尾碰撞) -------------

struct RearEnd {
    double v1;      // striking car, km/h
    double v2;      // struck car, km/h (may come out negative: inconsistent inputs)
    double common;  // sqrt(2g(φ1 m1 s1 k1 + f2 m2 s2)/(m1 + m2)) × 3.6, km/h
    double dv1;     // m2 [2 × 17.9 x2/(m1 + m2) + 4.6/m1], km/h
    double dv2;     // 2 × 17.9 m1 x2/(m1 + m2) + 4.6, km/h
};
// Row 2: v1 = common + dv1, v2 = common − dv2.
RearEnd rearEnd(double m1, double m2, double phi1, double k1, double s1, double s2, double f2,
                double x2, double g);

// ---- Row 3: vehicle-to-vehicle right-angle side collision (汽车与汽车直角侧面碰撞)

struct TwoSpeeds {
    double v1;  // km/h
    double v2;  // km/h
};
// Row 3: v1 = (u1 cosα + m2/m1 u2 sinβ) × 3.6, v2 = (m1/m2 u1 sinα + u2 cosβ) × 3.6,
// u_i = sqrt(2 g φ_i k_i s_i); α, β in degrees.
TwoSpeeds rightAngle(double m1, double m2, double phi1, double phi2, double k1, double k2,
                     double s1, double s2, double alpha, double beta, double g);

// ---- Row 4: motorcycle strikes car side, car's lateral motion changed -----
// (摩托车碰撞汽车侧面且汽车碰撞后侧向运动状态改变)
// v1 (car) = sqrt(2gφks) cosθ × 3.6;
// v2 (motorcycle) = (1 + m1/(m2 + mp)) sqrt(2gφks) sinθ × 3.6 when the rider
// lands in front of the car, (1 + m1/m2) sqrt(2gφks) sinθ × 3.6 when the rider
// passes over its roof. m1 car, m2 motorcycle, mp rider; θ in degrees.
TwoSpeeds motorcycleSide(double m1, double m2, double mp, double phi, double k, double s,
                         double theta, bool riderOverRoof, double g);

// ---- Row 5: motorcycle strikes car side, wheelbase reduced (摩托车碰撞轿车侧面且轴距减少)
// v = (1 + m1/m2)/(1 + m1/1950) × (150 D + 12), km/h; m1 motorcycle, m2 car, D in m.
// Empirical, for motorcycles of 90-219 kg (note; erratum G6). No g.
double motorcycleWheelbase(double m1, double m2, double d);

// ---- Row 6: car strikes a two-wheeler's side at its centre of mass --------
// (汽车与二轮摩托车或自行车质心侧面碰撞)
struct TwoWheelerCentroid {
    double v1;  // two-wheeler, km/h
    double v2;  // car, km/h
    double u1;  // two-wheeler slide speed sqrt(2 g μ1 s1), km/h
    double up;  // rider throw speed (reading-dependent), km/h
    double u2;  // car slide speed sqrt(2 g φ2 k2 s2), km/h
};
// v1 = [m1 cosθ1 u1 + mp cosθp up]/(m1 + mp) × 3.6,
// v2 = [m1 sinθ1 u1 + mp sinθp up + m2 u2]/m2 × 3.6, with
// up = sqrt(2g)·μp·(sqrt(h + sp/μp) − sqrt(h)) (consistent reading, erratum G1) or
// up = sqrt(2gμp)·(sqrt(h + sp/μp) − sqrt(h)) (printed). m1 two-wheeler, m2 car,
// mp rider; angles in degrees; μp > 0.
TwoWheelerCentroid twoWheelerCentroid(double m1, double m2, double mp, double mu1, double s1,
                                      double theta1, double mup, double sp, double thetap,
                                      double h, double phi2, double k2, double s2, bool printed,
                                      double g);

// ---- Row 7: car strikes a two-wheeler's side forward of its centre of mass
// (汽车与二轮摩托车或自行车质心的前侧侧面碰撞)
// v1 (two-wheeler) = sqrt(2gφks) sinθ × 3.6 (a lower bound, erratum G4),
// v2 (car) = sqrt(2gφks) cosθ × 3.6; θ in degrees (θ = 90° gives v2 = 0 exactly).
TwoSpeeds twoWheelerFrontSide(double phi, double k, double s, double theta, double g);

// ---- Row 8: car rear-ends a bicycle (汽车与自行车追尾碰撞) ------------------
// v1 = (m2 + m1 + mp)/m1 · sqrt(2gφks1) × 3.6; m1 car, m2 bicycle, mp rider.
double bicycleRearEnd(double m1, double m2, double mp, double phi, double k, double s1, double g);

// ---- Row 9: vehicle strikes a pedestrian, pedestrian thrown ---------------
// (汽车与行人碰撞且行人碰撞后被抛出)
// v = sqrt(2g) × μp × (sqrt(h + x/μp) − sqrt(h)) × 3.6; μp > 0.
double pedestrian(double mup, double x, double h, double g);

// ---- Row 10: critical rollover speed on a level road (汽车在水平路面侧翻的临界速度)
// r = C²/(8L) + L/2 (m), L > 0.
double arcRadius(double chord, double chordHeight);
// v = sqrt(g r d/(2h)) × 3.6; h > 0.
double rolloverCritical(double r, double d, double h, double g);

// ---- Row 11: run-off-road fall, first landing at the foot of the slope ----
// (路外坠车且汽车第一落地点为坡底)
// Consistent reading (erratum G2): v = sqrt(2g)·f·(sqrt(h + x/f) − sqrt(h)) × 3.6;
// printed: v = sqrt(2gf(sqrt(h + x/f) − sqrt(h))) × 3.6. f > 0.
double fall(double f, double x, double h, bool printed, double g);

// ---- Row 12: car strikes a fixed object (轿车撞固定物) ----------------------
// v = 67 l, km/h, l in m (empirical, frontal tests against a 25 cm concrete pole). No g.
double fixedObject(double l);

// ---- Row 13: body slides on the road after rollover (汽车翻车后车体在路面滑行)
// v = sqrt(2g(μ ± i) s) × 3.6, i the grade as a fraction (uphill +). μ + i ≥ 0.
double rolloverSlide(double mu, double i, double s, double g);

// ---- Row 14: rollover or vault after striking an obstacle (汽车撞障碍物后翻滚或跳跃)
// v = 11.27 s/sqrt(s ± h) with 11.27 = 3.6·sqrt(9.8) (erratum G5): computed as
// 3.6·sqrt(g)·s/sqrt(s + h), h > 0 for a fall, h < 0 for a rise. s + h > 0.
// It is the take-off speed of a 45° projectile landing s ahead and h below.
double vault(double s, double h, double g);

} // namespace crashspeed::gbt
