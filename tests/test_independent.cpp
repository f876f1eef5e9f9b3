// Random valid cases: the registry's GB/T forms against the formulas of
// Table A.1 typed in again here from the standard, and crashspeed-cli's
// `batch` against in-process evaluation for all forms (digit for digit).
#include "test_support.h"

#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <functional>
#include <numbers>
#include <random>

using namespace crashspeed;
using namespace crashspeed::testing;

namespace {

using Values = std::map<std::string, double>;
using Formula = std::function<std::map<std::string, double>(const Values&)>;

double rad(double degrees) { return degrees * std::numbers::pi / 180; }

// GB/T 33195-2016 Table A.1, consistent reading (ERRATA.md G1, G2), g from the inputs.
std::map<std::string, Formula> standardFormulas() {
    std::map<std::string, Formula> f;
    f["gbt-frontal"] = [](const Values& v) {
        const double g = v.at("g");
        const double x1 = v.at("shape") == 0 ? v.at("y10") / v.at("y11") * (v.at("x10") + v.at("x11")) / 2
                                             : (v.at("x10") + v.at("x11")) / 2;
        const double sign = v.at("car2_after") == 0 ? -1 : +1;  // own-direction: "−"
        const double common = (v.at("m1") * std::sqrt(2 * v.at("phi1") * g * v.at("s1") * v.at("k1")) +
                               sign * v.at("m2") * std::sqrt(2 * v.at("phi2") * g * v.at("s2") * v.at("k2"))) /
                              (v.at("m1") + v.at("m2")) * 3.6;
        return std::map<std::string, double>{{"x1", x1}, {"v1", 105.3 * x1 + common},
                                             {"v2", 105.3 * x1 * v.at("m1") / v.at("m2") - common}};
    };
    f["gbt-rear-end"] = [](const Values& v) {
        const double m1 = v.at("m1"), m2 = v.at("m2");
        const double w = std::sqrt(2 * v.at("g") * (v.at("phi1") * m1 * v.at("s1") * v.at("k1") + v.at("f2") * m2 * v.at("s2")) / (m1 + m2)) * 3.6;
        return std::map<std::string, double>{{"v1", w + m2 * (2 * 17.9 * v.at("x2") / (m1 + m2) + 4.6 / m1)},
                                             {"v2", w - 2 * 17.9 * m1 * v.at("x2") / (m1 + m2) - 4.6}};
    };
    f["gbt-right-angle"] = [](const Values& v) {
        const double g = v.at("g");
        const double a = std::sqrt(2 * g * v.at("phi1") * v.at("k1") * v.at("s1"));
        const double b = std::sqrt(2 * g * v.at("phi2") * v.at("k2") * v.at("s2"));
        return std::map<std::string, double>{
            {"v1", (a * std::cos(rad(v.at("alpha"))) + v.at("m2") / v.at("m1") * b * std::sin(rad(v.at("beta")))) * 3.6},
            {"v2", (v.at("m1") / v.at("m2") * a * std::sin(rad(v.at("alpha"))) + b * std::cos(rad(v.at("beta")))) * 3.6}};
    };
    f["gbt-motorcycle-side"] = [](const Values& v) {
        const double root = std::sqrt(2 * v.at("g") * v.at("phi") * v.at("k") * v.at("s"));
        const double factor = v.at("rider") == 0 ? 1 + v.at("m1") / (v.at("m2") + v.at("mp")) : 1 + v.at("m1") / v.at("m2");
        return std::map<std::string, double>{{"v1", root * std::cos(rad(v.at("theta"))) * 3.6},
                                             {"v2", factor * root * std::sin(rad(v.at("theta"))) * 3.6}};
    };
    f["gbt-motorcycle-wheelbase"] = [](const Values& v) {
        return std::map<std::string, double>{
            {"v", (1 + v.at("m1") / v.at("m2")) / (1 + v.at("m1") / 1950) * (150 * v.at("D") + 12)}};
    };
    f["gbt-two-wheeler-centroid"] = [](const Values& v) {
        const double g = v.at("g"), mup = v.at("mup");
        const double bike = std::sqrt(2 * g * v.at("mu1") * v.at("s1"));
        const double rider = std::sqrt(2 * g) * mup * (std::sqrt(v.at("h") + v.at("sp") / mup) - std::sqrt(v.at("h")));
        const double car = std::sqrt(2 * g * v.at("phi2") * v.at("k2") * v.at("s2"));
        const double m1 = v.at("m1"), m2 = v.at("m2"), mp = v.at("mp");
        return std::map<std::string, double>{
            {"v1", (m1 * std::cos(rad(v.at("theta1"))) * bike + mp * rider * std::cos(rad(v.at("thetap")))) / (m1 + mp) * 3.6},
            {"v2", (m1 * std::sin(rad(v.at("theta1"))) * bike + mp * rider * std::sin(rad(v.at("thetap"))) + m2 * car) / m2 * 3.6}};
    };
    f["gbt-two-wheeler-front-side"] = [](const Values& v) {
        const double root = std::sqrt(2 * v.at("g") * v.at("phi") * v.at("k") * v.at("s"));
        return std::map<std::string, double>{{"v1", root * std::sin(rad(v.at("theta"))) * 3.6},
                                             {"v2", root * std::cos(rad(v.at("theta"))) * 3.6}};
    };
    f["gbt-bicycle-rear-end"] = [](const Values& v) {
        return std::map<std::string, double>{
            {"v1", (v.at("m2") + v.at("m1") + v.at("mp")) / v.at("m1") * std::sqrt(2 * v.at("g") * v.at("phi") * v.at("k") * v.at("s1")) * 3.6}};
    };
    f["gbt-pedestrian"] = [](const Values& v) {
        const double mup = v.at("mup");
        return std::map<std::string, double>{
            {"v", std::sqrt(2 * v.at("g")) * mup * (std::sqrt(v.at("h") + v.at("x") / mup) - std::sqrt(v.at("h"))) * 3.6}};
    };
    f["gbt-rollover-critical"] = [](const Values& v) {
        const double r = v.at("C") * v.at("C") / (8 * v.at("L")) + v.at("L") / 2;
        return std::map<std::string, double>{{"r", r}, {"v", std::sqrt(v.at("g") * r * v.at("d") / (2 * v.at("h"))) * 3.6}};
    };
    f["gbt-fall"] = [](const Values& v) {
        const double fr = v.at("f");
        return std::map<std::string, double>{
            {"v", std::sqrt(2 * v.at("g")) * fr * (std::sqrt(v.at("h") + v.at("x") / fr) - std::sqrt(v.at("h"))) * 3.6}};
    };
    f["gbt-fixed-object"] = [](const Values& v) { return std::map<std::string, double>{{"v", 67 * v.at("l")}}; };
    f["gbt-rollover-slide"] = [](const Values& v) {
        return std::map<std::string, double>{{"v", std::sqrt(2 * v.at("g") * (v.at("mu") + v.at("i") / 100) * v.at("s")) * 3.6}};
    };
    f["gbt-vault"] = [](const Values& v) {
        // 11.27 = 3.6·√9.8 (erratum G5): the 45° projectile, v = 3.6·√g·s/√(s + h).
        return std::map<std::string, double>{{"v", 3.6 * std::sqrt(v.at("g")) * v.at("s") / std::sqrt(v.at("s") + v.at("h"))}};
    };
    return f;
}

// A random value of an input: within its valid range, within ±40 % of its default.
double randomValue(const InputSpec& input, std::mt19937_64& rng) {
    if (input.isChoice()) {
        return static_cast<double>(std::uniform_int_distribution<std::size_t>(0, input.choices.size() - 1)(rng));
    }
    const double d = input.defaultValue;
    const double spread = d == 0 ? 0.5 : std::abs(d) * 0.4;
    double lo = std::max(input.min, d - spread), hi = std::min(input.max, d + spread);
    if (input.minOpen) lo = std::max(lo, input.min + 1e-9 * std::max(1.0, std::abs(input.min)));
    if (input.maxOpen) hi = std::min(hi, input.max - 1e-9 * std::max(1.0, std::abs(input.max)));
    return std::uniform_real_distribution<double>(lo, hi)(rng);
}

bool close(double a, double b) { return std::abs(a - b) <= 1e-7 * std::max(1.0, std::max(std::abs(a), std::abs(b))); }

QString number(double v) { return QString::fromStdString(formatNumber(v)); }

} // namespace

