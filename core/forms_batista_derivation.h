// Internal to forms_batista*.cpp: the derivations of the five Batista (2008)
// sheets (derivation.h), and the groups of cells several of them share
// (forms_batista_derivation.cpp). Each derive function states the form's
// evaluate a second time, as cells in the order of the sheet's rows; the
// forms' evaluate functions and core/batista.cpp stay the fast path, and
// tests/test_derivation_batista.cpp proves that both agree.
#pragma once

#include "derivation.h"
#include "expr.h"

#include <string>

namespace crashspeed::batistaSheets {

// ---- the sheets (FormSpec::derive) ------------------------------------------------

void deriveAnalysis(DerivationBuilder& d);        // Fig. 2: forms_batista_throw_derivation.cpp
void deriveReconstruction(DerivationBuilder& d);  // Fig. 3, App. A
void deriveSearle(DerivationBuilder& d);          // Fig. 6
void deriveFlight(DerivationBuilder& d);          // Fig. 7: forms_batista_flight_derivation.cpp
void deriveFlightSearle(DerivationBuilder& d);    // Fig. 8

namespace cells {

using expr::Expr;

// A cell, or the output's cell when `id` is an output of the form (then the
// symbol, unit and name are the output's).
Expr put(DerivationBuilder& d, const std::string& id, const std::string& symbol, const std::string& unit,
         const char* name, const std::string& source, const Expr& e);

// An output that is undefined for these inputs (theta_crit for μ ≥ 1, an
// "other" root that is not admissible): its cell holds 0/0, i.e. null.
void undefinedOutput(DerivationBuilder& d, const char* id, const std::string& source);

// The grade p (percent) as a fraction: the cell p_frac = p × 0.01, the very
// factor by which the form boundary converts percent for evaluate
// (InputSpec::unitFactor), not DerivationBuilder::fraction's p/100, which
// differs from it in the last bit for about one value in eight. That bit
// matters at a double root of the quartic (45) (sP = s0 + s1, no slide),
// which it moves by ~1e-8: sqrt of the rounding.
Expr grade(DerivationBuilder& d, const std::string& source);

// A speed in m/s shown in km/h: the output `id` = ms × 3.6.
Expr kmh(DerivationBuilder& d, const char* id, const Expr& ms, const std::string& source);
// Eq. (24): the vehicle impact speed of the output `id` (km/h) from a launch
// speed in m/s, (1 + m_P/m_C)·v_P0/η × 3.6.
Expr impactKmh(DerivationBuilder& d, const char* id, const Expr& v0ms);

// The road angle α of p = tan α (eq. (22)), with the sheets' rows cos α and
// sin α; `p` is the grade as a fraction (the p_frac cell).
struct Road {
    Expr p, cosAlpha, sinAlpha;
};
Road road(DerivationBuilder& d, const Expr& p, const std::string& source);

// Which forward analysis a group of cells belongs to: the cells' ids end in
// `suffix` and their symbols in `tag` ("" for the sheet's own, Fig. 2; e.g.
// "_r1" and "(\theta_{1})" for the check of a root).
struct Tag {
    std::string suffix;
    std::string symbol;
};

// The launch of a forward analysis (Fig. 2): launch speed v_P0 (m/s), the
// angle's cosine and sine (null Exprs: a horizontal launch, θ = 0), the
// friction μ and the road.
struct Launch {
    Expr v0, cosTheta, sinTheta, mu;
    Road road;
    bool horizontal() const { return cosTheta.isNull(); }
};

// Eqs. (9) and (10) with erratum B1: flying time t1 and flying distance s1
// (ids t1, s1 + suffix; the form's outputs when they are).
struct Flight {
    Expr t1, s1;
};
Flight flight(DerivationBuilder& d, const Launch& l, const Tag& tag);
// Eqs. (7) and (12): the velocity at the ground impact (vx_ms, vy_ms) and
// after it (vxp_ms: v_x+ = v_x + μ v_y, negative when the pedestrian would
// stop at landing), all in m/s.
struct Landing {
    Expr vx, vy, vxp;
};
Landing landing(DerivationBuilder& d, const Launch& l, const Expr& t1, const Tag& tag);
// Eq. (18): s2 = max(v_x+, 0)² / [2g(sin α + μ cos α)] (no slide when (12)
// gives v_x+ ≤ 0), and eq. (1): s_P = s0 + s1 + s2.
Expr slideDistance(DerivationBuilder& d, const Launch& l, const Expr& vxp, const Tag& tag);
Expr throwDistance(DerivationBuilder& d, const Expr& s1, const Expr& s2, const Tag& tag);

// Eqs. (34) and (30): the Searle minimum and maximum launch speeds (m/s) for
// the friction `mu` (the input, or a root of (45) or (43)).
Expr searleMin(DerivationBuilder& d, const std::string& id, const std::string& symbol, const Expr& mu,
               const Expr& p, const std::string& source);
Expr searleMax(DerivationBuilder& d, const std::string& id, const std::string& symbol, const Expr& mu,
               const Expr& p, const std::string& source);

// Eq. (35): the flying distance s1 = s_* − s0 (output s1) and Q = (s1 + p h)²,
// the left-hand factor of the compatibility equation (38) corrected (B3),
// written as the product batista.cpp computes, to the last bit (see grade()).
Expr flyingDistance(DerivationBuilder& d);
Expr compatibilityQ(DerivationBuilder& d, const Expr& s1, const Expr& p);

// One rule for every root (ERRATA.md B17, INTERFACE.md "throw-flight"): the
// forward analysis of Fig. 2 from the launch speed and angle reported for the
// root (the cells t1, s1, vx_ms, vy_ms, vxp_ms, s2, sp + tag) must give back
// s0 + s1 and sP, with v_x+ ≥ 0. The thresholds are evaluate's (batista.cpp
// checkForward): v_x+ ≥ −1e-12·v_P0, s1 and sP to 1e-7 relative. The caller
// checks the geometry first and appends the launch speed's cell.
struct RootLaunch {
    Expr v0;     // the launch speed the form reports for the root (m/s), a cell
    Expr theta;  // the launch angle's cell (rad); null: horizontal (θ = 0)
    Expr mu;
};
bool reproducesThrow(DerivationBuilder& d, const RootLaunch& root, const Road& road, const Expr& s1,
                     const Tag& tag);

// A condition of the geometry of (36) and (21) as a cell; true when it holds (> 0).
bool positive(DerivationBuilder& d, const std::string& id, const std::string& symbol, const std::string& unit,
              const char* name, const std::string& source, const Expr& e);

} // namespace cells
} // namespace crashspeed::batistaSheets
