// Internal to forms_gbt*.cpp: the shared parameters of the Table A.1 rows (in forms_gbt.cpp).
#pragma once

#include "derivation.h"
#include "expr.h"
#include "form.h"

#include <string>
#include <vector>

// The texts are defined in forms_gbt.cpp, not here: the core-strings
// extraction for lupdate reads the core's .cpp files only.
namespace crashspeed::tableA1 {

extern const char* const kConstants;
extern const char* const kInput;
extern const char* const kOutput;

std::string rowRef(int row);

// A number for a message, rounded to `decimals` places (inputs are quoted in
// full with formatNumber; derived values are rounded for legibility).
std::string rounded(double value, int decimals = 2);

inline int choiceOf(double value) {
    return static_cast<int>(value);
}

// ---- shared parameters (forms_gbt.cpp) -----------------------------------------

InputSpec inG(int row);
// Rows 5 and 12 are empirical formulas in km/h without g.
InputSpec inGUnused(int row);
InputSpec inMass(const char* id, const char* symbol, const char* name, double value, double lo,
                 double hi, int row);
InputSpec inVehicleMass(const char* id, const char* symbol, const char* name, double value,
                        int row);
InputSpec inTwoWheelerMass(const char* id, const char* symbol, const char* name, double value,
                           int row);
InputSpec inRiderMass(const char* name, double value, int row);
// Sliding adhesion coefficient φ of a car (Table B.1).
InputSpec inPhi(const char* id, const char* symbol, const char* name, double value, int row);
// Adhesion coefficient correction factor k (7.5.2).
InputSpec inK(const char* id, const char* symbol, const char* name, int row);
InputSpec inDistance(const char* id, const char* symbol, const char* name, const char* description,
                     double value, double hi, int row);
InputSpec inSlide(const char* id, const char* symbol, const char* name, double value, int row);
// Slip deflection and throw angles: degrees in 0..90 (erratum G3).
InputSpec inAngle(const char* id, const char* symbol, const char* name, const char* description,
                  double value, int row);
InputSpec inChoice(const char* id, const char* name, const char* description,
                   std::vector<Choice> choices, int value, int row);
OutputSpec out(const char* id, const char* symbol, const char* unit, const char* name);

// Rows 3, 4 and 7.
extern const char* const kSlipAngleDescription;
extern const char* const kAnglesInDegrees;

// Rows 6 and 11: the consistent reading of the printed formula, or the printed one (errata G1, G2).
enum Reading { kConsistent, kPrinted };

// Rows 9 and 11: the decomposition behind the formula (a horizontal launch at
// v from the height h, then a slide to rest): fall time, flight and slide distance.
void addThrowSteps(double speedKmh, double x, double h, double g, EvalResult& res);

// ---- derivations (derivation.h) -----------------------------------------------------

// Rows 3-8: the post-impact speed from a slide to rest, √(2gφks) in m/s, as
// a cell (gbt::slideSpeed before its × 3.6); k nullptr: √(2gφs). The
// arguments name the input cells.
expr::Expr slideSpeedCell(DerivationBuilder& d, const char* id, const char* symbol, const char* name,
                          const std::string& source, const char* phi, const char* k, const char* s);
// Rows 6, 9, 11: the throw speed √(2g)·μ·(√(h + x/μ) − √h) in m/s as a cell,
// written as gbt::throwSpeed computes it, without cancellation:
// √(2g)·x/(√(h + x/μ) + √h) (the same number; 0 when x = 0). The arguments
// name the input cells.
expr::Expr throwSpeedCell(DerivationBuilder& d, const char* id, const char* symbol, const char* name,
                          const std::string& source, const char* mu, const char* x, const char* h);
// Rows 9 and 11: the decomposition of addThrowSteps as cells, from the
// launch speed in m/s: fall time, flight and slide distance.
void addThrowCells(DerivationBuilder& d, const expr::Expr& speed, const char* x, const char* h,
                   const std::string& source);

// ---- the rows, by kind of accident, in row order --------------------------------

std::vector<FormSpec> vehicleToVehicleForms(); // rows 1-3, forms_gbt_vehicles.cpp
std::vector<FormSpec> twoWheelerForms();       // rows 4-8, forms_gbt_two_wheelers.cpp
std::vector<FormSpec> pedestrianForms();       // row 9, forms_gbt_pedestrian.cpp
std::vector<FormSpec> singleVehicleForms();    // rows 10-14, forms_gbt_single_vehicle.cpp

} // namespace crashspeed::tableA1