class TestIndependent : public QObject {
    Q_OBJECT

private slots:
    void gbtFormsMatchTheStandard() {
        const auto formulas = standardFormulas();
        std::mt19937_64 rng(33195);
        for (const auto& [id, formula] : formulas) {
            const FormSpec* form = findForm(id);
            QVERIFY2(form != nullptr, id.c_str());
            int compared = 0;
            for (int trial = 0; trial < 400; ++trial) {
                std::vector<double> values;
                Values named;
                for (const auto& input : form->inputs) {
                    values.push_back(randomValue(input, rng));
                    named[input.id] = values.back();
                }
                if (form->inputIndex("reading") >= 0) {
                    values[static_cast<std::size_t>(form->inputIndex("reading"))] = 0;  // consistent
                }
                const EvalResult r = evaluate(*form, values);
                if (!r.ok()) {
                    continue;  // a domain error for this random case
                }
                for (const auto& [outputId, expected] : formula(named)) {
                    const int o = form->outputIndex(outputId);
                    QVERIFY2(o >= 0, (id + "." + outputId).c_str());
                    const auto got = r.output(o);
                    QVERIFY2(got.has_value(), (id + "." + outputId).c_str());
                    QVERIFY2(close(*got, expected), qPrintable(QStringLiteral("%1.%2: %3 vs %4").arg(QString::fromStdString(id),
                                                               QString::fromStdString(outputId), number(*got), number(expected))));
                }
                ++compared;
            }
            QVERIFY2(compared > 300, qPrintable(QStringLiteral("%1: only %2 cases evaluated").arg(QString::fromStdString(id)).arg(compared)));
        }
    }

