// GB/T 33195-2016 Annex A, Table A.1: the 14 typical accident forms as form
// descriptors, in row order (INTERFACE.md "GB/T 33195-2016, Annex A").
#include "gbt.h"
#include "registry.h"
#include "tr.h"

#include <cmath>
#include <string>

namespace crashspeed {
namespace {

const char* const kConstants = CS_TR("CONSTANTS");
const char* const kInput = CS_TR("INPUT");
const char* const kOutput = CS_TR("OUTPUT");

std::string rowRef(int row) { return "GB/T 33195-2016 Table A.1 row " + std::to_string(row); }

// A number for a message, rounded to `decimals` places (inputs are quoted in
// full with formatNumber; derived values are rounded for legibility).
std::string rounded(double value, int decimals = 2) {
    const double scale = std::pow(10.0, decimals);
    return formatNumber(std::round(value * scale) / scale);
}

int choiceOf(double value) { return static_cast<int>(value); }

// ---- shared parameters -------------------------------------------------------

InputSpec inG(int row) {
    return {.id = "g", .symbol = "g", .unit = "m/s²", .name = CS_TR("gravitational acceleration"),
            .description = CS_TR("gravitational acceleration; GB/T 33195 prescribes 9.8 m/s²"),
            .defaultValue = 9.8, .min = 9.5, .max = 10.0, .section = kConstants,
            .source = rowRef(row)};
}

// Rows 5 and 12 are empirical formulas in km/h without g.
InputSpec inGUnused(int row) {
    InputSpec spec = inG(row);
    spec.description = CS_TR("not used: this row is an empirical formula in km/h that contains no g; the input is kept only for a uniform interface");
    spec.used = false;
    return spec;
}

InputSpec inMass(const char* id, const char* symbol, const char* name, double value, double lo,
                 double hi, int row) {
    return {.id = id, .symbol = symbol, .unit = "kg", .name = name, .description = name,
            .defaultValue = value, .min = lo, .max = hi, .section = kInput, .source = rowRef(row)};
}
InputSpec inVehicleMass(const char* id, const char* symbol, const char* name, double value, int row) {
    return inMass(id, symbol, name, value, 100, 60000, row);
}
InputSpec inTwoWheelerMass(const char* id, const char* symbol, const char* name, double value, int row) {
    return inMass(id, symbol, name, value, 5, 1000, row);
}
InputSpec inRiderMass(const char* name, double value, int row) {
    return inMass("mp", "m_p", name, value, 1, 300, row);
}

// Sliding adhesion coefficient φ of a car (Table B.1).
InputSpec inPhi(const char* id, const char* symbol, const char* name, double value, int row) {
    return {.id = id, .symbol = symbol, .unit = "", .name = name,
            .description = CS_TR("sliding adhesion coefficient of the car on the road (measured at the scene, 7.5.1, or from Table B.1)"),
            .defaultValue = value, .min = 0, .max = 1.5, .minOpen = true, .section = kInput,
            .source = rowRef(row), .annexTable = "B.1", .belowMinimum = belowMinimum::slidingAdhesion};
}

// Adhesion coefficient correction factor k (7.5.2).
InputSpec inK(const char* id, const char* symbol, const char* name, int row) {
    return {.id = id, .symbol = symbol, .unit = "", .name = name,
            .description = CS_TR("adhesion coefficient correction factor: 1 when all wheels brake; 0.5 for a four-wheeled vehicle braking one front and one rear wheel (7.5.2)"),
            .defaultValue = 1, .min = 0, .max = 1, .minOpen = true, .section = kInput,
            .source = rowRef(row), .belowMinimum = belowMinimum::correctionFactor};
}

InputSpec inDistance(const char* id, const char* symbol, const char* name, const char* description,
                     double value, double hi, int row) {
    return {.id = id, .symbol = symbol, .unit = "m", .name = name, .description = description,
            .defaultValue = value, .min = 0, .max = hi, .section = kInput, .source = rowRef(row)};
}

InputSpec inSlide(const char* id, const char* symbol, const char* name, double value, int row) {
    return inDistance(id, symbol, name,
                      CS_TR("slide distance after the impact, from the tyre or scrape marks (7.5.3)"),
                      value, 300, row);
}

// Slip deflection and throw angles: degrees in 0..90 (erratum G3).
InputSpec inAngle(const char* id, const char* symbol, const char* name, const char* description,
                  double value, int row) {
    return {.id = id, .symbol = symbol, .unit = "deg", .name = name, .description = description,
            .defaultValue = value, .min = 0, .max = 90, .section = kInput, .source = rowRef(row)};
}

InputSpec inChoice(const char* id, const char* name, const char* description,
                   std::vector<Choice> choices, int value, int row) {
    const auto last = static_cast<double>(choices.size() - 1);  // read before the move below
    return {.id = id, .symbol = id, .unit = "", .name = name, .description = description,
            .defaultValue = static_cast<double>(value), .min = 0, .max = last,
            .choices = std::move(choices), .section = kInput, .source = rowRef(row)};
}

OutputSpec out(const char* id, const char* symbol, const char* unit, const char* name) {
    return {.id = id, .symbol = symbol, .unit = unit, .name = name, .description = name,
            .section = kOutput};
}

const char* const kSlipAngleDescription =
    CS_TR("slip deflection angle, in degrees (erratum G3): the angle between the direction of travel before the impact and the line from the centre of mass at impact to the centre of mass at rest (7.5.7)");
const char* const kAnglesInDegrees =
    CS_TR("Angles are entered in degrees: the standard's label “单位为度 (rad)” contradicts itself (erratum G3).");

// A negative speed from rows 1 and 2 means the inputs do not fit together.
void warnIfNegative(double speed, const char* id, EvalResult& res) {
    if (speed < 0) {
        res.warn(makeMessage(code::applicability, id,
                             CS_TR("%1 = %2 km/h is negative: the inputs are inconsistent (check the plastic deformation, the slide distances and the direction after the impact)"),
                             {id, rounded(speed)}));
    }
}

// Rows 9 and 11: the decomposition behind the formula (a horizontal launch at
// v from the height h, then a slide to rest): fall time, flight and slide distance.
void addThrowSteps(double speedKmh, double x, double h, double g, EvalResult& res) {
    const double fallTime = std::sqrt(2.0 * h / g);
    const double flight = speedKmh / gbt::kKmh * fallTime;
    res.step("t = √(2h/g)", CS_TR("fall time from the height h"), fallTime, "s");
    res.step("v·t", CS_TR("flight distance before the first ground contact"), flight, "m");
    res.step("x − v·t", CS_TR("slide distance on the ground"), x - flight, "m");
}

// ---- Row 1: car-to-car frontal collision --------------------------------------

namespace frontal {
enum In { m1, m2, phi1, phi2, k1, k2, s1, s2, x10, x11, y10, y11, shape, car2_after, g };
enum Out { x1, v1, v2 };
enum Shape { kA1, kA2 };
enum After { kOwnDirection, kWithCar1 };

void evaluate(const double* in, EvalResult& res, bool steps) {
    if (in[x10] > in[x11]) {
        res.fail(makeMessage(code::outOfRange, "x10",
                             CS_TR("x10 = %1 m exceeds x11 = %2 m: the minimum plastic deformation x10 must not exceed the maximum x11"),
                             {formatNumber(in[x10]), formatNumber(in[x11])}));
        return;
    }
    const bool figA1 = choiceOf(in[shape]) == kA1;
    if (figA1 && !(in[y11] > 0)) {
        res.fail(makeMessage(code::noSolution, "y11",
                             CS_TR("y11 = %1 m: with shape a1 (Fig. A.1) x1 = y10/y11 × (x10 + x11)/2 needs a width of the deformed side y11 > 0"),
                             {formatNumber(in[y11])}));
        return;
    }
    const double crush = figA1 ? gbt::crushFigA1(in[x10], in[x11], in[y10], in[y11])
                               : gbt::crushFigA2(in[x10], in[x11]);
    if (!std::isfinite(crush)) {
        res.fail(makeMessage(code::noSolution, "y11",
                             CS_TR("y11 = %1 m is too small: x1 = y10/y11 × (x10 + x11)/2 has no finite value"),
                             {formatNumber(in[y11])}));
        return;
    }
    const bool withCar1 = choiceOf(in[car2_after]) == kWithCar1;
    const auto f = gbt::frontal(in[m1], in[m2], in[phi1], in[phi2], in[k1], in[k2], in[s1], in[s2],
                                crush, withCar1, in[g]);
    res.set(x1, crush);
    res.set(v1, f.v1);
    res.set(v2, f.v2);
    if (figA1 && in[y10] > in[y11]) {
        res.warn(makeMessage(code::applicability, "y10",
                             CS_TR("y10 = %1 m exceeds the width of the deformed side y11 = %2 m: with Fig. A.1 the deformed length should not exceed the width, and x1 now exceeds the mean deformation"),
                             {formatNumber(in[y10]), formatNumber(in[y11])}));
    }
    warnIfNegative(f.v1, "v1", res);
    warnIfNegative(f.v2, "v2", res);
    if (steps) {
        res.step("x1", figA1 ? CS_TR("plastic deformation, Fig. A.1: y10/y11 × (x10 + x11)/2")
                             : CS_TR("plastic deformation, Fig. A.2: (x10 + x11)/2"),
                 crush, "m");
        res.step("105.3·x1", CS_TR("effective collision speed of car 1 (empirical, note 1)"), f.dv1, "km/h");
        res.step("105.3·x1·m1/m2", CS_TR("effective collision speed of car 2"), f.dv2, "km/h");
        res.step("√(2φ1gs1k1)", CS_TR("post-impact speed of car 1, from its slide"), f.u1, "km/h");
        res.step("√(2φ2gs2k2)", CS_TR("post-impact speed of car 2, from its slide"), f.u2, "km/h");
        res.step(withCar1 ? "(m1u1 + m2u2)/(m1 + m2)" : "(m1u1 − m2u2)/(m1 + m2)",
                 CS_TR("momentum-weighted post-impact speed (sign from note 2)"), f.common, "km/h");
    }
}

FormSpec spec() {
    const int row = 1;
    return {
        .id = "gbt-frontal",
        .title = CS_TR("Car-to-car frontal collision"),
        .titleZh = "轿车与轿车正面碰撞",
        .reference = rowRef(row),
        .group = "gbt",
        .formula = CS_TR("v1 = 105.3·x1 + [m1·√(2φ1gs1k1) ± m2·√(2φ2gs2k2)]/(m1 + m2) × 3.6; v2 = 105.3·x1·m1/m2 − [m1·√(2φ1gs1k1) ± m2·√(2φ2gs2k2)]/(m1 + m2) × 3.6; Fig. A.1: x1 = y10/y11 × (x10 + x11)/2; Fig. A.2: x1 = (x10 + x11)/2"),
        .inputs = {inVehicleMass("m1", "m1", CS_TR("mass of car 1"), 1500, row),
                   inVehicleMass("m2", "m2", CS_TR("mass of car 2"), 1300, row),
                   inPhi("phi1", "φ1", CS_TR("sliding adhesion coefficient of car 1"), 0.7, row),
                   inPhi("phi2", "φ2", CS_TR("sliding adhesion coefficient of car 2"), 0.7, row),
                   inK("k1", "k1", CS_TR("adhesion coefficient correction factor of car 1"), row),
                   inK("k2", "k2", CS_TR("adhesion coefficient correction factor of car 2"), row),
                   inSlide("s1", "s1", CS_TR("slide distance of car 1 after the impact"), 3, row),
                   inSlide("s2", "s2", CS_TR("slide distance of car 2 after the impact"), 2, row),
                   inDistance("x10", "x10", CS_TR("minimum plastic deformation"),
                              CS_TR("minimum plastic deformation (residual crush) of the deformed front"), 0.3, 3, row),
                   inDistance("x11", "x11", CS_TR("maximum plastic deformation"),
                              CS_TR("maximum plastic deformation (residual crush) of the deformed front"), 0.5, 3, row),
                   inDistance("y10", "y10", CS_TR("length from the minimum to the maximum deformation"),
                              CS_TR("length from the point of minimum to the point of maximum plastic deformation; used only with shape a1 (Fig. A.1)"), 1.2, 5, row),
                   inDistance("y11", "y11", CS_TR("width of the deformed side"),
                              CS_TR("width of the deformed side of the car; used only with shape a1 (Fig. A.1), where it must be > 0"), 1.6, 5, row),
                   inChoice("shape", CS_TR("deformation shape"),
                            CS_TR("shape of the deformation projected on the ground: Fig. A.1 or Fig. A.2 of the standard"),
                            {{"a1", CS_TR("Fig. A.1: x1 = y10/y11 × (x10 + x11)/2")},
                             {"a2", CS_TR("Fig. A.2: x1 = (x10 + x11)/2")}},
                            kA2, row),
                   inChoice("car2_after", CS_TR("motion of car 2 after the impact"),
                            CS_TR("note 2 of row 1: “−” when car 2 keeps moving in its own direction, “+” when it is carried along in car 1's direction"),
                            {{"own-direction", CS_TR("car 2 keeps its own direction (“−” sign)")},
                             {"with-car1", CS_TR("car 2 moves with car 1 in car 1's direction (“+” sign)")}},
                            kOwnDirection, row),
                   inG(row)},
        .outputs = {out("x1", "x1", "m", CS_TR("plastic deformation")),
                    {.id = "v1", .symbol = "v1", .unit = "km/h", .name = CS_TR("speed of car 1 at the instant of the accident"),
                     .description = CS_TR("speed of car 1 at the instant of the accident, positive in car 1's direction of travel"),
                     .section = kOutput},
                    {.id = "v2", .symbol = "v2", .unit = "km/h", .name = CS_TR("speed of car 2 at the instant of the accident"),
                     .description = CS_TR("speed of car 2 at the instant of the accident, positive in car 2's own direction of travel, towards car 1 (opposite to car 1's direction)"),
                     .section = kOutput}},
        .notes = {CS_TR("Note 1: the formulas use the empirical relation between the effective collision speed and the plastic deformation of cars in frontal collisions (105.3 km/h per metre)."),
                  CS_TR("Note 2: take “−” when car 2 keeps moving in its original direction after the impact, “+” when car 2 moves with car 1 in car 1's direction."),
                  CS_TR("Directions: v1 is measured in car 1's direction of travel and v2 in car 2's own direction, towards car 1 (the cars meet head-on): a positive v2 means that car 2 was moving towards car 1. In a frame along car 1's direction of travel, car 2's velocity is −v2 (e.g. v2 = +17.0 km/h is −4.7 m/s there)."),
                  CS_TR("A negative speed means that the inputs are inconsistent; it is shown with a warning.")},
        .errata = {},
        .evaluate = evaluate,
        .mainInput = "x11",
    };
}
} // namespace frontal

// ---- Row 2: car-to-car rear-end collision -------------------------------------

namespace rearEnd {
enum In { m1, m2, phi1, k1, s1, s2, f2, x2, g };
enum Out { v1, v2 };

void evaluate(const double* in, EvalResult& res, bool steps) {
    const auto re = gbt::rearEnd(in[m1], in[m2], in[phi1], in[k1], in[s1], in[s2], in[f2], in[x2], in[g]);
    res.set(v1, re.v1);
    res.set(v2, re.v2);
    warnIfNegative(re.v2, "v2", res);
    if (steps) {
        res.step("√[2g(φ1m1s1k1 + f2m2s2)/(m1 + m2)]", CS_TR("common post-impact speed of the two cars"), re.common, "km/h");
        res.step("m2[2×17.9x2/(m1 + m2) + 4.6/m1]", CS_TR("effective collision speed of the striking car (empirical)"), re.dv1, "km/h");
        res.step("2×17.9m1x2/(m1 + m2) + 4.6", CS_TR("effective collision speed of the struck car (empirical)"), re.dv2, "km/h");
    }
}

FormSpec spec() {
    const int row = 2;
    return {
        .id = "gbt-rear-end",
        .title = CS_TR("Car-to-car rear-end collision"),
        .titleZh = "轿车与轿车追尾碰撞",
        .reference = rowRef(row),
        .group = "gbt",
        .formula = CS_TR("v1 = √[2g(φ1m1s1k1 + f2m2s2)/(m1 + m2)] × 3.6 + m2·[2 × 17.9·x2/(m1 + m2) + 4.6/m1]; v2 = √[2g(φ1m1s1k1 + f2m2s2)/(m1 + m2)] × 3.6 − 2 × 17.9·m1·x2/(m1 + m2) − 4.6"),
        .inputs = {inVehicleMass("m1", "m1", CS_TR("mass of the striking car"), 1500, row),
                   inVehicleMass("m2", "m2", CS_TR("mass of the struck car"), 1300, row),
                   inPhi("phi1", "φ1", CS_TR("sliding adhesion coefficient of the striking car"), 0.7, row),
                   inK("k1", "k1", CS_TR("adhesion coefficient correction factor of the striking car"), row),
                   inSlide("s1", "s1", CS_TR("slide distance of the striking car after the impact"), 5, row),
                   inSlide("s2", "s2", CS_TR("slide distance of the struck car after the impact"), 8, row),
                   {.id = "f2", .symbol = "f2", .unit = "", .name = CS_TR("rolling resistance coefficient of the struck car"),
                    .description = CS_TR("rolling resistance coefficient of the struck car (measured, or from Table B.5, 7.5.4); 0: no rolling resistance, its roll after the impact takes no energy"),
                    .defaultValue = 0.015, .min = 0, .max = 1, .section = kInput, .source = rowRef(row),
                    .annexTable = "B.5"},
                   inDistance("x2", "x2", CS_TR("plastic deformation of the struck car"),
                              CS_TR("plastic deformation (residual crush) of the struck car"), 0.3, 3, row),
                   inG(row)},
        .outputs = {out("v1", "v1", "km/h", CS_TR("speed of the striking car at the instant of the accident")),
                    out("v2", "v2", "km/h", CS_TR("speed of the struck car at the instant of the accident"))},
        .notes = {CS_TR("Note: the formulas use the empirical relation between the effective collision speed and the plastic deformation of cars in rear-end collisions."),
                  CS_TR("A negative v2 means that the inputs are inconsistent; it is shown with a warning.")},
        .errata = {},
        .evaluate = evaluate,
        .mainInput = "x2",
    };
}
} // namespace rearEnd

// ---- Row 3: vehicle-to-vehicle right-angle side collision ---------------------

namespace rightAngle {
enum In { m1, m2, phi1, phi2, k1, k2, s1, s2, alpha, beta, g };
enum Out { v1, v2 };

void evaluate(const double* in, EvalResult& res, bool steps) {
    const auto ra = gbt::rightAngle(in[m1], in[m2], in[phi1], in[phi2], in[k1], in[k2], in[s1], in[s2],
                                    in[alpha], in[beta], in[g]);
    res.set(v1, ra.v1);
    res.set(v2, ra.v2);
    if (steps) {
        res.step("√(2gφ1k1s1)", CS_TR("post-impact speed of the striking vehicle, from its slide"),
                 gbt::slideSpeed(in[phi1], in[k1], in[s1], in[g]), "km/h");
        res.step("√(2gφ2k2s2)", CS_TR("post-impact speed of the struck vehicle, from its slide"),
                 gbt::slideSpeed(in[phi2], in[k2], in[s2], in[g]), "km/h");
    }
}

FormSpec spec() {
    const int row = 3;
    return {
        .id = "gbt-right-angle",
        .title = CS_TR("Vehicle-to-vehicle right-angle side collision"),
        .titleZh = "汽车与汽车直角侧面碰撞",
        .reference = rowRef(row),
        .group = "gbt",
        .formula = CS_TR("v1 = [√(2gφ1k1s1)·cosα + (m2/m1)·√(2gφ2k2s2)·sinβ] × 3.6; v2 = [(m1/m2)·√(2φ1gk1s1)·sinα + √(2φ2gk2s2)·cosβ] × 3.6"),
        .inputs = {inVehicleMass("m1", "m1", CS_TR("mass of the striking vehicle"), 1500, row),
                   inVehicleMass("m2", "m2", CS_TR("mass of the struck vehicle"), 1300, row),
                   inPhi("phi1", "φ1", CS_TR("sliding adhesion coefficient of the striking vehicle"), 0.7, row),
                   inPhi("phi2", "φ2", CS_TR("sliding adhesion coefficient of the struck vehicle"), 0.7, row),
                   inK("k1", "k1", CS_TR("adhesion coefficient correction factor of the striking vehicle"), row),
                   inK("k2", "k2", CS_TR("adhesion coefficient correction factor of the struck vehicle"), row),
                   inSlide("s1", "s1", CS_TR("slide distance of the striking vehicle after the impact"), 6, row),
                   inSlide("s2", "s2", CS_TR("slide distance of the struck vehicle after the impact"), 5, row),
                   inAngle("alpha", "α", CS_TR("slip deflection angle of the striking vehicle"), kSlipAngleDescription, 20, row),
                   inAngle("beta", "β", CS_TR("slip deflection angle of the struck vehicle"), kSlipAngleDescription, 30, row),
                   inG(row)},
        .outputs = {out("v1", "v1", "km/h", CS_TR("speed of the striking vehicle at the instant of the accident")),
                    out("v2", "v2", "km/h", CS_TR("speed of the struck vehicle at the instant of the accident"))},
        .notes = {kAnglesInDegrees},
        .errata = {"G3"},
        .evaluate = evaluate,
        .mainInput = "s1",
    };
}
} // namespace rightAngle

// ---- Row 4: motorcycle strikes car side, car's lateral motion changed ----------

namespace motorcycleSide {
enum In { m1, m2, mp, phi, k, s, theta, rider, g };
enum Out { v1, v2 };
enum Rider { kFrontOfCar, kOverRoof };

void evaluate(const double* in, EvalResult& res, bool steps) {
    const bool overRoof = choiceOf(in[rider]) == kOverRoof;
    const auto ms = gbt::motorcycleSide(in[m1], in[m2], in[mp], in[phi], in[k], in[s], in[theta], overRoof, in[g]);
    res.set(v1, ms.v1);
    res.set(v2, ms.v2);
    if (steps) {
        res.step("√(2gφks)", CS_TR("post-impact speed of the car, from its slide"),
                 gbt::slideSpeed(in[phi], in[k], in[s], in[g]), "km/h");
        res.step(overRoof ? "1 + m1/m2" : "1 + m1/(m2 + mp)",
                 overRoof ? CS_TR("momentum factor, rider over the roof")
                          : CS_TR("momentum factor, rider in front of the car"),
                 overRoof ? 1.0 + in[m1] / in[m2] : 1.0 + in[m1] / (in[m2] + in[mp]), "");
    }
}

FormSpec spec() {
    const int row = 4;
    return {
        .id = "gbt-motorcycle-side",
        .title = CS_TR("Motorcycle strikes car side, car's lateral motion changed"),
        .titleZh = "摩托车碰撞汽车侧面且汽车碰撞后侧向运动状态改变",
        .reference = rowRef(row),
        .group = "gbt",
        .formula = CS_TR("v1 = √(2gφks)·cosθ × 3.6; rider lands in front of the struck car: v2 = [1 + m1/(m2 + mp)]·√(2gφks)·sinθ × 3.6; rider passes over its roof: v2 = (1 + m1/m2)·√(2gφks)·sinθ × 3.6"),
        .inputs = {inVehicleMass("m1", "m1", CS_TR("mass of the car"), 1400, row),
                   inTwoWheelerMass("m2", "m2", CS_TR("mass of the motorcycle"), 150, row),
                   {.id = "mp", .symbol = "m_p", .unit = "kg", .name = CS_TR("mass of the rider"),
                    .description = CS_TR("mass of the rider; used only when the rider lands in front of the struck car"),
                    .defaultValue = 70, .min = 1, .max = 300, .section = kInput, .source = rowRef(row)},
                   inPhi("phi", "φ", CS_TR("sliding adhesion coefficient of the car"), 0.7, row),
                   inK("k", "k", CS_TR("adhesion coefficient correction factor"), row),
                   inSlide("s", "s", CS_TR("slide distance of the car after the impact"), 1.5, row),
                   inAngle("theta", "θ", CS_TR("slip deflection angle of the struck car"), kSlipAngleDescription, 20, row),
                   inChoice("rider", CS_TR("motion of the rider"),
                            CS_TR("where the rider went: landed in front of the struck car (his mass moves with the motorcycle) or passed over its roof"),
                            {{"front-of-car", CS_TR("rider lands in front of the struck car")},
                             {"over-roof", CS_TR("rider passes over the struck car's roof")}},
                            kFrontOfCar, row),
                   inG(row)},
        .outputs = {out("v1", "v1", "km/h", CS_TR("speed of the car at the instant of the accident")),
                    out("v2", "v2", "km/h", CS_TR("speed of the motorcycle at the instant of the accident"))},
        .notes = {kAnglesInDegrees},
        .errata = {"G3"},
        .evaluate = evaluate,
        .mainInput = "s",
    };
}
} // namespace motorcycleSide

// ---- Row 5: motorcycle strikes car side, wheelbase reduced ----------------------

namespace motorcycleWheelbase {
enum In { m1, m2, D, g };
enum Out { v };

void evaluate(const double* in, EvalResult& res, bool steps) {
    res.set(v, gbt::motorcycleWheelbase(in[m1], in[m2], in[D]));
    if (in[m1] < 90 || in[m1] > 219) {
        res.warn(makeMessage(code::applicability, "m1",
                             CS_TR("m1 = %1 kg is outside 90–219 kg, the motorcycle masses the empirical formula was derived for (note of row 5, erratum G6): the result is an extrapolation"),
                             {formatNumber(in[m1])}));
    }
    if (steps) {
        res.step("(1 + m1/m2)/(1 + m1/1950)", CS_TR("mass factor"),
                 (1.0 + in[m1] / in[m2]) / (1.0 + in[m1] / 1950.0), "");
        res.step("150D + 12", CS_TR("speed from the wheelbase reduction (empirical)"), 150.0 * in[D] + 12.0, "km/h");
    }
}

FormSpec spec() {
    const int row = 5;
    return {
        .id = "gbt-motorcycle-wheelbase",
        .title = CS_TR("Motorcycle strikes car side, wheelbase reduced"),
        .titleZh = "摩托车碰撞轿车侧面且轴距减少",
        .reference = rowRef(row),
        .group = "gbt",
        .formula = CS_TR("v = (1 + m1/m2)/(1 + m1/1950) × (150D + 12)"),
        .inputs = {inMass("m1", "m1", CS_TR("mass of the motorcycle"), 150, 20, 1000, row),
                   inVehicleMass("m2", "m2", CS_TR("mass of the car"), 1400, row),
                   inDistance("D", "D", CS_TR("wheelbase reduction"),
                              CS_TR("reduction of the motorcycle's wheelbase by the impact"), 0.2, 1, row),
                   inGUnused(row)},
        .outputs = {out("v", "v", "km/h", CS_TR("speed of the motorcycle at the instant of the accident"))},
        .notes = {CS_TR("Note: the formula applies to collisions of motorcycles of 90–219 kg with cars; outside that range the result is given with a warning (erratum G6)."),
                  CS_TR("Empirical formula in km/h: g has no effect.")},
        .errata = {"G6"},
        .evaluate = evaluate,
        .mainInput = "D",
    };
}
} // namespace motorcycleWheelbase

// ---- Row 6: car strikes a two-wheeler's side at its centre of mass ---------------

enum Reading { kConsistent, kPrinted };

namespace twoWheelerCentroid {
enum In { m1, m2, mp, mu1, s1, theta1, mup, sp, thetap, h, phi2, k2, s2, reading, g };
enum Out { v1, v2 };

void evaluate(const double* in, EvalResult& res, bool steps) {
    const bool printed = choiceOf(in[reading]) == kPrinted;
    const auto tw = gbt::twoWheelerCentroid(in[m1], in[m2], in[mp], in[mu1], in[s1], in[theta1], in[mup],
                                            in[sp], in[thetap], in[h], in[phi2], in[k2], in[s2], printed, in[g]);
    res.set(v1, tw.v1);
    res.set(v2, tw.v2);
    if (printed) {
        res.warn(makeMessage(code::printedReading, "reading",
                             CS_TR("Printed reading (erratum G1): the rider term uses √(2gμp) as printed, which does not reduce to the slide speed √(2gμp·sp) for h = 0 and falls as μp rises; it exceeds the consistent reading by the factor 1/√μp = %1. Use it for comparison only."),
                             {rounded(1.0 / std::sqrt(in[mup]), 4)}));
    }
    if (steps) {
        res.step("√(2gμ1s1)", CS_TR("post-impact speed of the two-wheeler, from its slide"), tw.u1, "km/h");
        res.step(printed ? "√(2gμp)·(√(h + sp/μp) − √h)" : "√(2g)·μp·(√(h + sp/μp) − √h)",
                 printed ? CS_TR("throw speed of the rider, printed reading (erratum G1)")
                         : CS_TR("throw speed of the rider (row 9's formula, erratum G1)"),
                 tw.up, "km/h");
        res.step("√(2gφ2k2s2)", CS_TR("post-impact speed of the car, from its slide"), tw.u2, "km/h");
    }
}

FormSpec spec() {
    const int row = 6;
    return {
        .id = "gbt-two-wheeler-centroid",
        .title = CS_TR("Car strikes a two-wheeler's side at its centre of mass"),
        .titleZh = "汽车与二轮摩托车或自行车质心侧面碰撞",
        .reference = rowRef(row),
        .group = "gbt",
        .formula = CS_TR("v1 = [m1·cosθ1·√(2gμ1s1) + mp·√(2g)·μp·cosθp·(√(h + sp/μp) − √h)]/(m1 + mp) × 3.6; v2 = [m1·sinθ1·√(2gμ1s1) + mp·√(2g)·μp·sinθp·(√(h + sp/μp) − √h) + m2·√(2gφ2k2s2)]/m2 × 3.6"),
        .inputs = {inTwoWheelerMass("m1", "m1", CS_TR("mass of the two-wheeler"), 100, row),
                   inVehicleMass("m2", "m2", CS_TR("mass of the car"), 1500, row),
                   inRiderMass(CS_TR("mass of the rider"), 70, row),
                   {.id = "mu1", .symbol = "μ1", .unit = "", .name = CS_TR("friction coefficient of the two-wheeler's body on the road"),
                    .description = CS_TR("friction coefficient between the fallen two-wheeler's body and the road (Table B.2: overturned motorcycle 0.55–0.7)"),
                    .defaultValue = 0.6, .min = 0, .max = 1.5, .minOpen = true, .section = kInput,
                    .source = rowRef(row), .annexTable = "B.2", .belowMinimum = belowMinimum::friction},
                   inSlide("s1", "s1", CS_TR("slide distance of the two-wheeler after the impact"), 10, row),
                   inAngle("theta1", "θ1", CS_TR("throw angle of the two-wheeler"),
                           CS_TR("angle at which the two-wheeler is thrown, from its direction of travel, in degrees"), 30, row),
                   {.id = "mup", .symbol = "μp", .unit = "", .name = CS_TR("friction coefficient between the rider and the ground"),
                    .description = CS_TR("friction coefficient between the clothed rider and the ground (Table B.4)"),
                    .defaultValue = 0.5, .min = 0, .max = 1.5, .minOpen = true, .section = kInput,
                    .source = rowRef(row), .annexTable = "B.4", .belowMinimum = belowMinimum::friction},
                   inDistance("sp", "s_p", CS_TR("throw distance of the rider"),
                              CS_TR("distance the rider travels after the impact, from the impact to his rest position"), 12, 200, row),
                   inAngle("thetap", "θp", CS_TR("throw angle of the rider"),
                           CS_TR("angle at which the rider is thrown, from the two-wheeler's direction of travel, in degrees"), 30, row),
                   inDistance("h", "h", CS_TR("centre-of-mass height of the rider"),
                              CS_TR("height of the rider's centre of mass at the impact"), 1, 3, row),
                   inPhi("phi2", "φ2", CS_TR("sliding adhesion coefficient of the car"), 0.7, row),
                   inK("k2", "k2", CS_TR("adhesion coefficient correction factor of the car"), row),
                   inSlide("s2", "s2", CS_TR("slide distance of the car after the impact"), 8, row),
                   inChoice("reading", CS_TR("reading of the rider term"),
                            CS_TR("consistent: the rider's throw speed of row 9, √(2g)·μp·(…) (erratum G1); printed: √(2gμp)·(…) exactly as printed, for comparison, always with a warning"),
                            {{"consistent", CS_TR("consistent reading √(2g)·μp (erratum G1)")},
                             {"printed", CS_TR("as printed √(2gμp) (for comparison)")}},
                            kConsistent, row),
                   inG(row)},
        .outputs = {out("v1", "v1", "km/h", CS_TR("speed of the two-wheeler at the instant of the accident")),
                    out("v2", "v2", "km/h", CS_TR("speed of the car at the instant of the accident"))},
        .notes = {CS_TR("The throw angles θ1 and θp, for which the row prints no unit, are entered in degrees, like the angles of rows 3, 4 and 7."),
                  CS_TR("The rider term is the rider's throw speed of row 9, √(2g)·μp·(√(h + sp/μp) − √h); the standard prints √(2gμp) in place of √(2g)·μp (erratum G1). reading=printed reproduces the printed formula for comparison.")},
        .errata = {"G1"},
        .evaluate = evaluate,
        .mainInput = "s1",
    };
}
} // namespace twoWheelerCentroid

// ---- Row 7: car strikes a two-wheeler's side forward of its centre of mass -------

namespace twoWheelerFrontSide {
enum In { phi, k, s, theta, g };
enum Out { v1, v2 };

void evaluate(const double* in, EvalResult& res, bool steps) {
    const auto fs = gbt::twoWheelerFrontSide(in[phi], in[k], in[s], in[theta], in[g]);
    res.set(v1, fs.v1);
    res.set(v2, fs.v2);
    res.warn(makeMessage(code::bound, "v1",
                         CS_TR("v1 ignores the masses (erratum G4): it is a lower bound for the two-wheeler's speed; momentum conservation gives more unless the masses are equal")));
    if (steps) {
        res.step("√(2gφks)", CS_TR("post-impact speed of the car, from its slide"),
                 gbt::slideSpeed(in[phi], in[k], in[s], in[g]), "km/h");
    }
}

FormSpec spec() {
    const int row = 7;
    return {
        .id = "gbt-two-wheeler-front-side",
        .title = CS_TR("Car strikes a two-wheeler's side forward of its centre of mass"),
        .titleZh = "汽车与二轮摩托车或自行车质心的前侧侧面碰撞",
        .reference = rowRef(row),
        .group = "gbt",
        .formula = CS_TR("v1 = √(2gφks) × sinθ × 3.6; v2 = √(2gφks) × cosθ × 3.6"),
        .inputs = {inPhi("phi", "φ", CS_TR("sliding adhesion coefficient of the car"), 0.7, row),
                   inK("k", "k", CS_TR("adhesion coefficient correction factor of the car"), row),
                   inSlide("s", "s", CS_TR("slide distance of the car after the impact"), 8, row),
                   inAngle("theta", "θ", CS_TR("slip deflection angle of the car"), kSlipAngleDescription, 30, row),
                   inG(row)},
        .outputs = {out("v1", "v1", "km/h", CS_TR("speed of the two-wheeler at the instant of the accident (lower bound)")),
                    out("v2", "v2", "km/h", CS_TR("speed of the car at the instant of the accident"))},
        .notes = {kAnglesInDegrees,
                  CS_TR("v1 does not depend on the masses: it is a lower bound for the two-wheeler's speed (erratum G4).")},
        .errata = {"G3", "G4"},
        .evaluate = evaluate,
        .mainInput = "s",
    };
}
} // namespace twoWheelerFrontSide

// ---- Row 8: car rear-ends a bicycle -------------------------------------------------

namespace bicycleRearEnd {
enum In { m1, m2, mp, phi, k, s1, g };
enum Out { v1 };

void evaluate(const double* in, EvalResult& res, bool steps) {
    res.set(v1, gbt::bicycleRearEnd(in[m1], in[m2], in[mp], in[phi], in[k], in[s1], in[g]));
    if (steps) {
        res.step("√(2gφks1)", CS_TR("post-impact speed of the car, from its slide"),
                 gbt::slideSpeed(in[phi], in[k], in[s1], in[g]), "km/h");
        res.step("(m2 + m1 + mp)/m1", CS_TR("mass factor"), (in[m2] + in[m1] + in[mp]) / in[m1], "");
    }
}

FormSpec spec() {
    const int row = 8;
    return {
        .id = "gbt-bicycle-rear-end",
        .title = CS_TR("Car rear-ends a bicycle"),
        .titleZh = "汽车与自行车追尾碰撞",
        .reference = rowRef(row),
        .group = "gbt",
        .formula = CS_TR("v1 = (m2 + m1 + mp)/m1 · √(2gφks1) × 3.6"),
        .inputs = {inVehicleMass("m1", "m1", CS_TR("mass of the car"), 1400, row),
                   inMass("m2", "m2", CS_TR("mass of the bicycle"), 20, 3, 200, row),
                   inRiderMass(CS_TR("mass of the rider"), 70, row),
                   inPhi("phi", "φ", CS_TR("sliding adhesion coefficient of the car"), 0.7, row),
                   inK("k", "k", CS_TR("adhesion coefficient correction factor of the car"), row),
                   inSlide("s1", "s1", CS_TR("slide distance of the car after the impact"), 10, row),
                   inG(row)},
        .outputs = {out("v1", "v1", "km/h", CS_TR("speed of the car at the instant of the accident"))},
        .notes = {CS_TR("The momentum balance of the formula treats the bicycle and its rider as at rest before the impact; a bicycle moving ahead in the same direction would give a lower car speed.")},
        .errata = {},
        .evaluate = evaluate,
        .mainInput = "s1",
    };
}
} // namespace bicycleRearEnd

// ---- Row 9: vehicle strikes a pedestrian, pedestrian thrown --------------------------

namespace pedestrian {
enum In { mup, x, h, g };
enum Out { v };

void evaluate(const double* in, EvalResult& res, bool steps) {
    const double speed = gbt::pedestrian(in[mup], in[x], in[h], in[g]);
    res.set(v, speed);
    if (steps) {
        addThrowSteps(speed, in[x], in[h], in[g], res);
    }
}

FormSpec spec() {
    const int row = 9;
    return {
        .id = "gbt-pedestrian",
        .title = CS_TR("Vehicle strikes a pedestrian, pedestrian thrown"),
        .titleZh = "汽车与行人碰撞且行人碰撞后被抛出",
        .reference = rowRef(row),
        .group = "gbt",
        .formula = CS_TR("v = √(2g) × μp × (√(h + x/μp) − √h) × 3.6"),
        .inputs = {{.id = "mup", .symbol = "μp", .unit = "", .name = CS_TR("friction coefficient between the body and the ground"),
                    .description = CS_TR("friction coefficient between the clothed body and the ground (Table B.4)"),
                    .defaultValue = 0.5, .min = 0, .max = 1.5, .minOpen = true, .section = kInput,
                    .source = rowRef(row), .annexTable = "B.4", .belowMinimum = belowMinimum::friction},
                   inDistance("x", "x", CS_TR("throw distance"),
                              CS_TR("straight-line distance from the point of contact to the final rest position of the pedestrian's centre of mass"), 15, 200, row),
                   inDistance("h", "h", CS_TR("centre-of-mass height of the pedestrian"),
                              CS_TR("height of the pedestrian's centre of mass at the impact"), 1, 3, row),
                   inG(row)},
        .outputs = {out("v", "v", "km/h", CS_TR("speed of the vehicle at the instant of the accident"))},
        .notes = {CS_TR("The formula is that of a body launched horizontally from the height h at the vehicle's speed that then slides to rest: x = v·√(2h/g) + v²/(2gμp).")},
        .errata = {},
        .evaluate = evaluate,
        .mainInput = "x",
    };
}
} // namespace pedestrian

// ---- Row 10: critical rollover speed on a level road ----------------------------------

namespace rolloverCritical {
enum In { C, L, d, h, g };
enum Out { r, v };

void evaluate(const double* in, EvalResult& res, bool steps) {
    const double radius = gbt::arcRadius(in[C], in[L]);
    if (!std::isfinite(radius)) {
        res.fail(makeMessage(code::noSolution, "L",
                             CS_TR("L = %1 m is too small: r = C²/(8L) + L/2 has no finite value"),
                             {formatNumber(in[L])}));
        return;
    }
    const double threshold = in[d] / (2.0 * in[h]);
    const double speed = gbt::rolloverCritical(radius, in[d], in[h], in[g]);
    if (!std::isfinite(threshold) || !std::isfinite(speed)) {
        res.fail(makeMessage(code::noSolution, "h",
                             CS_TR("h = %1 m is too small: v = √(g·r·d/(2h)) × 3.6 has no finite value"),
                             {formatNumber(in[h])}));
        return;
    }
    res.set(r, radius);
    res.set(v, speed);
    res.warn(makeMessage(code::applicability, "",
                         CS_TR("Critical rollover speed of a rigid vehicle: valid only if the tyres do not slide sideways first, i.e. if the sliding adhesion coefficient φ ≥ d/(2h) = %1; with a smaller φ the vehicle slides before it reaches this speed"),
                         {rounded(threshold, 3)}));
    if (in[L] > in[C] / 2.0) {
        res.warn(makeMessage(code::applicability, "L",
                             CS_TR("L = %1 m exceeds half the chord C/2 = %2 m: the arc would be more than a semicircle; check the chord and the chord height"),
                             {formatNumber(in[L]), formatNumber(in[C] / 2.0)}));
    }
    if (steps) {
        res.step("r = C²/(8L) + L/2", CS_TR("turning radius (radius of the arc mark)"), radius, "m");
        res.step("d/(2h)", CS_TR("rollover threshold: lateral acceleration in units of g, and the least φ for rollover before sliding"), threshold, "");
    }
}

FormSpec spec() {
    const int row = 10;
    return {
        .id = "gbt-rollover-critical",
        .title = CS_TR("Critical rollover speed on a level road"),
        .titleZh = "汽车在水平路面侧翻的临界速度",
        .reference = rowRef(row),
        .group = "gbt",
        .formula = CS_TR("v = √(g·r·d/(2h)) × 3.6, r = C²/(8L) + L/2"),
        .inputs = {{.id = "C", .symbol = "C", .unit = "m", .name = CS_TR("chord length"),
                    .description = CS_TR("length of a chord of the arc tyre mark"),
                    .defaultValue = 20, .min = 0, .max = 500, .minOpen = true, .section = kInput, .source = rowRef(row)},
                   {.id = "L", .symbol = "L", .unit = "m", .name = CS_TR("chord height (middle ordinate)"),
                    .description = CS_TR("height of the arc above the middle of the chord; must be > 0"),
                    .defaultValue = 1, .min = 0, .max = 250, .minOpen = true, .section = kInput, .source = rowRef(row)},
                   {.id = "d", .symbol = "d", .unit = "m", .name = CS_TR("track width"),
                    .description = CS_TR("track width of the vehicle"),
                    .defaultValue = 1.5, .min = 0, .max = 4, .minOpen = true, .section = kInput, .source = rowRef(row)},
                   {.id = "h", .symbol = "h", .unit = "m", .name = CS_TR("centre-of-mass height"),
                    .description = CS_TR("height of the vehicle's centre of mass; must be > 0"),
                    .defaultValue = 0.7, .min = 0, .max = 5, .minOpen = true, .section = kInput, .source = rowRef(row)},
                   inG(row)},
        .outputs = {out("r", "r", "m", CS_TR("turning radius (radius of the arc mark)")),
                    out("v", "v", "km/h", CS_TR("critical rollover speed on a level road"))},
        .notes = {CS_TR("r is the turning radius, the radius of the arc mark on the ground, from its chord length C and chord height L (7.3)."),
                  CS_TR("The formula gives the speed at which a rigid vehicle tips over (lateral acceleration g·d/(2h)); it holds only if the tyres do not slide first, which needs φ ≥ d/(2h).")},
        .errata = {},
        .evaluate = evaluate,
        .mainInput = "C",
    };
}
} // namespace rolloverCritical

// ---- Row 11: run-off-road fall, first landing at the foot of the slope -----------------

namespace fall {
enum In { f, x, h, reading, g };
enum Out { v };

void evaluate(const double* in, EvalResult& res, bool steps) {
    const bool printed = choiceOf(in[reading]) == kPrinted;
    const double speed = gbt::fall(in[f], in[x], in[h], printed, in[g]);
    res.set(v, speed);
    if (printed) {
        res.warn(makeMessage(code::printedReading, "reading",
                             CS_TR("Printed reading (erratum G2): v = √(2gf(√(h + x/f) − √h)) × 3.6 as printed has the units m^0.75/s, and its value changes with the length unit; use it for comparison only")));
    }
    if (steps) {
        if (printed) {  // the printed value is not a speed: no decomposition
            res.step("t = √(2h/g)", CS_TR("fall time from the height h"), std::sqrt(2.0 * in[h] / in[g]), "s");
        } else {
            addThrowSteps(speed, in[x], in[h], in[g], res);
        }
    }
}

FormSpec spec() {
    const int row = 11;
    return {
        .id = "gbt-fall",
        .title = CS_TR("Run-off-road fall, first landing at the foot of the slope"),
        .titleZh = "路外坠车且汽车第一落地点为坡底",
        .reference = rowRef(row),
        .group = "gbt",
        .formula = CS_TR("v = √(2g) × f × (√(h + x/f) − √h) × 3.6"),
        .inputs = {{.id = "f", .symbol = "f", .unit = "", .name = CS_TR("rolling resistance coefficient"),
                    .description = CS_TR("rolling resistance coefficient between the fallen car and the ground (Table B.5, 7.5.4)"),
                    .defaultValue = 0.2, .min = 0, .max = 1, .minOpen = true, .section = kInput,
                    .source = rowRef(row), .annexTable = "B.5", .belowMinimum = belowMinimum::rollingResistance},
                   inDistance("x", "x", CS_TR("horizontal distance from the fall to the rest position"),
                              CS_TR("horizontal distance from the point where the car left the road to the point where it stopped"), 20, 500, row),
                   inDistance("h", "h", CS_TR("fall height"), CS_TR("height of the fall"), 5, 200, row),
                   inChoice("reading", CS_TR("reading of the formula"),
                            CS_TR("consistent: √(2g)·f·(…), row 9's formula with f (erratum G2); printed: √(2gf(…)) exactly as printed, for comparison, always with a warning"),
                            {{"consistent", CS_TR("consistent reading √(2g)·f·(…) (erratum G2)")},
                             {"printed", CS_TR("as printed √(2gf(…)) (for comparison)")}},
                            kConsistent, row),
                   inG(row)},
        .outputs = {out("v", "v", "km/h", CS_TR("speed of the car at the instant of the fall"))},
        .notes = {CS_TR("The standard prints v = √(2gf(√(h + x/f) − √h)) × 3.6, whose units are not a speed; CrashSpeed uses √(2g)·f·(√(h + x/f) − √h) × 3.6, row 9's formula with f (erratum G2). reading=printed reproduces the printed formula for comparison.")},
        .errata = {"G2"},
        .evaluate = evaluate,
        .mainInput = "x",
    };
}
} // namespace fall

// ---- Row 12: car strikes a fixed object ---------------------------------------------------

namespace fixedObject {
enum In { l, g };
enum Out { v };

void evaluate(const double* in, EvalResult& res, bool steps) {
    res.set(v, gbt::fixedObject(in[l]));
    res.warn(makeMessage(code::applicability, "",
                         CS_TR("Empirical formula from frontal crash tests of cars against a concrete pole 25 cm in diameter (note of row 12): other objects, vehicles or impact configurations may give other speeds")));
    if (steps) {
        res.step("67·l", CS_TR("speed from the plastic deformation (empirical)"), gbt::fixedObject(in[l]), "km/h");
    }
}

FormSpec spec() {
    const int row = 12;
    return {
        .id = "gbt-fixed-object",
        .title = CS_TR("Car strikes a fixed object"),
        .titleZh = "轿车撞固定物",
        .reference = rowRef(row),
        .group = "gbt",
        .formula = CS_TR("v = 67·l"),
        .inputs = {inDistance("l", "l", CS_TR("plastic deformation"),
                              CS_TR("plastic deformation (residual crush) of the car's front"), 0.5, 2, row),
                   inGUnused(row)},
        .outputs = {out("v", "v", "km/h", CS_TR("speed of the car before it struck the fixed object"))},
        .notes = {CS_TR("Note: empirical formula from foreign frontal crash tests of cars against a concrete pole 25 cm in diameter."),
                  CS_TR("Empirical formula in km/h: g has no effect.")},
        .errata = {},
        .evaluate = evaluate,
        .mainInput = "l",
    };
}
} // namespace fixedObject

// ---- Row 13: body slides on the road after rollover ------------------------------------------

namespace rolloverSlide {
enum In { mu, i, s, g };
enum Out { v };

void evaluate(const double* in, EvalResult& res, bool steps) {
    if (!(in[mu] + in[i] > 0)) {
        res.fail(makeMessage(code::noSolution, "i",
                             CS_TR("i = %1 %: on this downhill grade the body cannot come to rest with μ = %2; μ + i must be > 0"),
                             {rounded(in[i] * 100.0, 9), formatNumber(in[mu])}));
        return;
    }
    res.set(v, gbt::rolloverSlide(in[mu], in[i], in[s], in[g]));
    if (steps) {
        res.step("μ ± i", CS_TR("friction coefficient plus grade"), in[mu] + in[i], "");
    }
}

FormSpec spec() {
    const int row = 13;
    return {
        .id = "gbt-rollover-slide",
        .title = CS_TR("Body slides on the road after rollover"),
        .titleZh = "汽车翻车后车体在路面滑行",
        .reference = rowRef(row),
        .group = "gbt",
        .formula = CS_TR("v = √(2g(μ ± i) × s) × 3.6"),
        .inputs = {{.id = "mu", .symbol = "μ", .unit = "", .name = CS_TR("friction coefficient between the body and the road"),
                    .description = CS_TR("sliding friction coefficient between the overturned body and the road (Table B.2, 7.5.5)"),
                    .defaultValue = 0.4, .min = 0, .max = 1.5, .minOpen = true, .section = kInput,
                    .source = rowRef(row), .annexTable = "B.2", .belowMinimum = belowMinimum::friction},
                   {.id = "i", .symbol = "i", .unit = "%", .name = CS_TR("road grade"),
                    .description = CS_TR("road grade in percent: positive uphill, negative downhill (7.5.6)"),
                    .defaultValue = 0, .min = -30, .max = 30, .section = kInput, .source = rowRef(row)},
                   inDistance("s", "s", CS_TR("slide distance of the body"),
                              CS_TR("distance the overturned body slides on the road"), 20, 300, row),
                   inG(row)},
        .outputs = {out("v", "v", "km/h", CS_TR("speed of the car before the rollover"))},
        .notes = {CS_TR("i is the road grade: “+” uphill, “−” downhill; it is entered in percent and used as a fraction.")},
        .errata = {},
        .evaluate = evaluate,
        .mainInput = "s",
    };
}
} // namespace rolloverSlide

// ---- Row 14: rollover or vault after striking an obstacle --------------------------------------

namespace vault {
enum In { s, h, g };
enum Out { v };

void evaluate(const double* in, EvalResult& res, bool steps) {
    if (!(in[s] + in[h] > 0)) {
        res.fail(makeMessage(code::noSolution, "h",
                             CS_TR("h = %1 m: a rise of −h ≥ s = %2 m cannot be reached by a 45° vault; s + h must be > 0"),
                             {formatNumber(in[h]), formatNumber(in[s])}));
        return;
    }
    res.set(v, gbt::vault(in[s], in[h], in[g]));
    res.warn(makeMessage(code::applicability, "",
                         CS_TR("The formula is the take-off speed of a 45° projectile (11.27 = 3.6·√9.8, erratum G5); the standard calls it experimental and allows it to be corrected: another take-off angle gives another speed")));
    if (steps) {
        res.step("3.6·√g", CS_TR("coefficient (11.27 for g = 9.8)"), gbt::kKmh * std::sqrt(in[g]), "");
        res.step("s ± h", CS_TR("horizontal distance plus fall height"), in[s] + in[h], "m");
    }
}

FormSpec spec() {
    const int row = 14;
    return {
        .id = "gbt-vault",
        .title = CS_TR("Rollover or vault after striking an obstacle"),
        .titleZh = "汽车撞障碍物后翻滚或跳跃",
        .reference = rowRef(row),
        .group = "gbt",
        .formula = CS_TR("v = 11.27·s/√(s ± h), 11.27 = 3.6·√g with g = 9.8 (erratum G5)"),
        .inputs = {{.id = "s", .symbol = "s", .unit = "m", .name = CS_TR("horizontal distance of the vault"),
                    .description = CS_TR("horizontal distance between the centre of mass at the impact and at the first ground contact after the rollover or vault"),
                    .defaultValue = 10, .min = 0, .max = 200, .minOpen = true, .section = kInput, .source = rowRef(row)},
                   {.id = "h", .symbol = "h", .unit = "m", .name = CS_TR("vertical distance of the fall or rise"),
                    .description = CS_TR("vertical distance: positive for a fall, negative for a rise; s + h must be > 0"),
                    .defaultValue = 0, .min = -50, .max = 200, .section = kInput, .source = rowRef(row)},
                   inG(row)},
        .outputs = {out("v", "v", "km/h", CS_TR("speed of the car before the rollover or vault"))},
        .notes = {CS_TR("Note: experimental formula; in practice it may be corrected."),
                  CS_TR("h is positive for a fall and negative for a rise (“+” and “−” of the printed s ± h)."),
                  CS_TR("11.27 = 3.6·√9.8: the formula is exactly the take-off speed of a 45° projectile that lands s ahead and h below (erratum G5); CrashSpeed computes 3.6·√g.")},
        .errata = {"G5"},
        .evaluate = evaluate,
        .mainInput = "s",
    };
}
} // namespace vault

} // namespace

std::vector<FormSpec> gbtForms() {
    return {frontal::spec(),          rearEnd::spec(),          rightAngle::spec(),
            motorcycleSide::spec(),   motorcycleWheelbase::spec(), twoWheelerCentroid::spec(),
            twoWheelerFrontSide::spec(), bicycleRearEnd::spec(),  pedestrian::spec(),
            rolloverCritical::spec(), fall::spec(),             fixedObject::spec(),
            rolloverSlide::spec(),    vault::spec()};
}

} // namespace crashspeed
