// Core invariants: the value parser, messages, the registry's descriptors and
// the promise that no NaN or infinity ever leaves an evaluation.
#include "errata.h"
#include "message.h"
#include "montecarlo.h"
#include "polynomial.h"
#include "test_support.h"
#include "units.h"
#include "value_parse.h"

#include <QtTest>
#include <QRegularExpression>

#include <cmath>
#include <limits>
#include <random>
#include <set>

using namespace crashspeed;
using namespace crashspeed::testing;

class TestCore : public QObject {
    Q_OBJECT

private slots:
    void parseNumber_data() {
        columns<QString, bool, double>("text", "valid", "value");
        QTest::newRow("decimal") << "0.6" << true << 0.6;
        QTest::newRow("negative") << "-3" << true << -3.0;
        QTest::newRow("exponent") << "1e3" << true << 1000.0;
        QTest::newRow("plus") << "+2.5" << true << 2.5;
        QTest::newRow("leading-dot") << ".5" << true << 0.5;
        QTest::newRow("negative-zero") << "-0" << true << 0.0;
        QTest::newRow("comma") << "1,5" << false << 0.0;
        QTest::newRow("letters") << "abc" << false << 0.0;
        QTest::newRow("empty") << "" << false << 0.0;
        QTest::newRow("space") << " 1" << false << 0.0;
        QTest::newRow("nan") << "nan" << false << 0.0;
        QTest::newRow("inf") << "inf" << false << 0.0;
        QTest::newRow("overflow") << "1e999" << false << 0.0;
        QTest::newRow("hex") << "0x10" << false << 0.0;
        QTest::newRow("double-sign") << "+-1" << false << 0.0;
        QTest::newRow("trailing") << "1.5m" << false << 0.0;
        QTest::newRow("huge-finite") << "1e308" << true << 1e308;
        QTest::newRow("over-long") << QString(200, QLatin1Char('1')) << false << 0.0;
    }
    void parseNumber() {
        QFETCH(QString, text);
        QFETCH(bool, valid);
        QFETCH(double, value);
        const auto parsed = crashspeed::parseNumber(text.toStdString());
        QCOMPARE(parsed.has_value(), valid);
        if (valid) {
            QCOMPARE(*parsed, value);
        }
    }

    void parseInputValue_data() {
        // error empty: valid.
        columns<QString, QString, double>("text", "error", "nominal");
        QTest::newRow("number") << "0.6" << "" << 0.6;
        QTest::newRow("range") << "0.5..0.7" << "" << 0.6;
        QTest::newRow("range-exponent") << "5e-1..7e-1" << "" << 0.6;
        // An inverted range is malformed (invalid-number, exit 2), also when its ends are out of range.
        QTest::newRow("inverted") << "0.7..0.5" << code::invalidNumber << 0.0;
        QTest::newRow("inverted-ends-out-of-range") << "9..5" << code::invalidNumber << 0.0;
        QTest::newRow("half-range") << "0.5.." << code::invalidNumber << 0.0;
        QTest::newRow("range-endpoint-out") << "0.5..4" << code::outOfRange << 0.0;
        QTest::newRow("out-of-range") << "4" << code::outOfRange << 0.0;
        QTest::newRow("zero-open-minimum") << "0" << code::outOfRange << 0.0;
        QTest::newRow("comma") << "0,6" << code::invalidNumber << 0.0;
        QTest::newRow("mean-sd") << "0.6~0.05" << code::invalidNumber << 0.0;
        // fuzz_value_parse: the text quoted in the message was cut inside a
        // character, so the message was not valid UTF-8.
        QTest::newRow("fuzz-long-utf8") << QString(41, QChar(0x03BC)) << code::invalidNumber << 0.0;
    }
    void parseInputValue() {
        QFETCH(QString, text);
        QFETCH(QString, error);
        QFETCH(double, nominal);
        const FormSpec& form = formById("throw-searle");
        const auto parsed = crashspeed::parseInputValue(form.inputs[static_cast<std::size_t>(form.inputIndex("mu"))],
                                                        text.toStdString());
        if (error.isEmpty()) {
            QVERIFY(parsed.value.has_value());
            QVERIFY(std::abs(parsed.value->value - nominal) < 1e-15);
        } else {
            QVERIFY(parsed.error.has_value());
            QCOMPARE(QString::fromStdString(parsed.error->code), error);
            QCOMPARE(parsed.error->parameter, std::string("mu"));
            // The sentence names the parameter and the value.
            QVERIFY(QString::fromStdString(parsed.error->english()).contains(QStringLiteral("mu")));
            // ... and is valid UTF-8 (it survives a round trip through QString).
            const std::string sentence = parsed.error->english();
            QCOMPARE(QString::fromUtf8(sentence.data(), static_cast<qsizetype>(sentence.size())).toStdString(), sentence);
        }
    }

