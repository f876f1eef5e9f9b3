// Monte Carlo: reproducibility (seed, threads), statistical correctness against
// exact percentiles of monotonic transforms, truncation, correlation, failures.
#include "batista.h"
#include "mc_pin_cases.h"
#include "mc_pin_values.h"
#include "montecarlo.h"
#include "test_support.h"

#include <QtTest>

#include <sys/resource.h>

#include <algorithm>
#include <cmath>

using namespace crashspeed;
using namespace crashspeed::testing;

namespace {

Distribution& input(MonteCarloSetup& s, const FormSpec& form, const char* id) {
    return s.inputs[static_cast<std::size_t>(form.inputIndex(id))];
}

const OutputStatistics& stats(const MonteCarloResult& r, const FormSpec& form, const char* id) {
    return *r.outputs[static_cast<std::size_t>(form.outputIndex(id))];
}

// vc0_min of throw-searle as a function of sp alone (eq. (34), (24)), written
// out independently of the form.
double searleMin(double sp) {
    const double mu = 0.6, p = 0.08, s0 = 2, h = 1, g = 9.81;
    const double v0 = std::sqrt(2 * g * (mu + p) * (sp - s0 - mu * h) / ((1 + mu * mu) * std::sqrt(1 + p * p)));
    return v0 * (1 + 80.0 / 1460) / 0.9 * 3.6;
}

// Compares a run with its regression pin (tests/data/mc_pin_values.json), digit for digit.
void comparePinned(const mcpin::Case& c, const MonteCarloResult& r, const mcpin::PinnedRun& pin, const char* variant) {
    const QByteArray where = QByteArray(c.name) + " (" + variant + ")";
    QVERIFY2(!r.error && !r.cancelled, where.constData());
    QVERIFY2(r.samples == pin.samples && r.failedSamples == pin.failedSamples, where.constData());
    const FormSpec& form = formById(c.form);
    QCOMPARE(form.outputs.size(), pin.outputs.size());
    for (std::size_t o = 0; o < pin.outputs.size(); ++o) {
        const mcpin::PinnedOutput& p = pin.outputs[o];
        const QByteArray at = where + " " + QByteArray::fromStdString(p.id);
        QVERIFY2(form.outputs[o].id == p.id, at.constData());
        QVERIFY2(r.outputs[o].has_value() == (p.used > 0), at.constData());
        if (!r.outputs[o]) {
            continue;
        }
        const OutputStatistics& st = *r.outputs[o];
        QVERIFY2(st.used == p.used && st.failed == p.failed, at.constData());
        QVERIFY2(st.mean == p.mean, (at + " mean " + QByteArray::number(st.mean, 'g', 17)).constData());
        QVERIFY2(st.sd == p.sd, (at + " sd " + QByteArray::number(st.sd, 'g', 17)).constData());
        QVERIFY2(st.min == p.min && st.max == p.max, (at + " min/max").constData());
        QVERIFY2(st.percentiles == p.percentiles, (at + " percentiles").constData());
        QVERIFY2(st.histogram.low == p.min && st.histogram.high == p.max, (at + " histogram range").constData());
        QVERIFY2(mcpin::histogramDigest(st.histogram) == p.histogramDigest, (at + " histogram").constData());
    }
}

} // namespace

class TestMonteCarlo : public QObject {
    Q_OBJECT

private slots:
    // A run larger than its budget stays within it: a million samples of
    // throw-analysis's twelve outputs are 96 MB; with a budget of 16 MiB the
    // process grows by far less (the first test of the suite, so that the
    // peak is this run's).
    void boundedMemoryStaysWithinTheBudget() {
        rusage before{};
        getrusage(RUSAGE_SELF, &before);
        const FormSpec& form = formById("throw-analysis");
        auto s = mcpin::fixedSetup(form, 1000000, 5);
        input(s, form, "vc0") = Distribution::uniform(30, 60);
        input(s, form, "mu") = Distribution::normal(0.6, 0.1);
        s.memoryBudget = std::size_t{16} << 20;
        const auto r = runMonteCarlo(form, s, [](double) { return true; });
        QVERIFY(!r.error && !r.cancelled);
        rusage after{};
        getrusage(RUSAGE_SELF, &after);
        const long grownKb = after.ru_maxrss - before.ru_maxrss;
        QVERIFY2(grownKb < 40 * 1024, qPrintable(QStringLiteral("grew by %1 kB").arg(grownKb)));
        QVERIFY(r.outputs[static_cast<std::size_t>(form.outputIndex("sp"))].has_value());
        QCOMPARE(stats(r, form, "sp").used, std::uint64_t(1000000));
        s.threads = 1;  // progress is called from the worker threads: one here
        std::vector<double> fractions;
        QVERIFY(!runMonteCarlo(form, s, [&](double f) {
                     fractions.push_back(f);
                     return true;
                 }).error);
        QVERIFY(!fractions.empty());
        QVERIFY(std::is_sorted(fractions.begin(), fractions.end()));
        QCOMPARE(fractions.back(), 1.0);
        // Cancelled in the second pass: a cancelled result, no statistics.
        const auto cancelled = runMonteCarlo(form, s, [](double f) { return f < 0.7; });
        QVERIFY(cancelled.cancelled);
        QVERIFY(cancelled.outputs.empty());
    }

