// Batista (2008) Figs. 2, 3, 6: the throw analysis, the reconstructions from the throw distance.
#include "batista.h"
#include "forms_batista_common.h"
#include "forms_batista_derivation.h"
#include "message.h"
#include "tr.h"
#include "units.h"

#include <algorithm>
#include <cmath>

namespace crashspeed::batistaSheets {
namespace {

using units::degrees;
using units::kmh;
using units::radians;
namespace bt = batista;

// ---- throw-analysis, Fig. 2 ----------------------------------------------

namespace analysis {
enum In { mc, mp, vc0, eta, t0, s0, h, theta, p, mu, g };
enum Out { v0, t1, s1, t_ground, s_ground, vx, vy, vxp, t2, s2, tp, sp };

void evaluate(const double* in, EvalResult& r, bool steps) {
    if (!checkCanStop(in[p], in[mu], r)) {
        return;
    }
    const double uc0 = in[vc0] / (1.0 + in[mp] / in[mc]);  // eq. (3)
    const double launch = bt::launchSpeed(in[vc0], in[mc], in[mp], in[eta]);
    // θ reaches the form in degrees (InputSpec::toEvaluation); the model's functions take radians.
    const auto ph = bt::throwPhases(launch, radians(in[theta]), in[t0], in[s0], in[h], in[p], in[mu], in[g]);
    r.set(v0, kmh(launch));
    r.set(t1, ph.t1);
    r.set(s1, ph.s1);
    r.set(t_ground, in[t0] + ph.t1);
    r.set(s_ground, in[s0] + ph.s1);
    r.set(vx, kmh(ph.vx));
    r.set(vy, kmh(ph.vy));
    r.set(vxp, kmh(std::max(ph.vxp, 0.0)));
    r.set(t2, ph.t2);
    r.set(s2, ph.s2);
    r.set(tp, ph.tp);
    r.set(sp, ph.sp);
    warnIfStopsAtLanding(ph, r);
    if (ph.s1 < 0) {
        r.warn(makeMessage(code::applicability, "s1",
                           CS_TR("The flying distance is negative: the pedestrian lands behind the launch point")));
    }
    if (steps) {
        r.step("u_C0", CS_TR("common post-impact speed, eq. (3)"), kmh(uc0), "km/h");
        r.step("v_P0", CS_TR("pedestrian launch speed, eq. (4)"), kmh(launch), "km/h");
        r.step("t1", CS_TR("flying time, eq. (9)"), ph.t1, "s");
        r.step("s1", CS_TR("flying distance, eq. (10) with erratum B1"), ph.s1, "m");
        r.step("vx", CS_TR("horizontal velocity at ground impact, eq. (7)"), kmh(ph.vx), "km/h");
        r.step("vy", CS_TR("vertical velocity at ground impact, eq. (7)"), kmh(ph.vy), "km/h");
        r.step("v_x+", CS_TR("horizontal velocity after ground impact, eq. (12)"), kmh(ph.vxp), "km/h");
        r.step("t2", CS_TR("sliding time, eq. (17)"), ph.t2, "s");
        r.step("s2", CS_TR("sliding distance, eq. (18)"), ph.s2, "m");
        r.step("t_P", CS_TR("total throw time, eq. (2)"), ph.tp, "s");
        r.step("s_P", CS_TR("total throw distance, eq. (1)"), ph.sp, "m");
    }
}

FormSpec spec() {
    return {
        .id = "throw-analysis",
        .title = CS_TR("Analysis of pedestrian throw distance"),
        .titleZh = "行人抛距分析",
        .shortTitle = "Throw distance analysis (Fig. 2)",
        .shortTitleZh = "抛距分析（图 2）",
        .reference = "Batista (2008) Fig. 2, eqs. (3)-(20)",
        .group = "batista",
        .formula = CS_TR("v_P0 = η·v_C0/(1 + m_P/m_C); t1 = [v_P0 sinθ + √(v_P0² sin²θ + 2gh cosα)]/(g cosα); s1 = v_P0 cosθ·t1 − g sinα·t1²/2; v_x+ = v_x + μ v_y; s2 = (v_x+)²/[2g(sinα + μ cosα)]; s_P = s0 + s1 + s2"),
        .inputs = {inMc(), inMp(), inVc0(), inEta(), inT0(), inS0(), inH(), inTheta(), inP(), inMu(), inG()},
        .outputs = {withTex(out("v0", "v0", "km/h", CS_TR("launch speed of pedestrian")), "v_{P0}"),
                    withTex(out("t1", "t1", "s", CS_TR("flying time")), "t_{1}"),
                    withTex(out("s1", "s1", "m", CS_TR("flying distance")), "s_{1}"),
                    withTex(out("t_ground", "t0+t1", "s", CS_TR("impact time")), "t_{\\text{*}}"),
                    withTex(out("s_ground", "s0+s1", "m", CS_TR("impact distance")), "s_{\\text{*}}"),
                    withTex(out("vx", "vx", "km/h", CS_TR("horizontal velocity at impact with ground")), "v_{x}"),
                    withTex(out("vy", "vy", "km/h", CS_TR("vertical velocity at impact with ground (negative = downwards)")), "v_{y}"),
                    withTex(out("vxp", "vxp", "km/h", CS_TR("initial horizontal velocity after impact with ground")), "v_{x}^{+}"),
                    withTex(out("t2", "t2", "s", CS_TR("sliding time")), "t_{2}"),
                    withTex(out("s2", "s2", "m", CS_TR("sliding distance")), "s_{2}"),
                    withTex(out("tp", "tp", "s", CS_TR("total time")), "t_{P}"),
                    withTex(out("sp", "sp", "m", CS_TR("total distance")), "s_{P}")},
        .notes = {CS_TR("The pedestrian is a mass point launched from height h; air resistance is neglected; the impact with the ground is plastic with Coulomb friction (Batista 2008, §2.1)."),
                  CS_TR("Road grade p = tan α, positive uphill.")},
        .errata = {"B1", "B2", "B15"},
        .evaluate = evaluate,
        .derive = deriveAnalysis,
        .mainInput = "vc0",
        .opinionOutputs = {"sp"},  // the form answers how far the pedestrian is thrown
    };
}
} // namespace analysis

// ---- throw-reconstruction, Fig. 3 and Appendix A ----------------------------

namespace reconstruction {
enum In { mc, mp, eta, s0, h, theta, p, mu, sp, g, cov_h, cov_sp, cov_s0, cov_p, cov_theta, cov_mu };
enum Out { v0, vc0, vc0_min, vc0_max, cv, sens_h, sens_sp, sens_s0, sens_p, sens_theta, sens_mu };

void evaluate(const double* in, EvalResult& r, bool steps) {
    if (!checkCanStop(in[p], in[mu], r) || !checkThrowLongEnough(in[sp], in[s0], in[h], in[mu], r)) {
        return;
    }
    if (1.0 + in[mu] * units::tanDeg(in[theta]) <= 0) {
        r.fail(makeMessage(code::noSolution, "theta",
                           CS_TR("θ = %1° is too steep downwards: eq. (23) needs 1 + μ·tanθ > 0"),
                           {formatNumber(in[theta])}));
        return;
    }
    // θ reaches the form in degrees (InputSpec::toEvaluation); the model's functions take radians.
    const double angle = radians(in[theta]);
    const double launch = bt::launchSpeedForThrow(in[sp], in[s0], in[h], angle, in[p], in[mu], in[g]);
    const double impact = bt::impactSpeed(launch, in[mc], in[mp], in[eta]);
    const auto f = bt::sensitivities(in[sp], in[s0], in[h], angle, in[p], in[mu]);
    const bt::Sensitivities c{in[cov_h], in[cov_sp], in[cov_s0], in[cov_p], in[cov_theta], in[cov_mu]};
    const double variation = bt::coefficientOfVariation(f, c);
    r.set(v0, kmh(launch));
    r.set(vc0, kmh(impact));
    r.set(vc0_min, kmh(impact) * (1.0 - variation));
    r.set(vc0_max, kmh(impact) * (1.0 + variation));
    r.set(cv, variation);
    r.set(sens_h, f.h);
    r.set(sens_sp, f.sp);
    r.set(sens_s0, f.s0);
    r.set(sens_p, f.p);
    r.set(sens_theta, f.theta);
    r.set(sens_mu, f.mu);
    if (r.wantsWarnings()) {
        warnIfStopsAtLanding(bt::throwPhases(launch, angle, 0, in[s0], in[h], in[p], in[mu], in[g]), r);
    }
    if (variation >= 1.0) {
        r.warn(makeMessage(code::applicability, "cv",
                           CS_TR("The coefficient of variation is 1 or more: the lower bound vc0·(1 − c_v) is not meaningful")));
    }
    if (steps) {
        r.step("sP − s0 − μh", CS_TR("throw distance less contact and landing terms"), in[sp] - in[s0] - in[mu] * in[h], "m");
        r.step("v_P0", CS_TR("pedestrian launch speed, eq. (23)"), kmh(launch), "km/h");
        r.step("v_C0", CS_TR("vehicle impact speed, eq. (24)"), kmh(impact), "km/h");
        r.step("c_v", CS_TR("coefficient of variation, eq. (49) with erratum B8"), variation, "");
    }
}

FormSpec spec() {
    return {
        .id = "throw-reconstruction",
        .title = CS_TR("Reconstruction from the throw distance"),
        .titleZh = "由抛距再现碰撞车速",
        .shortTitle = "Throw reconstruction (Fig. 3)",
        .shortTitleZh = "由抛距再现（图 3）",
        .reference = "Batista (2008) Fig. 3, eqs. (21)-(24), Appendix A eqs. (49)-(55)",
        .group = "batista",
        .formula = CS_TR("v_P0 = √[2g(p + μ)(1 + tan²θ)(s_P − s0 − μh)/√(1 + p²)] / (1 + μ tanθ) (21, 23; erratum B16); v_C0 = (1 + m_P/m_C)·v_P0/η; c_v = √Σ(f_k c_k)²; v_C0 min/max = v_C0(1 ∓ c_v)"),
        .inputs = {inMc(), inMp(), inEta(), inS0(), inH(), inTheta(), inP(), inMu(), inSp(), inG(),
                   inCov("cov_h", "c_h", "c_{h}", CS_TR("coefficient of variation of h")),
                   inCov("cov_sp", "c_sp", "c_{s_{P}}", CS_TR("coefficient of variation of sp")),
                   inCov("cov_s0", "c_s0", "c_{s_{0}}", CS_TR("coefficient of variation of s0")),
                   inCov("cov_p", "c_p", "c_{p}", CS_TR("coefficient of variation of p")),
                   inCov("cov_theta", "c_θ", "c_{\\theta}", CS_TR("coefficient of variation of θ")),
                   inCov("cov_mu", "c_μ", "c_{\\mu}", CS_TR("coefficient of variation of μ"))},
        .outputs = {withTex(out("v0", "v0", "km/h", CS_TR("launch speed of pedestrian")), "v_{P0}"),
                    withTex(out("vc0", "vc0", "km/h", CS_TR("initial speed of vehicle")), "v_{C0}"),
                    withTex(out("vc0_min", "vc0 min", "km/h", CS_TR("initial speed of vehicle, lower bound vc0·(1 − c_v)")), "v_{C0\\mathrm{min}}"),
                    withTex(out("vc0_max", "vc0 max", "km/h", CS_TR("initial speed of vehicle, upper bound vc0·(1 + c_v)")), "v_{C0\\mathrm{max}}"),
                    withTex(out("cv", "c_v", "", CS_TR("coefficient of variation of the result, eq. (49)"), kSensitivity), "c_{v}"),
                    withTex(out("sens_h", "f_h", "", CS_TR("sensitivity to h, eq. (50)"), kSensitivity), "f_{h}"),
                    withTex(out("sens_sp", "f_sp", "", CS_TR("sensitivity to sp, eq. (51)"), kSensitivity), "f_{s_{P}}"),
                    withTex(out("sens_s0", "f_s0", "", CS_TR("sensitivity to s0, eq. (52)"), kSensitivity), "f_{s_{0}}"),
                    withTex(out("sens_p", "f_p", "", CS_TR("sensitivity to p, eq. (53)"), kSensitivity), "f_{p}"),
                    withTex(out("sens_theta", "f_θ", "", CS_TR("sensitivity to θ, eq. (54)"), kSensitivity), "f_{\\theta}"),
                    withTex(out("sens_mu", "f_μ", "", CS_TR("sensitivity to μ, eq. (55) corrected (erratum B6)"), kSensitivity), "f_{\\mu}")},
        .notes = {CS_TR("For p = 0 and s0 = 0, eq. (23) is the Searle formula."),
                  CS_TR("The sensitivity coefficients are relative: f_k = (ξ_k / v_P0)·∂v_P0/∂ξ_k; they hold for v_C0 as well, which is proportional to v_P0.")},
        .errata = {"B6", "B7", "B8", "B15", "B16"},
        .evaluate = evaluate,
        .derive = deriveReconstruction,
        .mainInput = "sp",
        .mainOutput = "vc0",
    };
}
} // namespace reconstruction

// ---- throw-searle, Fig. 6 ---------------------------------------------------

namespace searle {
enum In { mc, mp, eta, s0, h, p, mu, sp, g };
enum Out { theta_min, theta_crit, v0_min, vc0_min, v0_max, vc0_max };

void evaluate(const double* in, EvalResult& r, bool steps) {
    if (!checkCanStop(in[p], in[mu], r) || !checkThrowLongEnough(in[sp], in[s0], in[h], in[mu], r)) {
        return;
    }
    const double vmin = bt::searleMinLaunchSpeed(in[sp], in[s0], in[h], in[p], in[mu], in[g]);
    const double vmax = bt::searleMaxLaunchSpeed(in[sp], in[s0], in[h], in[p], in[mu], in[g]);
    r.set(theta_min, degrees(std::atan(in[mu])));  // eq. (32)
    if (const auto critical = bt::criticalAngle(in[mu])) {
        r.set(theta_crit, degrees(*critical));
    } else {
        r.warn(makeMessage(code::undefinedOutput, "theta_crit",
                           CS_TR("θ* is undefined for μ ≥ 1 (eq. (29)): u_θ < 1 for every angle, and the maximum is at θ = 0")));
    }
    r.set(v0_min, kmh(vmin));
    r.set(vc0_min, kmh(bt::impactSpeed(vmin, in[mc], in[mp], in[eta])));
    r.set(v0_max, kmh(vmax));
    r.set(vc0_max, kmh(bt::impactSpeed(vmax, in[mc], in[mp], in[eta])));
    if (in[mu] < 1.0) {
        r.warn(makeMessage(code::bound, "",
                           CS_TR("The maximum holds for launch angles up to θ* (eq. (30)); steeper launches could need up to 1/μ times more (eq. (31))")));
    }
    if (steps) {
        r.step("tanθ = μ", CS_TR("launch angle of the minimum, eq. (32)"), degrees(std::atan(in[mu])), "deg");
        r.step("u_θ min", CS_TR("minimal angle factor, eq. (33)"), 1.0 / std::sqrt(1.0 + in[mu] * in[mu]), "");
        r.step("u_α", CS_TR("grade factor, eq. (26)"), bt::gradeFactor(in[mu], in[p]), "");
    }
}

FormSpec spec() {
    return {
        .id = "throw-searle",
        .title = CS_TR("Reconstruction from the throw distance (Searle method)"),
        .titleZh = "由抛距再现碰撞车速（Searle 法）",
        .shortTitle = "Searle bounds (Fig. 6)",
        .shortTitleZh = "Searle 界限（图 6）",
        .reference = "Batista (2008) Fig. 6, eqs. (29)-(34)",
        .group = "batista",
        .formula = CS_TR("v_P0 min = √[2g(μ + p)(s_P − s0 − μh) / ((1 + μ²)√(1 + p²))] (34); v_P0 max = √[2g(μ + p)(s_P − s0 − μh)/√(1 + p²)] (30); θ* = arctan[2μ/(1 − μ²)] (29)"),
        .inputs = {inMc(), inMp(), inEta(), inS0(), inH(), inP(), inMu(), inSp(), inG()},
        .outputs = {withTex(out("theta_min", "θ", "deg", CS_TR("angle of launch of the minimum, tanθ = μ")), "\\theta_{\\mathrm{min}}"),
                    withTex(out("theta_crit", "θ*", "deg", CS_TR("critical launch angle")), "\\theta_{\\text{*}}"),
                    withTex(out("v0_min", "v0 min", "km/h", CS_TR("launch speed of pedestrian, minimum")), "v_{P0\\mathrm{min}}"),
                    withTex(out("vc0_min", "vc0 min", "km/h", CS_TR("initial speed of vehicle, minimum")), "v_{C0\\mathrm{min}}"),
                    withTex(out("v0_max", "v0 max", "km/h", CS_TR("launch speed of pedestrian, maximum")), "v_{P0\\mathrm{max}}"),
                    withTex(out("vc0_max", "vc0 max", "km/h", CS_TR("initial speed of vehicle, maximum")), "v_{C0\\mathrm{max}}")},
        .notes = {CS_TR("The Searle method brackets the launch speed over the unknown launch angle: the minimum at tanθ = μ, the maximum at θ = 0 (or θ = θ*).")},
        .errata = {"B15"},
        .evaluate = evaluate,
        .derive = deriveSearle,
        .mainInput = "sp",
        .mainOutput = "vc0_min",
        .opinionOutputs = {"vc0_min", "vc0_max"},  // the Searle bounds, eqs. (33)-(34)
    };
}
} // namespace searle

} // namespace

std::vector<FormSpec> throwForms() {
    return {analysis::spec(), reconstruction::spec(), searle::spec()};
}

} // namespace crashspeed::batistaSheets
