// Chained calculations (core/chain.h, issue #17): links, order, refusals, and
// joint bands checked against a brute-force search over the primary box,
// with each form evaluated by hand at the same points.
#include "chain.h"
#include "test_support.h"

#include <QtTest>

#include <algorithm>
#include <limits>

using namespace crashspeed;
using namespace crashspeed::testing;

namespace {

std::vector<InputValue> defaultsOf(const FormSpec& form) {
    std::vector<InputValue> values;
    for (const auto& input : form.inputs) {
        values.push_back(InputValue::fixed(input.defaultValue));
    }
    return values;
}

ChainStep stepOf(const char* formId) {
    const FormSpec& form = formById(formId);
    return ChainStep{&form, defaultsOf(form), std::vector<std::optional<ChainLink>>(form.inputs.size())};
}

void setValue(ChainStep& step, const char* input, InputValue value) {
    step.values[static_cast<std::size_t>(step.form->inputIndex(input))] = value;
}

void link(ChainStep& step, const char* input, int from, const char* output, const std::vector<ChainStep>& steps) {
    const FormSpec& upstream = *steps[static_cast<std::size_t>(from)].form;
    step.links[static_cast<std::size_t>(step.form->inputIndex(input))] = ChainLink{from, upstream.outputIndex(output)};
}

double outputAt(const FormSpec& form, std::vector<double> values, const char* output) {
    const EvalResult r = evaluate(form, values);
    return r.ok() ? r.output(form.outputIndex(output)).value_or(std::numeric_limits<double>::quiet_NaN())
                  : std::numeric_limits<double>::quiet_NaN();
}

std::vector<double> nominalOf(const ChainStep& step) {
    std::vector<double> values;
    for (const auto& v : step.values) {
        values.push_back(v.value);
    }
    return values;
}

const Band& bandOf(const ChainResult& r, int step, const char* output, const std::vector<ChainStep>& steps) {
    const auto& bands = r.results[static_cast<std::size_t>(step)].bands;
    const int o = steps[static_cast<std::size_t>(step)].form->outputIndex(output);
    if (bands.empty() || !bands[static_cast<std::size_t>(o)]) {
        qFatal("no band for %s", output);
    }
    return *bands[static_cast<std::size_t>(o)];
}

// The pedestrian thrown forward (Batista's analysis, Fig. 2) and the same
// throw read back (Fig. 3): reconstruction's sp is taken from analysis's sp.
std::vector<ChainStep> throwRoundTrip() {
    std::vector<ChainStep> steps{stepOf("throw-analysis"), stepOf("throw-reconstruction")};
    link(steps[1], "sp", 0, "sp", steps);
    return steps;
}

} // namespace

class TestChain : public QObject {
    Q_OBJECT

private slots:
    // The inverse of the forward model gives the speed back: Fig. 3 solves
    // eq. (21) for v_C0 from the s_P that Fig. 2's forward analysis gives for
    // v_C0 = 50 km/h with the same parameters (every other input at the
    // shared defaults of both forms: mc 1460, mp 80, η 0.9, s0 2, h 1, θ 16,
    // p 8 %, μ 0.6).
    void nominalLinkCarriesTheValue() {
        const auto steps = throwRoundTrip();
        const ChainResult r = evaluateChain(steps);
        QVERIFY(!r.error);
        QCOMPARE(r.order, (std::vector<int>{0, 1}));
        const double sp = outputAt(*steps[0].form, nominalOf(steps[0]), "sp");
        const auto& linked = r.inputs[1][static_cast<std::size_t>(steps[1].form->inputIndex("sp"))];
        QCOMPARE(linked.value, sp);
        QVERIFY(!linked.ranged());
        const auto vc0 = r.results[1].nominal.output(steps[1].form->outputIndex("vc0"));
        QVERIFY(vc0.has_value());
        QVERIFY(std::abs(*vc0 - 50.0) < 1e-9);
        QVERIFY(!r.results[0].hasBands() && !r.results[1].hasBands());
    }

