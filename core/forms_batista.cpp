// The five spreadsheets of Batista (2008) as form descriptors (Figs. 2, 3, 6, 7, 8):
// here the parameters and checks they share, the sheets in forms_batista_*.cpp.
#include "batista.h"
#include "forms_batista_common.h"
#include "registry.h"
#include "tr.h"

namespace crashspeed {
namespace batistaSheets {

const char* const kConstants = CS_TR("CONSTANTS");
const char* const kInput = CS_TR("INPUT");
const char* const kOutput = CS_TR("OUTPUT");
const char* const kSensitivity = CS_TR("SENSITIVITY");
const char* const kUncertainty = CS_TR("COEFFICIENTS OF VARIATION");

// ---- shared parameters (INTERFACE.md, Batista spreadsheets) ----------------

InputSpec inG() {
    return {.id = "g", .symbol = "g", .unit = "m/s²", .name = CS_TR("acceleration of gravity"),
            .description = CS_TR("gravitational acceleration; the paper's spreadsheets use 9.81 (erratum B15)"),
            .defaultValue = 9.81, .min = 9.5, .max = 10.0, .section = kConstants,
            .source = "Batista (2008) §2.1"};
}
InputSpec inMc() {
    return {.id = "mc", .symbol = "mc", .tex = "m_{C}", .unit = "kg", .name = CS_TR("mass of vehicle"),
            .description = CS_TR("mass of the striking vehicle"),
            .defaultValue = 1460, .min = 100, .max = 60000, .section = kInput,
            .source = "Batista (2008) eq. (3)"};
}
InputSpec inMp() {
    return {.id = "mp", .symbol = "mp", .tex = "m_{P}", .unit = "kg", .name = CS_TR("mass of pedestrian"),
            .description = CS_TR("mass of the pedestrian"),
            .defaultValue = 80, .min = 1, .max = 300, .section = kInput,
            .source = "Batista (2008) eq. (3)"};
}
InputSpec inVc0() {
    return {.id = "vc0", .symbol = "vc0", .tex = "v_{C0}", .unit = "km/h", .name = CS_TR("initial speed of vehicle"),
            .description = CS_TR("vehicle impact speed"),
            .defaultValue = 50, .min = 0, .max = 250, .minOpen = true, .section = kInput,
            .source = "Batista (2008) eq. (4)"};
}
InputSpec inEta() {
    return {.id = "eta", .symbol = "η", .unit = "", .name = CS_TR("car-pedestrian launch factor"),
            .description = CS_TR("pedestrian impact factor: launch speed over the common post-impact speed"),
            .defaultValue = 0.9, .min = 0.2, .max = 2, .section = kInput,
            .source = "Batista (2008) eq. (4)", .belowMinimum = belowMinimum::launchFactor};
}
InputSpec inT0() {
    return {.id = "t0", .symbol = "t0", .tex = "t_{0}", .unit = "s", .name = CS_TR("contact time"),
            .description = CS_TR("time the pedestrian stays in contact with the vehicle"),
            .defaultValue = 0.2, .min = 0, .max = 5, .section = kInput,
            .source = "Batista (2008) eq. (2)"};
}
InputSpec inS0() {
    return {.id = "s0", .symbol = "s0", .tex = "s_{0}", .unit = "m", .name = CS_TR("contact distance"),
            .description = CS_TR("distance travelled while in contact with the vehicle"),
            .defaultValue = 2, .min = 0, .max = 20, .section = kInput,
            .source = "Batista (2008) eq. (1)"};
}
InputSpec inH(bool positive) {
    return {.id = "h", .symbol = "h", .unit = "m", .name = CS_TR("height of pedestrian COG at launch"),
            .description = CS_TR("launch height of the pedestrian's centre of gravity"),
            .defaultValue = 1, .min = 0, .max = 5, .minOpen = positive, .section = kInput,
            .source = "Batista (2008) eq. (6)"};
}
InputSpec inTheta() {
    return {.id = "theta", .symbol = "θ", .unit = "deg", .name = CS_TR("angle of launch relative to x axis"),
            .description = CS_TR("pedestrian launch angle, measured from the road surface"),
            .defaultValue = 16, .min = -90, .max = 90, .minOpen = true, .maxOpen = true,
            .section = kInput, .source = "Batista (2008) eq. (6)"};
}
InputSpec inP() {
    return {.id = "p", .symbol = "p", .unit = "%", .name = CS_TR("road grade = tan α"),
            .description = CS_TR("road grade, positive uphill in the direction of travel"),
            .defaultValue = 8, .min = -30, .max = 30, .section = kInput,
            .source = "Batista (2008) eq. (22)"};
}
InputSpec inMu() {
    return {.id = "mu", .symbol = "μ", .unit = "", .name = CS_TR("coefficient of friction over sliding distance"),
            .description = CS_TR("pedestrian-ground friction coefficient (GB/T 33195 Table B.4)"),
            .defaultValue = 0.6, .min = 0, .max = 3, .minOpen = true, .section = kInput,
            .source = "Batista (2008) eq. (12)", .annexTable = "B.4", .belowMinimum = belowMinimum::friction};
}
InputSpec inSp() {
    return {.id = "sp", .symbol = "sp", .tex = "s_{P}", .unit = "m", .name = CS_TR("total distance"),
            .description = CS_TR("total throw distance, from first contact to the pedestrian's rest position"),
            .defaultValue = 16, .min = 0, .max = 500, .minOpen = true, .section = kInput,
            .source = "Batista (2008) eq. (1)"};
}
InputSpec inSGround() {
    return {.id = "s_ground", .symbol = "s0+s1", .tex = "s_{\\text{*}}", .unit = "m", .name = CS_TR("distance to impact with ground"),
            .description = CS_TR("distance from first contact to the pedestrian's first ground impact"),
            .defaultValue = 11.9, .min = 0, .max = 500, .minOpen = true, .section = kInput,
            .source = "Batista (2008) eq. (35)"};
}
InputSpec inCov(const char* id, const char* symbol, const char* tex, const char* name) {
    return {.id = id, .symbol = symbol, .tex = tex, .unit = "", .name = name,
            .description = CS_TR("estimated coefficient of variation of this input, used in eq. (49)"),
            .defaultValue = 0.1, .min = 0, .max = 1, .section = kUncertainty,
            .source = "Batista (2008) eq. (49)"};
}

OutputSpec out(const char* id, const char* symbol, const char* unit, const char* name,
               const char* section) {
    return {.id = id, .symbol = symbol, .unit = unit, .name = name, .description = name,
            .section = section};
}

OutputSpec withTex(OutputSpec output, const char* tex) {
    output.tex = tex;
    return output;
}

// ---- shared domain checks ------------------------------------------------

// The pedestrian can come to rest only when sinα + μ cosα > 0, i.e. μ > −p.
bool checkCanStop(double p, double mu, EvalResult& r) {
    if (p + mu > 0) {
        return true;
    }
    r.fail(makeMessage(code::noSolution, "mu",
                       CS_TR("μ = %1 cannot stop the pedestrian on a %2 % grade: μ must exceed −p = %3"),
                       {formatNumber(mu), formatNumber(p * 100), formatNumber(-p)}));
    return false;
}

// Eq. (21) needs sP − s0 − μh > 0.
bool checkThrowLongEnough(double sp, double s0, double h, double mu, EvalResult& r) {
    if (sp - s0 - mu * h > 0) {
        return true;
    }
    r.fail(makeMessage(code::noSolution, "sp",
                       CS_TR("sp = %1 m is too short: the throw distance must exceed s0 + μ·h = %2 m"),
                       {formatNumber(sp), formatNumber(s0 + mu * h)}));
    return false;
}

// The model assumes the pedestrian slides after landing (eq. (12) gives v_x+ > 0).
void warnIfStopsAtLanding(const batista::Phases& phases, EvalResult& r) {
    if (phases.stopsAtLanding) {
        r.warn(makeMessage(code::applicability, "",
                           CS_TR("The pedestrian stops at landing (eq. (12) gives v_x+ ≤ 0): there is no sliding phase, and the throw model's sliding assumption does not hold")));
    }
}

} // namespace batistaSheets

std::vector<FormSpec> batistaForms() {
    std::vector<FormSpec> list = batistaSheets::throwForms();
    for (auto& form : batistaSheets::flightForms()) {
        list.push_back(std::move(form));
    }
    return list;
}

} // namespace crashspeed
