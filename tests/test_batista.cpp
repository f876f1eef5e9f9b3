// The Batista (2008) throw model against the paper's printed spreadsheets and
// tables (with the corrections of ERRATA.md), and against an independent
// numerical implementation written in this file.
#include "batista.h"
#include "polynomial.h"
#include "batista_figures.h"
#include "test_support.h"
#include "units.h"

#include <QtTest>

#include <cmath>
#include <map>
#include <numbers>
#include <random>

using namespace crashspeed;
using namespace crashspeed::testing;

namespace {

// "mc=1542 mp=80" -> overrides
Overrides parseOverrides(const QString& text) {
    Overrides out;
    for (const QString& pair : text.split(QLatin1Char(' '), Qt::SkipEmptyParts)) {
        const auto parts = pair.split(QLatin1Char('='));
        out[parts[0].toStdString()] = parts[1].toDouble();
    }
    return out;
}

// ---- an independent implementation, by other means than the closed forms ----
namespace independent {

constexpr double kmh = 3.6;

struct Case {
    double mc, mp, vc0, eta, t0, s0, h, theta, p, mu, g;  // display units
};

struct Throw {
    double v0, t1, s1, vx, vy, vxp, t2, s2, tp, sp;  // SI
};

// Flight by bisection on y(t) = 0 (no closed-form root), sliding by integrating
// the deceleration until rest.
Throw forward(const Case& c) {
    const double alpha = std::atan(c.p / 100.0);
    const double theta = c.theta * std::numbers::pi / 180.0;
    const double v0 = c.eta * (c.vc0 / kmh) * c.mc / (c.mc + c.mp);
    auto y = [&](double t) {
        return c.h + v0 * std::sin(theta) * t - c.g * std::cos(alpha) * t * t / 2.0;
    };
    double lo = 0, hi = 1;
    while (y(hi) > 0) {
        hi *= 2;
    }
    for (int i = 0; i < 200; ++i) {
        const double mid = (lo + hi) / 2;
        (y(mid) > 0 ? lo : hi) = mid;
    }
    Throw r{};
    r.v0 = v0;
    r.t1 = (lo + hi) / 2;
    r.s1 = v0 * std::cos(theta) * r.t1 - c.g * std::sin(alpha) * r.t1 * r.t1 / 2.0;
    r.vx = v0 * std::cos(theta) - c.g * std::sin(alpha) * r.t1;
    r.vy = v0 * std::sin(theta) - c.g * std::cos(alpha) * r.t1;
    r.vxp = r.vx + c.mu * r.vy;  // impulse ratio of the plastic, Coulomb impact
    const double a = c.g * (std::sin(alpha) + c.mu * std::cos(alpha));
    // Work-energy theorem for the slide: ½ m v² = m a s.
    r.s2 = r.vxp * r.vxp / (2 * a);
    r.t2 = r.vxp / a;
    r.tp = c.t0 + r.t1 + r.t2;
    r.sp = c.s0 + r.s1 + r.s2;
    return r;
}

// The launch speed that reaches sp, by bisection on the forward model.
double launchSpeedFor(Case c, double sp) {
    double lo = 0.01, hi = 200;  // km/h of vehicle
    for (int i = 0; i < 200; ++i) {
        c.vc0 = (lo + hi) / 2;
        (forward(c).sp < sp ? lo : hi) = c.vc0;
    }
    c.vc0 = (lo + hi) / 2;
    return c.vc0;
}

} // namespace independent

} // namespace

class TestBatista : public QObject {
    Q_OBJECT

private slots:
    void paperValues_data();
    void paperValues();
    void fig7Quadratic();
    void fig7OtherRootIsExtraneous();
    void flightWithoutSliding();
    void fig8Quartic();
    void theta_critNullForMuAtLeastOne();
    void stopsAtLandingWarns();
    void domainErrors_data();
    void domainErrors();
    void forwardMatchesIndependent();
    void closedFormsEqualPhaseSums();
    void reconstructionInvertsForward();
    void reconstructionMatchesIndependentInverse();
    void sensitivitiesEqualFiniteDifferences();
    void searleBoundsAreExtremesOverTheta();
    void flightRecoversLaunch();
    void flightSearleRootSatisfiesCompatibility();
    void flightRootsReproduceTheThrow();
    void flightSearleRootsReproduceTheThrow();
};