    // The digits of today's runs do not change (a regression pin, see
    // mc_pin_values.h), whatever the number of threads.
    void pinnedRunsKeepTheirDigits() {
        const auto cases = mcpin::cases();
        const auto pins = mcpin::pinnedRuns();
        QCOMPARE(cases.size(), pins.size());
        for (std::size_t i = 0; i < cases.size(); ++i) {
            QCOMPARE(QByteArray(cases[i].name), QByteArray::fromStdString(pins[i].name));
            const FormSpec& form = formById(cases[i].form);
            comparePinned(cases[i], runMonteCarlo(form, cases[i].setup), pins[i], "default threads");
            MonteCarloSetup one = cases[i].setup;
            one.threads = 1;
            comparePinned(cases[i], runMonteCarlo(form, one), pins[i], "one thread");
        }
    }

    // The same digits when the samples do not fit the memory budget and are
    // drawn again: one block at a time with gathers of about 1000 values (so
    // that full bins are counted finer, down to one key for a point mass),
    // and a few blocks at a time on three threads.
    void pinnedRunsKeepTheirDigitsInBoundedMemory() {
        const auto cases = mcpin::cases();
        const auto pins = mcpin::pinnedRuns();
        QCOMPARE(cases.size(), pins.size());
        for (std::size_t i = 0; i < cases.size(); ++i) {
            const FormSpec& form = formById(cases[i].form);
            MonteCarloSetup tiny = cases[i].setup;
            tiny.memoryBudget = 1;
            comparePinned(cases[i], runMonteCarlo(form, tiny), pins[i], "budget of one block");
            MonteCarloSetup small = cases[i].setup;
            small.memoryBudget = 5 * 4096 * 8 * form.outputs.size();
            small.threads = 3;
            comparePinned(cases[i], runMonteCarlo(form, small), pins[i], "budget of a few blocks");
        }
    }

    // Statistics of a run in bounded memory against exact values: row 12,
    // v = 67·l km/h with l ~ U(0.4, 0.6) m, is uniform on [26.8, 40.2]:
    // mean 33.5, sd 13.4/√12 = 3.8682, q-quantile 26.8 + 13.4·q, and each of
    // the 40 histogram bins holds n/40 samples on average.
    void boundedMemoryStatisticsOfAUniformOutput() {
        const FormSpec& form = formById("gbt-fixed-object");
        auto s = mcpin::fixedSetup(form, 400000, 21);
        input(s, form, "l") = Distribution::uniform(0.4, 0.6);
        s.percentiles = {5, 50, 95};
        s.memoryBudget = 64 * 1024;  // 8 blocks of the one output: drawn again
        const auto r = runMonteCarlo(form, s);
        QVERIFY(!r.error);
        const auto& st = stats(r, form, "v");
        const double n = 400000, width = 13.4;
        QCOMPARE(st.used, std::uint64_t(400000));
        QVERIFY(std::abs(st.mean - 33.5) < 4 * width / std::sqrt(12 * n));
        // The sample sd's standard error: σ·√((κ − 1)/n)/2 with the uniform's kurtosis κ = 1.8.
        QVERIFY(std::abs(st.sd - width / std::sqrt(12.0)) < 4 * width / std::sqrt(12.0) * std::sqrt(0.8 / n) / 2 + 1e-12);
        QVERIFY(st.min >= 26.8 && st.min < 26.8 + 10 * width / n);
        QVERIFY(st.max <= 40.2 && st.max > 40.2 - 10 * width / n);
        const double q[3] = {0.05, 0.50, 0.95};
        for (int i = 0; i < 3; ++i) {
            const double expected = 26.8 + width * q[i];
            QVERIFY2(std::abs(st.percentiles[static_cast<std::size_t>(i)] - expected) < 4 * std::sqrt(q[i] * (1 - q[i]) / n) * width,
                     qPrintable(QStringLiteral("p%1: %2 vs %3").arg(q[i]).arg(st.percentiles[static_cast<std::size_t>(i)]).arg(expected)));
        }
        QCOMPARE(st.histogram.counts.size(), std::size_t(40));
        std::uint64_t total = 0;
        for (const std::uint64_t c : st.histogram.counts) {
            total += c;
            QVERIFY(std::abs(static_cast<double>(c) - n / 40) < 5 * std::sqrt(n / 40));
        }
        QCOMPARE(total, std::uint64_t(400000));
    }

