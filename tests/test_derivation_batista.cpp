// The derivations of the five Batista (2008) sheets (core/forms_batista_*_derivation.cpp):
// the intermediate cells against the paper's printed values (with the
// corrections of ERRATA.md), and, at each form's defaults, at fixed points
// and at 300 random valid points of each, every output cell against
// evaluate() (1e-12 relative, null exactly where the output is undefined),
// every cell's expr text, parsed and evaluated from the earlier cells,
// against the cell, and the LaTeX within the typesetter's subset
// (derivation_checks.h, shared with test_derivation).
#include "derivation.h"
#include "derivation_checks.h"
#include "expr.h"
#include "batista_figures.h"
#include "test_support.h"

#include <QtTest>

#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <random>
#include <string>

using namespace crashspeed;
using namespace crashspeed::testing;

Q_DECLARE_METATYPE(crashspeed::testing::Overrides)
Q_DECLARE_METATYPE(std::vector<crashspeed::testing::Overrides>)

namespace {

// ---- random valid points ------------------------------------------------------------

double uniform(std::mt19937_64& rng, double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }

// Every input uniform over its valid range.
std::vector<double> anywhere(const FormSpec& form, std::mt19937_64& rng) {
    std::vector<double> values;
    for (const auto& input : form.inputs) {
        const double lo = input.minOpen ? std::nextafter(input.min, input.max) : input.min;
        const double hi = input.maxOpen ? std::nextafter(input.max, input.min) : input.max;
        values.push_back(uniform(rng, lo, hi));
    }
    return values;
}

// A point of a form whose inputs hold s_ground and sp: a throw of Fig. 2
// (tan θ = μ for the Searle form), at half the points with sp moved, so
// that (39), (45) and (43) meet every kind of root.
std::vector<double> fromThrow(const FormSpec& form, std::mt19937_64& rng, bool searle) {
    const FormSpec& analysis = formById("throw-analysis");
    Overrides in{{"mc", uniform(rng, 100, 60000)}, {"mp", uniform(rng, 1, 300)}, {"vc0", uniform(rng, 1, 250)},
                 {"eta", uniform(rng, 0.2, 2)},     {"t0", 0},                     {"s0", uniform(rng, 0, 20)},
                 {"h", uniform(rng, 0.05, 5)},     {"p", uniform(rng, -30, 30)},  {"mu", uniform(rng, 0.01, 3)},
                 {"g", uniform(rng, 9.5, 10)}};
    in["theta"] = searle ? std::atan(in["mu"]) * 180 / M_PI : uniform(rng, -60, 85);
    const EvalResult r = evaluate(analysis, inputsWith(analysis, in), false, true);
    if (r.ok()) {
        in["s_ground"] = outputOf("throw-analysis", r, "s_ground");
        in["sp"] = outputOf("throw-analysis", r, "sp");
        if (std::uniform_int_distribution<int>(0, 1)(rng) == 1) {
            in["sp"] = in["s_ground"] + uniform(rng, 0, 2) * (in["sp"] - in["s_ground"]);
        }
    }
    Overrides kept;
    for (const auto& [id, value] : in) {
        if (form.inputIndex(id) >= 0) {
            kept[id] = value;
        }
    }
    std::vector<double> values = inputsWith(form, kept);
    for (std::size_t i = 0; i < values.size(); ++i) {
        if (!form.inputs[i].contains(values[i])) {
            return anywhere(form, rng);
        }
    }
    return values;
}

// What a point exercises, from evaluate's own account of it (its outputs and
// the roots its steps list with their status).
std::vector<std::string> kindsAt(const FormSpec& form, const std::vector<double>& values) {
    const EvalResult r = evaluate(form, values, true, true);
    std::vector<std::string> kinds;
    const auto undefined = [&](const char* id) { return !r.output(form.outputIndex(id)).has_value(); };
    // The roots of (39) or of the quartic (45), and those of (43) ("(43): ..."),
    // in ascending order: a root rejected before the one used is one the
    // derivation must step over.
    std::map<std::string, std::vector<std::string>> rejected;
    int roots = 0;
    for (const Step& s : r.steps) {
        if (!s.isRoot()) {
            continue;
        }
        const bool horizontal = s.symbol == "μ (θ = 0)";
        const std::string prefix = horizontal ? "(43): " : "";
        roots += horizontal ? 0 : 1;
        if (s.kind == Step::Kind::usedRoot) {
            for (const std::string& code : rejected[prefix]) {
                kinds.push_back(prefix + "a smaller root rejected (" + code + ")");
            }
        } else if (s.kind == Step::Kind::rejectedRoot) {
            rejected[prefix].push_back(s.status.code);
            kinds.push_back(prefix + "a root " + s.status.code);
        }
    }
    if (form.id == "throw-analysis" && outputOf("throw-analysis", r, "vxp") == 0) {
        kinds.push_back("stops at landing (v_x+ <= 0)");
    }
    if (form.id == "throw-searle" && undefined("theta_crit")) {
        kinds.push_back("mu >= 1: theta_crit null");
    }
    if (form.id == "throw-flight") {
        kinds.push_back(roots == 2 ? "two real roots of (39)" : "one root of (39)");
        kinds.push_back(undefined("theta_alt") ? "theta_alt null" : "theta_alt defined");
    }
    if (form.id == "throw-flight-searle") {
        kinds.push_back(undefined("mu_horizontal") ? "no admissible root of (43): mu_horizontal null"
                                                   : "mu_horizontal defined");
    }
    return kinds;
}

} // namespace

