// GB/T 33195-2016 Table A.1 row 9: a vehicle strikes a pedestrian, who is thrown.
#include "forms_gbt_common.h"
#include "gbt.h"
#include "message.h"
#include "tr.h"

#include <cmath>
#include <string>

namespace crashspeed::tableA1 {
namespace {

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

// The same calculation as evaluate, as cells (derivation.h).
void derive(DerivationBuilder& d) {
    using namespace expr;
    const std::string source = rowRef(9);
    const Expr v0 = throwSpeedCell(d, "v_ms", "v_{0}", CS_TR("speed of the vehicle (the pedestrian's launch speed) √(2g)·μp·(√(h + x/μp) − √h) in m/s, computed as √(2g)·x/(√(h + x/μp) + √h)"),
                                   source, "mup", "x", "h");
    d.output("v", source, v0 * 3.6);
    addThrowCells(d, v0, "x", "h", source + ", note: a launch from the height h, then a slide");
}

FormSpec spec() {
    const int row = 9;
    return {
        .id = "gbt-pedestrian",
        .title = CS_TR("Vehicle strikes a pedestrian, pedestrian thrown"),
        .titleZh = "汽车与行人碰撞且行人碰撞后被抛出",
        .shortTitle = "Pedestrian thrown (row 9)",
        .shortTitleZh = "行人被抛出（序号 9）",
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
        .derive = derive,
        .mainInput = "x",
    };
}
} // namespace pedestrian

} // namespace

std::vector<FormSpec> pedestrianForms() {
    return {pedestrian::spec()};
}

} // namespace crashspeed::tableA1