    void reproducibleAcrossRunsAndThreads() {
        const FormSpec& form = formById("throw-reconstruction");
        auto s = mcpin::fixedSetup(form, 50000, 7);
        input(s, form, "mu") = Distribution::normal(0.6, 0.05);
        input(s, form, "sp") = Distribution::uniform(15, 17);
        input(s, form, "theta") = Distribution::triangular(5, 16, 30);
        s.threads = 1;
        const auto a = runMonteCarlo(form, s);
        s.threads = 2;
        const auto b = runMonteCarlo(form, s);
        s.threads = 5;
        const auto c = runMonteCarlo(form, s);
        QVERIFY(!a.error && !b.error && !c.error);
        for (const char* id : {"vc0", "v0", "cv", "sens_mu"}) {
            QCOMPARE(stats(a, form, id).mean, stats(b, form, id).mean);
            QCOMPARE(stats(a, form, id).sd, stats(c, form, id).sd);
            QCOMPARE(stats(a, form, id).percentiles, stats(c, form, id).percentiles);
            QCOMPARE(stats(a, form, id).histogram.counts, stats(b, form, id).histogram.counts);
        }
        s.seed = 8;
        QVERIFY(stats(runMonteCarlo(form, s), form, "vc0").mean != stats(a, form, "vc0").mean);
    }

    void percentilesOfMonotonicTransform() {
        // sp ~ U(15, 17): the q-th percentile of vc0_min is searleMin(15 + 2q) exactly;
        // the sample percentile's standard error is √(q(1−q)/n)/density = 0.0014 m here.
        const FormSpec& form = formById("throw-searle");
        auto s = mcpin::fixedSetup(form, 100000, 1);
        input(s, form, "sp") = Distribution::uniform(15, 17);
        const auto r = runMonteCarlo(form, s);
        QVERIFY(!r.error);
        const auto& st = stats(r, form, "vc0_min");
        QCOMPARE(st.used, std::uint64_t(100000));
        const double q[3] = {0.05, 0.50, 0.95};
        for (int i = 0; i < 3; ++i) {
            const double expected = searleMin(15 + 2 * q[i]);
            const double slope = (searleMin(15 + 2 * q[i] + 1e-4) - searleMin(15 + 2 * q[i] - 1e-4)) / 2e-4;
            const double se = std::sqrt(q[i] * (1 - q[i]) / 100000.0) / 0.5 * slope;
            QVERIFY2(std::abs(st.percentiles[static_cast<std::size_t>(i)] - expected) < 4 * se,
                     qPrintable(QStringLiteral("p%1: %2 vs %3").arg(q[i]).arg(st.percentiles[static_cast<std::size_t>(i)]).arg(expected)));
        }
        // The mean: ∫ searleMin over U(15, 17), by Simpson's rule.
        double integral = 0;
        const int n = 1000;
        for (int k = 0; k <= n; ++k) {
            const double w = (k == 0 || k == n) ? 1 : (k % 2 ? 4 : 2);
            integral += w * searleMin(15 + 2.0 * k / n);
        }
        const double mean = integral / (3.0 * n);
        QVERIFY(std::abs(st.mean - mean) < 4 * st.sd / std::sqrt(100000.0));
    }

