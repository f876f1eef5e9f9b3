// GB/T 33195-2016 5.2 (kinematics and braking): the speed before braking from
// up to three braked segments (gbt-braking), and the time and distance from a
// speed to a lower one after a reaction time (gbt-time-distance).
// INTERFACE.md "GB/T 33195-2016, 5.2". The relations are those of 5.2.1
// (v = v0 + at, s′ = v0·t + at²/2, v² − v0² = 2as′) with the braking
// deceleration of 5.2.2 (a = φgk) plus the grade i of Table A.1 row 13
// (uphill positive): a = g·(φk + i/100).
#include "forms_gbt_common.h"
#include "message.h"
#include "registry.h"
#include "tr.h"

#include <array>
#include <cmath>
#include <string>

namespace crashspeed {
namespace {

using namespace tableA1;

const std::string kClause521 = "GB/T 33195-2016 5.2.1";
const std::string kClause522 = "GB/T 33195-2016 5.2.2";
const std::string kGradeSource = "GB/T 33195-2016 5.2.2, Table A.1 row 13";  // the grade's sign rule
constexpr double kKmh = 3.6;

InputSpec withSource(InputSpec spec, const std::string& source, const char* section = kInput) {
    spec.source = source;
    spec.section = section;
    return spec;
}

InputSpec inSpeed(const char* id, const char* symbol, const char* tex, const char* name,
                  const char* description, double value) {
    return {.id = id, .symbol = symbol, .tex = tex, .unit = "km/h", .name = name,
            .description = description, .defaultValue = value, .min = 0, .max = 300,
            .section = kInput, .source = kClause521};
}

InputSpec inGrade() {
    return {.id = "i", .symbol = "i", .unit = "%", .name = CS_TR("road grade"),
            .description = CS_TR("road grade in percent: positive uphill, negative downhill (7.5.6; the sign rule of Table A.1 row 13)"),
            .defaultValue = 0, .min = -30, .max = 30, .section = kInput, .source = kGradeSource};
}

InputSpec inGravity() {
    InputSpec spec = inG(13);
    spec.source = kClause522;
    return spec;
}

// A number for the messages of a deceleration ≤ 0, rounded to 4 places
// without a "-0" (φk + i/100 may be a rounding error below 0).
std::string roundedSum(double value) {
    return formatNumber(std::round(value * 1e4) / 1e4 + 0.0);
}

// The grade in percent as entered (the form receives it as a fraction).
std::string gradeText(double gradeFraction) {
    return rounded(gradeFraction * 100.0, 9);
}

// ---- gbt-braking: speed before braking over up to three segments -------------------------

namespace braking {
enum In { v_end, phi1, k1, s1, phi2, k2, s2, phi3, k3, s3, i, g };
enum Out { v0, v1_end, v2_end, t };
constexpr int kSegments = 3;

struct Segment {
    double phi, k, s;
};
Segment segment(const double* in, int j) {  // j = 0, 1, 2: segment j + 1
    return {in[phi1 + 3 * j], in[k1 + 3 * j], in[s1 + 3 * j]};
}

const char* const kNoDeceleration =
    CS_TR("Segment %1: φ%1·k%1 + i/100 = %2 × %3 + (%4)/100 = %5 ≤ 0, so the vehicle does not decelerate on this downhill grade (a%1 = g·(φ%1·k%1 + i/100) ≤ 0); on a braked segment (s%1 > 0) φ%1·k%1 + i/100 must be > 0");

void evaluate(const double* in, EvalResult& res, bool steps) {
    std::array<double, kSegments> deceleration{};
    for (int j = 0; j < kSegments; ++j) {
        const Segment seg = segment(in, j);
        deceleration[j] = in[g] * (seg.phi * seg.k + in[i]);  // 5.2.2 with the grade
        if (seg.s > 0 && !(deceleration[j] > 0)) {
            res.fail(makeMessage(code::noSolution, "i", kNoDeceleration,
                                 {std::to_string(j + 1), formatNumber(seg.phi), formatNumber(seg.k),
                                  gradeText(in[i]), roundedSum(seg.phi * seg.k + in[i])}));
            return;
        }
    }
    // From the end of braking back to its start: v_start² = v_end² + 2·a·s (5.2.1).
    std::array<double, kSegments> endSpeed{};
    std::array<double, kSegments> time{};
    double speed = in[v_end];
    for (int j = kSegments - 1; j >= 0; --j) {
        endSpeed[j] = speed;
        const double s = segment(in, j).s;
        if (s > 0) {
            const double start = std::sqrt(speed * speed + 2.0 * deceleration[j] * s);
            time[j] = (start - speed) / deceleration[j];  // 5.2.1: v = v0 + at
            speed = start;
        }
    }
    res.set(v0, speed * kKmh);
    res.set(v1_end, endSpeed[0] * kKmh);
    res.set(v2_end, endSpeed[1] * kKmh);
    res.set(t, time[0] + time[1] + time[2]);
    if (steps) {
        static const std::array<const char*, kSegments> symbols = {"a₁", "a₂", "a₃"};
        static const std::array<const char*, kSegments> times = {"t₁", "t₂", "t₃"};
        for (int j = 0; j < kSegments; ++j) {
            const bool braked = segment(in, j).s > 0;
            res.step(symbols[j], braked ? CS_TR("deceleration on the segment, g·(φk + i/100)")
                                        : CS_TR("deceleration the segment would have; not used: its length is 0"),
                     deceleration[j], "m/s²");
            if (braked) {
                res.step(times[j], CS_TR("braking time on the segment"), time[j], "s");
            }
        }
    }
}

// The same calculation as evaluate, as cells (derivation.h), in km/h from
// the end of braking back to its start: the speed at the start of segment j
// is that at the end of segment j − 1 (v0 for segment 1). A segment of
// length 0 is not braked: it has no cells, and the speed does not change.
void derive(DerivationBuilder& d) {
    using namespace expr;
    static const std::array<const char*, kSegments> ids = {"1", "2", "3"};
    static const std::array<const char*, kSegments> startOutputs = {"v0", "v1_end", "v2_end"};
    const Expr grade = d.fraction("i", kGradeSource);
    Expr speed = ref("v_end");  // km/h at the end of the segment in hand
    std::array<Expr, kSegments> time;
    std::array<bool, kSegments> braked{};
    for (int j = kSegments - 1; j >= 0; --j) {
        const std::string n = ids[j];
        braked[j] = d.input("s" + n) > 0;
        if (!braked[j]) {
            speed = d.output(startOutputs[j], kClause521 + ", s" + n + " = 0", speed);
            continue;
        }
        const Expr a = d.cell("a" + n, "a_{" + n + "}", "m/s²", CS_TR("deceleration on the segment, g·(φk + i/100)"),
                              kGradeSource, ref("g") * (ref("phi" + n) * ref("k" + n) + grade));
        // v² − v0² = 2as′ with the speeds in m/s.
        const Expr start = d.output(startOutputs[j], kClause521, 3.6 * sqrt(pow(speed / 3.6, 2) + 2 * a * ref("s" + n)));
        time[j] = d.cell("t" + n, "t_{" + n + "}", "s", CS_TR("braking time on the segment, from v = v0 + at"),
                         kClause521, (start - speed) / (3.6 * a));
        speed = start;
    }
    Expr total = time[0];  // segment 1 is braked: s1 > 0
    for (int j = 1; j < kSegments; ++j) {
        if (braked[j]) {
            total = total + time[j];
        }
    }
    d.output("t", kClause521, total);
}

// The panel's sections, one a segment.
const char* const segment1 = CS_TR("SEGMENT 1 (where braking starts)");
const char* const segment2 = CS_TR("SEGMENT 2 (unused while s2 = 0)");
const char* const segment3 = CS_TR("SEGMENT 3 (last; unused while s3 = 0)");

// Segment 1 must be braked (s1 > 0): it is where braking starts.
InputSpec firstLength(const char* description) {
    InputSpec spec = withSource(inDistance("s1", "s1", CS_TR("length of segment 1"), description, 20, 300, 13), kClause521, segment1);
    spec.minOpen = true;
    return spec;
}

FormSpec spec() {
    const char* const lengthText = CS_TR("length of the braked segment, from the tyre marks (7.5.3); 0: the segment is not used");
    return {
        .id = "gbt-braking",
        .title = CS_TR("Speed before braking over up to three braked segments"),
        .titleZh = "依据制动痕迹分段计算制动前车速",
        .shortTitle = "Speed before braking (5.2)",
        .shortTitleZh = "制动前车速（5.2）",
        .reference = "GB/T 33195-2016 5.2.1, 5.2.2",
        .group = "gbt",
        .formula = CS_TR("v0 = 3.6·√((v_end/3.6)² + 2·Σ aj·sj), aj = g·(φj·kj + i/100)"),
        .inputs = {inSpeed("v_end", "v_e", "v_{e}", CS_TR("speed at the end of braking"),
                           CS_TR("speed at the end of the last braked segment: 0 when the vehicle stopped, else e.g. the speed at the instant of the accident"), 0),
                   withSource(inPhi("phi1", "φ1", CS_TR("sliding adhesion coefficient, segment 1"), 0.7, 13), kClause522, segment1),
                   withSource(inK("k1", "k1", CS_TR("adhesion coefficient correction factor, segment 1"), 13), kClause522, segment1),
                   firstLength(CS_TR("length of segment 1, where braking starts, from the tyre marks (7.5.3); must be > 0")),
                   withSource(inPhi("phi2", "φ2", CS_TR("sliding adhesion coefficient, segment 2"), 0.7, 13), kClause522, segment2),
                   withSource(inK("k2", "k2", CS_TR("adhesion coefficient correction factor, segment 2"), 13), kClause522, segment2),
                   withSource(inDistance("s2", "s2", CS_TR("length of segment 2"), lengthText, 0, 300, 13), kClause521, segment2),
                   withSource(inPhi("phi3", "φ3", CS_TR("sliding adhesion coefficient, segment 3"), 0.7, 13), kClause522, segment3),
                   withSource(inK("k3", "k3", CS_TR("adhesion coefficient correction factor, segment 3"), 13), kClause522, segment3),
                   withSource(inDistance("s3", "s3", CS_TR("length of segment 3"), lengthText, 0, 300, 13), kClause521, segment3),
                   inGrade(),
                   inGravity()},
        .outputs = {out("v0", "v0", "km/h", CS_TR("speed at the start of braking")),
                    out("v1_end", "v1", "km/h", CS_TR("speed at the end of segment 1")),
                    out("v2_end", "v2", "km/h", CS_TR("speed at the end of segment 2")),
                    out("t", "t", "s", CS_TR("braking time"))},
        .notes = {CS_TR("Segment 1 is where braking starts, segment 3 the last before the speed v_end; each segment j decelerates at aj = g·(φj·kj + i/100) (5.2.2 with the grade) over its length sj, and v² − v0² = 2as′ (5.2.1) gives the speed at its start."),
                  CS_TR("A segment of length 0 is not braked: its φ and k are not used (segments 2 and 3 have length 0 by default). The speed at the end of segment 2 is then v_end when segment 3 is not used."),
                  CS_TR("i is the road grade: “+” uphill, “−” downhill (as in Table A.1 row 13); it is entered in percent and used as a fraction. On a braked segment φk + i/100 must be > 0."),
                  CS_TR("The braking time is Σ (v_start − v_end)j / aj, from v = v0 + at on each segment (5.2.1).")},
        .errata = {},
        .evaluate = evaluate,
        .derive = derive,
        .mainInput = "s1",
    };
}
} // namespace braking

// ---- gbt-time-distance: reaction, braking and stopping time and distance -----------------

namespace timeDistance {
enum In { v0, v, phi, k, i, t_r, g };
enum Out { a, t_b, s_b, s_r, t, s };

const char* const kNoDeceleration =
    CS_TR("φ·k + i/100 = %1 × %2 + (%3)/100 = %4 ≤ 0, so the vehicle does not decelerate on this downhill grade (a = g·(φ·k + i/100) ≤ 0); to brake from v0 to v < v0, φ·k + i/100 must be > 0");

void evaluate(const double* in, EvalResult& res, bool /*steps*/) {
    if (in[v] > in[v0]) {
        res.fail(makeMessage(code::outOfRange, "v",
                             CS_TR("v = %1 km/h exceeds v0 = %2 km/h: braking only slows the vehicle; v must be ≤ v0 (0 for a stop)"),
                             {rounded(in[v] * kKmh, 9), rounded(in[v0] * kKmh, 9)}));
        return;
    }
    const double adhesionAndGrade = in[phi] * in[k] + in[i];
    const double deceleration = in[g] * adhesionAndGrade;  // 5.2.2 with the grade
    const bool braking = in[v] < in[v0];
    if (braking && !(deceleration > 0)) {
        res.fail(makeMessage(code::noSolution, "i", kNoDeceleration,
                             {formatNumber(in[phi]), formatNumber(in[k]), gradeText(in[i]), roundedSum(adhesionAndGrade)}));
        return;
    }
    // 5.2.1: v = v0 − a·t_b and v² − v0² = −2a·s_b for a deceleration a > 0.
    const double brakingTime = braking ? (in[v0] - in[v]) / deceleration : 0.0;
    const double brakingDistance = braking ? (in[v0] * in[v0] - in[v] * in[v]) / (2.0 * deceleration) : 0.0;
    const double reactionDistance = in[v0] * in[t_r];  // constant speed during the reaction time
    res.set(a, deceleration);
    res.set(t_b, brakingTime);
    res.set(s_b, brakingDistance);
    res.set(s_r, reactionDistance);
    res.set(t, in[t_r] + brakingTime);
    res.set(s, reactionDistance + brakingDistance);
    if (!braking && !(deceleration > 0)) {
        res.warn(makeMessage(code::applicability, "i",
                             CS_TR("a = %1 m/s² ≤ 0: on this downhill grade the vehicle could not brake at all; the results hold only because v = v0 asks for no braking"),
                             {roundedSum(deceleration)}));
    }
}

// The same calculation as evaluate, as cells (derivation.h).
void derive(DerivationBuilder& d) {
    using namespace expr;
    const Expr grade = d.fraction("i", kGradeSource);
    const Expr deceleration = d.output("a", kGradeSource, ref("g") * (ref("phi") * ref("k") + grade));
    const Expr u0 = d.cell("v0_ms", "v_{0}", "m/s", CS_TR("speed before braking in m/s"), kClause521, ref("v0") / 3.6);
    const Expr u = d.cell("v_ms", "v", "m/s", CS_TR("speed after braking in m/s"), kClause521, ref("v") / 3.6);
    const bool braking = d.input("v") < d.input("v0");
    const std::string noBraking = kClause521 + ", v = v0";  // nothing braked
    const Expr tb = d.output("t_b", braking ? kClause521 : noBraking, braking ? (u0 - u) / deceleration : num(0));
    const Expr sb = d.output("s_b", braking ? kClause521 : noBraking,
                             braking ? (pow(u0, 2) - pow(u, 2)) / (2 * deceleration) : num(0));
    const Expr sr = d.output("s_r", kClause521, u0 * ref("t_r"));  // constant speed v0 during t_r
    d.output("t", kClause521, ref("t_r") + tb);
    d.output("s", kClause521, sr + sb);
}

FormSpec spec() {
    return {
        .id = "gbt-time-distance",
        .title = CS_TR("Reaction, braking and stopping: time and distance"),
        .titleZh = "反应、制动与停车的时间和距离",
        .shortTitle = "Stopping distance (5.2)",
        .shortTitleZh = "停车距离（5.2）",
        .reference = "GB/T 33195-2016 5.2.1, 5.2.2",
        .group = "gbt",
        .formula = CS_TR("a = g·(φk + i/100), t_b = (v0 − v)/a, s_b = (v0² − v²)/(2a), s_r = v0·t_r, s = s_r + s_b"),
        .inputs = {inSpeed("v0", "v0", "v_{0}", CS_TR("speed before braking"),
                           CS_TR("speed at the onset of the reaction, e.g. the speed limit or the speed at the start of braking"), 60),
                   inSpeed("v", "v", "v", CS_TR("speed after braking"),
                           CS_TR("speed at the end of braking: 0 for a stop; must be ≤ v0"), 0),
                   withSource(inPhi("phi", "φ", CS_TR("sliding adhesion coefficient"), 0.7, 13), kClause522),
                   withSource(inK("k", "k", CS_TR("adhesion coefficient correction factor"), 13), kClause522),
                   inGrade(),
                   {.id = "t_r", .symbol = "t_r", .unit = "s", .name = CS_TR("reaction time"),
                    .description = CS_TR("time from the perception of the danger to the onset of braking, travelled at the constant speed v0"),
                    .defaultValue = 1, .min = 0, .max = 10, .section = kInput, .source = kClause521},
                   inGravity()},
        .outputs = {out("a", "a", "m/s²", CS_TR("deceleration")),
                    out("t_b", "t_b", "s", CS_TR("braking time")),
                    out("s_b", "s_b", "m", CS_TR("braking distance")),
                    out("s_r", "s_r", "m", CS_TR("reaction distance")),
                    out("t", "t", "s", CS_TR("total time (reaction and braking)")),
                    out("s", "s", "m", CS_TR("stopping distance (reaction and braking)"))},
        .notes = {CS_TR("First the reaction time t_r at the constant speed v0 (s_r = v0·t_r), then braking at the deceleration a = g·(φk + i/100) (5.2.2 with the grade) from v0 to v: t_b = (v0 − v)/a and s_b = (v0² − v²)/(2a) (5.2.1 with a taken as a deceleration, a > 0)."),
                  CS_TR("With v = 0 (a stop), s is the stopping distance from v0, e.g. at the speed limit, to compare with the distance to the point of impact."),
                  CS_TR("i is the road grade: “+” uphill, “−” downhill (as in Table A.1 row 13); it is entered in percent and used as a fraction.")},
        .errata = {},
        .evaluate = evaluate,
        .derive = derive,
        .mainInput = "v0",
        .mainOutput = "s",  // the stopping distance, to compare with the distance to the point of impact
    };
}
} // namespace timeDistance

} // namespace

std::vector<FormSpec> gbtBrakingForms() {
    return {braking::spec(), timeDistance::spec()};
}

} // namespace crashspeed