    void batchEqualsInProcessEvaluation() {
        // For every form: 50 random rows through `crashspeed-cli batch`, each
        // output equal to the digit to evaluate().
        QTemporaryDir dir;
        std::mt19937_64 rng(2008);
        for (const auto& form : forms()) {
            QString csv;
            QStringList header;
            for (const auto& input : form.inputs) {
                header << QString::fromStdString(input.id);
            }
            csv += header.join(QLatin1Char(',')) + QLatin1Char('\n');
            std::vector<std::vector<double>> rows;
            for (int k = 0; k < 50; ++k) {
                std::vector<double> values;
                QStringList cells;
                for (const auto& input : form.inputs) {
                    values.push_back(randomValue(input, rng));
                    cells << (input.isChoice() ? QString::fromStdString(input.choices[static_cast<std::size_t>(values.back())].id)
                                               : number(values.back()));
                }
                rows.push_back(values);
                csv += cells.join(QLatin1Char(',')) + QLatin1Char('\n');
            }
            const ProgramRun cli = runCli({QStringLiteral("batch"), QString::fromStdString(form.id)}, csv.toUtf8());
            QVERIFY(cli.code >= 0);  // it started and finished
            const QStringList lines = QString::fromUtf8(cli.out).split(QLatin1Char('\n'), Qt::SkipEmptyParts);
            QCOMPARE(lines.size(), 51);
            const QStringList outHeader = lines[0].split(QLatin1Char(','));
            for (std::size_t k = 0; k < rows.size(); ++k) {
                const QStringList cells = lines[static_cast<int>(k) + 1].split(QLatin1Char(','));
                QCOMPARE(cells.size(), outHeader.size());
                const EvalResult r = evaluate(form, rows[k]);
                const QString error = cells.last();
                QCOMPARE(error.isEmpty(), r.ok());
                for (std::size_t o = 0; o < form.outputs.size(); ++o) {
                    const qsizetype column = outHeader.indexOf(QString::fromStdString(form.outputs[o].id));
                    QVERIFY(column >= 0);
                    const auto expected = r.output(static_cast<int>(o));
                    if (!expected) {
                        QVERIFY(cells[column].isEmpty());
                        continue;
                    }
                    QCOMPARE(cells[column].toDouble(), *expected);  // shortest round trip: exact
                }
            }
        }
    }
};

QTEST_APPLESS_MAIN(TestIndependent)
#include "test_independent.moc"
