// GB/T 33195-2016 Table A.1 rows 4-8: a car and a two-wheeler (motorcycle, bicycle) collide.
#include "forms_gbt_common.h"
#include "gbt.h"
#include "message.h"
#include "tr.h"

#include <cmath>
#include <string>

namespace crashspeed::tableA1 {
namespace {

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

// The same calculation as evaluate, as cells (derivation.h).
void derive(DerivationBuilder& d) {
    using namespace expr;
    const std::string source = rowRef(4);
    const bool overRoof = d.choose("rider", {CS_TR("the rider landed in front of the struck car: his mass moves with the motorcycle, 1 + m1/(m2 + mp)"),
                                             CS_TR("the rider passed over the struck car's roof: 1 + m1/m2")}) == kOverRoof;
    const Expr theta = d.radians("theta", source);
    const Expr u = slideSpeedCell(d, "u", "u", CS_TR("post-impact speed of the car, from its slide"), source, "phi", "k", "s");
    const Expr factor = overRoof ? d.cell("c_m", "c_{m}", "", CS_TR("momentum factor, rider over the roof"), source, 1 + ref("m1") / ref("m2"))
                                 : d.cell("c_m", "c_{m}", "", CS_TR("momentum factor, rider in front of the car"), source,
                                          1 + ref("m1") / (ref("m2") + ref("mp")));
    d.output("v1", source, u * cos(theta) * 3.6);
    d.output("v2", source, factor * u * sin(theta) * 3.6);
}

FormSpec spec() {
    const int row = 4;
    return {
        .id = "gbt-motorcycle-side",
        .title = CS_TR("Motorcycle strikes car side, car's lateral motion changed"),
        .titleZh = "摩托车碰撞汽车侧面且汽车碰撞后侧向运动状态改变",
        .shortTitle = "Motorcycle into car side (row 4)",
        .shortTitleZh = "摩托车碰侧面（序号 4）",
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
        .derive = derive,
        .mainInput = "s",
        .opinionOutputs = {"v1", "v2"},  // both vehicles' speeds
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

// The same calculation as evaluate, as cells (derivation.h).
void derive(DerivationBuilder& d) {
    using namespace expr;
    const std::string source = rowRef(5);
    const Expr factor = d.cell("c_m", "c_{m}", "", CS_TR("mass factor"), source,
                               (1 + ref("m1") / ref("m2")) / (1 + ref("m1") / 1950));
    const Expr speed = d.cell("v_D", "v_{D}", "km/h", CS_TR("speed from the wheelbase reduction (empirical)"), source,
                              150 * ref("D") + 12);
    d.output("v", source, factor * speed);
}

FormSpec spec() {
    const int row = 5;
    return {
        .id = "gbt-motorcycle-wheelbase",
        .title = CS_TR("Motorcycle strikes car side, wheelbase reduced"),
        .titleZh = "摩托车碰撞轿车侧面且轴距减少",
        .shortTitle = "Motorcycle, wheelbase (row 5)",
        .shortTitleZh = "摩托车轴距减少（序号 5）",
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
        .derive = derive,
        .mainInput = "D",
    };
}
} // namespace motorcycleWheelbase

// ---- Row 6: car strikes a two-wheeler's side at its centre of mass ---------------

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

// The same calculation as evaluate, as cells (derivation.h).
void derive(DerivationBuilder& d) {
    using namespace expr;
    const std::string source = rowRef(6);
    const bool printed = d.choose("reading", {CS_TR("consistent reading: the rider's throw speed is row 9's formula √(2g)·μp·(√(h + sp/μp) − √h) (erratum G1)"),
                                              CS_TR("printed reading: the rider term √(2gμp)·(√(h + sp/μp) − √h) exactly as printed, for comparison (erratum G1)")}) == kPrinted;
    const Expr theta1 = d.radians("theta1", source);
    const Expr thetap = d.radians("thetap", source);
    const Expr u1 = slideSpeedCell(d, "u1", "u_{1}", CS_TR("post-impact speed of the two-wheeler, from its slide"), source, "mu1", nullptr, "s1");
    Expr up;
    if (!printed) {
        up = throwSpeedCell(d, "u_p", "u_{p}", CS_TR("throw speed of the rider √(2g)·μp·(√(h + sp/μp) − √h) (row 9's formula, erratum G1), computed as √(2g)·sp/(√(h + sp/μp) + √h)"),
                            source + ", erratum G1", "mup", "sp", "h");
    } else if (d.input("sp") == 0) {  // gbt::throwSpeedPrintedRow6 returns 0
        up = d.cell("u_p", "u_{p}", "m/s", CS_TR("throw speed of the rider, printed reading (erratum G1)"), source, num(0));
    } else {
        const Expr muh = ref("mup") * ref("h");
        up = d.cell("u_p", "u_{p}", "m/s", CS_TR("rider term as printed √(2gμp)·(√(h + sp/μp) − √h) (erratum G1), computed as √(2g)·sp/(√(μp·h + sp) + √(μp·h))"),
                    source, sqrt(2 * ref("g")) * ref("sp") / (sqrt(muh + ref("sp")) + sqrt(muh)));
    }
    const Expr u2 = slideSpeedCell(d, "u2", "u_{2}", CS_TR("post-impact speed of the car, from its slide"), source, "phi2", "k2", "s2");
    const Expr m1 = ref("m1");
    const Expr mp = ref("mp");
    d.output("v1", source, (m1 * cos(theta1) * u1 + mp * cos(thetap) * up) / (m1 + mp) * 3.6);
    d.output("v2", source, (m1 * sin(theta1) * u1 + mp * sin(thetap) * up + ref("m2") * u2) / ref("m2") * 3.6);
}

FormSpec spec() {
    const int row = 6;
    return {
        .id = "gbt-two-wheeler-centroid",
        .title = CS_TR("Car strikes a two-wheeler's side at its centre of mass"),
        .titleZh = "汽车与二轮摩托车或自行车质心侧面碰撞",
        .shortTitle = "Two-wheeler at centroid (row 6)",
        .shortTitleZh = "二轮车质心侧碰（序号 6）",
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
                  CS_TR("The rider term is the rider's throw speed of row 9, √(2g)·μp·(√(h + sp/μp) − √h); the standard prints √(2gμp) in place of √(2g)·μp (erratum G1). The reading “as printed” reproduces the printed formula, for comparison only.")},
        .errata = {"G1"},
        .evaluate = evaluate,
        .derive = derive,
        .mainInput = "s1",
        .opinionOutputs = {"v1", "v2"},  // both vehicles' speeds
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

// The same calculation as evaluate, as cells (derivation.h).
void derive(DerivationBuilder& d) {
    using namespace expr;
    const std::string source = rowRef(7);
    const Expr theta = d.radians("theta", source);
    const Expr u = slideSpeedCell(d, "u", "u", CS_TR("post-impact speed of the car, from its slide"), source, "phi", "k", "s");
    d.output("v1", source + ", erratum G4", u * sin(theta) * 3.6);
    d.output("v2", source, u * cos(theta) * 3.6);
}

FormSpec spec() {
    const int row = 7;
    return {
        .id = "gbt-two-wheeler-front-side",
        .title = CS_TR("Car strikes a two-wheeler's side forward of its centre of mass"),
        .titleZh = "汽车与二轮摩托车或自行车质心的前侧侧面碰撞",
        .shortTitle = "Two-wheeler, front side (row 7)",
        .shortTitleZh = "二轮车质心前侧（序号 7）",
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
        .derive = derive,
        .mainInput = "s",
        .opinionOutputs = {"v1", "v2"},  // both vehicles' speeds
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

// The same calculation as evaluate, as cells (derivation.h).
void derive(DerivationBuilder& d) {
    using namespace expr;
    const std::string source = rowRef(8);
    const Expr u = slideSpeedCell(d, "u", "u", CS_TR("post-impact speed of the car, from its slide"), source, "phi", "k", "s1");
    const Expr factor = d.cell("c_m", "c_{m}", "", CS_TR("mass factor"), source,
                               (ref("m2") + ref("m1") + ref("mp")) / ref("m1"));
    d.output("v1", source, factor * u * 3.6);
}

FormSpec spec() {
    const int row = 8;
    return {
        .id = "gbt-bicycle-rear-end",
        .title = CS_TR("Car rear-ends a bicycle"),
        .titleZh = "汽车与自行车追尾碰撞",
        .shortTitle = "Bicycle rear-ended (row 8)",
        .shortTitleZh = "追尾自行车（序号 8）",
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
        .derive = derive,
        .mainInput = "s1",
    };
}
} // namespace bicycleRearEnd

} // namespace

std::vector<FormSpec> twoWheelerForms() {
    return {motorcycleSide::spec(), motorcycleWheelbase::spec(), twoWheelerCentroid::spec(), twoWheelerFrontSide::spec(), bicycleRearEnd::spec()};
}

} // namespace crashspeed::tableA1