    // The inverted range's sentence names the parameter and both ends, and
    // says what is allowed (issue #12).
    void invertedRangeMessageNamesBothEnds() {
        const FormSpec& form = formById("throw-searle");
        const auto parsed = crashspeed::parseInputValue(form.inputs[static_cast<std::size_t>(form.inputIndex("mu"))], "0.7..0.5");
        QVERIFY(parsed.error.has_value());
        QCOMPARE(QString::fromStdString(parsed.error->english()),
                 QStringLiteral("mu = 0.7..0.5 is not a valid range: its lower end 0.7 exceeds its upper end 0.5; write the lower end first, 0.5..0.7"));
        // The same rule for a Monte Carlo uniform (case files and the GUI's distribution fields use it).
        const auto shape = shapeProblem(Distribution::uniform(0.7, 0.5), "mu");
        QVERIFY(shape.has_value());
        QCOMPARE(shape->code, std::string(code::invalidNumber));
        QCOMPARE(shape->english(), parsed.error->english());
    }

    // Each coefficient's lower bound (issue #12): zero is accepted where it is
    // a physical limit for which the formula still holds (row 2's f2: the
    // struck car's roll takes no energy; the coefficients of variation: an
    // input known exactly); elsewhere the message says why it is refused.
    void zeroCoefficients_data() {
        // reason empty: accepted.
        columns<QString, QString, double, QString>("form", "input", "value", "reason");
        const QString adhesion = QStringLiteral("with a sliding adhesion coefficient of 0 a sliding car would never stop");
        const QString correction = QStringLiteral("a correction factor of 0 would mean that no wheel brakes");
        const QString friction = QStringLiteral("with a friction coefficient of 0 a sliding body would not come to rest");
        const QString rolling = QStringLiteral("with a rolling resistance coefficient of 0 the car would roll on after landing");
        const QString launch = QStringLiteral("η is the ratio of the pedestrian's launch speed to the common post-impact speed");
        QTest::newRow("row2-f2") << "gbt-rear-end" << "f2" << 0.0 << "";
        QTest::newRow("cov_mu") << "throw-reconstruction" << "cov_mu" << 0.0 << "";
        QTest::newRow("row1-phi1") << "gbt-frontal" << "phi1" << 0.0 << adhesion;
        QTest::newRow("row1-phi2-negative") << "gbt-frontal" << "phi2" << -0.1 << adhesion;
        QTest::newRow("row1-k2") << "gbt-frontal" << "k2" << 0.0 << correction;
        QTest::newRow("row2-phi1") << "gbt-rear-end" << "phi1" << 0.0 << adhesion;
        QTest::newRow("row3-k1") << "gbt-right-angle" << "k1" << 0.0 << correction;
        QTest::newRow("row4-phi") << "gbt-motorcycle-side" << "phi" << 0.0 << adhesion;
        QTest::newRow("row6-mu1") << "gbt-two-wheeler-centroid" << "mu1" << 0.0 << friction;
        QTest::newRow("row6-mup") << "gbt-two-wheeler-centroid" << "mup" << 0.0 << friction;
        QTest::newRow("row7-k") << "gbt-two-wheeler-front-side" << "k" << 0.0 << correction;
        QTest::newRow("row8-phi") << "gbt-bicycle-rear-end" << "phi" << 0.0 << adhesion;
        QTest::newRow("row9-mup") << "gbt-pedestrian" << "mup" << 0.0 << friction;
        QTest::newRow("row11-f") << "gbt-fall" << "f" << 0.0 << rolling;
        QTest::newRow("row13-mu") << "gbt-rollover-slide" << "mu" << 0.0 << friction;
        QTest::newRow("batista-mu") << "throw-searle" << "mu" << 0.0 << friction;
        QTest::newRow("batista-eta") << "throw-analysis" << "eta" << 0.0 << launch;
        QTest::newRow("batista-eta-below-0.2") << "throw-analysis" << "eta" << 0.1 << launch;
    }
    void zeroCoefficients() {
        QFETCH(QString, form);
        QFETCH(QString, input);
        QFETCH(double, value);
        QFETCH(QString, reason);
        const std::string formId = form.toStdString();
        const EvalResult r = run(formId.c_str(), {{input.toStdString(), value}}, true);
        if (reason.isEmpty()) {
            QVERIFY2(r.ok(), qPrintable(describe(r)));
            const FormSpec& f = formById(formId.c_str());
            for (std::size_t k = 0; k < f.outputs.size(); ++k) {
                QVERIFY(!r.defined(static_cast<int>(k)) || std::isfinite(r.values[k]));
            }
            return;
        }
        QVERIFY(!r.ok());
        QCOMPARE(r.error->code, std::string(code::outOfRange));
        QCOMPARE(QString::fromStdString(r.error->parameter), input);
        const QString sentence = QString::fromStdString(r.error->english());
        // The plain part (parameter, value, allowed range) and the reason.
        QVERIFY2(sentence.startsWith(input + QStringLiteral(" = ")) && sentence.contains(QStringLiteral("outside its valid range: it must be ")),
                 qPrintable(sentence));
        QVERIFY2(sentence.contains(reason), qPrintable(sentence));
        // Above the maximum the plain sentence stays.
        if (input != u"eta") {
            const EvalResult high = run(formId.c_str(), {{input.toStdString(), 1e6}});
            QVERIFY(!high.ok());
            QVERIFY(!QString::fromStdString(high.error->english()).contains(reason));
        }
    }

