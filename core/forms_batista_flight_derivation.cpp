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

// A candidate root μ of (45) (tan θ = μ, launch speed (34)) or of (43)
// (θ = 0, launch speed (30)): μ > 0, p + μ > 0, sP − s0 − μh > 0 (the domain
// of (21)), for (45) also 1 − pμ > 0 (the geometry of (36) at tan θ = μ;
// s1 μ + h > 0 and 1 + μ² > 0 hold for every μ > 0, and at θ = 0 the
// geometry holds whenever s1 + p h > 0, which the quartic's root needed),
// then the forward analysis. Returns the launch speed's cell, null when the
// root is not admissible.
Expr checkFrictionRoot(DerivationBuilder& d, const Expr& mu, bool horizontal, const std::string& n,
                       const std::string& symbol, const Expr& s1, const Road& r) {
    const Tag tag{(horizontal ? "_h" : "_q") + n, "(" + symbol + ")"};
    const std::string domain = "eq. (21), ERRATA B17";
    if (!(d.value(mu.id()).value_or(0) > 0) ||
        !positive(d, "stops" + tag.suffix, "p + " + symbol, "", CS_TR("p + μ, must be > 0: the pedestrian comes to rest"),
                  domain, r.p + mu) ||
        !positive(d, "reach" + tag.suffix, "s_{P} - s_{0} - " + symbol + " h", "m",
                  CS_TR("sP − s0 − μh, must be > 0: the domain of (21)"), domain, ref("sp") - ref("s0") - mu * ref("h")) ||
        (!horizontal && !positive(d, "grade" + tag.suffix, "1 - p" + symbol, "",
                                  CS_TR("1 − p·μ, must be > 0: the geometry of (36) at tan θ = μ"),
                                  "eq. (36), ERRATA B17", 1 - r.p * mu))) {
        return {};
    }
    const Expr v0 = horizontal ? searleMax(d, "v0" + tag.suffix, "v_{P0\\mathrm{max}}" + tag.symbol, mu, r.p, "eq. (30)")
                               : searleMin(d, "v0" + tag.suffix, "v_{P0\\mathrm{min}}" + tag.symbol, mu, r.p, "eq. (34)");
    const Expr theta = horizontal ? Expr()
                                  : d.cell("theta" + tag.suffix, "\\theta" + tag.symbol, "rad",
                                           CS_TR("launch angle of this root, tan θ = μ"), "eq. (32)", atan(mu));
    return reproducesThrow(d, {v0, theta, mu}, r, s1, tag) ? v0 : Expr();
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

// ---- throw-flight-searle, Fig. 8: eqs. (41)-(46) ----------------------------------------

void deriveFlightSearle(DerivationBuilder& d) {
    const std::string fig = "Fig. 8";
    const Expr p = grade(d, fig);
    const Expr s1 = flyingDistance(d);
    const Expr q = compatibilityQ(d, s1, p);
    const Expr h = ref("h");
    const Expr s = ref("sp") - ref("s0");
    // (38) corrected (ERRATA B3) with tan θ = μ, expanded (ERRATA B5; (45)-(46)
    // as printed are garbled): a0 μ⁴ + a1 μ³ + a2 μ² + a3 μ + a4 = 0, from
    // Q(1 + μ²)² = 4(p + μ)(S − μh)(s1 μ + h)(1 − pμ), S = sP − s0. a0 is
    // (s1 − ph)² and a4 = (s1 + ph)² − 4phS as (46) prints them; each is
    // written as batista::searleFlightQuartic multiplies it out, to the last
    // bit: where sP = s0 + s1 (no slide) the root μ_min is a double root,
    // which a change in the last bit of a coefficient moves by ~1e-8.
    const std::string quartic = "eq. (45), ERRATA B5";
    const Expr ps = p * s;
    const Expr sh = s - p * h;
    const Expr fh = s1 - p * h;
    const Expr ps1 = p * s1;
    std::vector<Expr> coefficients{
        d.cell("a0", "a_{0}", "m²", CS_TR("quartic coefficient a0, eq. (45)"), quartic, q - 4 * h * ps1),
        d.cell("a1", "a_{1}", "m²", CS_TR("quartic coefficient a1, eq. (45)"), quartic, 4 * sh * ps1 + 4 * h * fh),
        d.cell("a2", "a_{2}", "m²", CS_TR("quartic coefficient a2, eq. (45)"), quartic,
               2 * q - (4 * sh * fh - 4 * ps * ps1 - 4 * h * h)),
        d.cell("a3", "a_{3}", "m²", CS_TR("quartic coefficient a3, eq. (45)"), quartic, -(4 * ps * fh + 4 * sh * h)),
        d.cell("a4", "a_{4}", "m²", CS_TR("quartic coefficient a4, eq. (45)"), quartic, q - 4 * ps * h)};
    const Road r = road(d, p, "eq. (22)");
    // μ_min: the smallest positive root of (45) that is admissible (evaluate
    // checks the real roots in ascending order). The first candidate is
    // posroot(a0, ..., a4); when it is not admissible, it is divided out
    // (synthetic division by μ − μ_k, the remainder dropped) and the next
    // candidate is the smallest positive root of the deflated polynomial:
    // the next positive root of (45).
    Expr mu;
    Expr vmin;
    for (int k = 1; coefficients.size() >= 2; ++k) {
        const std::string n = std::to_string(k);
        const Expr candidate = d.cell("mu_" + n, "\\mu_{" + n + "}", "",
                                      k == 1 ? CS_TR("smallest positive root of the quartic (45)")
                                             : CS_TR("next positive root of (45): the smallest of the deflated polynomial"),
                                      quartic, Expr::apply(Op::posroot, coefficients));
        if (!d.value(candidate.id())) {
            break;
        }
        vmin = checkFrictionRoot(d, candidate, false, n, "\\mu_{" + n + "}", s1, r);
        if (!vmin.isNull()) {
            mu = candidate;
            break;
        }
        std::vector<Expr> deflated{coefficients[0]};
        for (std::size_t i = 1; i + 1 < coefficients.size(); ++i) {
            deflated.push_back(d.cell("a" + std::to_string(i) + "_d" + n, "a_{" + std::to_string(i) + "}^{(" + n + ")}",
                                      "m²", CS_TR("coefficient of (45) with the rejected roots divided out"), quartic,
                                      coefficients[i] + candidate * deflated.back()));
        }
        coefficients = std::move(deflated);
    }
    if (mu.isNull()) {  // not reached: evaluate refuses these inputs
        for (const char* id : {"mu_min", "theta_min", "v0_min", "vc0_min", "vc0_max", "mu_horizontal",
                               "v0_max_horizontal", "vc0_max_horizontal"}) {
            undefinedOutput(d, id, "ERRATA B17");
        }
        return;
    }
    const Expr muMin = d.output("mu_min", "eq. (45), ERRATA B5, B17", mu);
    d.output("theta_min", "eq. (32)", atan(muMin) * 180 / pi());
    kmh(d, "v0_min", vmin, "eq. (34)");
    impactKmh(d, "vc0_min", vmin);
    // The first maximum: (30) with the quartic's μ; Fig. 8 prints it in m/s
    // and km/h (ERRATA B14: the vehicle's speed, not the pedestrian's).
    const Expr vmax = searleMax(d, "v0_max_ms", "v_{P0\\mathrm{max}}", muMin, p, "eq. (30)");
    const Expr vcmax = d.cell("vc0_max_ms", "v_{C0\\mathrm{max}}", "m/s", CS_TR("maximum vehicle impact speed in m/s"),
                              "eq. (24), ERRATA B14", (1 + ref("mp") / ref("mc")) * vmax / ref("eta"));
    kmh(d, "vc0_max", vcmax, "Fig. 8, ERRATA B14");
    // Eq. (43), the horizontal launch (θ = 0 in (38), ERRATA B4): the roots
    // [sP − s0 − ph ∓ √Δ]/(2h), ascending; the smaller admissible one is used.
    const Expr delta = d.cell("Delta", "\\Delta", "m²", CS_TR("discriminant of (43)"), "eq. (43), ERRATA B4",
                              (s - s1) * (s + s1 + 2 * p * h));
    Expr horizontal;
    Expr vh;
    if (valueOf(d, "Delta") >= 0) {
        for (const auto& [id, symbol, sign] : {std::tuple{"mu_minus", "\\mu_{-}", -1}, std::tuple{"mu_plus", "\\mu_{+}", 1}}) {
            const Expr root = d.cell(id, symbol, "", CS_TR("root of (43), horizontal launch"), "eq. (43), ERRATA B4",
                                     sign < 0 ? (s - p * h - sqrt(delta)) / (2 * h) : (s - p * h + sqrt(delta)) / (2 * h));
            vh = checkFrictionRoot(d, root, true, sign < 0 ? "1" : "2", symbol, s1, r);
            if (!vh.isNull()) {
                horizontal = root;
                break;
            }
        }
    }
    if (horizontal.isNull()) {
        for (const char* id : {"mu_horizontal", "v0_max_horizontal", "vc0_max_horizontal"}) {
            undefinedOutput(d, id, "eq. (43), ERRATA B17");
        }
        return;
    }
    d.output("mu_horizontal", "eq. (43), ERRATA B4, B17", horizontal);
    kmh(d, "v0_max_horizontal", vh, "eq. (30)");
    impactKmh(d, "vc0_max_horizontal", vh);
}

} // namespace crashspeed::batistaSheets
