// Internal to forms_batista*.cpp: the parameters and checks the sheets share (forms_batista.cpp).
#pragma once

#include "batista.h"
#include "form.h"

#include <vector>

// The texts are defined in forms_batista.cpp, not here: the core-strings
// extraction for lupdate reads the core's .cpp files only.
namespace crashspeed::batistaSheets {

extern const char* const kConstants;
extern const char* const kInput;
extern const char* const kOutput;
extern const char* const kSensitivity;

// ---- shared parameters (INTERFACE.md, Batista spreadsheets) ----------------

InputSpec inG();
InputSpec inMc();
InputSpec inMp();
InputSpec inVc0();
InputSpec inEta();
InputSpec inT0();
InputSpec inS0();
InputSpec inH(bool positive = false);
InputSpec inTheta();
InputSpec inP();
InputSpec inMu();
InputSpec inSp();
InputSpec inSGround();
InputSpec inCov(const char* id, const char* symbol, const char* tex, const char* name);
OutputSpec out(const char* id, const char* symbol, const char* unit, const char* name,
               const char* section = kOutput);
// The output with its LaTeX symbol for the derivations (the paper's: v_{P0}, v_{x}^{+}, ...).
OutputSpec withTex(OutputSpec output, const char* tex);

// ---- shared domain checks ------------------------------------------------

// The pedestrian can come to rest only when sinα + μ cosα > 0, i.e. μ > −p.
bool checkCanStop(double p, double mu, EvalResult& r);
// Eq. (21) needs sP − s0 − μh > 0.
bool checkThrowLongEnough(double sp, double s0, double h, double mu, EvalResult& r);
// The model assumes the pedestrian slides after landing (eq. (12) gives v_x+ > 0).
void warnIfStopsAtLanding(const batista::Phases& phases, EvalResult& r);

// ---- the sheets, in the paper's order ----------------------------------------

std::vector<FormSpec> throwForms();  // Figs. 2, 3, 6: forms_batista_throw.cpp
std::vector<FormSpec> flightForms(); // Figs. 7, 8: forms_batista_flight.cpp

} // namespace crashspeed::batistaSheets