    // Every dimensionless coefficient whose 0 is refused says why.
    void everyRefusedZeroSaysWhy() {
        for (const auto& form : forms()) {
            for (const auto& input : form.inputs) {
                if (input.isChoice() || !input.unit.empty() || input.min != 0 || !input.minOpen) {
                    continue;
                }
                QVERIFY2(*input.belowMinimum != '\0', qPrintable(QString::fromStdString(form.id + " " + input.id)));
            }
        }
    }

    void outOfRangeMessageNamesRange() {
        const auto r = run("throw-searle", {{"mu", 4}});
        QVERIFY(!r.ok());
        QCOMPARE(QString::fromStdString(r.error->english()),
                 QStringLiteral("mu = 4 is outside its valid range: it must be > 0 and ≤ 3"));
    }

    void substitute() {
        QCOMPARE(crashspeed::substitute("%1 = %2 %3", {"a", "b"}), std::string("a = b %3"));
        QCOMPARE(crashspeed::substitute("100%", {}), std::string("100%"));
        QCOMPARE(formatNumber(0.1), std::string("0.1"));
        QCOMPARE(formatNumber(1460), std::string("1460"));
    }

    void registryIsConsistent() {
        std::set<std::string> ids;
        for (const auto& form : forms()) {
            QVERIFY2(ids.insert(form.id).second, form.id.c_str());
            QVERIFY(form.evaluate != nullptr);
            QVERIFY(!form.titleZh.empty());
            QVERIFY(!form.reference.empty());
            QVERIFY(form.outputs.size() <= static_cast<std::size_t>(kMaxOutputs));
            QVERIFY(form.inputIndex("g") >= 0);
            QVERIFY2(form.mainInput.empty() || form.inputIndex(form.mainInput) >= 0, form.id.c_str());
            std::set<std::string> inputIds, outputIds;
            for (const auto& input : form.inputs) {
                QVERIFY2(inputIds.insert(input.id).second, input.id.c_str());
                QVERIFY2(input.contains(input.defaultValue), (form.id + "." + input.id).c_str());
                QVERIFY(!input.isChoice() || input.min <= input.max);
            }
            for (const auto& output : form.outputs) {
                QVERIFY2(outputIds.insert(output.id).second, output.id.c_str());
            }
            for (const auto& erratum : form.errata) {
                QVERIFY2(findErratum(erratum) != nullptr, erratum.c_str());
            }
            // Every form evaluates without error at its own defaults.
            const EvalResult r = evaluate(form, form.defaults(), true);
            QVERIFY2(r.ok(), (form.id + ": " + (r.error ? r.error->english() : "")).c_str());
        }
    }

