// Batista (2008) Figs. 7, 8: a known flying distance; one rule for the roots (ERRATA.md B17).
#include "batista.h"
#include "forms_batista_common.h"
#include "forms_batista_derivation.h"
#include "message.h"
#include "polynomial.h"
#include "tr.h"
#include "units.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>

namespace crashspeed::batistaSheets {
namespace {

using units::degrees;
using units::kmh;
namespace bt = batista;

// ---- the roots of (39), (43) and (45): one rule (ERRATA.md B17) -------------

// A number of a message, rounded for reading: 2 decimals (2 significant
// digits below 0.01 in magnitude).
std::string shown(double value, int decimals = 2) {
    const double scale = std::pow(10.0, decimals);
    if (std::abs(value) * scale >= 1 || value == 0) {
        return formatNumber(std::round(value * scale) / scale);
    }
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.2g", value);
    return buffer;
}

// A root's check, and the launch speed reported for it (when the geometry holds).
struct CheckedRoot {
    double value = 0;       // tanθ or μ
    bt::RootCheck check;
    double launch = 0;      // m/s
};

// Why a root is no solution, in words (its status in the Solutions list).
Message rejection(const bt::RootCheck& c, double s0) {
    using C = bt::RootCheck::Condition;
    using V = bt::RootCheck::Verdict;
    if (c.verdict == V::negative) {
        return makeMessage("negative", "", c.value < 0 ? CS_TR("negative: not a friction coefficient")
                                                        : CS_TR("zero: not a friction coefficient"));
    }
    const std::string v = shown(c.value, 4);
    switch (c.condition) {
    case C::flightReach:
        return makeMessage("outside-geometry", "", CS_TR("outside the geometry: s1 + p·h = %1 m ≤ 0 (eq. (36))"), {v});
    case C::landing:
        return makeMessage("outside-geometry", "", CS_TR("outside the geometry: s1·tanθ + h = %1 m ≤ 0 (eq. (36))"), {v});
    case C::grade:
        return makeMessage("outside-geometry", "", CS_TR("outside the geometry: 1 − p·tanθ = %1 ≤ 0 (eq. (36))"), {v});
    case C::friction:
        return makeMessage("outside-geometry", "", CS_TR("outside the geometry: 1 + μ·tanθ = %1 ≤ 0 (eq. (21))"), {v});
    case C::stops:
        return makeMessage("outside-geometry", "", CS_TR("outside the model: p + μ = %1 ≤ 0, the pedestrian would not come to rest"), {v});
    case C::throwLength:
        return makeMessage("outside-geometry", "", CS_TR("outside the model: sP − s0 − μ·h = %1 m ≤ 0 (eq. (21))"), {v});
    case C::stopsAtLanding:
        return makeMessage("extraneous", "", CS_TR("extraneous: the pedestrian would stop at landing, v_x+ = %1 km/h < 0 (erratum B17)"),
                           {shown(kmh(c.value))});
    case C::reproduces:
    case C::none:
        break;
    }
    return makeMessage("extraneous", "", CS_TR("extraneous: its forward analysis (Fig. 2) gives s0 + s1 = %1 m and sP = %2 m (erratum B17)"),
                       {shown(s0 + c.value), shown(c.sp)});
}

Message usedStatus() { return makeMessage("used", "", CS_TR("used by the results")); }

// ---- throw-flight, Fig. 7 ---------------------------------------------------

// s1 = (s0 + s1) − s0 (eq. (35)) and the checks shared by the two flight forms.
bool flyingDistance(double sGround, double s0, double sp, double& s1, EvalResult& r) {
    s1 = sGround - s0;
    if (s1 <= 0) {
        r.fail(makeMessage(code::noSolution, "s_ground",
                           CS_TR("s_ground = %1 m must exceed the contact distance s0 = %2 m"),
                           {formatNumber(sGround), formatNumber(s0)}));
        return false;
    }
    if (sp < sGround) {
        r.fail(makeMessage(code::outOfRange, "sp",
                           CS_TR("sp = %1 m is shorter than the distance to the first ground impact s_ground = %2 m"),
                           {formatNumber(sp), formatNumber(sGround)}));
        return false;
    }
    return true;
}

namespace flight {
enum In { mc, mp, eta, s0, h, p, mu, s_ground, sp, g };
enum Out { s1, theta, v0, vc0, theta_alt, v0_alt, vc0_alt };

// A root tanθ of (39): the geometry of (36) and (21), then the forward analysis
// from its launch speed (36).
CheckedRoot checkRoot(double t, double flying, const double* in) {
    CheckedRoot c{t, bt::checkFlightGeometry(t, flying, in[h], in[p], in[mu]), 0};
    if (c.check.physical()) {
        c.launch = bt::launchSpeedForFlight(flying, in[h], std::atan(t), in[p], in[g]);
        c.check = bt::checkForward(c.launch, t, flying, in[sp], in[s0], in[h], in[p], in[mu], in[g]);
    }
    return c;
}

void evaluate(const double* in, EvalResult& r, bool steps) {
    double flying = 0;
    if (!flyingDistance(in[s_ground], in[s0], in[sp], flying, r) || !checkCanStop(in[p], in[mu], r) ||
        !checkThrowLongEnough(in[sp], in[s0], in[h], in[mu], r)) {
        return;
    }
    const auto q = bt::flightAngleQuadratic(flying, in[sp], in[s0], in[h], in[p], in[mu]);
    double roots[2];
    int count = 0;
    const double scale = std::max({std::abs(q.a), std::abs(q.b), std::abs(q.c)});
    if (std::abs(q.a) <= 1e-12 * scale) {
        if (q.b != 0) {
            roots[count++] = -q.c / q.b;
        }
    } else if (const double d = q.discriminant(); std::abs(d) <= 1e-12 * q.b * q.b) {
        // A double root, within rounding (sP = s0 + s1: the pedestrian stops
        // just as it lands, v_x+ = 0): one root, −B/(2A), free of the noise
        // of √D.
        roots[count++] = -q.b / (2 * q.a);
    } else if (d > 0) {
        const double root = std::sqrt(d);
        // Numerically stable pair of roots.
        const double w = -0.5 * (q.b + std::copysign(root, q.b));
        roots[0] = w / q.a;
        roots[1] = w != 0 ? q.c / w : w / q.a;
        if (roots[0] > roots[1]) {
            std::swap(roots[0], roots[1]);
        }
        count = 2;
    }
    // Every root checked by the rule of ERRATA.md B17; ascending in tanθ.
    CheckedRoot checked[2];
    int physical[2];
    int found = 0;
    for (int k = 0; k < count; ++k) {
        checked[k] = checkRoot(roots[k], flying, in);
        if (checked[k].check.physical()) {
            physical[found++] = k;
        }
    }
    if (steps) {
        r.step("A", CS_TR("coefficient A of the quadratic (39) in tanθ"), q.a, "m²");
        r.step("B", CS_TR("coefficient B of the quadratic (39) in tanθ"), q.b, "m²");
        r.step("C", CS_TR("coefficient C of the quadratic (39) in tanθ"), q.c, "m²");
        r.step("D", CS_TR("discriminant B² − 4AC"), q.discriminant(), "m⁴");
        for (int k = 0; k < count; ++k) {
            if (found > 0 && k == physical[0]) {
                r.root("tanθ", CS_TR("root of (39)"), roots[k], Step::Kind::usedRoot, usedStatus());
            } else if (checked[k].check.physical()) {
                r.root("tanθ", CS_TR("root of (39)"), roots[k], Step::Kind::root,
                       makeMessage("physical", "", CS_TR("physical: given as the other root (θ alt)")));
            } else {
                r.root("tanθ", CS_TR("root of (39)"), roots[k], Step::Kind::rejectedRoot,
                       rejection(checked[k].check, in[s0]));
            }
        }
    }
    if (found == 0) {
        r.fail(makeMessage(code::noSolution, "s_ground",
                           CS_TR("No launch angle reconciles the flying distance %1 m with the throw distance %2 m for μ = %3 (eq. (39) has no admissible root)"),
                           {formatNumber(flying), formatNumber(in[sp]), formatNumber(in[mu])}));
        return;
    }
    r.set(s1, flying);
    auto fill = [&](const CheckedRoot& c, int thetaOut, int v0Out, int vc0Out) {
        r.set(thetaOut, degrees(std::atan(c.value)));
        r.set(v0Out, kmh(c.launch));
        r.set(vc0Out, kmh(bt::impactSpeed(c.launch, in[mc], in[mp], in[eta])));
    };
    const CheckedRoot& used = checked[physical[0]];
    fill(used, theta, v0, vc0);
    if (found > 1) {
        const CheckedRoot& other = checked[physical[1]];
        fill(other, theta_alt, v0_alt, vc0_alt);
        if (r.wantsWarnings()) {
            r.warn(makeMessage(code::applicability, "theta",
                               CS_TR("Eq. (39) has two physical roots (each gives back s0 + s1 and sP): the results use the flatter launch θ = %1°; the steeper one (θ = %2°) is given as the other root (θ alt, output theta_alt)"),
                               {shown(degrees(std::atan(used.value))), shown(degrees(std::atan(other.value)))}));
        }
    } else if (r.wantsWarnings()) {
        // Why there is no other root: the other root of (39), when there is one.
        const CheckedRoot* other = nullptr;
        for (int k = 0; k < count; ++k) {
            if (k != physical[0]) {
                other = &checked[k];
            }
        }
        for (const char* id : {"theta_alt", "v0_alt", "vc0_alt"}) {
            if (other == nullptr) {
                r.warn(makeMessage(code::undefinedOutput, id,
                                   CS_TR("%1 is undefined: eq. (39) has only one admissible root"), {id}));
            } else if (other->check.condition == bt::RootCheck::Condition::stopsAtLanding) {
                r.warn(makeMessage(code::undefinedOutput, id,
                                   CS_TR("%1 is undefined: the other root of eq. (39), tanθ = %2, is extraneous: the pedestrian would stop at landing (v_x+ = %3 km/h < 0, erratum B17)"),
                                   {id, shown(other->value, 4), shown(kmh(other->check.value))}));
            } else if (other->check.verdict == bt::RootCheck::Verdict::extraneous) {
                r.warn(makeMessage(code::undefinedOutput, id,
                                   CS_TR("%1 is undefined: the other root of eq. (39), tanθ = %2, is extraneous: it does not give back s0 + s1 and sP (erratum B17)"),
                                   {id, shown(other->value, 4)}));
            } else {
                r.warn(makeMessage(code::undefinedOutput, id,
                                   CS_TR("%1 is undefined: the other root of eq. (39), tanθ = %2, is outside the geometry of eqs. (36) and (21)"),
                                   {id, shown(other->value, 4)}));
            }
        }
    }
}

FormSpec spec() {
    return {
        .id = "throw-flight",
        .title = CS_TR("Reconstruction with known flying distance"),
        .titleZh = "已知飞行距离的碰撞车速再现",
        .shortTitle = "Known flying distance (Fig. 7)",
        .shortTitleZh = "已知飞行距离（图 7）",
        .reference = "Batista (2008) Fig. 7, eqs. (35)-(40)",
        .group = "batista",
        .formula = CS_TR("A tan²θ + B tanθ + C = 0 (39) from (s1 + p h)²(1 + μ tanθ)² = 4(p + μ)(s1 tanθ + h)(1 − p tanθ)(s_P − s0 − μh) (38, erratum B3); v_P0 = (s1 + p h)√{g(1 + tan²θ)/[2(s1 tanθ + h)(1 − p tanθ)√(1 + p²)]} (36)"),
        .inputs = {inMc(), inMp(), inEta(), inS0(), inH(true), inP(), inMu(), inSGround(), inSp(), inG()},
        .outputs = {withTex(out("s1", "s1", "m", CS_TR("flying distance")), "s_{1}"),
                    withTex(out("theta", "θ", "deg", CS_TR("launch angle (flatter physical root)")), "\\theta"),
                    withTex(out("v0", "v0", "km/h", CS_TR("launch speed of pedestrian")), "v_{P0}"),
                    withTex(out("vc0", "vc0", "km/h", CS_TR("initial speed of vehicle")), "v_{C0}"),
                    withTex(out("theta_alt", "θ alt", "deg", CS_TR("launch angle of the other physical root (none when that root is extraneous)")), "\\theta_{\\mathrm{alt}}"),
                    withTex(out("v0_alt", "v0 alt", "km/h", CS_TR("launch speed of pedestrian for the other root")), "v_{P0\\mathrm{alt}}"),
                    withTex(out("vc0_alt", "vc0 alt", "km/h", CS_TR("initial speed of vehicle for the other root")), "v_{C0\\mathrm{alt}}")},
        .notes = {CS_TR("A root tanθ of (39) is a solution only when s1·tanθ + h > 0, 1 − p·tanθ > 0, 1 + μ·tanθ > 0 and the pedestrian still slides at landing (v_x+ ≥ 0 in eq. (12)): its forward analysis (Fig. 2) then gives back s0 + s1 and sP. Eq. (38) squares v_x+, so a root with v_x+ < 0 is extraneous (erratum B17)."),
                  CS_TR("At Fig. 7's data the root tanθ = 0.2873 (θ = 16.03°) is used; the other root, tanθ = 3.396 (73.59°), is extraneous: thrown at that angle the pedestrian would stop at landing, 11.90 m from the first contact instead of 16 m.")},
        .errata = {"B3", "B15", "B17"},
        .evaluate = evaluate,
        .derive = deriveFlight,
        .mainInput = "s_ground",
        .mainOutput = "vc0",
    };
}
} // namespace flight

// ---- throw-flight-searle, Fig. 8 ---------------------------------------------

namespace flightSearle {
enum In { mc, mp, eta, s0, h, p, s_ground, sp, g };
enum Out { s1, mu_min, theta_min, v0_min, vc0_min, vc0_max, mu_horizontal, v0_max_horizontal,
           vc0_max_horizontal };

// A root μ of the quartic (45), with tanθ = μ and the launch speed (34); or
// of (43), with θ = 0 and the launch speed (30).
CheckedRoot checkRoot(double mu, bool horizontal, double flying, const double* in) {
    CheckedRoot c{mu, bt::checkFrictionRoot(mu, in[sp], in[s0], in[h], in[p]), 0};
    const double t = horizontal ? 0.0 : mu;
    if (c.check.physical()) {
        c.check = bt::checkFlightGeometry(t, flying, in[h], in[p], mu);
    }
    if (c.check.physical()) {
        c.launch = horizontal ? bt::searleMaxLaunchSpeed(in[sp], in[s0], in[h], in[p], mu, in[g])
                              : bt::searleMinLaunchSpeed(in[sp], in[s0], in[h], in[p], mu, in[g]);
        c.check = bt::checkForward(c.launch, t, flying, in[sp], in[s0], in[h], in[p], mu, in[g]);
    }
    return c;
}

// The roots of the quartic (at most 4) or of (43) (at most 2), each checked:
// all of them when they are listed, else up to the first physical one. No
// heap: the forms run this for every sample of a band or a Monte Carlo run.
struct CheckedRoots {
    std::array<CheckedRoot, 4> roots;
    std::size_t count = 0;
    int first = -1;  // the index of the smallest physical root, or −1
};

template <typename Roots>
CheckedRoots checkRoots(const Roots& roots, bool horizontal, double flying, const double* in, bool all) {
    CheckedRoots c;
    for (double root : roots) {
        if (c.count == c.roots.size()) {
            break;
        }
        c.roots[c.count] = checkRoot(root, horizontal, flying, in);
        if (c.first < 0 && c.roots[c.count].check.physical()) {
            c.first = static_cast<int>(c.count);
            if (!all) {
                ++c.count;
                break;
            }
        }
        ++c.count;
    }
    return c;
}

void listRoots(const CheckedRoots& checked, const char* symbol, const char* name, const char* otherPhysical, double s0,
               EvalResult& r) {
    for (std::size_t k = 0; k < checked.count; ++k) {
        const CheckedRoot& c = checked.roots[k];
        if (static_cast<int>(k) == checked.first) {
            r.root(symbol, name, c.value, Step::Kind::usedRoot, usedStatus());
        } else if (c.check.physical()) {
            r.root(symbol, name, c.value, Step::Kind::root, makeMessage("physical", "", otherPhysical));
        } else {
            r.root(symbol, name, c.value, Step::Kind::rejectedRoot, rejection(c.check, s0));
        }
    }
}

void evaluate(const double* in, EvalResult& r, bool steps) {
    double flying = 0;
    if (!flyingDistance(in[s_ground], in[s0], in[sp], flying, r)) {
        return;
    }
    const auto quartic = bt::searleFlightQuartic(flying, in[sp], in[s0], in[h], in[p]);
    const CheckedRoots quarticRoots = checkRoots(realPolynomialRoots(quartic), false, flying, in, steps);
    if (steps) {
        const char* names[5] = {CS_TR("quartic coefficient a0, eq. (45)"), CS_TR("quartic coefficient a1, eq. (45)"),
                                CS_TR("quartic coefficient a2, eq. (45)"), CS_TR("quartic coefficient a3, eq. (45)"),
                                CS_TR("quartic coefficient a4, eq. (45)")};
        for (std::size_t i = 0; i < 5; ++i) {
            r.step("a" + std::to_string(i), names[i], quartic[i], "m²");
        }
        listRoots(quarticRoots, "μ", CS_TR("real root of the quartic (45)"),
                  CS_TR("physical, not used: μ_min is the smallest physical root"), in[s0], r);
    }
    // (43) only when it is listed or the results need it.
    const CheckedRoots horizontalRoots =
        steps || quarticRoots.first >= 0
            ? checkRoots(bt::horizontalLaunchFriction(flying, in[sp], in[s0], in[h], in[p]), true, flying, in, steps)
            : CheckedRoots{};
    if (steps) {
        listRoots(horizontalRoots, "μ (θ = 0)", CS_TR("root of (43), horizontal launch"),
                  CS_TR("physical, not used: the results take the smaller physical root"), in[s0], r);
    }
    const int first = quarticRoots.first;
    const int horizontal = horizontalRoots.first;
    if (first < 0) {
        r.fail(makeMessage(code::noSolution, "s_ground",
                           CS_TR("The quartic (45) has no physical root for s_ground = %1 m and sp = %2 m: no positive friction coefficient gives them back through the forward analysis of Fig. 2"),
                           {formatNumber(in[s_ground]), formatNumber(in[sp])}));
        return;
    }
    const CheckedRoot& used = quarticRoots.roots[static_cast<std::size_t>(first)];
    const double mu = used.value;
    const double vmin = used.launch;
    const double vmax = bt::searleMaxLaunchSpeed(in[sp], in[s0], in[h], in[p], mu, in[g]);
    r.set(s1, flying);
    r.set(mu_min, mu);
    r.set(theta_min, degrees(std::atan(mu)));
    r.set(v0_min, kmh(vmin));
    r.set(vc0_min, kmh(bt::impactSpeed(vmin, in[mc], in[mp], in[eta])));
    r.set(vc0_max, kmh(bt::impactSpeed(vmax, in[mc], in[mp], in[eta])));

    if (horizontal >= 0) {
        const CheckedRoot& c = horizontalRoots.roots[static_cast<std::size_t>(horizontal)];
        r.set(mu_horizontal, c.value);
        r.set(v0_max_horizontal, kmh(c.launch));
        r.set(vc0_max_horizontal, kmh(bt::impactSpeed(c.launch, in[mc], in[mp], in[eta])));
        if (c.value >= 1.0 && r.wantsWarnings()) {
            r.warn(makeMessage(code::applicability, "mu_horizontal",
                               CS_TR("Eq. (43) gives μ = %1 ≥ 1, an unrealistic friction coefficient: the paper recommends its maximum only when μ < 1"),
                               {formatNumber(std::round(c.value * 1000) / 1000)}));
        }
    } else if (r.wantsWarnings()) {
        for (const char* id : {"mu_horizontal", "v0_max_horizontal", "vc0_max_horizontal"}) {
            r.warn(makeMessage(code::undefinedOutput, id,
                               CS_TR("%1 is undefined: eq. (43) has no physical root for these inputs (a positive μ that gives back s0 + s1 and sP with θ = 0)"), {id}));
        }
    }
}

FormSpec spec() {
    return {
        .id = "throw-flight-searle",
        .title = CS_TR("Reconstruction with known flying distance (Searle method)"),
        .titleZh = "已知飞行距离的碰撞车速再现（Searle 法）",
        .shortTitle = "Flying distance, Searle (Fig. 8)",
        .shortTitleZh = "Searle 飞距（图 8）",
        .reference = "Batista (2008) Fig. 8, eqs. (41)-(46)",
        .group = "batista",
        .formula = CS_TR("μ_min: smallest positive root of a0μ⁴ + a1μ³ + a2μ² + a3μ + a4 = 0, eq. (38) with tanθ = μ (errata B3, B5); v_C0 min from (34) and v_C0 max from (30) with μ_min; μ at θ = 0 from (43)"),
        .inputs = {inMc(), inMp(), inEta(), inS0(), inH(true), inP(), inSGround(), inSp(), inG()},
        .outputs = {withTex(out("s1", "s1", "m", CS_TR("flying distance")), "s_{1}"),
                    withTex(out("mu_min", "μ", "", CS_TR("coefficient of friction over sliding distance (quartic root)")), "\\mu_{\\mathrm{min}}"),
                    withTex(out("theta_min", "θ", "deg", CS_TR("launch angle, tanθ = μ")), "\\theta_{\\mathrm{min}}"),
                    withTex(out("v0_min", "v0 min", "km/h", CS_TR("launch speed of pedestrian, minimum (34)")), "v_{P0\\mathrm{min}}"),
                    withTex(out("vc0_min", "vc0 min", "km/h", CS_TR("initial speed of vehicle, minimum")), "v_{C0\\mathrm{min}}"),
                    withTex(out("vc0_max", "vc0 max", "km/h", CS_TR("initial speed of vehicle, maximum (30) with the quartic's μ")), "v_{C0\\mathrm{max}}"),
                    withTex(out("mu_horizontal", "μ (θ = 0)", "", CS_TR("coefficient of friction for a horizontal launch, eq. (43)")), "\\mu^{\\theta = 0}"),
                    withTex(out("v0_max_horizontal", "v0 max (θ = 0)", "km/h", CS_TR("launch speed of pedestrian, horizontal launch")), "v_{P0\\mathrm{max}}^{\\theta = 0}"),
                    withTex(out("vc0_max_horizontal", "vc0 max (θ = 0)", "km/h", CS_TR("initial speed of vehicle, horizontal launch")), "v_{C0\\mathrm{max}}^{\\theta = 0}")},
        .notes = {CS_TR("The quartic is solved for all its real roots; μ_min is the smallest positive root that is a solution, as the paper's Newton iteration from 0.5 finds for Fig. 8 (roots −2.1725, −0.6802, 0.4278, 1.5602)."),
                  CS_TR("A root μ of the quartic (with tanθ = μ) or of (43) (with θ = 0) is a solution only when its forward analysis (Fig. 2) gives back s0 + s1 and sP: the pedestrian must still slide at landing (v_x+ ≥ 0 in eq. (12)), since (38) squares v_x+ (erratum B17). At Fig. 8's data the larger root of (43), μ = 11.93, is extraneous."),
                  CS_TR("“θ = μ” in §3.3 of the paper means tanθ = μ.")},
        .errata = {"B3", "B4", "B5", "B14", "B15", "B17"},
        .evaluate = evaluate,
        .derive = deriveFlightSearle,
        .mainInput = "sp",
        .mainOutput = "vc0_min",
        .opinionOutputs = {"vc0_min", "vc0_max"},  // the bounds of Fig. 8
    };
}
} // namespace flightSearle

} // namespace

std::vector<FormSpec> flightForms() {
    return {flight::spec(), flightSearle::spec()};
}

} // namespace crashspeed::batistaSheets