// Every printed number of Figs. 2, 3, 6, 7, 8 at its printed precision (with
// the corrections of ERRATA.md), and Tables 1, 2, 6, 7, 8 with the parameters
// ERRATA.md gives.
void TestBatista::paperValues_data() {
    columns<QString, QString, QString, double, double>("form", "inputs", "output", "expected",
                                                       "tolerance");

    auto row = [](const char* name, const char* form, const char* inputs, const char* output,
                  double expected, double tolerance) {
        QTest::newRow(name) << QString::fromLatin1(form) << QString::fromLatin1(inputs)
                            << QString::fromLatin1(output) << expected << tolerance;
    };
    const double c2 = 0.005;  // two printed decimals
    // Figs. 2, 3, 6, 7 and 8 at the forms' defaults (batista_figures.h).
    for (const FigureValue& v : kFigureValues) {
        if (v.output != nullptr) {
            row(v.name, v.form, "", v.output, v.printed * v.outputPerPrinted, v.tolerance * v.outputPerPrinted);
        }
    }

    // Table 1, Searle method, parameters of erratum B9.
    const char* t1 = "mc=1542 mp=80 s0=1 eta=1.0 h=1.0 mu=0.6 p=0";
    const struct { const char* test; double sp, lo, hi; } table1[] = {
        {"65", 7.9, 27.96, 32.61}, {"67", 13.4, 38.27, 44.63}, {"68", 17.4, 44.28, 51.64},
        {"69", 61.9, 86.51, 100.89}, {"72", 20.7, 48.69, 56.78}};
    for (const auto& r : table1) {
        const QString inputs = QString::fromLatin1(t1) + QStringLiteral(" sp=%1").arg(r.sp);
        QTest::newRow(qPrintable(QStringLiteral("table1-test%1-min").arg(QLatin1String(r.test))))
            << QStringLiteral("throw-searle") << inputs << QStringLiteral("vc0_min") << r.lo << c2;
        QTest::newRow(qPrintable(QStringLiteral("table1-test%1-max").arg(QLatin1String(r.test))))
            << QStringLiteral("throw-searle") << inputs << QStringLiteral("vc0_max") << r.hi << c2;
    }
    // Table 2, Searle method with known flying distance, parameters of erratum B10:
    // v_C0min from (34) with the quartic's μ; v_C0max from (30) with μ of (43),
    // except the starred rows (1, 14), which use the quartic's μ in (30).
    const char* t2 = "mc=1460 mp=80 eta=1.0 h=1 s0=1 p=0";
    const struct { const char* trial; double sg, sp, muMin, muMax, lo, hi; bool starred; } table2[] = {
        {"1", 8.23, 10.38, 0.50, 1.70, 31.67, 35.38, true},
        {"3", 2.59, 5.42, 0.13, 0.15, 12.30, 13.37, false},
        {"4", 3.53, 7.41, 0.19, 0.26, 17.83, 21.28, false},
        {"10", 3.65, 4.73, 0.34, 0.55, 17.08, 22.29, false},
        {"11", 5.52, 8.52, 0.35, 0.76, 25.09, 38.01, false},
        {"14", 8.24, 8.51, 0.71, 2.76, 30.13, 36.96, true}};
    for (const auto& r : table2) {
        const QString inputs = QString::fromLatin1(t2) + QStringLiteral(" s_ground=%1 sp=%2").arg(r.sg).arg(r.sp);
        const QString prefix = QStringLiteral("table2-trial%1-").arg(QLatin1String(r.trial));
        const QString form = QStringLiteral("throw-flight-searle");
        QTest::newRow(qPrintable(prefix + QStringLiteral("mu-min"))) << form << inputs << QStringLiteral("mu_min") << r.muMin << c2;
        QTest::newRow(qPrintable(prefix + QStringLiteral("mu-max"))) << form << inputs << QStringLiteral("mu_horizontal") << r.muMax << c2;
        QTest::newRow(qPrintable(prefix + QStringLiteral("vc0-min"))) << form << inputs << QStringLiteral("vc0_min") << r.lo << c2;
        QTest::newRow(qPrintable(prefix + QStringLiteral("vc0-max")))
            << form << inputs << QString::fromLatin1(r.starred ? "vc0_max" : "vc0_max_horizontal") << r.hi << c2;
    }
    // Table 6, Searle method, exactly as captioned (erratum B11).
    const char* t6 = "mc=1460 mp=80 s0=2 eta=0.95 h=1.1 mu=0.6 p=0";
    const struct { int vc0; double sp, lo, hi; } table6[] = {
        {30, 7.56, 26.03, 30.36}, {40, 11.85, 35.65, 41.57}, {50, 16.87, 44.33, 51.70},
        {60, 23.20, 53.30, 62.15}, {70, 34.25, 66.10, 77.08}};
    for (const auto& r : table6) {
        const QString inputs = QString::fromLatin1(t6) + QStringLiteral(" sp=%1").arg(r.sp);
        QTest::newRow(qPrintable(QStringLiteral("table6-vc0-%1-min").arg(r.vc0)))
            << QStringLiteral("throw-searle") << inputs << QStringLiteral("vc0_min") << r.lo << c2;
        QTest::newRow(qPrintable(QStringLiteral("table6-vc0-%1-max").arg(r.vc0)))
            << QStringLiteral("throw-searle") << inputs << QStringLiteral("vc0_max") << r.hi << c2;
    }
    // Table 7, known flying distance, h = 1.0 m (erratum B12).
    const char* t7 = "mc=1460 mp=80 s0=2 eta=0.95 h=1.0 mu=0.6 p=0";
    const struct { int vc0; double sg, sp, out; } table7[] = {
        {30, 5.78, 7.56, 29.14}, {40, 8.62, 11.85, 37.51}, {50, 11.76, 16.87, 45.94},
        {60, 15.20, 23.20, 55.16}, {70, 20.71, 34.25, 68.53}};
    for (const auto& r : table7) {
        QTest::newRow(qPrintable(QStringLiteral("table7-vc0-%1").arg(r.vc0)))
            << QStringLiteral("throw-flight")
            << QString::fromLatin1(t7) + QStringLiteral(" s_ground=%1 sp=%2").arg(r.sg).arg(r.sp)
            << QStringLiteral("vc0") << r.out << c2;
    }
    // Table 8, Searle with known flying distance, as captioned; row 1 corrected (erratum B13).
    const char* t8 = "mc=1460 mp=80 s0=2 eta=0.95 h=1.1 p=0";
    const struct { int vc0; double sg, sp, mu, lo, hi; double muTolerance; } table8[] = {
        {30, 5.78, 7.56, 0.359, 22.68, 24.10, 0.0005},
        {40, 8.62, 11.85, 0.42, 32.32, 35.02, c2}, {50, 11.76, 16.87, 0.44, 40.70, 44.42, c2},
        {60, 15.20, 23.20, 0.43, 48.73, 53.13, c2}, {70, 20.71, 34.25, 0.42, 59.85, 65.01, c2}};
    for (const auto& r : table8) {
        const QString inputs = QString::fromLatin1(t8) + QStringLiteral(" s_ground=%1 sp=%2").arg(r.sg).arg(r.sp);
        const QString prefix = QStringLiteral("table8-vc0-%1-").arg(r.vc0);
        const QString form = QStringLiteral("throw-flight-searle");
        QTest::newRow(qPrintable(prefix + QStringLiteral("mu"))) << form << inputs << QStringLiteral("mu_min") << r.mu << r.muTolerance;
        QTest::newRow(qPrintable(prefix + QStringLiteral("min"))) << form << inputs << QStringLiteral("vc0_min") << r.lo << c2;
        QTest::newRow(qPrintable(prefix + QStringLiteral("max"))) << form << inputs << QStringLiteral("vc0_max") << r.hi << c2;
    }
}

