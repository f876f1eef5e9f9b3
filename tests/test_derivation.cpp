// Derivations (core/expr.h, core/derivation.h): the grammar and the
// renderings, and for every form with a derive function, at its defaults,
// at every combination of its choices and at 200 random valid points: each
// cell's expr text evaluates from the earlier cells to its value, every
// output is a cell holding evaluate()'s value, and the LaTeX keeps to the
// typesetter's subset. Hand-computed values from the standard close it.
#include "derivation.h"
#include "derivation_checks.h"
#include "registry.h"
#include "test_support.h"

#include <QtTest>

#include <cmath>
#include <random>

using namespace crashspeed;
using namespace crashspeed::testing;

Q_DECLARE_METATYPE(crashspeed::testing::Overrides)

namespace {

// The defaults with every combination of the choices.
std::vector<std::vector<double>> choiceCombinations(const FormSpec& form) {
    std::vector<std::vector<double>> points{form.defaults()};
    for (std::size_t i = 0; i < form.inputs.size(); ++i) {
        const std::size_t options = form.inputs[i].choices.size();
        std::vector<std::vector<double>> next;
        for (const auto& point : points) {
            for (std::size_t option = 0; option < std::max<std::size_t>(options, 1); ++option) {
                next.push_back(point);
                if (options > 0) {
                    next.back()[i] = static_cast<double>(option);
                }
            }
        }
        points = std::move(next);
    }
    return points;
}

// Each numeric input at its closed ends (the others at their defaults), and
// every input at its closed minimum at each combination of choices: the
// branches for zero distances (x = 0 and h = 0 of rows 9 and 11).
std::vector<std::vector<double>> edges(const FormSpec& form) {
    std::vector<std::vector<double>> points;
    for (auto lowest : choiceCombinations(form)) {
        for (std::size_t i = 0; i < form.inputs.size(); ++i) {
            const InputSpec& input = form.inputs[i];
            if (input.isChoice()) {
                continue;
            }
            for (const auto& [end, open] : {std::pair{input.min, input.minOpen}, std::pair{input.max, input.maxOpen}}) {
                if (!open && std::isfinite(end)) {
                    points.push_back(form.defaults());
                    points.back()[i] = end;
                }
            }
            if (!input.minOpen) {
                lowest[i] = input.min;
            }
        }
        points.push_back(lowest);
    }
    return points;
}

std::vector<double> randomPoint(const FormSpec& form, std::mt19937_64& rng) {
    std::vector<double> values;
    for (const auto& input : form.inputs) {
        if (input.isChoice()) {
            values.push_back(static_cast<double>(std::uniform_int_distribution<std::size_t>(0, input.choices.size() - 1)(rng)));
            continue;
        }
        const double lo = input.minOpen ? std::nextafter(input.min, input.max) : input.min;
        const double hi = std::isfinite(input.max) ? input.max : lo + 1000;
        values.push_back(std::uniform_real_distribution<double>(lo, hi)(rng));
    }
    return values;
}

double cellValue(const Derivation& d, const char* id) {
    const auto v = d.value(id);
    return v ? *v : std::nan("");
}

} // namespace

class TestDerivation : public QObject {
    Q_OBJECT

private slots:
    void grammar_data();
    void grammar();
    void roundTrip();
    void malformed();
    void texSymbols_data();
    void texSymbols();
    void renderings();
    void everyForm();
    void errors();
    void handChecked_data();
    void handChecked();
};

void TestDerivation::grammar_data() {
    // value NaN: null.
    columns<QString, double>("text", "value");
    QTest::newRow("interface-example") << "(1 + 80 / 1460) * 13.5 / 0.9" << (1 + 80.0 / 1460) * 13.5 / 0.9;
    QTest::newRow("power-right-assoc") << "2^3^2" << 512.0;
    QTest::newRow("power-binds-tightest") << "-2^2" << -4.0;
    QTest::newRow("negative-exponent") << "2^-1 * 4" << 2.0;
    QTest::newRow("branch-of-root") << "(-3 - sqrt(9 - 8)) / (2 * 1)" << -2.0;
    QTest::newRow("atan2") << "atan2(1, 1) * 4" << M_PI;
    QTest::newRow("min-max") << "min(3, 1, 2) + max(1, 5)" << 6.0;
    QTest::newRow("posroot-quadratic") << "posroot(1, 0, -4)" << 2.0;
    QTest::newRow("posroot-linear") << "posroot(2, -3)" << 1.5;
    QTest::newRow("posroot-none") << "posroot(1, 3, 2)" << std::nan("");
    QTest::newRow("posroot-quartic") << "posroot(1, 0, -5, 0, 4)" << 1.0;
    QTest::newRow("functions") << "exp(ln(2)) + abs(-1) + cos(pi) + asin(1) - acos(0) + tan(0) + atan(0) + sin(0)" << 2.0;
    QTest::newRow("sqrt-negative") << "sqrt(-1)" << std::nan("");
    QTest::newRow("division-by-zero") << "1 / 0" << std::nan("");
    QTest::newRow("c-numbers") << "1e3 + .5 + 2.5E-1" << 1000.75;
}

