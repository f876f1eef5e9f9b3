// GB/T 33195-2016 Annex A, Table A.1: the 14 typical accident forms as form
// descriptors, in row order (INTERFACE.md "GB/T 33195-2016, Annex A"); here
// their shared parameters, the rows in forms_gbt_*.cpp.
#include "forms_gbt_common.h"
#include "gbt.h"
#include "registry.h"
#include "tr.h"

#include <cmath>
#include <string>

namespace crashspeed {
namespace tableA1 {

const char* const kConstants = CS_TR("CONSTANTS");
const char* const kInput = CS_TR("INPUT");
const char* const kOutput = CS_TR("OUTPUT");

std::string rowRef(int row) { return "GB/T 33195-2016 Table A.1 row " + std::to_string(row); }

// A number for a message, rounded to `decimals` places (inputs are quoted in
// full with formatNumber; derived values are rounded for legibility).
std::string rounded(double value, int decimals) {
    const double scale = std::pow(10.0, decimals);
    return formatNumber(std::round(value * scale) / scale);
}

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

// Rows 9 and 11: the decomposition behind the formula (a horizontal launch at
// v from the height h, then a slide to rest): fall time, flight and slide distance.
void addThrowSteps(double speedKmh, double x, double h, double g, EvalResult& res) {
    const double fallTime = std::sqrt(2.0 * h / g);
    const double flight = speedKmh / gbt::kKmh * fallTime;
    res.step("t = √(2h/g)", CS_TR("fall time from the height h"), fallTime, "s");
    res.step("v·t", CS_TR("flight distance before the first ground contact"), flight, "m");
    res.step("x − v·t", CS_TR("slide distance on the ground"), x - flight, "m");
}

expr::Expr slideSpeedCell(DerivationBuilder& d, const char* id, const char* symbol, const char* name,
                          const std::string& source, const char* phi, const char* k, const char* s) {
    using namespace expr;
    const Expr adhesion = k == nullptr ? ref(phi) : ref(phi) * ref(k);
    return d.cell(id, symbol, "m/s", name, source, sqrt(2 * ref("g") * adhesion * ref(s)));
}

expr::Expr throwSpeedCell(DerivationBuilder& d, const char* id, const char* symbol, const char* name,
                          const std::string& source, const char* mu, const char* x, const char* h) {
    using namespace expr;
    if (d.input(x) == 0) {  // no throw: gbt::throwSpeed returns 0 (the formula would give 0/0 at h = 0)
        return d.cell(id, symbol, "m/s", name, source, num(0));
    }
    return d.cell(id, symbol, "m/s", name, source,
                  sqrt(2 * ref("g")) * ref(x) / (sqrt(ref(h) + ref(x) / ref(mu)) + sqrt(ref(h))));
}

void addThrowCells(DerivationBuilder& d, const expr::Expr& speed, const char* x, const char* h,
                   const std::string& source) {
    using namespace expr;
    const Expr t = d.cell("t_fall", "t", "s", CS_TR("fall time from the height h"), source,
                          sqrt(2 * ref(h) / ref("g")));
    const Expr flight = d.cell("x_flight", "x_{f}", "m", CS_TR("flight distance before the first ground contact"), source,
                               speed * t);
    d.cell("x_slide", "x_{s}", "m", CS_TR("slide distance on the ground"), source, ref(x) - flight);
}

} // namespace tableA1

std::vector<FormSpec> gbtForms() {
    std::vector<FormSpec> list;
    for (auto* rows : {tableA1::vehicleToVehicleForms, tableA1::twoWheelerForms, tableA1::pedestrianForms,
                       tableA1::singleVehicleForms}) {
        for (auto& form : rows()) {
            list.push_back(std::move(form));
        }
    }
    return list;
}

} // namespace crashspeed