    // INTERFACE.md `list`: short titles of at most 32 and 14 characters,
    // unique across forms, naming the figure or the Table A.1 row.
    void shortTitlesAsInterface() {
        std::set<QString> english, chinese;
        for (const auto& form : forms()) {
            const QString en = QString::fromStdString(form.shortTitle);
            const QString zh = QString::fromStdString(form.shortTitleZh);
            QVERIFY2(!en.isEmpty() && en.size() <= 32, form.id.c_str());
            QVERIFY2(!zh.isEmpty() && zh.toUcs4().size() <= 14, form.id.c_str());
            QVERIFY2(english.insert(en).second, qPrintable(en));
            QVERIFY2(chinese.insert(zh).second, qPrintable(zh));
            const QString reference = QString::fromStdString(form.reference);
            static const QRegularExpression place(QStringLiteral("(Fig\\. \\d+|row \\d+|5\\.2)"));
            const QString where = place.match(reference).captured(1);
            QVERIFY2(!where.isEmpty() && en.contains(where), qPrintable(en + " / " + reference));
            QString zhWhere = where;
            zhWhere.replace(QStringLiteral("Fig. "), QStringLiteral("图 ")).replace(QStringLiteral("row "), QStringLiteral("序号 "));
            QVERIFY2(zh.contains(zhWhere), qPrintable(zh + " / " + reference));
        }
    }

    void batistaIdsAsInterface() {
        // INTERFACE.md, "Batista (2008) spreadsheets".
        const struct { const char* form; const char* inputs; const char* outputs; } table[] = {
            {"throw-analysis", "mc mp vc0 eta t0 s0 h theta p mu g", "v0 t1 s1 t_ground s_ground vx vy vxp t2 s2 tp sp"},
            {"throw-reconstruction", "mc mp eta s0 h theta p mu sp g cov_h cov_sp cov_s0 cov_p cov_theta cov_mu",
             "v0 vc0 vc0_min vc0_max cv sens_h sens_sp sens_s0 sens_p sens_theta sens_mu"},
            {"throw-searle", "mc mp eta s0 h p mu sp g", "theta_min theta_crit v0_min vc0_min v0_max vc0_max"},
            {"throw-flight", "mc mp eta s0 h p mu s_ground sp g", "s1 theta v0 vc0 theta_alt v0_alt vc0_alt"},
            {"throw-flight-searle", "mc mp eta s0 h p s_ground sp g",
             "s1 mu_min theta_min v0_min vc0_min vc0_max mu_horizontal v0_max_horizontal vc0_max_horizontal"}};
        for (const auto& row : table) {
            const FormSpec& form = formById(row.form);
            for (const auto& id : QString::fromLatin1(row.inputs).split(QLatin1Char(' '))) {
                QVERIFY2(form.inputIndex(id.toStdString()) >= 0, qPrintable(id));
            }
            for (const auto& id : QString::fromLatin1(row.outputs).split(QLatin1Char(' '))) {
                QVERIFY2(form.outputIndex(id.toStdString()) >= 0, qPrintable(id));
            }
        }
        // The paper's example as defaults, g = 9.81 (INTERFACE.md).
        const FormSpec& analysis = formById("throw-analysis");
        const double expected[] = {1460, 80, 50, 0.9, 0.2, 2, 1, 16, 8, 0.6, 9.81};
        QCOMPARE(analysis.defaults(), std::vector<double>(std::begin(expected), std::end(expected)));
        QCOMPARE(formById("throw-flight").inputs[static_cast<std::size_t>(formById("throw-flight").inputIndex("s_ground"))].defaultValue, 11.9);
    }

