// The band mechanism: true extremes over the box of ranged inputs, checked
// against brute-force searches; partial boxes; invalid ranges.
#include "batista.h"
#include "test_support.h"

#include <QtTest>

#include <cmath>
#include <numbers>
#include <random>

using namespace crashspeed;
using namespace crashspeed::testing;

namespace {

std::vector<InputValue> fixedInputs(const FormSpec& form, const Overrides& overrides = {}) {
    std::vector<InputValue> values;
    for (double v : inputsWith(form, overrides)) {
        values.push_back(InputValue::fixed(v));
    }
    return values;
}

void setRange(const FormSpec& form, std::vector<InputValue>& values, const char* id, double lo, double hi) {
    values[static_cast<std::size_t>(form.inputIndex(id))] = InputValue::range(lo, hi);
}

// Brute force: a fine grid over the box, by direct evaluations.
struct Brute {
    std::vector<double> min, max;
};

Brute bruteForce(const FormSpec& form, const std::vector<InputValue>& values, int pointsPerDim) {
    std::vector<int> dims;
    for (std::size_t i = 0; i < values.size(); ++i) {
        if (values[i].ranged()) {
            dims.push_back(static_cast<int>(i));
        }
    }
    Brute b{std::vector<double>(form.outputs.size(), 1e300), std::vector<double>(form.outputs.size(), -1e300)};
    std::vector<int> index(dims.size(), 0);
    std::vector<double> point;
    for (const auto& v : values) {
        point.push_back(v.value);
    }
    while (true) {
        for (std::size_t d = 0; d < dims.size(); ++d) {
            const auto& v = values[static_cast<std::size_t>(dims[d])];
            point[static_cast<std::size_t>(dims[d])] = *v.lo + (*v.hi - *v.lo) * index[d] / (pointsPerDim - 1);
        }
        const EvalResult r = evaluate(form, point);
        if (r.ok()) {
            for (std::size_t o = 0; o < form.outputs.size(); ++o) {
                if (auto x = r.output(static_cast<int>(o))) {
                    b.min[o] = std::min(b.min[o], *x);
                    b.max[o] = std::max(b.max[o], *x);
                }
            }
        }
        std::size_t d = 0;
        while (d < dims.size() && ++index[d] == pointsPerDim) {
            index[d] = 0;
            ++d;
        }
        if (d == dims.size()) {
            break;
        }
    }
    return b;
}

// The band must contain every brute-force value and exceed it by no more than
// the grid's resolution allows.
void compareWithBrute(const FormSpec& form, const BandedResult& banded, const Brute& brute, double slack) {
    for (std::size_t o = 0; o < form.outputs.size(); ++o) {
        if (brute.max[o] < brute.min[o]) {
            continue;
        }
        QVERIFY2(banded.bands[o].has_value(), form.outputs[o].id.c_str());
        const Band band = *banded.bands[o];
        const double scale = std::max(1.0, std::abs(brute.max[o]));
        QVERIFY2(band.min <= brute.min[o] + 1e-9 * scale && band.max >= brute.max[o] - 1e-9 * scale,
                 qPrintable(QStringLiteral("%1: band %2..%3, brute %4..%5").arg(QString::fromStdString(form.outputs[o].id))
                                .arg(band.min, 0, 'g', 15).arg(band.max, 0, 'g', 15).arg(brute.min[o], 0, 'g', 15).arg(brute.max[o], 0, 'g', 15)));
        QVERIFY2(band.min >= brute.min[o] - slack * scale && band.max <= brute.max[o] + slack * scale,
                 qPrintable(QStringLiteral("%1: band %2..%3 wider than brute %4..%5").arg(QString::fromStdString(form.outputs[o].id))
                                .arg(band.min, 0, 'g', 15).arg(band.max, 0, 'g', 15).arg(brute.min[o], 0, 'g', 15).arg(brute.max[o], 0, 'g', 15)));
    }
}

} // namespace

class TestBands : public QObject {
    Q_OBJECT

private slots:
    void noRangeNoBands() {
        const FormSpec& form = formById("throw-searle");
        const auto r = evaluateWithBands(form, fixedInputs(form));
        QVERIFY(r.nominal.ok());
        QVERIFY(!r.hasBands());
    }

    void interiorMinimumOverTheta() {
        // vc0(θ) of eq. (21) has its minimum at tanθ = μ (eq. (32)), inside 10°..50°.
        const FormSpec& form = formById("throw-reconstruction");
        auto values = fixedInputs(form);
        setRange(form, values, "theta", 10, 50);
        const auto r = evaluateWithBands(form, values);
        QVERIFY(r.nominal.ok());
        const auto band = *r.bands[static_cast<std::size_t>(form.outputIndex("vc0"))];
        // Independent: the Searle minimum (34) is that interior minimum.
        const auto searle = run("throw-searle");
        const double expectedMin = outputOf("throw-searle", searle, "vc0_min");
        QVERIFY2(std::abs(band.min - expectedMin) < 1e-9 * expectedMin,
                 qPrintable(QStringLiteral("%1 vs %2").arg(band.min, 0, 'g', 16).arg(expectedMin, 0, 'g', 16)));
        // The maximum is at an end of the range (u_θ(10°) = 0.918 > u_θ(50°) = 0.907).
        const double at10 = outputOf("throw-reconstruction", run("throw-reconstruction", {{"theta", 10}}), "vc0");
        const double at50 = outputOf("throw-reconstruction", run("throw-reconstruction", {{"theta", 50}}), "vc0");
        QCOMPARE(band.max, std::max(at10, at50));
        compareWithBrute(form, r, bruteForce(form, values, 20001), 1e-9);
    }

