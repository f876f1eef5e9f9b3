// GB/T 33195-2016 Table A.1 rows 10-14: single-vehicle accidents (rollover, fall, vault...).
#include "forms_gbt_common.h"
#include "gbt.h"
#include "message.h"
#include "tr.h"

#include <cmath>
#include <string>

namespace crashspeed::tableA1 {
namespace {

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

// The same calculation as evaluate, as cells (derivation.h).
void derive(DerivationBuilder& d) {
    using namespace expr;
    const std::string source = rowRef(10);
    const Expr r = d.output("r", source, pow(ref("C"), 2) / (8 * ref("L")) + ref("L") / 2);
    d.cell("threshold", "\\frac{d}{2 h}", "", CS_TR("rollover threshold: lateral acceleration in units of g, and the least φ for rollover before sliding"),
           source + ", note", ref("d") / (2 * ref("h")));
    d.output("v", source, sqrt(ref("g") * r * ref("d") / (2 * ref("h"))) * 3.6);
}

FormSpec spec() {
    const int row = 10;
    return {
        .id = "gbt-rollover-critical",
        .title = CS_TR("Critical rollover speed on a level road"),
        .titleZh = "汽车在水平路面侧翻的临界速度",
        .shortTitle = "Critical rollover (row 10)",
        .shortTitleZh = "侧翻临界速度（序号 10）",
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
        .derive = derive,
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

// The same calculation as evaluate, as cells (derivation.h).
void derive(DerivationBuilder& d) {
    using namespace expr;
    const std::string source = rowRef(11);
    const bool printed = d.choose("reading", {CS_TR("consistent reading: row 9's formula with f, √(2g)·f·(√(h + x/f) − √h) (erratum G2)"),
                                              CS_TR("printed reading: √(2gf(√(h + x/f) − √h)) exactly as printed, for comparison (erratum G2)")}) == kPrinted;
    if (!printed) {
        const Expr v0 = throwSpeedCell(d, "v_ms", "v_{0}", CS_TR("speed of the car √(2g)·f·(√(h + x/f) − √h) in m/s (erratum G2), computed as √(2g)·x/(√(h + x/f) + √h)"),
                                       source + ", erratum G2", "f", "x", "h");
        d.output("v", source, v0 * 3.6);
        addThrowCells(d, v0, "x", "h", source + ", erratum G2: a launch from the height h, then a roll");
        return;
    }
    // gbt::throwSpeedPrintedRow11: √(2g·x/(√(h + x/f) + √h)) = √(2gf(√(h + x/f) − √h)); 0 when x = 0.
    const Expr term = d.input("x") == 0 ? num(0)
                                        : sqrt(2 * ref("g") * ref("x") / (sqrt(ref("h") + ref("x") / ref("f")) + sqrt(ref("h"))));
    const Expr v0 = d.cell("v_ms", "v_{0}", "", CS_TR("the printed formula √(2gf(√(h + x/f) − √h)) before × 3.6, computed as √(2gx/(√(h + x/f) + √h)); its units are m^0.75/s, not a speed (erratum G2)"),
                           source + ", as printed", term);
    d.output("v", source + ", as printed", v0 * 3.6);
    d.cell("t_fall", "t", "s", CS_TR("fall time from the height h"), source, sqrt(2 * ref("h") / ref("g")));
}

FormSpec spec() {
    const int row = 11;
    return {
        .id = "gbt-fall",
        .title = CS_TR("Run-off-road fall, first landing at the foot of the slope"),
        .titleZh = "路外坠车且汽车第一落地点为坡底",
        .shortTitle = "Run-off-road fall (row 11)",
        .shortTitleZh = "路外坠车（序号 11）",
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
        .notes = {CS_TR("The standard prints v = √(2gf(√(h + x/f) − √h)) × 3.6, whose units are not a speed; CrashSpeed uses √(2g)·f·(√(h + x/f) − √h) × 3.6, row 9's formula with f (erratum G2). The reading “as printed” reproduces the printed formula, for comparison only.")},
        .errata = {"G2"},
        .evaluate = evaluate,
        .derive = derive,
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

// The same calculation as evaluate, as cells (derivation.h).
void derive(DerivationBuilder& d) {
    d.output("v", rowRef(12) + ", note (empirical)", 67 * expr::ref("l"));
}

FormSpec spec() {
    const int row = 12;
    return {
        .id = "gbt-fixed-object",
        .title = CS_TR("Car strikes a fixed object"),
        .titleZh = "轿车撞固定物",
        .shortTitle = "Fixed object (row 12)",
        .shortTitleZh = "撞固定物（序号 12）",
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
        .derive = derive,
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

// The same calculation as evaluate, as cells (derivation.h).
void derive(DerivationBuilder& d) {
    using namespace expr;
    const std::string source = rowRef(13);
    const Expr i = d.fraction("i", source);
    const Expr mui = d.cell("mu_i", "\\mu + i", "", CS_TR("friction coefficient plus grade"), source, ref("mu") + i);
    d.output("v", source, sqrt(2 * ref("g") * mui * ref("s")) * 3.6);
}

FormSpec spec() {
    const int row = 13;
    return {
        .id = "gbt-rollover-slide",
        .title = CS_TR("Body slides on the road after rollover"),
        .titleZh = "汽车翻车后车体在路面滑行",
        .shortTitle = "Slide after rollover (row 13)",
        .shortTitleZh = "翻车后滑行（序号 13）",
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
        .derive = derive,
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

// The same calculation as evaluate, as cells (derivation.h).
void derive(DerivationBuilder& d) {
    using namespace expr;
    const std::string source = rowRef(14);
    const Expr k = d.cell("K", "K", "", CS_TR("coefficient (11.27 for g = 9.8)"), source + ", erratum G5", 3.6 * sqrt(ref("g")));
    const Expr sh = d.cell("s_h", "s + h", "m", CS_TR("horizontal distance plus fall height"), source, ref("s") + ref("h"));
    d.output("v", source, k * ref("s") / sqrt(sh));
}

FormSpec spec() {
    const int row = 14;
    return {
        .id = "gbt-vault",
        .title = CS_TR("Rollover or vault after striking an obstacle"),
        .titleZh = "汽车撞障碍物后翻滚或跳跃",
        .shortTitle = "Vault after obstacle (row 14)",
        .shortTitleZh = "撞障碍物后翻滚（序号 14）",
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
        .derive = derive,
        .mainInput = "s",
    };
}
} // namespace vault

} // namespace

std::vector<FormSpec> singleVehicleForms() {
    return {rolloverCritical::spec(), fall::spec(), fixedObject::spec(), rolloverSlide::spec(), vault::spec()};
}

} // namespace crashspeed::tableA1