void TestBatista::paperValues() {
    QFETCH(QString, form);
    QFETCH(QString, inputs);
    QFETCH(QString, output);
    QFETCH(double, expected);
    QFETCH(double, tolerance);
    const std::string formId = form.toStdString();
    const EvalResult result = run(formId.c_str(), parseOverrides(inputs));
    QVERIFY2(result.ok(), qPrintable(describe(result)));
    const double value = outputOf(formId.c_str(), result, output.toLatin1().constData());
    QVERIFY2(std::abs(value - expected) <= tolerance * (1 + 1e-9),
             qPrintable(QStringLiteral("%1 = %2, paper %3 ± %4").arg(output).arg(value, 0, 'g', 12).arg(expected).arg(tolerance)));
}

void TestBatista::fig7Quadratic() {
    // Fig. 7's "Solve quadratic" block: A −64.72, B 238.4, C −63.15, D 40484, tanθ 0.2873.
    const auto q = batista::flightAngleQuadratic(9.9, 16, 2, 1, 0.08, 0.6);
    QVERIFY(std::abs(q.a - -64.72) <= 0.005);
    QVERIFY(std::abs(q.b - 238.4) <= 0.05);
    QVERIFY(std::abs(q.c - -63.15) <= 0.005);
    QVERIFY(std::abs(q.discriminant() - 40484) <= 2);  // the sheet's D from its rounded B
    const double tanTheta = (-q.b + std::sqrt(q.discriminant())) / (2 * q.a);
    QVERIFY(std::abs(tanTheta - 0.2873) <= 0.00005);
    // Steps list both roots with their status: 0.2873 used, 3.396 extraneous (B17).
    const EvalResult r = run("throw-flight", {}, true);
    int roots = 0;
    for (const auto& step : r.steps) {
        QCOMPARE(step.isRoot(), step.symbol == "tanθ");  // the panel's "Solutions" list them
        if (!step.isRoot()) {
            continue;
        }
        ++roots;
        if (std::abs(step.value - 0.2873) <= 0.00005) {
            QCOMPARE(step.kind, Step::Kind::usedRoot);
            QCOMPARE(step.status.code, std::string("used"));
        } else {
            QVERIFY2(std::abs(step.value - 3.396) <= 0.0005, qPrintable(QString::number(step.value)));
            QCOMPARE(step.kind, Step::Kind::rejectedRoot);
            QCOMPARE(step.status.code, std::string("extraneous"));
        }
    }
    QCOMPARE(roots, 2);
}

void TestBatista::fig7OtherRootIsExtraneous() {
    // ERRATA.md B17: at Fig. 7's data theta = 16.03°, and theta_alt, v0_alt,
    // vc0_alt are null, each with a warning that says why.
    const EvalResult r = run("throw-flight");
    QVERIFY(r.ok());
    QVERIFY(std::abs(outputOf("throw-flight", r, "theta") - 16.03) <= 0.005);
    const FormSpec& form = formById("throw-flight");
    for (const char* id : {"theta_alt", "v0_alt", "vc0_alt"}) {
        QVERIFY2(!r.output(form.outputIndex(id)).has_value(), id);
        bool warned = false;
        for (const auto& w : r.warnings) {
            warned = warned || (w.parameter == id && w.code == code::undefinedOutput &&
                                w.english().find("extraneous") != std::string::npos);
        }
        QVERIFY2(warned, id);
    }
    for (const auto& w : r.warnings) {
        QVERIFY2(w.english().find("two physical roots") == std::string::npos, w.english().c_str());
    }
    // The other root, tanθ = 3.396 (θ = 73.59°, vc0 = 65.64 km/h, ERRATA.md),
    // fed into Fig. 2's analysis: the pedestrian stops at landing, and the
    // throw ends at the first ground impact, 11.90 m, not at 16 m.
    const EvalResult back = run("throw-analysis", {{"vc0", 65.64}, {"theta", 73.59}});
    QVERIFY(back.ok());
    QVERIFY(std::abs(outputOf("throw-analysis", back, "s_ground") - 11.90) <= 0.01);
    QVERIFY(std::abs(outputOf("throw-analysis", back, "sp") - 11.90) <= 0.01);
    QCOMPARE(outputOf("throw-analysis", back, "s2"), 0.0);
    // By hand: both roots satisfy the squared relation (38) with the same sP,
    // so the other root's v_x+ is minus the used root's, about −7.39 m/s
    // (Fig. 2 prints vxp = 7.39 m/s at θ = 16°, vc0 = 50 km/h; by hand at
    // Fig. 7's root, 7.384 m/s), i.e. −26.58 km/h. The independent forward
    // model agrees, and the step's status gives that number.
    independent::Case c{1460, 80, 65.64, 0.9, 0, 2, 1, 73.59, 8, 0.6, 9.81};
    QVERIFY(std::abs(independent::forward(c).vxp - -7.39) <= 0.01);
    const EvalResult steps = run("throw-flight", {}, true);
    bool listed = false;
    for (const auto& step : steps.steps) {
        if (step.kind == Step::Kind::rejectedRoot) {
            listed = true;
            const std::string text = step.status.english();
            QVERIFY2(text.find("the pedestrian would stop at landing") != std::string::npos, text.c_str());
            QVERIFY2(text.find("v_x+ = -26.58 km/h") != std::string::npos, text.c_str());
            QVERIFY2(text.find("admissible") == std::string::npos, text.c_str());
        }
    }
    QVERIFY(listed);
}