class TestDerivationBatista : public QObject {
    Q_OBJECT

private slots:
    void paperValues_data();
    void paperValues();
    void agreesWithEvaluate_data();
    void agreesWithEvaluate();
};

// The printed values of Figs. 2, 3, 6, 7 and 8 (inputs: the forms' defaults,
// the paper's example), to the printed precision, with the corrections of
// ERRATA.md: the cells of batista_figures.h, whose outputs test_batista checks.
void TestDerivationBatista::paperValues_data() {
    columns<QString, QString, double, double>("form", "cell", "expected", "tolerance");
    const auto row = [](const char* name, const char* form, const char* cell, double expected, double tolerance) {
        QTest::newRow(name) << QString::fromLatin1(form) << QString::fromLatin1(cell) << expected << tolerance;
    };
    for (const FigureValue& v : kFigureValues) {
        if (v.cell != nullptr) {
            row(v.name, v.form, v.cell, v.printed, v.tolerance);
        }
    }
}

void TestDerivationBatista::paperValues() {
    QFETCH(QString, form);
    QFETCH(QString, cell);
    QFETCH(double, expected);
    QFETCH(double, tolerance);
    const FormSpec& spec = formById(qPrintable(form));
    const Derivation d = derive(spec, spec.defaults());
    QVERIFY2(d.ok() && d.defects.empty(), d.defects.empty() ? "error" : d.defects.front().c_str());
    const auto value = d.value(cell.toStdString());
    QVERIFY2(value.has_value(), qPrintable(cell + QStringLiteral(" is null or no cell")));
    QVERIFY2(std::abs(*value - expected) <= tolerance * (1 + 1e-9),
             qPrintable(QStringLiteral("%1 = %2, paper %3 ± %4").arg(cell).arg(*value, 0, 'g', 12).arg(expected).arg(tolerance)));
}