void TestDerivation::grammar() {
    QFETCH(QString, text);
    QFETCH(double, value);
    const expr::ParseResult parsed = expr::parse(text.toStdString());
    QVERIFY2(parsed.ok(), parsed.error.c_str());
    const auto got = expr::evaluate(parsed.expr, nullptr);
    QCOMPARE(got.has_value(), !std::isnan(value));
    if (got) {
        QVERIFY2(closeTo(*got, value, 1e-15), digits17(*got).c_str());
    }
}

// toText gives back the very tree: the same text again, the same value to the bit.
void TestDerivation::roundTrip() {
    using namespace expr;
    const Expr a = ref("a");
    const Expr b = ref("b");
    const Expr c = ref("c");
    const std::vector<std::pair<Expr, std::string>> cases = {
        {a + (b + c), "a + (b + c)"},     {a - (b - c), "a - (b - c)"},     {(a - b) - c, "a - b - c"},
        {a / (b * c), "a / (b * c)"},     {a * b / c, "a * b / c"},         {-(a * b), "-(a * b)"},
        {-a * b, "-a * b"},               {a * -b, "a * (-b)"},             {pow(a, pow(b, c)), "a^b^c"},
        {pow(pow(a, b), c), "(a^b)^c"},   {pow(num(-2), a), "(-2)^a"},      {-pow(a, 2), "-a^2"},
        {a * pi() / 180, "a * pi / 180"}, {posroot(a, b, -1), "posroot(a, b, -1)"},
        {num(0.1) + 1e-300, "0.1 + 1e-300"},
    };
    const std::map<std::string, std::optional<double>> values = {{"a", 1.7}, {"b", 0.3}, {"c", 2.9}};
    const auto lookup = [&values](std::string_view id) { return values.at(std::string(id)); };
    for (const auto& [tree, text] : cases) {
        QCOMPARE(toText(tree), text);
        const ParseResult parsed = parse(text);
        QVERIFY2(parsed.ok(), text.c_str());
        QCOMPARE(toText(parsed.expr), text);
        QCOMPARE(evaluate(parsed.expr, lookup), evaluate(tree, lookup));
    }
}

void TestDerivation::malformed() {
    for (const char* text : {"", "1 +", "sin 2", "(a", "a b", "min(1)", "posroot(1, 2, 3, 4, 5, 6)", "foo(1)", "pi(2)",
                             "2 ** 3", "a,b", "1e", "atan2(1)"}) {
        QVERIFY2(!expr::parse(text).ok(), text);
    }
}

void TestDerivation::texSymbols_data() {
    columns<QString, QString, QString>("plain", "tex", "unicode");
    QTest::newRow("greek-index") << "φ1" << "\\varphi_{1}" << "φ₁";
    QTest::newRow("two-digits") << "x10" << "x_{10}" << "x₁₀";
    QTest::newRow("underscore") << "v_C0" << "v_{C0}" << "v_C0";
    QTest::newRow("greek") << "μ" << "\\mu" << "μ";
    QTest::newRow("rider") << "m_p" << "m_{p}" << "mₚ";
    QTest::newRow("greek-letter-index") << "θp" << "\\theta_{p}" << "θₚ";
    QTest::newRow("word-index") << "θ_min" << "\\theta_{\\mathrm{min}}" << "θₘᵢₙ";
    QTest::newRow("outside-the-rule") << "s0+s1" << "\\text{s0+s1}" << "s0+s1";
}

void TestDerivation::texSymbols() {
    QFETCH(QString, plain);
    QFETCH(QString, tex);
    QFETCH(QString, unicode);
    QCOMPARE(QString::fromStdString(expr::texSymbol(plain.toStdString())), tex);
    QCOMPARE(QString::fromStdString(expr::plainSymbol(tex.toStdString())), unicode);
}