    void truncatedNormalStaysInRange() {
        // mu ~ N(0.05, 0.1) truncated to (0, 3]: every sample valid; theta_min = atan(mu) > 0.
        const FormSpec& form = formById("throw-searle");
        auto s = mcpin::fixedSetup(form, 20000);
        input(s, form, "mu") = Distribution::normal(0.1, 0.1);
        const auto r = runMonteCarlo(form, s);
        QVERIFY(!r.error);
        QCOMPARE(r.failedSamples, std::uint64_t(0));
        QVERIFY(stats(r, form, "theta_min").min > 0);
        // Mean of N(0.1, 0.1) truncated at 0: 0.1 + 0.1·φ(1)/Φ(1) = 0.12876.
        const double meanMu = std::tan(stats(r, form, "theta_min").percentiles[1] * M_PI / 180);
        QVERIFY(meanMu > 0.08 && meanMu < 0.2);
    }

    void correlationChangesSpread() {
        // vc0 depends on sP − s0: a positive correlation of sP and s0 narrows it.
        const FormSpec& form = formById("throw-searle");
        double sd[3];
        const double r[3] = {-0.9, 0.0, 0.9};
        for (int i = 0; i < 3; ++i) {
            auto s = mcpin::fixedSetup(form, 40000);
            input(s, form, "sp") = Distribution::normal(16, 0.5);
            input(s, form, "s0") = Distribution::normal(2, 0.5);
            if (r[i] != 0) {
                s.correlations.push_back({form.inputIndex("sp"), form.inputIndex("s0"), r[i]});
            }
            const auto result = runMonteCarlo(form, s);
            QVERIFY(!result.error);
            sd[i] = stats(result, form, "vc0_min").sd;
        }
        QVERIFY(sd[0] > sd[1] && sd[1] > sd[2]);
        // Var(sp − s0) = 0.25 + 0.25 − 2·0.9·0.25 = 0.05: the sd shrinks by √(0.05/0.5) ≈ 0.32.
        QVERIFY(std::abs(sd[2] / sd[1] - std::sqrt(0.1)) < 0.03);
    }

    void failuresAreCounted() {
        // sp ~ U(1, 5): below s0 + μh = 2.6 m there is no solution (40 %).
        const FormSpec& form = formById("throw-searle");
        auto s = mcpin::fixedSetup(form, 100000);
        input(s, form, "sp") = Distribution::uniform(1, 5);
        const auto r = runMonteCarlo(form, s);
        QVERIFY(!r.error);
        const double fraction = static_cast<double>(r.failedSamples) / 100000.0;
        QVERIFY(std::abs(fraction - 0.4) < 4 * std::sqrt(0.4 * 0.6 / 100000));
        QCOMPARE(stats(r, form, "vc0_min").failed, r.failedSamples);
        QCOMPARE(stats(r, form, "vc0_min").used + r.failedSamples, std::uint64_t(100000));
    }

    void invalidSetups() {
        const FormSpec& form = formById("throw-searle");
        auto s = mcpin::fixedSetup(form, 100);
        input(s, form, "mu") = Distribution::uniform(0.7, 0.5);
        QVERIFY(runMonteCarlo(form, s).error);
        QCOMPARE(runMonteCarlo(form, s).error->code, std::string(code::invalidNumber));  // malformed, not out of range
        input(s, form, "mu") = Distribution::uniform(7, 5);  // ends outside (0, 3] as well
        QCOMPARE(runMonteCarlo(form, s).error->code, std::string(code::invalidNumber));
        s = mcpin::fixedSetup(form, 100);
        input(s, form, "mu") = Distribution::normal(-5, 0.1);  // outside (0, 3]
        QVERIFY(runMonteCarlo(form, s).error);
        s = mcpin::fixedSetup(form, 100);
        s.correlations.push_back({form.inputIndex("sp"), form.inputIndex("s0"), 0.5});  // not normal
        QVERIFY(runMonteCarlo(form, s).error);
        s = mcpin::fixedSetup(form, 0);
        QVERIFY(runMonteCarlo(form, s).error);
    }

    void cancel() {
        const FormSpec& form = formById("throw-searle");
        auto s = mcpin::fixedSetup(form, 1000000);
        input(s, form, "sp") = Distribution::uniform(15, 17);
        const auto r = runMonteCarlo(form, s, [](double fraction) { return fraction < 0.01; });
        QVERIFY(r.cancelled);
    }

    void percentileDefinition() {
        std::vector<double> v = {4, 1, 3, 2};
        QCOMPARE(percentileOf(v, 0), 1.0);
        QCOMPARE(percentileOf(v, 100), 4.0);
        QCOMPARE(percentileOf(v, 50), 2.5);
        QCOMPARE(percentileOf(v, 25), 1.75);
    }
};

QTEST_APPLESS_MAIN(TestMonteCarlo)
#include "test_montecarlo.moc"