void TestDerivationBatista::agreesWithEvaluate_data() {
    // fixed: points checked after the defaults; required: kinds of point the points must include.
    columns<QString, std::vector<Overrides>, QStringList>("form", "fixed", "required");
    using Points = std::vector<Overrides>;
    QTest::newRow("throw-analysis") << "throw-analysis" << Points{{{"h", 0}, {"theta", -10}}}
                                    << QStringList{"stops at landing (v_x+ <= 0)"};
    QTest::newRow("throw-reconstruction") << "throw-reconstruction" << Points{} << QStringList{};
    QTest::newRow("throw-searle") << "throw-searle" << Points{{{"mu", 1}}} << QStringList{"mu >= 1: theta_crit null"};
    // sp = s_ground: (39) has a double root (no slide), one root reported.
    QTest::newRow("throw-flight") << "throw-flight" << Points{{{"sp", 11.9}}}
                                  << QStringList{"two real roots of (39)", "one root of (39)", "a root extraneous",
                                                 "a root outside-geometry", "a smaller root rejected (outside-geometry)",
                                                 "theta_alt null"};
    // (43)'s roots are both positive and neither is admissible (found by a
    // search: a steep downhill, a flight of millimetres); sp = s_ground: a
    // double root of (45), which the last bit of a coefficient moves by ~1e-8
    // (at p = 6.2 %, p/100 and evaluate's p × 0.01 differ in it: the reason
    // for the p_frac cell of forms_batista_derivation.h); and no positive
    // root of (43) (both negative: sP − s0 < p h): then the quartic has no
    // admissible root either, and the derivation gives evaluate's error.
    const Points flightSearle{
        {{"s0", 0}, {"h", 0.0099211471287123636}, {"p", -16.478146371123664}, {"s_ground", 0.0016906625866736267},
         {"sp", 290.43069102116436}},
        {{"s0", 0.96666825428430359}, {"h", 0.011617030854995278}, {"p", -17.283737985822313},
         {"s_ground", 0.9688668355337845}, {"sp", 390.38332500199255}},
        {{"sp", 11.9}},
        {{"sp", 11.9}, {"p", 6.2}},
        {{"s0", 0}, {"h", 5}, {"p", 30}, {"s_ground", 1}, {"sp", 1}}};
    QTest::newRow("throw-flight-searle") << "throw-flight-searle" << flightSearle
                                         << QStringList{"a root negative", "a root extraneous", "(43): a root extraneous",
                                                        "mu_horizontal defined",
                                                        "no admissible root of (43): mu_horizontal null"};
}

// At the defaults, at the fixed points and at 300 random valid points that
// evaluate (the points that do not must give evaluate()'s error, and are
// checked too).
void TestDerivationBatista::agreesWithEvaluate() {
    QFETCH(QString, form);
    QFETCH(std::vector<Overrides>, fixed);
    QFETCH(QStringList, required);
    const FormSpec& spec = formById(qPrintable(form));
    const bool flight = spec.inputIndex("s_ground") >= 0;
    std::vector<std::vector<double>> points{spec.defaults()};
    for (const Overrides& o : fixed) {
        points.push_back(inputsWith(spec, o));
    }
    std::mt19937_64 rng(2008);
    std::map<std::string, int> kinds;
    int randomEvaluated = 0;
    int draws = 0;
    const int wanted = casesFor(300);
    for (std::size_t i = 0; i < points.size() || (randomEvaluated < wanted && draws < 20000); ++i) {
        const bool random = i >= points.size();
        const std::vector<double> point = !random                    ? points[i]
                                          : flight && draws % 4 != 3 ? fromThrow(spec, rng, spec.inputIndex("mu") < 0)
                                                                     : anywhere(spec, rng);
        draws += random ? 1 : 0;
        const std::string problem = derivationProblem(spec, point);
        if (!problem.empty()) {
            QString at;
            for (std::size_t k = 0; k < point.size(); ++k) {
                at += QStringLiteral(" %1=%2").arg(QString::fromStdString(spec.inputs[k].id)).arg(point[k], 0, 'g', 17);
            }
            QFAIL(qPrintable(QStringLiteral("%1 %2 #%3 (%4): %5").arg(form, random ? QStringLiteral("random point")
                                                                               : QStringLiteral("fixed point"))
                                 .arg(random ? draws : static_cast<int>(i)).arg(at.trimmed(), QString::fromStdString(problem))));
        }
        if (evaluate(spec, point, false, true).ok()) {
            randomEvaluated += random ? 1 : 0;
            for (const std::string& kind : kindsAt(spec, point)) {
                ++kinds[kind];
            }
        }
    }
    QString seen;
    for (const auto& [kind, n] : kinds) {
        seen += QStringLiteral("; %1: %2").arg(QString::fromStdString(kind)).arg(n);
    }
    qInfo("%s: the defaults, %zu fixed points and %d random points evaluated (%d drawn)%s", qPrintable(form),
          fixed.size(), randomEvaluated, draws, qPrintable(seen));
    QCOMPARE(randomEvaluated, wanted);
    // The sample covers every kind of case (with the sanitizers' tenth of it, not all).
    for (const QString& kind : required) {
        QVERIFY2(kUnderSanitizer || kinds.count(kind.toStdString()) != 0,
                 qPrintable(QStringLiteral("no point with: %1").arg(kind)));
    }
}

QTEST_APPLESS_MAIN(TestDerivationBatista)
#include "test_derivation_batista.moc"