void TestBatista::flightWithoutSliding() {
    // sp = s_ground: the pedestrian stops as it lands (v_x+ = 0, the limit the
    // rule v_x+ ≥ 0 admits). (39) then has a double root; the form reports it
    // once, and it gives back both distances.
    const EvalResult r = run("throw-flight", {{"sp", 11.9}}, true);
    QVERIFY2(r.ok(), qPrintable(describe(r)));
    const FormSpec& form = formById("throw-flight");
    QVERIFY(!r.output(form.outputIndex("theta_alt")).has_value());
    const double theta = outputOf("throw-flight", r, "theta"), vc0 = outputOf("throw-flight", r, "vc0");
    independent::Case c{1460, 80, vc0, 0.9, 0, 2, 1, theta, 8, 0.6, 9.81};
    const auto t = independent::forward(c);
    QVERIFY2(std::abs(t.vxp) <= 1e-6, qPrintable(QString::number(t.vxp)));
    QVERIFY(std::abs(2 + t.s1 - 11.9) <= 1e-9 * 11.9);
    int roots = 0;
    for (const auto& step : r.steps) {
        roots += step.isRoot();
    }
    QCOMPARE(roots, 1);
}

void TestBatista::fig8Quartic() {
    // Fig. 8: a0..a4 = 96.432, 83.379, −340.03, −99.674, 95.12 (erratum B5) and
    // the four real roots of ERRATA.md: −2.1725, −0.6802, 0.4278, 1.5602.
    const auto a = batista::searleFlightQuartic(9.9, 16, 2, 1, 0.08);
    const double printed[5] = {96.432, 83.379, -340.03, -99.674, 95.12};
    const double tolerance[5] = {0.0005, 0.0005, 0.005, 0.0005, 0.005};
    for (int i = 0; i < 5; ++i) {
        QVERIFY2(std::abs(a[static_cast<std::size_t>(i)] - printed[i]) <= tolerance[i], qPrintable(QString::number(i)));
    }
    const auto roots = realPolynomialRoots(a);
    QCOMPARE(roots.size(), std::size_t(4));
    const double expected[4] = {-2.1725, -0.6802, 0.4278, 1.5602};
    // The form's steps list the four roots of the quartic: μ_min = 0.4278 is
    // used, the two negative ones are no friction coefficients, and 1.5602 is
    // extraneous (by hand: tanθ = μ = 1.5602 with v0 of (34) gives
    // v_x+ = −11.47 m/s). They also list the two roots of (43): 1.99 used
    // (Fig. 8), 11.93 extraneous (v_x+ = −31.0 m/s at θ = 0).
    const EvalResult r = run("throw-flight-searle", {}, true);
    const std::map<double, std::string> statusOf = {{-2.1725, "negative"}, {-0.6802, "negative"}, {0.4278, "used"},
                                                    {1.5602, "extraneous"}, {1.99, "used"}, {11.93, "extraneous"}};
    int listed = 0;
    for (const auto& step : r.steps) {
        if (!step.isRoot()) {
            continue;
        }
        ++listed;
        bool known = false;
        for (const auto& [value, status] : statusOf) {
            if (std::abs(step.value - value) <= 0.005) {
                known = true;
                QCOMPARE(step.status.code, status);
                QCOMPARE(step.kind == Step::Kind::usedRoot, status == "used");
                QCOMPARE(step.kind == Step::Kind::rejectedRoot, status != "used");
            }
        }
        QVERIFY2(known, qPrintable(QString::number(step.value)));
        QCOMPARE(step.symbol, std::string(std::abs(step.value - 1.99) <= 0.005 || step.value > 11 ? "μ (θ = 0)" : "μ"));
    }
    QCOMPARE(listed, 6);
    for (int i = 0; i < 4; ++i) {
        QVERIFY(std::abs(roots[static_cast<std::size_t>(i)] - expected[i]) <= 0.00005);
        QVERIFY(std::abs(evaluatePolynomial(a, roots[static_cast<std::size_t>(i)])) < 1e-9);
    }
}

void TestBatista::theta_critNullForMuAtLeastOne() {
    const EvalResult r = run("throw-searle", {{"mu", 1.2}});
    QVERIFY(r.ok());
    QVERIFY(!r.output(formById("throw-searle").outputIndex("theta_crit")).has_value());
    bool warned = false;
    for (const auto& w : r.warnings) {
        warned = warned || w.parameter == "theta_crit";
    }
    QVERIFY(warned);
}

void TestBatista::stopsAtLandingWarns() {
    // A steep downward launch at high friction: v_x + μ v_y < 0 at landing.
    const EvalResult r = run("throw-analysis", {{"theta", -10}, {"mu", 2.5}, {"h", 1.5}, {"vc0", 20}});
    QVERIFY(r.ok());
    QCOMPARE(outputOf("throw-analysis", r, "s2"), 0.0);
    QCOMPARE(outputOf("throw-analysis", r, "vxp"), 0.0);
    bool warned = false;
    for (const auto& w : r.warnings) {
        warned = warned || w.code == code::applicability;
    }
    QVERIFY(warned);
}

void TestBatista::domainErrors_data() {
    columns<QString, QString, QString, QString>("form", "inputs", "code", "parameter");
    QTest::newRow("searle-sp-too-short") << "throw-searle" << "sp=2" << code::noSolution << "sp";
    QTest::newRow("searle-downhill-too-steep") << "throw-searle" << "p=-30 mu=0.2" << code::noSolution << "mu";
    QTest::newRow("analysis-mu-out-of-range") << "throw-analysis" << "mu=4" << code::outOfRange << "mu";
    QTest::newRow("analysis-negative-mass") << "throw-analysis" << "mc=-5" << code::outOfRange << "mc";
    QTest::newRow("reconstruction-theta-steep-down") << "throw-reconstruction" << "theta=-80 mu=0.6" << code::noSolution << "theta";
    QTest::newRow("flight-ground-before-contact") << "throw-flight" << "s_ground=1.5" << code::noSolution << "s_ground";
    QTest::newRow("flight-sp-shorter-than-flight") << "throw-flight" << "sp=10" << code::outOfRange << "sp";
    QTest::newRow("flight-incompatible") << "throw-flight" << "s_ground=2.2 mu=0.6 p=-10" << code::noSolution << "s_ground";
    QTest::newRow("flight-searle-zero-height") << "throw-flight-searle" << "h=0" << code::outOfRange << "h";
}

