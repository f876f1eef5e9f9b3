#include "teaching/errata_demo.h"

#include "batista.h"
#include "find_by.h"
#include "models/core_text.h"
#include "gbt.h"
#include "models/number_format.h"
#include "registry.h"
#include "units.h"
#include "verification.h"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <numbers>

namespace crashspeed::ui {
namespace {

namespace bt = batista;
using Role = DemoLine::Role;
constexpr double kNone = std::numeric_limits<double>::quiet_NaN();

// A form at its default values (the data of the paper's figure for the
// Batista forms), with SI access to its inputs.
struct Case {
    const FormSpec* form;
    std::vector<double> values;

    explicit Case(const char* id) : form(findForm(id)), values(form != nullptr ? form->defaults() : std::vector<double>{}) {}
    std::size_t index(const char* id) const { return static_cast<std::size_t>(form->inputIndex(id)); }
    double si(const char* id) const { return values[index(id)] * form->inputs[index(id)].toSI(); }
    void set(const char* id, double v) { values[index(id)] = v; }
    double out(const char* id) const {
        const EvalResult r = evaluate(*form, values);
        const auto v = r.ok() ? r.output(form->outputIndex(id)) : std::nullopt;
        return v.value_or(kNone);
    }
    // "θ = 16°, p = 8 %, …" for the listed inputs.
    QString text(std::initializer_list<const char*> ids) const {
        QStringList parts;
        for (const char* id : ids) {
            const InputSpec& in = form->inputs[index(id)];
            const QString unit = in.unit.empty() ? QString() : (in.unit == "deg" ? QString() : QStringLiteral(" "));
            parts << QStringLiteral("%1 = %2%3%4").arg(displaySymbol(in), formatInput(values[index(id)]), unit,
                                                       unitText(in.unit));
        }
        return parts.join(QStringLiteral(", "));
    }
};

double maxResidual(const PaperTable& table) {
    double worst = 0;
    for (const auto& row : table.rows) {
        const ComputedRow c = computePaperRow(table, row);
        for (std::size_t k = 0; k < row.printed.size() && k < c.values.size(); ++k) {
            if (row.printed[k] && c.values[k]) {
                worst = std::max(worst, std::abs(*c.values[k] - *row.printed[k]));
            } else if (row.printed[k]) {
                return kNone;
            }
        }
    }
    return worst;
}

const PaperTable* paperTable(const char* id) { return findBy(paperTables(), &PaperTable::id, id); }

// The table with some caption values replaced (the caption as printed).
PaperTable withCaption(const PaperTable& table, const std::vector<std::pair<const char*, double>>& printed) {
    PaperTable t = table;
    for (const auto& [id, value] : printed) {
        for (auto& [cid, cvalue] : t.common) {
            if (cid == id) {
                cvalue = value;
            }
        }
    }
    return t;
}

} // namespace

const DemoLine* ErratumDemo::find(DemoLine::Role role, const QString& label) const {
    for (const auto& line : lines) {
        if (line.role == role && (label.isEmpty() || line.label.startsWith(label))) {
            return &line;
        }
    }
    return nullptr;
}

QString ErrataDemos::roleName(DemoLine::Role role) {
    switch (role) {
    case Role::printed: return tr("as printed");
    case Role::applied: return tr("CrashSpeed");
    case Role::check: return tr("check");
    case Role::paper: return tr("the paper prints");
    }
    return {};
}

std::optional<ErratumDemo> ErrataDemos::compute(std::string_view id) {
    ErratumDemo d;
    d.id = std::string(id);
    auto add = [&d](Role role, const QString& label, double value, std::string unit, int decimals = -1) {
        d.lines.push_back({role, label, value, std::move(unit), decimals});
    };
    auto figureData = [](const Case& c, const QString& figure, std::initializer_list<const char*> ids) {
        return tr("%1 (the defaults of “%2”): %3").arg(figure, formTitle(*c.form), c.text(ids));
    };
    if (id == "B1" || id == "B2" || id == "B15") {
        const Case c("throw-analysis");
        const double v0 = bt::launchSpeed(c.si("vc0"), c.si("mc"), c.si("mp"), c.si("eta"));
        const double theta = c.si("theta"), p = c.si("p"), mu = c.si("mu"), g = c.si("g");
        const auto ph = bt::throwPhases(v0, theta, c.si("t0"), c.si("s0"), c.si("h"), p, mu, g);
        d.data = figureData(c, tr("Fig. 2's data"), {"vc0", "mc", "mp", "eta", "theta", "h", "p", "mu", "g"});
        if (id == "B1") {
            const double alpha = std::atan(p);
            const double plus = v0 * std::cos(theta) * ph.t1 + g * std::sin(alpha) * ph.t1 * ph.t1 / 2;
            add(Role::printed, tr("s1 with “+” (eq. (10) as printed)"), plus, "m");
            add(Role::applied, tr("s1 with “−” (as eq. (8) gives)"), ph.s1, "m");
            add(Role::paper, tr("s1 in Fig. 2"), 9.90, "m");
        } else if (id == "B2") {
            const double printedVy = 10.78 / 3.6;
            add(Role::paper, tr("vy in Fig. 2"), 10.78, "km/h");
            add(Role::applied, tr("vy = v0 sinθ − g cosα t1"), units::kmh(ph.vy), "km/h");
            add(Role::applied, tr("vy in m/s"), ph.vy, "m/s", 3);
            add(Role::check, tr("v_x+ = vx + μ·vy with this vy"), ph.vxp, "m/s");
            add(Role::printed, tr("v_x+ = vx + μ·vy with Fig. 2's vy"), ph.vx + mu * printedVy, "m/s");
            add(Role::paper, tr("v_x+ in Fig. 2"), 7.39, "m/s");
        } else {
            Case at98 = c;
            at98.set("g", 9.8);
            add(Role::applied, tr("sP with g = 9.81 m/s² (the spreadsheets)"), c.out("sp"), "m");
            add(Role::printed, tr("sP with g = 9.8 m/s² (§2.1)"), at98.out("sp"), "m");
            add(Role::paper, tr("sP in Fig. 2"), 16.00, "m");
        }
        return d;
    }
    if (id == "B3") {
        const Case c("throw-flight");
        const double s1 = c.si("s_ground") - c.si("s0"), sp = c.si("sp"), s0 = c.si("s0"), h = c.si("h");
        const double p = c.si("p"), mu = c.si("mu");
        const double t = std::tan(c.out("theta") * std::numbers::pi / 180);
        const auto q = bt::flightAngleQuadratic(s1, sp, s0, h, p, mu);
        const double lhs = std::pow((s1 + p * h) * (1 + mu * t), 2);
        const double rhs = lhs + (q.a * t * t + q.b * t + q.c);  // (39) is right − left of (38)
        const double lhsPrinted = std::pow((s1 * p + h) * (1 + mu * t), 2);
        const double rhsPrinted = rhs * (1 + p * p);
        d.data = figureData(c, tr("Fig. 7's data"), {"s_ground", "sp", "s0", "h", "p", "mu"});
        add(Role::applied, tr("tanθ, the root of (39) used"), t, "", 4);
        add(Role::applied, tr("corrected (38): right side / left side at that θ"), rhs / lhs, "", 4);
        add(Role::printed, tr("printed (38): right side / left side at that θ"), rhsPrinted / lhsPrinted, "", 1);
        return d;
    }
    if (id == "B17") {
        // Both roots of (39) through Fig. 2's forward analysis: the one used
        // gives back sP; the other satisfies the squared relation (38) only.
        const Case c("throw-flight");
        const double s0 = c.si("s0"), s1 = c.si("s_ground") - s0, sp = c.si("sp"), h = c.si("h");
        const double p = c.si("p"), mu = c.si("mu"), g = c.si("g");
        const auto q = bt::flightAngleQuadratic(s1, sp, s0, h, p, mu);
        const double root = std::sqrt(q.discriminant());
        const double t1 = (-q.b + root) / (2 * q.a), t2 = (-q.b - root) / (2 * q.a);
        const double used = std::min(t1, t2), other = std::max(t1, t2);
        auto forward = [&](double t) {
            const double v0 = bt::launchSpeedForFlight(s1, h, std::atan(t), p, g);
            return bt::throwPhasesTan(v0, t, 0, s0, h, p, mu, g);
        };
        const auto good = forward(used), bad = forward(other);
        d.data = figureData(c, tr("Fig. 7's data"), {"s_ground", "sp", "s0", "h", "p", "mu"});
        add(Role::applied, tr("tanθ, the root of (39) used"), used, "", 4);
        add(Role::applied, tr("v_x+ after landing at that root, eq. (12)"), units::kmh(good.vxp), "km/h");
        add(Role::check, tr("sP from Fig. 2's analysis at that root"), good.sp, "m");
        add(Role::printed, tr("tanθ, the other root of (39) (a solution, as the paper implies)"), other, "", 4);
        add(Role::printed, tr("v_x+ after landing at the other root: the pedestrian would stop"), units::kmh(bad.vxp), "km/h");
        add(Role::printed, tr("sP from Fig. 2's analysis at the other root"), bad.sp, "m");
        add(Role::paper, tr("sP in Fig. 7"), 16.00, "m");
        return d;
    }
    if (id == "B5" || id == "B14") {
        const Case c("throw-flight-searle");
        d.data = figureData(c, tr("Fig. 8's data"), {"s_ground", "sp", "s0", "h", "p"});
        if (id == "B5") {
            const auto a = bt::searleFlightQuartic(c.si("s_ground") - c.si("s0"), c.si("sp"), c.si("s0"), c.si("h"), c.si("p"));
            for (std::size_t k = 0; k < a.size(); ++k) {
                add(Role::applied, tr("a%1 of the quartic").arg(k), a[k], "", 3);
            }
            add(Role::applied, tr("its smallest positive root μ"), c.out("mu_min"), "", 4);
        } else {
            add(Role::applied, tr("vc0 max, eq. (30) with the quartic's μ"), c.out("vc0_max"), "km/h");
            add(Role::applied, tr("the same in m/s"), c.out("vc0_max") / 3.6, "m/s");
            add(Role::paper, tr("Fig. 8's row labelled a launch speed"), 13.61, "m/s");
        }
        return d;
    }
    if (id == "B6" || id == "B7" || id == "B8" || id == "B16") {
        const Case c("throw-reconstruction");
        const double sp = c.si("sp"), s0 = c.si("s0"), h = c.si("h"), theta = c.si("theta");
        const double p = c.si("p"), mu = c.si("mu"), g = c.si("g");
        const double t = std::tan(theta), s = sp - s0;
        d.data = figureData(c, tr("Fig. 3's data"), {"sp", "s0", "h", "theta", "p", "mu", "g"});
        if (id == "B6") {
            const double printed = (mu * (s - (2 * mu + p) * h) - ((2 * mu + p) * s - p * mu * h) * t) /
                                   (2 * (mu + p) * (s - mu * h) * (1 + mu * t));
            auto v = [&](double m) { return bt::launchSpeedForThrow(sp, s0, h, theta, p, m, g); };
            const double delta = mu * 1e-6;
            const double fd = mu / v(mu) * (v(mu + delta) - v(mu - delta)) / (2 * delta);
            add(Role::printed, tr("f_μ, eq. (55) as printed"), printed, "", 3);
            add(Role::applied, tr("f_μ, eq. (55) corrected"), bt::sensitivities(sp, s0, h, theta, p, mu).mu, "", 3);
            add(Role::check, tr("f_μ = (μ/v_P0)·∂v_P0/∂μ, central difference of eq. (21)"), fd, "", 4);
            add(Role::paper, tr("f_μ in Fig. 3"), 0.213, "", 3);
        } else if (id == "B7") {
            add(Role::applied, tr("c_v"), c.out("cv"), "", 4);
            add(Role::applied, tr("vc0 min"), c.out("vc0_min"), "km/h");
            add(Role::applied, tr("vc0 max"), c.out("vc0_max"), "km/h");
            add(Role::paper, tr("c_v in Fig. 3"), 0.065, "", 3);
            add(Role::paper, tr("vc0 min in Fig. 3"), 46.77, "km/h");
            add(Role::paper, tr("vc0 max in Fig. 3"), 53.22, "km/h");
        } else if (id == "B8") {
            const double v0 = c.out("v0") / 3.6;
            add(Role::applied, tr("c_v = √Σ(f_k c_k)²"), c.out("cv"), "", 4);
            add(Role::printed, tr("with the trailing “/ f” (f = v_P0 in m/s)"), c.out("cv") / v0, "", 5);
        } else {
            const double printed = std::sqrt(2 * g * (p + mu) * (1 + t * t) * (s - mu * h)) / ((1 + mu * t) * std::sqrt(1 + p * p));
            add(Role::printed, tr("v_P0, eq. (23) as transcribed"), printed, "m/s");
            add(Role::applied, tr("v_P0, eq. (21)"), bt::launchSpeedForThrow(sp, s0, h, theta, p, mu, g), "m/s");
            add(Role::paper, tr("v0 in Fig. 3"), 11.85, "m/s");
        }
        return d;
    }
    struct TableErratum {
        const char* id;
        const char* table;
        std::vector<std::pair<const char*, double>> printed;
    };
    const TableErratum tables[] = {{"B9", "table1", {{"s0", 2}, {"eta", 0.95}, {"h", 1.1}}},
                                   {"B10", "table2", {{"mc", 1500}}},
                                   {"B11", "table6", {}},
                                   {"B12", "table7", {{"h", 1.1}}}};
    for (const auto& te : tables) {
        if (id != te.id) {
            continue;
        }
        const PaperTable* table = paperTable(te.table);
        if (table == nullptr) {
            return std::nullopt;
        }
        d.data = tr("%1, every printed value").arg(coreText(table->caption));
        if (!te.printed.empty()) {
            add(Role::printed, tr("largest |computed − printed| with the caption as printed"),
                maxResidual(withCaption(*table, te.printed)), "", 2);
        }
        add(Role::applied, tr("largest |computed − printed| with CrashSpeed's parameters"), maxResidual(*table), "", 4);
        return d;
    }
    if (id == "B13") {
        const PaperTable* table = paperTable("table8");
        if (table == nullptr || table->rows.empty()) {
            return std::nullopt;
        }
        const PaperRow& row = table->rows.front();
        const ComputedRow c = computePaperRow(*table, row);
        d.data = tr("%1, row %2").arg(coreText(table->caption), QString::fromStdString(row.label));
        for (std::size_t k = 0; k < table->columns.size() && k < c.values.size(); ++k) {
            const std::string unit = k == 0 ? "" : "km/h";
            add(Role::paper, tr("%1 in Table 8").arg(coreText(table->columns[k].label)), row.printed[k].value_or(kNone), unit,
                k == 0 ? 2 : -1);
            add(Role::applied, tr("%1 computed").arg(coreText(table->columns[k].label)), c.values[k].value_or(kNone), unit,
                k == 0 ? 4 : -1);
        }
        return d;
    }
    if (id == "G1" || id == "G2") {
        Case c(id == "G1" ? "gbt-two-wheeler-centroid" : "gbt-fall");
        Case printed = c;
        const InputSpec& reading = c.form->inputs[c.index("reading")];
        printed.set("reading", reading.choiceIndex("printed"));
        c.set("reading", reading.choiceIndex("consistent"));
        if (id == "G1") {
            d.data = tr("the defaults of “%1”: %2").arg(formTitle(*c.form), c.text({"mup", "sp", "h", "thetap", "mp", "m1"}));
            add(Role::printed, tr("v1, printed reading √(2gμp)"), printed.out("v1"), "km/h");
            add(Role::applied, tr("v1, consistent reading √(2g)·μp"), c.out("v1"), "km/h");
            add(Role::printed, tr("v2, printed reading"), printed.out("v2"), "km/h");
            add(Role::applied, tr("v2, consistent reading"), c.out("v2"), "km/h");
            add(Role::check, tr("printed / consistent rider term = 1/√μp"),
                gbt::throwSpeedPrintedRow6(c.si("mup"), c.si("sp"), c.si("h"), c.si("g")) /
                    gbt::throwSpeed(c.si("mup"), c.si("sp"), c.si("h"), c.si("g")),
                "", 4);
        } else {
            const double f = c.si("f"), x = c.si("x"), h = c.si("h"), g = c.si("g");
            d.data = tr("the defaults of “%1”: %2").arg(formTitle(*c.form), c.text({"f", "x", "h", "g"}));
            add(Role::printed, tr("v, printed reading"), printed.out("v"), "km/h");
            add(Role::applied, tr("v, consistent reading"), c.out("v"), "km/h");
            // The same data in centimetres: a formula of a speed gives the same speed.
            add(Role::printed, tr("v, printed reading, computed in cm and converted"),
                gbt::fall(f, x * 100, h * 100, true, g * 100) / 100, "km/h");
            add(Role::applied, tr("v, consistent reading, computed in cm and converted"),
                gbt::fall(f, x * 100, h * 100, false, g * 100) / 100, "km/h");
        }
        return d;
    }
    if (id == "G5") {
        d.data = tr("g = 9.8 m/s², the standard's value");
        add(Role::applied, tr("3.6·√g"), gbt::kKmh * std::sqrt(9.8), "", 4);
        add(Role::paper, tr("the constant of row 14"), 11.27, "", 2);
        return d;
    }
    return std::nullopt;
}

} // namespace crashspeed::ui
