// GB/T 33195-2016 Table A.1 rows 1-3: two vehicles collide (frontal, rear-end, right angle).
#include "forms_gbt_common.h"
#include "gbt.h"
#include "message.h"
#include "tr.h"

#include <cmath>
#include <string>

namespace crashspeed::tableA1 {
namespace {

// A negative speed from rows 1 and 2 means the inputs do not fit together.
void warnIfNegative(double speed, const char* id, EvalResult& res) {
    if (speed < 0) {
        res.warn(makeMessage(code::applicability, id,
                             CS_TR("%1 = %2 km/h is negative: the inputs are inconsistent (check the plastic deformation, the slide distances and the direction after the impact)"),
                             {id, rounded(speed)}));
    }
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

// The same calculation as evaluate, as cells (derivation.h).
void derive(DerivationBuilder& d) {
    using namespace expr;
    const std::string source = rowRef(1);
    const bool figA1 = d.choose("shape", {CS_TR("Fig. A.1 selected: x1 = y10/y11 × (x10 + x11)/2"),
                                          CS_TR("Fig. A.2 selected: x1 = (x10 + x11)/2")}) == kA1;
    const Expr mean = (ref("x10") + ref("x11")) / 2;
    const Expr x1 = d.output("x1", source, figA1 ? ref("y10") / ref("y11") * mean : mean);
    const bool withCar1 = d.choose("car2_after", {CS_TR("car 2 keeps its own direction after the impact: the “−” sign of note 2"),
                                                  CS_TR("car 2 moves with car 1 in car 1's direction after the impact: the “+” sign of note 2")}) == kWithCar1;
    const Expr u1 = d.cell("u1", "u_{1}", "m/s", CS_TR("post-impact speed of car 1, from its slide"), source,
                           sqrt(2 * ref("phi1") * ref("g") * ref("s1") * ref("k1")));
    const Expr u2 = d.cell("u2", "u_{2}", "m/s", CS_TR("post-impact speed of car 2, from its slide"), source,
                           sqrt(2 * ref("phi2") * ref("g") * ref("s2") * ref("k2")));
    const Expr m1 = ref("m1");
    const Expr m2 = ref("m2");
    const Expr momentum = withCar1 ? m1 * u1 + m2 * u2 : m1 * u1 - m2 * u2;
    const Expr common = d.cell("u_c", "u_{c}", "km/h", CS_TR("momentum-weighted post-impact speed (sign from note 2)"), source,
                               momentum / (m1 + m2) * 3.6);
    const std::string note1 = source + ", note 1";
    const Expr dv1 = d.cell("dv1", "\\Delta v_{1}", "km/h", CS_TR("effective collision speed of car 1 (empirical, note 1)"), note1,
                            105.3 * x1);
    const Expr dv2 = d.cell("dv2", "\\Delta v_{2}", "km/h", CS_TR("effective collision speed of car 2"), note1,
                            105.3 * x1 * m1 / m2);
    d.output("v1", source, dv1 + common);
    d.output("v2", source, dv2 - common);
}

FormSpec spec() {
    const int row = 1;
    return {
        .id = "gbt-frontal",
        .title = CS_TR("Car-to-car frontal collision"),
        .titleZh = "轿车与轿车正面碰撞",
        .shortTitle = "Frontal collision (row 1)",
        .shortTitleZh = "正面碰撞（序号 1）",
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
        .derive = derive,
        .mainInput = "x11",
        .opinionOutputs = {"v1", "v2"},  // both vehicles' speeds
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

// The same calculation as evaluate, as cells (derivation.h).
void derive(DerivationBuilder& d) {
    using namespace expr;
    const std::string source = rowRef(2);
    const Expr m1 = ref("m1");
    const Expr m2 = ref("m2");
    const Expr common = d.cell("u_c", "u_{c}", "km/h", CS_TR("common post-impact speed of the two cars"), source,
                               sqrt(2 * ref("g") * (ref("phi1") * m1 * ref("s1") * ref("k1") + ref("f2") * m2 * ref("s2")) / (m1 + m2)) * 3.6);
    const std::string note = source + ", note";
    const Expr dv1 = d.cell("dv1", "\\Delta v_{1}", "km/h", CS_TR("effective collision speed of the striking car (empirical)"), note,
                            m2 * (2 * num(17.9) * ref("x2") / (m1 + m2) + 4.6 / m1));
    const Expr dv2 = d.cell("dv2", "\\Delta v_{2}", "km/h", CS_TR("effective collision speed of the struck car (empirical)"), note,
                            2 * num(17.9) * m1 * ref("x2") / (m1 + m2) + 4.6);
    d.output("v1", source, common + dv1);
    d.output("v2", source, common - dv2);
}

FormSpec spec() {
    const int row = 2;
    return {
        .id = "gbt-rear-end",
        .title = CS_TR("Car-to-car rear-end collision"),
        .titleZh = "轿车与轿车追尾碰撞",
        .shortTitle = "Rear-end collision (row 2)",
        .shortTitleZh = "追尾碰撞（序号 2）",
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
        .derive = derive,
        .mainInput = "x2",
        .opinionOutputs = {"v1", "v2"},  // both vehicles' speeds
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

// The same calculation as evaluate, as cells (derivation.h).
void derive(DerivationBuilder& d) {
    using namespace expr;
    const std::string source = rowRef(3);
    const Expr alpha = d.radians("alpha", source);
    const Expr beta = d.radians("beta", source);
    const Expr u1 = slideSpeedCell(d, "u1", "u_{1}", CS_TR("post-impact speed of the striking vehicle, from its slide"), source, "phi1", "k1", "s1");
    const Expr u2 = slideSpeedCell(d, "u2", "u_{2}", CS_TR("post-impact speed of the struck vehicle, from its slide"), source, "phi2", "k2", "s2");
    const Expr m1 = ref("m1");
    const Expr m2 = ref("m2");
    d.output("v1", source, (u1 * cos(alpha) + m2 / m1 * u2 * sin(beta)) * 3.6);
    d.output("v2", source, (m1 / m2 * u1 * sin(alpha) + u2 * cos(beta)) * 3.6);
}

FormSpec spec() {
    const int row = 3;
    return {
        .id = "gbt-right-angle",
        .title = CS_TR("Vehicle-to-vehicle right-angle side collision"),
        .titleZh = "汽车与汽车直角侧面碰撞",
        .shortTitle = "Right-angle side impact (row 3)",
        .shortTitleZh = "直角侧面碰撞（序号 3）",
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
        .derive = derive,
        .mainInput = "s1",
        .opinionOutputs = {"v1", "v2"},  // both vehicles' speeds
    };
}
} // namespace rightAngle

} // namespace

std::vector<FormSpec> vehicleToVehicleForms() {
    return {frontal::spec(), rearEnd::spec(), rightAngle::spec()};
}

} // namespace crashspeed::tableA1