void TestBatista::domainErrors() {
    QFETCH(QString, form);
    QFETCH(QString, inputs);
    QFETCH(QString, code);
    QFETCH(QString, parameter);
    const std::string formId = form.toStdString();
    const EvalResult r = run(formId.c_str(), parseOverrides(inputs));
    QVERIFY(!r.ok());
    QCOMPARE(QString::fromStdString(r.error->code), code);
    QCOMPARE(QString::fromStdString(r.error->parameter), parameter);
    QVERIFY(!r.error->english().empty());
    QCOMPARE(r.definedMask, 0U);
}

namespace {

independent::Case randomCase(std::mt19937_64& rng) {
    auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
    independent::Case c{};
    c.mc = uniform(800, 3000);
    c.mp = uniform(20, 120);
    c.vc0 = uniform(15, 120);
    c.eta = uniform(0.7, 1.2);
    c.t0 = uniform(0, 0.4);
    c.s0 = uniform(0, 3);
    c.h = uniform(0.5, 1.6);
    c.theta = uniform(-5, 35);
    c.p = uniform(-8, 12);
    c.mu = uniform(0.4, 1.2);
    c.g = 9.81;
    return c;
}

Overrides overridesOf(const independent::Case& c) {
    return {{"mc", c.mc}, {"mp", c.mp}, {"vc0", c.vc0}, {"eta", c.eta}, {"t0", c.t0}, {"s0", c.s0},
            {"h", c.h}, {"theta", c.theta}, {"p", c.p}, {"mu", c.mu}, {"g", c.g}};
}

bool relativelyClose(double a, double b, double tolerance) {
    return std::abs(a - b) <= tolerance * std::max(1.0, std::max(std::abs(a), std::abs(b)));
}

} // namespace

void TestBatista::forwardMatchesIndependent() {
    std::mt19937_64 rng(20081106);
    int compared = 0;
    for (int i = 0; i < 500; ++i) {
        const auto c = randomCase(rng);
        const auto expected = independent::forward(c);
        const EvalResult r = run("throw-analysis", overridesOf(c));
        QVERIFY2(r.ok(), qPrintable(describe(r)));
        if (expected.vxp <= 0) {
            continue;
        }
        const char* f = "throw-analysis";
        QVERIFY(relativelyClose(outputOf(f, r, "v0"), expected.v0 * 3.6, 1e-7));
        QVERIFY(relativelyClose(outputOf(f, r, "t1"), expected.t1, 1e-7));
        QVERIFY(relativelyClose(outputOf(f, r, "s1"), expected.s1, 1e-7));
        QVERIFY(relativelyClose(outputOf(f, r, "vy"), expected.vy * 3.6, 1e-7));
        QVERIFY(relativelyClose(outputOf(f, r, "vxp"), expected.vxp * 3.6, 1e-7));
        QVERIFY(relativelyClose(outputOf(f, r, "s2"), expected.s2, 1e-7));
        QVERIFY(relativelyClose(outputOf(f, r, "tp"), expected.tp, 1e-7));
        QVERIFY(relativelyClose(outputOf(f, r, "sp"), expected.sp, 1e-7));
        ++compared;
    }
    QVERIFY(compared > 400);
}

void TestBatista::closedFormsEqualPhaseSums() {
    std::mt19937_64 rng(19);
    for (int i = 0; i < 500; ++i) {
        const auto c = randomCase(rng);
        const double theta = c.theta * std::numbers::pi / 180, p = c.p / 100;
        const double v0 = batista::launchSpeed(c.vc0 / 3.6, c.mc, c.mp, c.eta);
        const auto phases = batista::throwPhases(v0, theta, c.t0, c.s0, c.h, p, c.mu, c.g);
        if (phases.stopsAtLanding) {
            continue;
        }
        QVERIFY(relativelyClose(phases.tp, batista::totalTimeClosed(v0, theta, c.t0, p, c.mu, c.g), 1e-12));  // (19)
        QVERIFY(relativelyClose(phases.sp, batista::totalDistanceClosed(v0, theta, c.s0, c.h, p, c.mu, c.g), 1e-12));  // (20)
    }
}

void TestBatista::reconstructionInvertsForward() {
    std::mt19937_64 rng(7);
    for (int i = 0; i < 500; ++i) {
        const auto c = randomCase(rng);
        const EvalResult f = run("throw-analysis", overridesOf(c));
        QVERIFY(f.ok());
        if (outputOf("throw-analysis", f, "vxp") <= 0) {
            continue;
        }
        const double sp = outputOf("throw-analysis", f, "sp");
        const EvalResult r = run("throw-reconstruction",
                                 {{"mc", c.mc}, {"mp", c.mp}, {"eta", c.eta}, {"s0", c.s0}, {"h", c.h},
                                  {"theta", c.theta}, {"p", c.p}, {"mu", c.mu}, {"sp", sp}});
        QVERIFY2(r.ok(), qPrintable(describe(r)));
        QVERIFY(relativelyClose(outputOf("throw-reconstruction", r, "vc0"), c.vc0, 1e-9));
    }
}

void TestBatista::reconstructionMatchesIndependentInverse() {
    // Inverse by bisection on the independent forward model, to 1e-7 relative.
    std::mt19937_64 rng(11);
    for (int i = 0; i < 100; ++i) {
        auto c = randomCase(rng);
        const double sp = independent::forward(c).sp;
        if (independent::forward(c).vxp <= 0) {
            continue;
        }
        const double expected = independent::launchSpeedFor(c, sp);
        const EvalResult r = run("throw-reconstruction",
                                 {{"mc", c.mc}, {"mp", c.mp}, {"eta", c.eta}, {"s0", c.s0}, {"h", c.h},
                                  {"theta", c.theta}, {"p", c.p}, {"mu", c.mu}, {"sp", sp}});
        QVERIFY(r.ok());
        QVERIFY(relativelyClose(outputOf("throw-reconstruction", r, "vc0"), expected, 1e-7));
    }
}