    // A range upstream: v_C0 = 45..55 km/h in Fig. 2 gives back 45..55 km/h
    // through Fig. 3 (the round trip is the identity), and the linked s_P
    // shows the upstream band as its range.
    void rangeUpstreamGoesThroughTheChain() {
        auto steps = throwRoundTrip();
        setValue(steps[0], "vc0", InputValue::range(45, 55));
        const ChainResult r = evaluateChain(steps);
        QVERIFY(!r.error);
        const Band& back = bandOf(r, 1, "vc0", steps);
        QVERIFY2(std::abs(back.min - 45) < 1e-6 && std::abs(back.max - 55) < 1e-6,
                 qPrintable(QStringLiteral("%1..%2").arg(back.min).arg(back.max)));
        const Band& sp = bandOf(r, 0, "sp", steps);
        const auto& linked = r.inputs[1][static_cast<std::size_t>(steps[1].form->inputIndex("sp"))];
        QVERIFY(linked.ranged());
        QCOMPARE(*linked.lo, sp.min);
        QCOMPARE(*linked.hi, sp.max);
    }

    // Ranges on both sides: v_C0 = 45..55 upstream and μ = 0.5..0.7 in Fig. 3.
    // The chain's band of the reconstructed v_C0 equals a brute-force grid of
    // 201 × 201 points, each pushed by hand through the two forms.
    void jointBandEqualsBruteForce() {
        auto steps = throwRoundTrip();
        setValue(steps[0], "vc0", InputValue::range(45, 55));
        setValue(steps[1], "mu", InputValue::range(0.5, 0.7));
        const ChainResult r = evaluateChain(steps);
        QVERIFY(!r.error);
        const Band& band = bandOf(r, 1, "vc0", steps);
        double lo = std::numeric_limits<double>::infinity();
        double hi = -lo;
        const int n = casesFor(201);
        std::vector<double> a = nominalOf(steps[0]);
        std::vector<double> b = nominalOf(steps[1]);
        const auto vc0 = static_cast<std::size_t>(steps[0].form->inputIndex("vc0"));
        const auto mu = static_cast<std::size_t>(steps[1].form->inputIndex("mu"));
        const auto sp = static_cast<std::size_t>(steps[1].form->inputIndex("sp"));
        for (int i = 0; i < n; ++i) {
            a[vc0] = 45 + 10.0 * i / (n - 1);
            b[sp] = outputAt(*steps[0].form, a, "sp");
            for (int j = 0; j < n; ++j) {
                b[mu] = 0.5 + 0.2 * j / (n - 1);
                const double v = outputAt(*steps[1].form, b, "vc0");
                lo = std::min(lo, v);
                hi = std::max(hi, v);
            }
        }
        QVERIFY2(std::abs(band.min - lo) < 1e-6 * lo && std::abs(band.max - hi) < 1e-6 * hi,
                 qPrintable(QStringLiteral("chain %1..%2, brute force %3..%4").arg(band.min).arg(band.max).arg(lo).arg(hi)));
    }

    // Steps are evaluated after those they take from, whatever their places.
    void orderFollowsTheLinks() {
        std::vector<ChainStep> steps{stepOf("throw-reconstruction"), stepOf("throw-analysis")};
        link(steps[0], "sp", 1, "sp", steps);
        const ChainResult r = evaluateChain(steps);
        QVERIFY(!r.error);
        QCOMPARE(r.order, (std::vector<int>{1, 0}));
        QVERIFY(std::abs(*r.results[0].nominal.output(steps[0].form->outputIndex("vc0")) - 50.0) < 1e-9);
    }

    void cycleIsRefused() {
        auto steps = throwRoundTrip();
        link(steps[0], "vc0", 1, "vc0", steps);
        const ChainResult r = evaluateChain(steps);
        QVERIFY(r.error);
        QCOMPARE(r.error->code, std::string(code::invalidLink));
        QVERIFY(r.error->english().find("cycle") != std::string::npos);
    }

    void unitMismatchIsRefused() {
        auto steps = throwRoundTrip();
        link(steps[1], "mc", 0, "v0", steps);  // a mass from a speed
        const ChainResult r = evaluateChain(steps);
        QVERIFY(r.error);
        QCOMPARE(r.error->code, std::string(code::invalidLink));
        const std::string text = r.error->english();
        QVERIFY2(text.find("mc is in kg but v0 of calculation 1 is in km/h") != std::string::npos, text.c_str());
    }