// The three renderings of Table A.1 row 1 at its defaults (Fig. A.2: x1 = 0.4 m).
void TestDerivation::renderings() {
    const FormSpec& form = formById("gbt-frontal");
    const Derivation d = derive(form, form.defaults());
    const DerivationCell* x1 = d.find("x1");
    const DerivationCell* u1 = d.find("u1");
    QVERIFY(x1 != nullptr && u1 != nullptr);
    QCOMPARE(d.exprText(*x1), std::string("(x10 + x11) / 2"));
    QCOMPARE(d.tex(*x1), std::string("\\frac{x_{10} + x_{11}}{2}"));
    QCOMPARE(d.substitutedTex(*x1), std::string("\\frac{0.3 + 0.5}{2}"));
    QCOMPARE(d.substitutedTex(*x1, true), std::string("\\frac{0.3\\,\\mathrm{m} + 0.5\\,\\mathrm{m}}{2}"));
    QCOMPARE(d.plainText(*x1), std::string("x₁ = (x₁₀ + x₁₁)/2 = 0.4 m"));
    QCOMPARE(d.tex(*u1), std::string("\\sqrt{2 \\varphi_{1} g s_{1} k_{1}}"));
    QCOMPARE(d.substitutedTex(*u1), std::string("\\sqrt{2 \\times 0.7 \\times 9.8 \\times 3 \\times 1}"));
    QCOMPARE(texValue(-3.14159, "km/h").tex, std::string("\\left(-3.142\\,\\mathrm{km/h}\\right)"));
    QCOMPARE(texValue(20, "deg").tex, std::string("20\\text{°}"));
    QCOMPARE(texValue(1.23456e-7, "").tex, std::string("1.235 \\times 10^{-7}"));
    QCOMPARE(d.choices.size(), std::size_t{2});
    QCOMPARE(d.choices[0].choice, std::string("a2"));
}

void TestDerivation::everyForm() {
    std::mt19937_64 rng(14);
    int covered = 0;
    QStringList skipped;
    for (const FormSpec& form : forms()) {
        if (form.derive == nullptr) {
            skipped << QString::fromStdString(form.id);
            continue;
        }
        ++covered;
        // The choices at the defaults, the ends of the ranges, then random points until 200 of them
        // evaluate (those that give an error are checked too: the same error).
        std::vector<std::vector<double>> fixed = choiceCombinations(form);
        const std::size_t combinations = fixed.size();
        for (auto& point : edges(form)) {
            fixed.push_back(std::move(point));
        }
        int evaluated = 0;
        int draws = 0;
        const int wanted = casesFor(200);
        for (std::size_t i = 0; i < fixed.size() || (evaluated < wanted && draws < 4000); ++i) {
            const bool random = i >= fixed.size();
            const std::vector<double> point = random ? randomPoint(form, rng) : fixed[i];
            draws += random ? 1 : 0;
            const std::string problem = derivationProblem(form, point);
            const std::string where = form.id + (random ? " random #" + std::to_string(draws) : " fixed point #" + std::to_string(i));
            QVERIFY2(problem.empty(), (where + ": " + problem).c_str());
            evaluated += random && evaluate(form, point, false, true).ok() ? 1 : 0;
        }
        qInfo("%s: %zu combinations of choices, %zu points at the ends of the ranges, %d random points evaluated (of %d drawn; the others give evaluate()'s error, checked too)",
              form.id.c_str(), combinations, fixed.size() - combinations, evaluated, draws);
        QVERIFY2(evaluated == wanted, form.id.c_str());
    }
    qInfo("%d forms with a derivation; skipped (no derive function yet): %s", covered,
          qPrintable(skipped.join(QStringLiteral(", "))));
    QVERIFY(covered > 0);
}

// Out of range and no solution: the derivation gives evaluate()'s error and no cells.
void TestDerivation::errors() {
    const FormSpec& frontal = formById("gbt-frontal");
    for (const auto& overrides : {Overrides{{"m1", 50}}, Overrides{{"x10", 0.6}}, Overrides{{"shape", 0}, {"y11", 0}}}) {
        const auto values = inputsWith(frontal, overrides);
        const Derivation d = derive(frontal, values);
        QVERIFY(d.error.has_value());
        QVERIFY(d.cells.empty());
        QCOMPARE(d.error->english(), evaluate(frontal, values).error->english());
    }
}

