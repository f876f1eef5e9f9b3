// Derivations of Batista (2008) Figs. 7 and 8 (forms_batista_flight.cpp): a
// known flying distance. Each root of (39), (45) and (43) the results may use
// gets the cells of its check (ERRATA.md B17): the geometry of (36) and (21),
// then the forward analysis of Fig. 2 from the launch speed reported for it,
// which must give back s0 + s1 and sP (forms_batista_derivation.cpp).
#include "forms_batista_derivation.h"

#include "tr.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace crashspeed::batistaSheets {

using namespace expr;
using namespace cells;

namespace {

double valueOf(const DerivationBuilder& d, const char* id) { return d.value(id).value_or(std::nan("")); }

// A root of (39) with the cells of its check, and the launch speed (36) for it.
struct FlightRoot {
    Expr tan, v0;
    bool admissible = false;
};

// The roots of A t² + B t + C = 0 in t = tan θ (eq. (39)), ascending, each
// written as the branch evaluate takes: A ≈ 0, the linear root; D ≈ 0, the
// double root (sP = s0 + s1: no slide); else the numerically stable pair
// w/A and C/w with w = −(B + sgn(B)√D)/2 (evaluate's, so the very same
// numbers), in the order of their values.
std::vector<Expr> quadraticRoots(DerivationBuilder& d, const Expr& a, const Expr& b, const Expr& c, const Expr& disc) {
    const double av = valueOf(d, "A"), bv = valueOf(d, "B"), cv = valueOf(d, "C"), dv = valueOf(d, "D");
    const std::string source = "eq. (39)";
    const auto root = [&d, &source](int k, const Expr& e) {
        return d.cell("tan_theta_" + std::to_string(k), "\\tan\\theta_{" + std::to_string(k) + "}", "",
                      CS_TR("root of the quadratic (39) in tan θ"), source, e);
    };
    const double scale = std::max({std::abs(av), std::abs(bv), std::abs(cv)});
    if (std::abs(av) <= 1e-12 * scale) {
        return bv != 0 ? std::vector<Expr>{root(1, -c / b)} : std::vector<Expr>{};
    }
    if (std::abs(dv) <= 1e-12 * bv * bv) {
        return {root(1, -b / (2 * a))};
    }
    if (!(dv > 0)) {
        return {};
    }
    const Expr twiceW = std::signbit(bv) ? -b + sqrt(disc) : -b - sqrt(disc);
    const double w = std::signbit(bv) ? -bv + std::sqrt(dv) : -bv - std::sqrt(dv);
    const double first = w / (2 * av);
    const double second = w != 0 ? 2 * cv / w : first;
    Expr e1 = twiceW / (2 * a);
    Expr e2 = w != 0 ? 2 * c / twiceW : e1;
    if (first > second) {
        std::swap(e1, e2);
    }
    return {root(1, e1), root(2, e2)};
}

// The check of root k of (39): s1 tan θ + h > 0, 1 − p tan θ > 0,
// 1 + μ tan θ > 0 (the geometry of (36) and (21)), then its launch speed
// (36) and the forward analysis.
FlightRoot checkFlightRoot(DerivationBuilder& d, int k, const Expr& t, const Expr& s1, const Road& r) {
    const std::string n = std::to_string(k);
    const Tag tag{"_r" + n, "(\\theta_{" + n + "})"};
    const std::string tk = "\\tan\\theta_{" + n + "}";
    const std::string geometry = "eq. (36), ERRATA B17";
    const Expr h = ref("h");
    const Expr mu = ref("mu");
    FlightRoot root{t, Expr(), false};
    if (!positive(d, "landing" + tag.suffix, "s_{1}" + tk + " + h", "m",
                  CS_TR("s1·tan θ + h, must be > 0: the geometry of (36)"), geometry, s1 * t + h) ||
        !positive(d, "grade" + tag.suffix, "1 - p" + tk, "", CS_TR("1 − p·tan θ, must be > 0: the geometry of (36)"),
                  geometry, 1 - r.p * t) ||
        !positive(d, "friction" + tag.suffix, "1 + \\mu" + tk, "",
                  CS_TR("1 + μ·tan θ, must be > 0: the geometry of (21)"), "eq. (21), ERRATA B17", 1 + mu * t)) {
        return root;
    }
    root.v0 = d.cell("v0" + tag.suffix, "v_{P0}" + tag.symbol, "m/s", CS_TR("launch speed for this root"), "eq. (36)",
                     (s1 + r.p * h) * sqrt(ref("g") * (1 + pow(t, 2)) /
                                           (2 * (s1 * t + h) * (1 - r.p * t) * sqrt(1 + pow(r.p, 2)))));
    const Expr theta = d.cell("theta" + tag.suffix, "\\theta_{" + n + "}", "rad", CS_TR("launch angle of this root"),
                              "eq. (39)", atan(t));
    root.admissible = reproducesThrow(d, {root.v0, theta, mu}, r, s1, tag);
    return root;
}

} // namespace