void TestBatista::sensitivitiesEqualFiniteDifferences() {
    // f_k = (ξ_k / f) ∂f/∂ξ_k of eq. (23), by central differences.
    std::mt19937_64 rng(55);
    for (int i = 0; i < 300; ++i) {
        const auto c = randomCase(rng);
        const double sp = c.s0 + c.mu * c.h + std::uniform_real_distribution<double>(2, 40)(rng);
        double x[6] = {c.h, sp, c.s0 + 0.5, c.p / 100 + 0.01, c.theta * std::numbers::pi / 180 + 0.01, c.mu};
        auto f = [&](const double* v) {
            return batista::launchSpeedForThrow(v[1], v[2], v[0], v[4], v[3], v[5], 9.81);
        };
        const auto analytic = batista::sensitivities(x[1], x[2], x[0], x[4], x[3], x[5]);
        const double a[6] = {analytic.h, analytic.sp, analytic.s0, analytic.p, analytic.theta, analytic.mu};
        const double base = f(x);
        for (int k = 0; k < 6; ++k) {
            double up[6], down[6];
            std::copy(x, x + 6, up);
            std::copy(x, x + 6, down);
            const double step = 1e-6 * std::max(1e-3, std::abs(x[k]));
            up[k] += step;
            down[k] -= step;
            const double numeric = x[k] / base * (f(up) - f(down)) / (2 * step);
            QVERIFY2(std::abs(numeric - a[k]) <= 1e-6 * std::max(1.0, std::abs(a[k])),
                     qPrintable(QStringLiteral("k=%1 analytic %2 numeric %3").arg(k).arg(a[k]).arg(numeric)));
        }
    }
}

void TestBatista::searleBoundsAreExtremesOverTheta() {
    // (34) is the minimum of (23) over θ, and (30) its value at θ = 0 and θ*.
    std::mt19937_64 rng(3);
    for (int i = 0; i < 200; ++i) {
        const auto c = randomCase(rng);
        const double p = c.p / 100, sp = c.s0 + c.mu * c.h + 10;
        const double vmin = batista::searleMinLaunchSpeed(sp, c.s0, c.h, p, c.mu, c.g);
        const double vmax = batista::searleMaxLaunchSpeed(sp, c.s0, c.h, p, c.mu, c.g);
        double lowest = 1e300;
        for (int k = 0; k <= 20000; ++k) {
            const double theta = k * (std::numbers::pi / 2 - 1e-3) / 20000;
            lowest = std::min(lowest, batista::launchSpeedForThrow(sp, c.s0, c.h, theta, p, c.mu, c.g));
        }
        QVERIFY(relativelyClose(lowest, vmin, 1e-7));
        QVERIFY(relativelyClose(batista::launchSpeedForThrow(sp, c.s0, c.h, 0, p, c.mu, c.g), vmax, 1e-12));
        if (const auto critical = batista::criticalAngle(c.mu)) {
            QVERIFY(relativelyClose(batista::launchSpeedForThrow(sp, c.s0, c.h, *critical, p, c.mu, c.g), vmax, 1e-9));
        }
    }
}

void TestBatista::flightRecoversLaunch() {
    // Forward model → (s0 + s1, sP) → throw-flight gives back θ and v_C0 (one of the roots).
    std::mt19937_64 rng(23);
    int checked = 0;
    for (int i = 0; i < 300; ++i) {
        auto c = randomCase(rng);
        c.theta = std::uniform_real_distribution<double>(2, 40)(rng);
        const auto t = independent::forward(c);
        if (t.vxp <= 0 || t.s1 <= 0.5) {
            continue;
        }
        const EvalResult r = run("throw-flight", {{"mc", c.mc}, {"mp", c.mp}, {"eta", c.eta}, {"s0", c.s0},
                                                  {"h", c.h}, {"p", c.p}, {"mu", c.mu},
                                                  {"s_ground", c.s0 + t.s1}, {"sp", t.sp}});
        QVERIFY2(r.ok(), qPrintable(describe(r)));
        const double theta = outputOf("throw-flight", r, "theta");
        const double alt = r.output(formById("throw-flight").outputIndex("theta_alt")).value_or(1e9);
        const bool first = relativelyClose(theta, c.theta, 1e-7);
        QVERIFY2(first || relativelyClose(alt, c.theta, 1e-7),
                 qPrintable(QStringLiteral("θ %1 / %2, expected %3").arg(theta).arg(alt).arg(c.theta)));
        const char* vc0 = first ? "vc0" : "vc0_alt";
        QVERIFY(relativelyClose(outputOf("throw-flight", r, vc0), c.vc0, 1e-7));
        ++checked;
    }
    QVERIFY(checked > 200);
}

void TestBatista::flightSearleRootSatisfiesCompatibility() {
    // μ_min with tanθ = μ satisfies the corrected eq. (38) (erratum B3).
    std::mt19937_64 rng(31);
    int checked = 0;
    for (int i = 0; i < 300; ++i) {
        auto c = randomCase(rng);
        const auto t = independent::forward(c);
        if (t.vxp <= 0 || t.s1 <= 0.5) {
            continue;
        }
        const EvalResult r = run("throw-flight-searle", {{"mc", c.mc}, {"mp", c.mp}, {"eta", c.eta}, {"s0", c.s0},
                                                         {"h", c.h}, {"p", c.p}, {"s_ground", c.s0 + t.s1}, {"sp", t.sp}});
        if (!r.ok()) {
            continue;
        }
        const double mu = outputOf("throw-flight-searle", r, "mu_min");
        const double p = c.p / 100, s1 = t.s1, s = t.sp - c.s0;
        const double lhs = std::pow((s1 + p * c.h) * (1 + mu * mu), 2);
        const double rhs = 4 * (p + mu) * (s1 * mu + c.h) * (1 - p * mu) * (s - mu * c.h);
        QVERIFY(relativelyClose(lhs, rhs, 1e-9));
        // Its launch speed from (34) equals (36) at tanθ = μ.
        const double v34 = batista::searleMinLaunchSpeed(t.sp, c.s0, c.h, p, mu, 9.81);
        const double v36 = batista::launchSpeedForFlight(s1, c.h, std::atan(mu), p, 9.81);
        QVERIFY(relativelyClose(v34, v36, 1e-9));
        ++checked;
    }
    QVERIFY(checked > 100);
}