    void noNonFiniteOutputEver() {
        // Random inputs anywhere in (and just outside) each parameter's range,
        // including the extremes: an error, or finite outputs only.
        std::mt19937_64 rng(1234);
        for (const auto& form : forms()) {
            for (int trial = 0; trial < 3000; ++trial) {
                std::vector<double> values = form.defaults();
                for (std::size_t i = 0; i < values.size(); ++i) {
                    const auto& input = form.inputs[i];
                    if (input.isChoice()) {
                        values[i] = static_cast<double>(std::uniform_int_distribution<std::size_t>(0, input.choices.size() - 1)(rng));
                        continue;
                    }
                    switch (std::uniform_int_distribution<int>(0, 9)(rng)) {
                    case 0: values[i] = input.min; break;
                    case 1: values[i] = input.max; break;
                    case 2: values[i] = std::numeric_limits<double>::quiet_NaN(); break;
                    case 3: values[i] = std::numeric_limits<double>::denorm_min(); break;
                    case 4: values[i] = -1e308; break;
                    case 5: break;
                    default:
                        values[i] = std::uniform_real_distribution<double>(input.min, input.max)(rng);
                    }
                }
                const EvalResult r = evaluate(form, values, trial % 7 == 0);
                if (!r.ok()) {
                    QVERIFY(!r.error->code.empty());
                    QCOMPARE(r.definedMask, 0U);
                    continue;
                }
                for (std::size_t o = 0; o < form.outputs.size(); ++o) {
                    if (auto v = r.output(static_cast<int>(o))) {
                        QVERIFY2(std::isfinite(*v), (form.id + "." + form.outputs[o].id).c_str());
                    }
                }
                for (const auto& step : r.steps) {
                    QVERIFY2(std::isfinite(step.value), (form.id + " step " + step.symbol).c_str());
                }
            }
        }
    }

    void fuzzMonteCarloHugeOutputs() {
        // fuzz_montecarlo: η ~ N(1e-275, 5e-276) was valid (η > 0) and gave finite
        // vc0 near 1e277 km/h, whose squared deviations overflowed. η now has a
        // physical lower bound (0.2), so that set-up is refused; the statistics
        // keep their overflow-safe paths (percentiles of extreme values below).
        const FormSpec& form = formById("throw-flight");
        MonteCarloSetup setup;
        for (double v : form.defaults()) {
            setup.inputs.push_back(Distribution::fixed(v));
        }
        setup.inputs[static_cast<std::size_t>(form.inputIndex("eta"))] = Distribution::normal(1e-275, 5e-276);
        setup.samples = 151;
        setup.seed = 768;
        const MonteCarloResult r = runMonteCarlo(form, setup);
        QVERIFY(r.error.has_value());
        QCOMPARE(r.error->parameter, std::string("eta"));
        std::vector<double> extremes = {-1.5e308, 1.5e308};
        QCOMPARE(percentileOf(extremes, 50), 0.0);
        QVERIFY(std::isfinite(percentileOf(extremes, 25)));
    }

    void fuzzMonteCarloJointTruncationIsBounded() {
        // fuzz_montecarlo (timeout): each normal input has just over 1e-3 of its
        // mass inside its range, so each passes validation, but all three
        // together have ~2.5e-9: every sample made 10,000 rejected draws (a hang
        // for --mc 100000). Now the set-up is an error, found quickly.
        const FormSpec& form = formById("throw-searle");
        MonteCarloSetup setup;
        for (double v : form.defaults()) {
            setup.inputs.push_back(Distribution::fixed(v));
        }
        for (const char* id : {"mu", "eta", "g"}) {
            const InputSpec& in = form.inputs[static_cast<std::size_t>(form.inputIndex(id))];
            setup.inputs[static_cast<std::size_t>(form.inputIndex(id))] = Distribution::normal(in.min - 0.3, 0.1);
        }
        setup.samples = 20000;
        const MonteCarloResult r = runMonteCarlo(form, setup);
        QVERIFY(r.error.has_value());
        QCOMPARE(QString::fromStdString(r.error->code), QString::fromLatin1(code::outOfRange));
    }