void TestDerivation::handChecked_data() {
    columns<QString, Overrides, QString, double, double>("form", "inputs", "cell", "expected",
                                                         "tolerance");
    const double g = 9.8;
    // ERRATA.md "Worked GB/T values": rows 9, 12, 14 as printed there.
    QTest::newRow("row9-errata") << "gbt-pedestrian" << Overrides{{"mup", 0.5}, {"x", 15}, {"h", 1}} << "v" << 36.40 << 0.005;
    QTest::newRow("row12-errata") << "gbt-fixed-object" << Overrides{{"l", 0.5}} << "v" << 33.50 << 0.005;
    QTest::newRow("row14-errata") << "gbt-vault" << Overrides{{"s", 10}, {"h", 0}} << "v" << 35.64 << 0.005;
    // Row 1 at its defaults, from the formula as printed (Fig. A.2, "−" sign).
    const double u1 = std::sqrt(2 * 0.7 * g * 3 * 1);
    const double u2 = std::sqrt(2 * 0.7 * g * 2 * 1);
    const double common = (1500 * u1 - 1300 * u2) / (1500 + 1300) * 3.6;
    QTest::newRow("row1-x1-figA2") << "gbt-frontal" << Overrides{} << "x1" << 0.4 << 1e-12;
    QTest::newRow("row1-x1-figA1") << "gbt-frontal" << Overrides{{"shape", 0}} << "x1" << 1.2 / 1.6 * 0.4 << 1e-12;
    QTest::newRow("row1-u1") << "gbt-frontal" << Overrides{} << "u1" << u1 << 1e-12;
    QTest::newRow("row1-dv2") << "gbt-frontal" << Overrides{} << "dv2" << 105.3 * 0.4 * 1500 / 1300 << 1e-12;
    QTest::newRow("row1-v1") << "gbt-frontal" << Overrides{} << "v1" << 105.3 * 0.4 + common << 1e-12;
    QTest::newRow("row1-v2") << "gbt-frontal" << Overrides{} << "v2" << 105.3 * 0.4 * 1500 / 1300 - common << 1e-12;
    // Row 2 at its defaults.
    const double common2 = std::sqrt(2 * g * (0.7 * 1500 * 5 * 1 + 0.015 * 1300 * 8) / 2800) * 3.6;
    QTest::newRow("row2-v1") << "gbt-rear-end" << Overrides{} << "v1"
                             << common2 + 1300 * (2 * 17.9 * 0.3 / 2800 + 4.6 / 1500) << 1e-12;
    QTest::newRow("row2-v2") << "gbt-rear-end" << Overrides{} << "v2" << common2 - 2 * 17.9 * 1500 * 0.3 / 2800 - 4.6 << 1e-12;
    // Row 6, consistent reading, with the rider term in the standard's own
    // form μp·(√(h + sp/μp) − √h) (the code writes it without cancellation).
    const double up = std::sqrt(2 * g) * 0.5 * (std::sqrt(1 + 12 / 0.5) - 1);
    const double c1 = std::cos(M_PI / 6);
    QTest::newRow("row6-v1") << "gbt-two-wheeler-centroid" << Overrides{} << "v1"
                             << (100 * c1 * std::sqrt(2 * g * 0.6 * 10) + 70 * c1 * up) / 170 * 3.6 << 1e-12;
    // Row 10: r = 20²/8 + 1/2 = 50.5 m.
    QTest::newRow("row10-r") << "gbt-rollover-critical" << Overrides{} << "r" << 50.5 << 1e-12;
    QTest::newRow("row10-v") << "gbt-rollover-critical" << Overrides{} << "v" << std::sqrt(g * 50.5 * 1.5 / 1.4) * 3.6 << 1e-12;
    // Row 11 as printed (erratum G2): √(2gf(√(h + x/f) − √h)) × 3.6.
    QTest::newRow("row11-printed") << "gbt-fall" << Overrides{{"reading", 1}} << "v"
                                   << std::sqrt(2 * g * 0.2 * (std::sqrt(5 + 20 / 0.2) - std::sqrt(5))) * 3.6 << 1e-12;
    // Row 13 uphill 5 %: √(2g(μ + i)s) × 3.6.
    QTest::newRow("row13-uphill") << "gbt-rollover-slide" << Overrides{{"i", 5}} << "v" << std::sqrt(2 * g * 0.45 * 20) * 3.6 << 1e-12;
    // Row 5: (1 + 150/1400)/(1 + 150/1950) × (150 × 0.2 + 12).
    QTest::newRow("row5-v") << "gbt-motorcycle-wheelbase" << Overrides{} << "v"
                            << (1 + 150.0 / 1400) / (1 + 150.0 / 1950) * 42 << 1e-12;
}

void TestDerivation::handChecked() {
    QFETCH(QString, form);
    QFETCH(Overrides, inputs);
    QFETCH(QString, cell);
    QFETCH(double, expected);
    QFETCH(double, tolerance);
    const FormSpec& spec = formById(qPrintable(form));
    if (spec.derive == nullptr) {
        QSKIP("no derive function yet");
    }
    const Derivation d = derive(spec, inputsWith(spec, inputs));
    const double got = cellValue(d, qPrintable(cell));
    QVERIFY2(tolerance >= 1e-3 ? std::abs(got - expected) <= tolerance : closeTo(got, expected, tolerance),
             qPrintable(QStringLiteral("%1 = %2, expected %3").arg(cell).arg(got, 0, 'g', 17).arg(expected, 0, 'g', 17)));
}

QTEST_APPLESS_MAIN(TestDerivation)
#include "test_derivation.moc"