namespace {

// throw-analysis (Fig. 2) at display values, through the form's own
// evaluation but without its input ranges (a root μ of (43) may exceed the
// form's μ ≤ 3); t0 = 0 (no distance depends on it).
EvalResult analysisAt(double mc, double mp, double vc0, double eta, double s0, double h, double thetaDeg, double p,
                      double mu, double g) {
    // Evaluation units (InputSpec::toEvaluation): SI, except that angles stay in degrees.
    const double si[] = {mc, mp, vc0 / 3.6, eta, 0, s0, h, thetaDeg, p / 100, mu, g};
    EvalResult r;
    formById("throw-analysis").evaluate(si, r, false);
    return r;
}

bool relativeTo(double value, double reference, double tolerance) {
    return std::abs(value - reference) <= tolerance * std::abs(reference);
}

// The inputs common to the two flight forms, at random; s_ground and sp
// either from the independent forward model at a random launch (a case with
// a solution) or anywhere in a box (roots of every kind).
struct FlightCase {
    double mc, mp, eta, s0, h, p, mu, sGround, sp, g;
    double trueTheta = std::numeric_limits<double>::quiet_NaN();  // the launch that made the case, when known
};

// The measured quantities of a case as the inputs of throw-flight (with μ)
// or of throw-flight-searle (without).
Overrides flightInputs(const FlightCase& f, bool withMu) {
    Overrides in{{"mc", f.mc}, {"mp", f.mp}, {"eta", f.eta}, {"s0", f.s0},
                 {"h", f.h},   {"p", f.p},   {"s_ground", f.sGround}, {"sp", f.sp}};
    if (withMu) {
        in["mu"] = f.mu;
    }
    return in;
}

// A root (μ, θ, v_C0) fed into throw-analysis: empty when it gives back the
// case's s_ground and sp to 1e-9 relative, else what it gives instead.
QString throwMismatch(const FlightCase& f, double mu, double thetaDeg, double vc0) {
    const EvalResult back = analysisAt(f.mc, f.mp, vc0, f.eta, f.s0, f.h, thetaDeg, f.p, mu, f.g);
    if (!back.ok()) {
        return QStringLiteral("throw-analysis fails: ") + describe(back);
    }
    const double sGround = outputOf("throw-analysis", back, "s_ground");
    const double sp = outputOf("throw-analysis", back, "sp");
    if (relativeTo(sGround, f.sGround, 1e-9) && relativeTo(sp, f.sp, 1e-9)) {
        return {};
    }
    return QStringLiteral("s_ground %1 / %2, sp %3 / %4")
        .arg(sGround, 0, 'g', 17).arg(f.sGround, 0, 'g', 17).arg(sp, 0, 'g', 17).arg(f.sp, 0, 'g', 17);
}

FlightCase randomFlightCase(std::mt19937_64& rng, bool fromForward, bool searle) {
    auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
    FlightCase f{};
    f.mc = uniform(800, 3000);
    f.mp = uniform(20, 120);
    f.eta = uniform(0.7, 1.2);
    f.s0 = uniform(0, 3);
    f.h = uniform(0.5, 1.6);
    f.p = uniform(-10, 12);
    f.mu = uniform(0.3, 1.2);
    f.g = 9.81;
    if (fromForward) {
        independent::Case c{f.mc, f.mp, uniform(15, 110), f.eta, 0, f.s0, f.h, 0, f.p, f.mu, f.g};
        // The Searle forms assume tanθ = μ (their minimum); else any launch.
        c.theta = searle ? std::atan(f.mu) * 180 / std::numbers::pi : uniform(-5, 45);
        const auto t = independent::forward(c);
        f.sGround = f.s0 + t.s1;
        f.sp = t.sp;
        f.trueTheta = t.vxp > 0 && t.s1 > 0 ? c.theta : f.trueTheta;
    } else {
        f.sGround = f.s0 + uniform(0.3, 25);
        f.sp = f.sGround + uniform(0, 25);
    }
    return f;
}

// Runs throw-flight (searle false, with the case's μ) or throw-flight-searle
// on 10,000 random cases, every other one made by the forward model, which
// the form must solve; calls check(i, case, result) for each case solved.
// Stops at the first failed check.
template <typename Check>
void forEachSolvedFlightCase(std::uint64_t seed, bool searle, Check check) {
    std::mt19937_64 rng(seed);
    const char* formId = searle ? "throw-flight-searle" : "throw-flight";
    for (int i = 0; i < 10000 && !QTest::currentTestFailed(); ++i) {
        const bool fromForward = i % 2 == 0;
        const FlightCase f = randomFlightCase(rng, fromForward, searle);
        if (f.sGround <= f.s0 || f.sp < f.sGround) {
            continue;
        }
        const EvalResult r = run(formId, flightInputs(f, !searle), true);
        // Forward model: the case's own launch (its own μ, for a Searle form) is a physical root.
        QVERIFY2(r.ok() || std::isnan(f.trueTheta), qPrintable(describe(r)));
        if (r.ok()) {
            check(i, f, r);
        }
    }
}

} // namespace

