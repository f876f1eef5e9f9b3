// Derivations of Batista (2008) Figs. 2, 3 and 6 (forms_batista_throw.cpp):
// the cells in the order of the sheets' rows, each with the paper's symbol
// and equation. The groups of cells shared with Figs. 7 and 8 are in
// forms_batista_derivation.cpp.
#include "forms_batista_derivation.h"

#include "tr.h"

namespace crashspeed::batistaSheets {

using namespace expr;
using namespace cells;

// ---- throw-analysis, Fig. 2: eqs. (3)-(20) --------------------------------------

void deriveAnalysis(DerivationBuilder& d) {
    const std::string fig = "Fig. 2";
    // The sheet's rows cos(theta), sin(theta), cos(alpha), sin(alpha).
    const Expr theta = d.radians("theta", fig);
    const Expr cosTheta = d.cell("cos_theta", "\\cos\\theta", "", CS_TR("cosine of the launch angle"), fig, cos(theta));
    const Expr sinTheta = d.cell("sin_theta", "\\sin\\theta", "", CS_TR("sine of the launch angle"), fig, sin(theta));
    const Road r = road(d, grade(d, fig), "eq. (22)");
    // Eqs. (3), (4): the plastic vehicle-pedestrian impact and the impact factor η.
    const Expr vc0 = d.cell("vc0_ms", "v_{C0}", "m/s", CS_TR("vehicle impact speed in m/s"), fig, ref("vc0") / 3.6);
    const Expr u = d.cell("u_C0", "u_{C0}", "m/s", CS_TR("common post-impact speed of vehicle and pedestrian"),
                          "eq. (3)", vc0 / (1 + ref("mp") / ref("mc")));
    const Expr v0 = d.cell("v0_ms", "v_{P0}", "m/s", CS_TR("pedestrian launch speed"), "eq. (4)", ref("eta") * u);
    kmh(d, "v0", v0, fig);
    // Eqs. (9), (10): the flying phase; the sheet's impact time and distance.
    const Launch launch{v0, cosTheta, sinTheta, ref("mu"), r};
    const Flight f = flight(d, launch, {});
    d.output("t_ground", fig, ref("t0") + f.t1);
    d.output("s_ground", fig, ref("s0") + f.s1);
    // Eqs. (7), (12): the ground impact; the sheet shows the speeds in km/h.
    const Landing landed = landing(d, launch, f.t1, {});
    kmh(d, "vx", landed.vx, "eq. (7)");
    kmh(d, "vy", landed.vy, "eq. (7), ERRATA B2");
    d.output("vxp", "eq. (12)", max(landed.vxp, 0) * 3.6);
    // Eqs. (17), (18): the slide (none when (12) gives v_x+ ≤ 0); (2), (1): the totals.
    const Expr t2 = d.output("t2", "eq. (17)", max(landed.vxp, 0) / (ref("g") * (r.sinAlpha + ref("mu") * r.cosAlpha)));
    const Expr s2 = slideDistance(d, launch, landed.vxp, {});
    d.output("tp", "eq. (2)", ref("t0") + f.t1 + t2);
    throwDistance(d, f.s1, s2, {});
}

// ---- throw-reconstruction, Fig. 3 and Appendix A: eqs. (21)-(24), (49)-(55) ----------

void deriveReconstruction(DerivationBuilder& d) {
    const std::string fig = "Fig. 3";
    const Expr theta = d.radians("theta", fig);
    const Expr tanTheta = d.cell("tan_theta", "\\tan\\theta", "", CS_TR("tangent of the launch angle"), fig, tan(theta));
    const Expr p = grade(d, fig);
    const Expr g = ref("g");
    const Expr h = ref("h");
    const Expr mu = ref("mu");
    const Expr s0 = ref("s0");
    const Expr sp = ref("sp");
    const Expr rest = sp - s0 - mu * h;  // s_P − s0 − μh, > 0 (evaluate refuses it otherwise)
    // Eq. (23) with the √(1 + p²) under the root, i.e. (21) exactly (ERRATA B16).
    const Expr v0 = d.cell("v0_ms", "v_{P0}", "m/s", CS_TR("pedestrian launch speed"), "eq. (23), ERRATA B16",
                           sqrt(2 * g * (p + mu) * (1 + pow(tanTheta, 2)) * rest / sqrt(1 + pow(p, 2))) /
                               (1 + mu * tanTheta));
    kmh(d, "v0", v0, fig);
    const Expr vc0 = impactKmh(d, "vc0", v0);
    // Eqs. (50)-(55): the relative sensitivities f_k = (ξ_k / v_P0) ∂v_P0/∂ξ_k, f_μ corrected (ERRATA B6).
    const Expr fh = d.output("sens_h", "eq. (50)", -(mu * h) / (2 * rest));
    const Expr fsp = d.output("sens_sp", "eq. (51)", sp / (2 * rest));
    const Expr fs0 = d.output("sens_s0", "eq. (52)", -s0 / (2 * rest));
    const Expr fp = d.output("sens_p", "eq. (53)", p / 2 * (1 - mu * p) / ((1 + pow(p, 2)) * (p + mu)));
    const Expr ftheta = d.output("sens_theta", "eq. (54)", theta * (tanTheta - mu) / (1 + mu * tanTheta));
    const Expr fmu = d.output("sens_mu", "eq. (55), ERRATA B6",
                              mu * ((sp - s0 - (2 * mu + p) * h) - ((mu + 2 * p) * (sp - s0) - p * mu * h) * tanTheta) /
                                  (2 * (mu + p) * rest * (1 + mu * tanTheta)));
    // Eq. (49) without its trailing "/ f" (ERRATA B8): the f_k are relative already.
    const Expr cv = d.output("cv", "eq. (49), ERRATA B8",
                             sqrt(pow(fh * ref("cov_h"), 2) + pow(fsp * ref("cov_sp"), 2) + pow(fs0 * ref("cov_s0"), 2) +
                                  pow(fp * ref("cov_p"), 2) + pow(ftheta * ref("cov_theta"), 2) +
                                  pow(fmu * ref("cov_mu"), 2)));
    d.output("vc0_min", "Fig. 3, ERRATA B7", vc0 * (1 - cv));
    d.output("vc0_max", "Fig. 3, ERRATA B7", vc0 * (1 + cv));
}

// ---- throw-searle, Fig. 6: eqs. (29)-(34) -------------------------------------------

void deriveSearle(DerivationBuilder& d) {
    const std::string fig = "Fig. 6";
    const Expr p = grade(d, fig);
    const Expr mu = ref("mu");
    // Eq. (32): the minimum of (28) is at tan θ = μ.
    d.output("theta_min", "eq. (32)", atan(mu) * 180 / pi());
    // Eq. (29): for μ ≥ 1, u_θ < 1 at every launch angle and there is no θ*
    // (evaluate's output is null with a warning; the cell is null too).
    if (d.input("mu") < 1.0) {
        d.output("theta_crit", "eq. (29)", atan(2 * mu / (1 - pow(mu, 2))) * 180 / pi());
    } else {
        undefinedOutput(d, "theta_crit", "eq. (29)");
    }
    const Expr vmin = searleMin(d, "v0_min_ms", "v_{P0\\mathrm{min}}", mu, p, "eq. (34)");
    kmh(d, "v0_min", vmin, fig);
    impactKmh(d, "vc0_min", vmin);
    const Expr vmax = searleMax(d, "v0_max_ms", "v_{P0\\mathrm{max}}", mu, p, "eq. (30)");
    kmh(d, "v0_max", vmax, fig);
    impactKmh(d, "vc0_max", vmax);
}

} // namespace crashspeed::batistaSheets