    void linkToAMissingCalculationIsRefused() {
        auto steps = throwRoundTrip();
        steps[1].links[static_cast<std::size_t>(steps[1].form->inputIndex("sp"))] = ChainLink{5, 0};
        const ChainResult r = evaluateChain(steps);
        QVERIFY(r.error);
        QVERIFY(r.error->english().find("calculation 6") != std::string::npos);
    }

    // Upstream without a solution: the downstream step fails and says why.
    void upstreamFailureNamesTheLink() {
        std::vector<ChainStep> steps{stepOf("throw-searle"), stepOf("throw-analysis")};
        setValue(steps[0], "sp", InputValue::fixed(1));  // shorter than s0 + μh: no Searle speed
        link(steps[1], "vc0", 0, "vc0_min", steps);
        const ChainResult r = evaluateChain(steps);
        QVERIFY(!r.error);
        QVERIFY(!r.results[0].nominal.ok() || !r.results[0].nominal.output(steps[0].form->outputIndex("vc0_min")));
        QVERIFY(!r.results[1].nominal.ok());
        const std::string text = r.results[1].nominal.error->english();
        QVERIFY2(text.find("vc0 takes its value from vc0_min of calculation 1") != std::string::npos, text.c_str());
    }

    // Monte Carlo through the chain: each sample of the primary inputs is
    // drawn once and pushed through both forms. Recorded sample by sample,
    // the chain's outputs equal the two forms evaluated by hand on the same
    // values (Fig. 2's s_P fed to Fig. 3), and the statistics are those of
    // the hand-pushed values.
    void monteCarloPushesEachSampleThroughTheChain() {
        const auto steps = throwRoundTrip();
        const auto order = std::get<std::vector<int>>(chainOrder(steps));
        const SampledModel chain = chainModel(steps, order);
        QCOMPARE(chain.inputs.size(), steps[0].form->inputs.size() + steps[1].form->inputs.size());
        std::vector<std::vector<double>> drawn;
        std::vector<std::vector<double>> outputs;
        SampledModel recording = chain;
        recording.evaluate = [&](const std::vector<double>& values, double* out) {
            const bool ok = chain.evaluate(values, out);
            drawn.push_back(values);
            outputs.emplace_back(out, out + chain.outputs);
            return ok;
        };
        MonteCarloSetup setup;
        for (const ChainStep& step : steps) {
            for (const InputValue& v : step.values) {
                setup.inputs.push_back(Distribution::fixed(v.value));
            }
        }
        const std::size_t vc0In = chainInputIndex(steps, 0, static_cast<std::size_t>(steps[0].form->inputIndex("vc0")));
        const std::size_t muIn = chainInputIndex(steps, 1, static_cast<std::size_t>(steps[1].form->inputIndex("mu")));
        setup.inputs[vc0In] = Distribution::uniform(40, 60);
        setup.inputs[muIn] = Distribution::normal(0.6, 0.03);
        setup.samples = 500;
        setup.seed = 17;
        setup.threads = 1;  // the recording is not shared between threads
        const MonteCarloResult r = runMonteCarlo(recording, setup);
        QVERIFY(!r.error && !r.cancelled);
        QCOMPARE(drawn.size(), std::size_t{500});
        const std::size_t vc0Out = chainOutputIndex(steps, 1, static_cast<std::size_t>(steps[1].form->outputIndex("vc0")));
        const auto spIn = static_cast<std::size_t>(steps[1].form->inputIndex("sp"));
        double sum = 0;
        for (std::size_t k = 0; k < drawn.size(); ++k) {
            const auto& v = drawn[k];
            const std::vector<double> a(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(steps[0].form->inputs.size()));
            std::vector<double> b(v.begin() + static_cast<std::ptrdiff_t>(steps[0].form->inputs.size()), v.end());
            b[spIn] = outputAt(*steps[0].form, a, "sp");
            const double byHand = outputAt(*steps[1].form, b, "vc0");
            QCOMPARE(outputs[k][vc0Out], byHand);
            sum += byHand;
        }
        const auto& stats = r.outputs[vc0Out];
        QVERIFY(stats.has_value());
        QCOMPARE(stats->used, std::uint64_t{500});
        QVERIFY(std::abs(stats->mean - sum / 500) < 1e-9);
    }
};

QTEST_APPLESS_MAIN(TestChain)
#include "test_chain.moc"