// ---- throw-flight, Fig. 7: eqs. (35)-(40) ----------------------------------------------

void deriveFlight(DerivationBuilder& d) {
    const std::string fig = "Fig. 7";
    const Expr p = grade(d, fig);
    const Expr s1 = flyingDistance(d);
    const Expr h = ref("h");
    const Expr mu = ref("mu");
    // (38) corrected (ERRATA B3): Q (1 + μ t)² = K (s1 t + h)(1 − p t), t = tan θ,
    // arranged as the quadratic (39); the coefficients of (40) follow from it.
    const std::string quadratic = "eq. (39), ERRATA B3";
    const Expr k = d.cell("K", "K", "m", CS_TR("4(p + μ)(sP − s0 − μh), the right-hand factor of (38)"),
                          "eq. (38), ERRATA B3", 4 * (p + mu) * (ref("sp") - ref("s0") - mu * h));
    const Expr q = compatibilityQ(d, s1, p);
    const Expr a = d.cell("A", "A_{\\mu}", "m²", CS_TR("coefficient A of the quadratic (39) in tan θ"), quadratic,
                          -(k * p * s1) - q * pow(mu, 2));
    const Expr b = d.cell("B", "B_{\\mu}", "m²", CS_TR("coefficient B of the quadratic (39) in tan θ"), quadratic,
                          k * (s1 - p * h) - 2 * q * mu);
    const Expr c = d.cell("C", "C_{\\mu}", "m²", CS_TR("coefficient C of the quadratic (39) in tan θ"), quadratic, k * h - q);
    const Expr disc = d.cell("D", "D", "m⁴", CS_TR("discriminant B² − 4AC"), "eq. (39)", pow(b, 2) - 4 * a * c);
    const std::vector<Expr> roots = quadraticRoots(d, a, b, c, disc);
    // Every root is checked (theta_alt needs the other one); evaluate has
    // refused the inputs when none is admissible.
    const Road r = road(d, p, "eq. (22)");
    std::vector<FlightRoot> admissible;
    for (std::size_t i = 0; i < roots.size(); ++i) {
        const FlightRoot root = checkFlightRoot(d, static_cast<int>(i) + 1, roots[i], s1, r);
        if (root.admissible) {
            admissible.push_back(root);
        }
    }
    if (admissible.empty()) {  // not reached: evaluate refuses these inputs
        for (const char* id : {"theta", "v0", "vc0", "theta_alt", "v0_alt", "vc0_alt"}) {
            undefinedOutput(d, id, "ERRATA B17");
        }
        return;
    }
    // Fig. 7: the admissible root with the smaller tan θ (0.2873; the other,
    // 3.396, is extraneous, ERRATA B17); the roots are in ascending order.
    const Expr tanTheta = d.cell("tan_theta", "\\tan\\theta", "", CS_TR("the admissible root of (39) with the smaller tan θ"),
                                 "Fig. 7, ERRATA B17", admissible[0].tan);
    d.output("theta", fig, atan(tanTheta) * 180 / pi());
    kmh(d, "v0", admissible[0].v0, "eq. (36)");
    impactKmh(d, "vc0", admissible[0].v0);
    // The other root, when it is admissible too (INTERFACE.md: theta_alt).
    if (admissible.size() > 1) {
        d.output("theta_alt", "eq. (39), ERRATA B17", atan(admissible[1].tan) * 180 / pi());
        kmh(d, "v0_alt", admissible[1].v0, "eq. (36)");
        impactKmh(d, "vc0_alt", admissible[1].v0);
    } else {
        for (const char* id : {"theta_alt", "v0_alt", "vc0_alt"}) {
            undefinedOutput(d, id, "ERRATA B17");
        }
    }
}

} // namespace crashspeed::batistaSheets