    void polynomialRoots() {
        // (x − 1)(x − 2)(x + 3) = x³ − 7x + 6
        const auto roots = realPolynomialRoots({1, 0, -7, 6});
        QCOMPARE(roots.size(), std::size_t(3));
        QVERIFY(std::abs(roots[0] + 3) < 1e-12 && std::abs(roots[1] - 1) < 1e-12 && std::abs(roots[2] - 2) < 1e-12);
        QVERIFY(realPolynomialRoots({1, 0, 1}).empty());     // x² + 1
        QCOMPARE(realPolynomialRoots({0, 0, 2, -4}).size(), std::size_t(1));  // leading zeros dropped
        QVERIFY(realPolynomialRoots({5}).empty());
        // A double root touches zero: counted twice, as the eigenvalue method did.
        const auto twice = realPolynomialRoots({1, -4, 4});  // (x − 2)²
        QCOMPARE(twice.size(), std::size_t(2));
        QCOMPARE(twice[0], 2.0);
        QCOMPARE(twice[1], 2.0);
        QCOMPARE(realPolynomialRoots({1, 0, 0, 0, 0}).size(), std::size_t(4));  // x⁴: a quadruple root
    }

    void quarticRootsByConstruction() {
        // Quartics built from their roots: four real ones, two real and a
        // complex pair, two complex pairs, a double root; scaled as in (45).
        // Every real root is found to 1e-12 of its scale and no other.
        std::mt19937_64 random(45);
        std::uniform_real_distribution<double> u(-4, 4);
        for (int trial = 0; trial < 20000; ++trial) {
            const int kind = trial % 4;
            std::vector<double> real;
            // Coefficients of Π(x − r) · Π(x² − 2 a x + a² + b²), descending.
            std::vector<double> c{u(random) > 0 ? 50.0 : -0.02};
            const auto times = [&c](std::vector<double> factor) {
                std::vector<double> out(c.size() + factor.size() - 1, 0.0);
                for (std::size_t i = 0; i < c.size(); ++i) {
                    for (std::size_t j = 0; j < factor.size(); ++j) {
                        out[i + j] += c[i] * factor[j];
                    }
                }
                c = out;
            };
            const int realCount = kind == 0 ? 4 : kind == 1 ? 2 : 0;
            for (int k = 0; k < realCount; ++k) {
                real.push_back(u(random));
                times({1, -real.back()});
            }
            for (int k = realCount; k < 4 && kind != 3; k += 2) {
                const double a = u(random), b = 0.05 + std::abs(u(random));
                times({1, -2 * a, a * a + b * b});
            }
            if (kind == 3) {  // (x − r)² (x − s)(x − t)
                const double r = u(random);
                real = {r, r, u(random), u(random)};
                for (double x : real) {
                    times({1, -x});
                }
            }
            std::sort(real.begin(), real.end());
            const auto found = realPolynomialRoots(c);
            // Well separated simple roots only (others are ill-conditioned).
            bool separated = true;
            for (std::size_t k = 1; k < real.size(); ++k) {
                separated = separated && (real[k] - real[k - 1] > 1e-3 || (kind == 3 && real[k] == real[k - 1]));
            }
            if (!separated) {
                continue;
            }
            // The coefficients are rounded products: a constructed double
            // root may become a complex pair with an imaginary part beyond
            // the tolerance, so the pair is found twice or not at all.
            std::vector<double> expected = real;
            if (kind == 3 && found.size() == 2) {
                expected.erase(std::remove(expected.begin(), expected.end(), real[std::adjacent_find(real.begin(), real.end()) - real.begin()]),
                               expected.end());
            }
            QVERIFY2(found.size() == expected.size(),
                     qPrintable(QStringLiteral("trial %1: %2 roots, expected %3").arg(trial).arg(found.size()).arg(expected.size())));
            for (std::size_t k = 0; k < expected.size(); ++k) {
                const double x = expected[k];
                const bool doubled = std::count(expected.begin(), expected.end(), x) == 2;
                // The forward error of a simple root: the rounding of the
                // coefficients and of Horner's rule, Σ|c_i xⁱ|·ε, over |p'(x)|.
                // A double root moves by the square root of that over |p''(x)/2|.
                double size = 0, slope = 0, half = 0;
                for (std::size_t i = 0; i < c.size(); ++i) {
                    const auto power = static_cast<double>(c.size() - 1 - i);
                    size += std::abs(c[i]) * std::pow(std::abs(x), power);
                    slope += power > 0 ? c[i] * power * std::pow(x, power - 1) : 0;
                    half += power > 1 ? c[i] * power * (power - 1) / 2 * std::pow(x, power - 2) : 0;
                }
                const double noise = 100 * std::numeric_limits<double>::epsilon() * size;
                const double tolerance = doubled ? std::sqrt(noise / std::abs(half)) : noise / std::abs(slope) + 1e-15;
                QVERIFY2(std::abs(found[k] - x) <= tolerance,
                         qPrintable(QStringLiteral("trial %1: root %2 vs %3").arg(trial).arg(found[k], 0, 'g', 17).arg(x, 0, 'g', 17)));
            }
        }
    }