    void monotonicCornersTwoDimensions() {
        const FormSpec& form = formById("throw-searle");
        auto values = fixedInputs(form);
        setRange(form, values, "mu", 0.55, 0.65);
        setRange(form, values, "sp", 15, 17);
        const auto r = evaluateWithBands(form, values);
        QVERIFY(r.nominal.ok());
        // The nominal value is the midpoint of each range.
        QCOMPARE(outputOf("throw-searle", r.nominal, "vc0_min"),
                 outputOf("throw-searle", run("throw-searle", {{"mu", 0.6}, {"sp", 16}}), "vc0_min"));
        const auto band = *r.bands[static_cast<std::size_t>(form.outputIndex("vc0_max"))];
        QCOMPARE(band.min, outputOf("throw-searle", run("throw-searle", {{"mu", 0.55}, {"sp", 15}}), "vc0_max"));
        QCOMPARE(band.max, outputOf("throw-searle", run("throw-searle", {{"mu", 0.65}, {"sp", 17}}), "vc0_max"));
        compareWithBrute(form, r, bruteForce(form, values, 201), 1e-9);
    }

    void bandsContainNominalAndMatchBruteForce() {
        // Random boxes of one to three ranged inputs over every Batista form.
        std::mt19937_64 rng(42);
        const char* formsToTest[] = {"throw-analysis", "throw-reconstruction", "throw-searle", "throw-flight",
                                     "throw-flight-searle"};
        for (const char* id : formsToTest) {
            const FormSpec& form = formById(id);
            for (int trial = 0; trial < 6; ++trial) {
                auto values = fixedInputs(form);
                const int ranged = 1 + trial % 3;
                for (int k = 0; k < ranged; ++k) {
                    const auto i = std::uniform_int_distribution<std::size_t>(0, form.inputs.size() - 1)(rng);
                    const double v = values[i].value;
                    const double halfWidth = std::max(0.01, std::abs(v) * 0.05);
                    const double lo = std::max(form.inputs[i].min + 1e-9, v - halfWidth);
                    const double hi = std::min(form.inputs[i].max - 1e-9, v + halfWidth);
                    if (lo < hi && v >= lo && v <= hi) {
                        values[i] = InputValue{v, lo, hi};
                    }
                }
                const auto r = evaluateWithBands(form, values);
                if (!r.nominal.ok()) {
                    continue;
                }
                for (std::size_t o = 0; o < form.outputs.size(); ++o) {
                    if (auto x = r.nominal.output(static_cast<int>(o)); x && r.hasBands()) {
                        QVERIFY(r.bands[o]->min <= *x && *x <= r.bands[o]->max);
                    }
                }
                if (r.hasBands()) {
                    compareWithBrute(form, r, bruteForce(form, values, ranged == 1 ? 2001 : ranged == 2 ? 61 : 17), 1e-6);
                }
            }
        }
    }

    void partialBoxIsReported() {
        // sp from 2 m to 20 m: below s0 + μh = 2.6 m there is no solution.
        const FormSpec& form = formById("throw-searle");
        auto values = fixedInputs(form);
        values[static_cast<std::size_t>(form.inputIndex("sp"))] = InputValue{16, 2, 20};
        const auto r = evaluateWithBands(form, values);
        QVERIFY(r.nominal.ok());
        QVERIFY(r.failedSamples > 0);
        bool warned = false;
        for (const auto& w : r.nominal.warnings) {
            warned = warned || w.code == code::bandPartial;
        }
        QVERIFY(warned);
        // The minimum approaches 0 as sp → s0 + μh.
        const auto band = *r.bands[static_cast<std::size_t>(form.outputIndex("vc0_min"))];
        QVERIFY(band.min < 3.0);
    }

    // An inverted range is a malformed range (invalid-number, INTERFACE.md's
    // exit 2), also when its ends lie outside the valid range.
    void invertedRangeIsAnError() {
        const FormSpec& form = formById("throw-searle");
        auto values = fixedInputs(form);
        values[static_cast<std::size_t>(form.inputIndex("mu"))] = InputValue{0.6, 0.7, 0.5};
        const auto r = evaluateWithBands(form, values);
        QVERIFY(!r.nominal.ok());
        QCOMPARE(r.nominal.error->code, std::string(code::invalidNumber));
        QCOMPARE(r.nominal.error->parameter, std::string("mu"));
        values[static_cast<std::size_t>(form.inputIndex("mu"))] = InputValue{7, 9, 5};
        const auto out = evaluateWithBands(form, values);
        QVERIFY(!out.nominal.ok());
        QCOMPARE(out.nominal.error->code, std::string(code::invalidNumber));
    }

    void rangeEndpointOutsideValidRange() {
        const FormSpec& form = formById("throw-searle");
        auto values = fixedInputs(form);
        values[static_cast<std::size_t>(form.inputIndex("mu"))] = InputValue{0.6, -0.1, 0.7};
        const auto r = evaluateWithBands(form, values);
        QVERIFY(!r.nominal.ok());
        QCOMPARE(r.nominal.error->parameter, std::string("mu"));
    }
};

QTEST_APPLESS_MAIN(TestBands)
#include "test_bands.moc"