void TestBatista::flightRootsReproduceTheThrow() {
    // INTERFACE.md: every root throw-flight reports (theta with v0 and vc0,
    // theta_alt with v0_alt and vc0_alt), fed into throw-analysis, gives back
    // s_ground and sp to 1e-9 relative; a root listed as extraneous does not;
    // and a case made by the forward model gets its launch angle back.
    int reported = 0, alternatives = 0, extraneous = 0, recovered = 0;
    const FormSpec& form = formById("throw-flight");
    forEachSolvedFlightCase(17, false, [&](int i, const FlightCase& f, const EvalResult& r) {
        const int recoveredBefore = recovered;
        for (const auto& [theta, vc0] : {std::pair{"theta", "vc0"}, std::pair{"theta_alt", "vc0_alt"}}) {
            const auto angle = r.output(form.outputIndex(theta));
            const auto speed = r.output(form.outputIndex(vc0));
            QCOMPARE(angle.has_value(), speed.has_value());
            if (!angle) {
                continue;
            }
            const QString mismatch = throwMismatch(f, f.mu, *angle, *speed);
            QVERIFY2(mismatch.isEmpty(), qPrintable(QStringLiteral("case %1, %2 = %3°: ").arg(i).arg(QLatin1String(theta))
                                                        .arg(*angle, 0, 'g', 17) + mismatch));
            ++reported;
            alternatives += theta == std::string_view("theta_alt");
            if (!std::isnan(f.trueTheta) && std::abs(*angle - f.trueTheta) <= 1e-7 * std::max(1.0, std::abs(f.trueTheta))) {
                ++recovered;
            }
        }
        if (!std::isnan(f.trueTheta)) {
            QVERIFY2(recovered == recoveredBefore + 1,
                     qPrintable(QStringLiteral("case %1: θ %2 not recovered (%3)").arg(i).arg(f.trueTheta, 0, 'g', 17)
                                    .arg(outputOf("throw-flight", r, "theta"), 0, 'g', 17)));
        }
        // A root listed as extraneous, with its launch speed from (36) written
        // out here: the independent forward model has the pedestrian stop at
        // landing (v_x+ < 0), and Fig. 2's analysis ends the throw at the
        // first ground impact, short of sp.
        for (const auto& step : r.steps) {
            if (step.kind != Step::Kind::rejectedRoot || step.status.code != "extraneous") {
                continue;
            }
            const double t = step.value, p = f.p / 100, s1 = f.sGround - f.s0;
            const double v0 = (s1 + p * f.h) * std::sqrt(f.g * (1 + t * t) / (2 * (s1 * t + f.h) * (1 - p * t) * std::sqrt(1 + p * p)));
            const double vc0 = 3.6 * v0 * (1 + f.mp / f.mc) / f.eta;
            const double thetaDeg = std::atan(t) * 180 / std::numbers::pi;
            const independent::Case c{f.mc, f.mp, vc0, f.eta, 0, f.s0, f.h, thetaDeg, f.p, f.mu, f.g};
            QVERIFY2(independent::forward(c).vxp < 0, qPrintable(QStringLiteral("case %1: tanθ %2").arg(i).arg(t)));
            const EvalResult back = analysisAt(f.mc, f.mp, vc0, f.eta, f.s0, f.h, thetaDeg, f.p, f.mu, f.g);
            QVERIFY(back.ok());
            QCOMPARE(outputOf("throw-analysis", back, "sp"), outputOf("throw-analysis", back, "s_ground"));
            QVERIFY(f.sp == f.sGround || outputOf("throw-analysis", back, "sp") < f.sp);
            ++extraneous;
        }
    });
    if (QTest::currentTestFailed()) {
        return;
    }
    // Every case made by the forward model got its launch back (both halves of
    // the loop ran), and the rule had roots to reject.
    QVERIFY2(recovered >= 4000, qPrintable(QString::number(recovered)));
    QVERIFY2(reported >= 7000, qPrintable(QString::number(reported)));
    QVERIFY2(extraneous >= 1000, qPrintable(QString::number(extraneous)));
    qInfo("throw-flight: %d roots reported (%d as theta_alt), %d extraneous roots rejected, %d launches recovered",
          reported, alternatives, extraneous, recovered);
}

void TestBatista::flightSearleRootsReproduceTheThrow() {
    // The same for throw-flight-searle: mu_min with tanθ = μ and v0_min
    // (vc0_min), and mu_horizontal with θ = 0 and v0_max_horizontal
    // (vc0_max_horizontal), fed into throw-analysis, give back s_ground and sp.
    int reported = 0, horizontal = 0, extraneous = 0, lower = 0;
    const FormSpec& form = formById("throw-flight-searle");
    forEachSolvedFlightCase(45, true, [&](int i, const FlightCase& f, const EvalResult& r) {
        const auto check = [&](double mu, double thetaDeg, double vc0, const char* what) {
            const QString mismatch = throwMismatch(f, mu, thetaDeg, vc0);
            QVERIFY2(mismatch.isEmpty(), qPrintable(QStringLiteral("case %1, %2 μ = %3: ").arg(i).arg(QLatin1String(what))
                                                        .arg(mu, 0, 'g', 17) + mismatch));
        };
        const double muMin = *r.output(form.outputIndex("mu_min"));
        // tanθ = μ: theta_min is atan(mu_min).
        QVERIFY(relativelyClose(*r.output(form.outputIndex("theta_min")), std::atan(muMin) * 180 / std::numbers::pi, 1e-12));
        check(muMin, *r.output(form.outputIndex("theta_min")), *r.output(form.outputIndex("vc0_min")), "mu_min");
        ++reported;
        if (!std::isnan(f.trueTheta)) {
            // μ_min is the smallest physical root: at most the case's own μ.
            QVERIFY(muMin <= f.mu * (1 + 1e-9));
            lower += muMin < f.mu * (1 - 1e-6);
        }
        if (const auto muH = r.output(form.outputIndex("mu_horizontal"))) {
            check(*muH, 0, *r.output(form.outputIndex("vc0_max_horizontal")), "mu_horizontal");
            ++reported;
            ++horizontal;
        }
        for (const auto& step : r.steps) {
            extraneous += step.kind == Step::Kind::rejectedRoot && step.status.code == "extraneous";
        }
    });
    if (QTest::currentTestFailed()) {
        return;
    }
    QVERIFY2(reported >= 7000, qPrintable(QString::number(reported)));
    QVERIFY2(horizontal >= 3000, qPrintable(QString::number(horizontal)));
    QVERIFY2(extraneous >= 1000, qPrintable(QString::number(extraneous)));
    qInfo("throw-flight-searle: %d roots reported (%d of (43)), %d extraneous roots rejected, %d cases with a smaller physical μ",
          reported, horizontal, extraneous, lower);
}

QTEST_APPLESS_MAIN(TestBatista)
#include "test_batista.moc"
