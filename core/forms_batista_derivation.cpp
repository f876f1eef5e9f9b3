// The groups of cells the Batista derivations share (forms_batista_derivation.h):
// the launch and the three phases of Fig. 2, the Searle bounds (30) and (34),
// the flying distance (35) and the rule for the roots (ERRATA.md B17).
#include "forms_batista_derivation.h"

#include "tr.h"

#include <algorithm>
#include <cmath>

namespace crashspeed::batistaSheets::cells {

using namespace expr;

namespace {
double valueOf(const DerivationBuilder& d, const Expr& cell) { return d.value(cell.id()).value_or(std::nan("")); }
} // namespace

Expr put(DerivationBuilder& d, const std::string& id, const std::string& symbol, const std::string& unit,
         const char* name, const std::string& source, const Expr& e) {
    if (d.form().outputIndex(id) >= 0) {
        return d.output(id, source, e);
    }
    return d.cell(id, symbol, unit, name, source, e);
}

void undefinedOutput(DerivationBuilder& d, const char* id, const std::string& source) {
    d.output(id, source, num(0) / num(0));
}

Expr grade(DerivationBuilder& d, const std::string& source) {
    return d.fraction("p", source);
}

Expr kmh(DerivationBuilder& d, const char* id, const Expr& ms, const std::string& source) {
    return d.output(id, source, ms * 3.6);
}

Expr impactKmh(DerivationBuilder& d, const char* id, const Expr& v0ms) {
    return d.output(id, "eq. (24)", (1 + ref("mp") / ref("mc")) * v0ms / ref("eta") * 3.6);
}

// Eq. (22): p = tan α; the sheets' rows cos α and sin α.
Road road(DerivationBuilder& d, const Expr& p, const std::string& source) {
    const Expr alpha = d.cell("alpha", "\\alpha", "rad", CS_TR("road angle, p = tan α"), source, atan(p));
    return {p, d.cell("cos_alpha", "\\cos\\alpha", "", CS_TR("cosine of the road angle"), source, cos(alpha)),
            d.cell("sin_alpha", "\\sin\\alpha", "", CS_TR("sine of the road angle"), source, sin(alpha))};
}

// ---- the forward analysis, Fig. 2 --------------------------------------------------

Flight flight(DerivationBuilder& d, const Launch& l, const Tag& tag) {
    const Expr g = ref("g");
    const Expr h = ref("h");
    // Eq. (9): the positive root of y(t1) = 0 in (8); for θ = 0 its first term is 0.
    const Expr fall = 2 * g * h * l.road.cosAlpha;
    const Expr t1 = put(d, "t1" + tag.suffix, "t_{1}" + tag.symbol, "s", CS_TR("flying time"), "eq. (9)",
                        l.horizontal() ? sqrt(fall) / (g * l.road.cosAlpha)
                                       : (l.v0 * l.sinTheta + sqrt(pow(l.v0 * l.sinTheta, 2) + fall)) /
                                             (g * l.road.cosAlpha));
    // Eq. (10) with erratum B1: the grade term is subtracted, as (8) gives.
    const Expr run = l.horizontal() ? l.v0 * t1 : l.v0 * l.cosTheta * t1;
    const Expr s1 = put(d, "s1" + tag.suffix, "s_{1}" + tag.symbol, "m", CS_TR("flying distance"),
                        "eq. (10), ERRATA B1", run - g * l.road.sinAlpha * pow(t1, 2) / 2);
    return {t1, s1};
}

Landing landing(DerivationBuilder& d, const Launch& l, const Expr& t1, const Tag& tag) {
    const Expr g = ref("g");
    // Eq. (7) at t1; v_y is signed (negative: downwards, ERRATA B2).
    const Expr vx = d.cell("vx_ms" + tag.suffix, "v_{x}" + tag.symbol, "m/s",
                           CS_TR("horizontal velocity at the ground impact"), "eq. (7)",
                           (l.horizontal() ? l.v0 : l.v0 * l.cosTheta) - g * l.road.sinAlpha * t1);
    const Expr vy = d.cell("vy_ms" + tag.suffix, "v_{y}" + tag.symbol, "m/s",
                           CS_TR("vertical velocity at the ground impact (negative: downwards)"), "eq. (7), ERRATA B2",
                           l.horizontal() ? -(g * l.road.cosAlpha * t1) : l.v0 * l.sinTheta - g * l.road.cosAlpha * t1);
    // Eq. (12): plastic impact with Coulomb friction, v_x+ = v_x- + μ v_y-.
    const Expr vxp = d.cell("vxp_ms" + tag.suffix, "v_{x}^{+}" + tag.symbol, "m/s",
                            CS_TR("horizontal velocity after the ground impact (negative: the pedestrian stops at landing)"),
                            "eq. (12)", vx + l.mu * vy);
    return {vx, vy, vxp};
}

Expr slideDistance(DerivationBuilder& d, const Launch& l, const Expr& vxp, const Tag& tag) {
    // Eq. (18); a pedestrian that stops at landing (v_x+ ≤ 0) does not slide.
    return put(d, "s2" + tag.suffix, "s_{2}" + tag.symbol, "m", CS_TR("sliding distance"), "eq. (18)",
               pow(max(vxp, 0), 2) / (2 * ref("g") * (l.road.sinAlpha + l.mu * l.road.cosAlpha)));
}

Expr throwDistance(DerivationBuilder& d, const Expr& s1, const Expr& s2, const Tag& tag) {
    return put(d, "sp" + tag.suffix, "s_{P}" + tag.symbol, "m", CS_TR("total throw distance"), "eq. (1)",
               ref("s0") + s1 + s2);
}

// ---- Searle bounds, eqs. (30) and (34) --------------------------------------------------

Expr searleMin(DerivationBuilder& d, const std::string& id, const std::string& symbol, const Expr& mu,
               const Expr& p, const std::string& source) {
    return d.cell(id, symbol, "m/s", CS_TR("minimum launch speed, at tan θ = μ"), source,
                  sqrt(2 * ref("g") * (mu + p) * (ref("sp") - ref("s0") - mu * ref("h")) /
                       ((1 + pow(mu, 2)) * sqrt(1 + pow(p, 2)))));
}

Expr searleMax(DerivationBuilder& d, const std::string& id, const std::string& symbol, const Expr& mu,
               const Expr& p, const std::string& source) {
    return d.cell(id, symbol, "m/s", CS_TR("maximum launch speed, at θ = 0 (or θ = θ*)"), source,
                  sqrt(2 * ref("g") * (mu + p) / sqrt(1 + pow(p, 2)) * (ref("sp") - ref("s0") - mu * ref("h"))));
}

// ---- a known flying distance, Figs. 7 and 8 -------------------------------------------

Expr flyingDistance(DerivationBuilder& d) { return d.output("s1", "eq. (35)", ref("s_ground") - ref("s0")); }

Expr compatibilityQ(DerivationBuilder& d, const Expr& s1, const Expr& p) {
    return d.cell("Q", "Q", "m²", CS_TR("(s1 + p·h)², the left-hand factor of the compatibility equation (38)"),
                  "eq. (38), ERRATA B3", (s1 + p * ref("h")) * (s1 + p * ref("h")));
}

bool positive(DerivationBuilder& d, const std::string& id, const std::string& symbol, const std::string& unit,
              const char* name, const std::string& source, const Expr& e) {
    return valueOf(d, d.cell(id, symbol, unit, name, source, e)) > 0;
}

// ERRATA.md B17: the forward analysis of Fig. 2 from the root's launch
// speed and angle (t0 plays no part) must give back s0 + s1 and sP. (38)
// squares v_x+, so a root with v_x+ < 0 satisfies it and is extraneous: its
// pedestrian stops at landing, at s0 + s1, short of sP.
bool reproducesThrow(DerivationBuilder& d, const RootLaunch& root, const Road& road, const Expr& s1,
                     const Tag& tag) {
    Launch l{root.v0, Expr(), Expr(), root.mu, road};
    if (!root.theta.isNull()) {
        l.cosTheta = cos(root.theta);
        l.sinTheta = sin(root.theta);
    }
    const Flight f = flight(d, l, tag);
    const Landing landed = landing(d, l, f.t1, tag);
    const Expr sp = throwDistance(d, f.s1, slideDistance(d, l, landed.vxp, tag), tag);
    const auto near = [](double a, double b) { return std::abs(a - b) <= 1e-7 * std::max(1.0, std::abs(b)); };
    const double v0 = valueOf(d, root.v0);
    return valueOf(d, landed.vxp) >= -1e-12 * std::abs(v0) && near(valueOf(d, f.s1), valueOf(d, s1)) &&
           near(valueOf(d, sp), d.input("sp"));
}

} // namespace crashspeed::batistaSheets::cells