    // Trigonometry of angles in degrees (units.h): exact at every multiple of
    // 90° (the values 0, 1, −1 by definition of sin and cos), the library's
    // value for |d| ≤ 45° (the reduction leaves such an angle as it is), and
    // within one unit in the last place of the true value elsewhere (checked
    // against sinl/cosl in long double, an independent computation).
    void trigonometryInDegrees() {
        for (int k = -8; k <= 8; ++k) {
            const double d = 90.0 * k;
            const double s[4] = {0, 1, 0, -1}, c[4] = {1, 0, -1, 0};
            const int q = ((k % 4) + 4) % 4;
            QVERIFY2(units::sinDeg(d) == s[q], qPrintable(QString::number(d)));
            QVERIFY2(units::cosDeg(d) == c[q], qPrintable(QString::number(d)));
            QVERIFY(!std::signbit(units::sinDeg(d)) || s[q] < 0);  // 0, not −0
            QVERIFY(!std::signbit(units::cosDeg(d)) || c[q] < 0);
            if (k % 2 == 0) {
                QVERIFY2(units::tanDeg(d) == 0, qPrintable(QString::number(d)));
            } else {
                QVERIFY(std::isinf(units::tanDeg(d)));
            }
        }
        for (int i = -4500; i <= 4500; ++i) {
            const double d = i / 100.0;
            const double x = d * (std::numbers::pi / 180.0);
            QCOMPARE(units::sinDeg(d), std::sin(x));
            QCOMPARE(units::cosDeg(d), std::cos(x));
            QCOMPARE(units::tanDeg(d), std::tan(x));
        }
        const long double kPi = 3.141592653589793238462643383279502884L;
        for (int i = -72000; i <= 72000; i += 7) {
            const double d = i / 100.0;
            const long double x = static_cast<long double>(d) * kPi / 180.0L;
            const double ulp = std::numeric_limits<double>::epsilon();
            QVERIFY2(std::abs(static_cast<long double>(units::sinDeg(d)) - sinl(x)) <= ulp, qPrintable(QString::number(d)));
            QVERIFY2(std::abs(static_cast<long double>(units::cosDeg(d)) - cosl(x)) <= ulp, qPrintable(QString::number(d)));
        }
        QVERIFY(std::isnan(units::sinDeg(std::numeric_limits<double>::infinity())));
        // The one factor of the core: the SI factor of "deg", and the evaluation
        // factor that keeps degrees for the forms.
        QCOMPARE(InputSpec::unitFactor("deg"), std::numbers::pi / 180.0);
        QCOMPARE(InputSpec::evaluationFactor("deg"), 1.0);
        QCOMPARE(InputSpec::evaluationFactor("%"), 0.01);
    }

    void errataComplete() {
        // Every erratum of ERRATA.md is known to the program.
        for (const char* id : {"B1", "B2", "B3", "B4", "B5", "B6", "B7", "B8", "B9", "B10", "B11", "B12", "B13", "B14",
                               "B15", "B16", "B17", "G1", "G2", "G3", "G4", "G5", "G6", "G7", "G8", "G9"}) {
            QVERIFY2(findErratum(id) != nullptr, id);
        }
    }
};

QTEST_APPLESS_MAIN(TestCore)
#include "test_core.moc"
