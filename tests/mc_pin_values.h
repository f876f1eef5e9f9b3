// REGRESSION PIN, not an independent expectation: the Monte Carlo results of
// the set-ups of tests/mc_pin_cases.h exactly as the code printed them at
// commit ea8c1e7 (every sample held in memory), each statistic in its
// shortest round-trip form, kept as data in tests/data/mc_pin_values.json.
// They guard "the same N, seed and inputs give the same digits" across
// changes of the algorithm (bounded memory); the statistics themselves are
// checked against independent values elsewhere in test_montecarlo.cpp.
#pragma once

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <cstdint>
#include <string>
#include <vector>

namespace crashspeed::testing::mcpin {

struct PinnedOutput {
    std::string id;
    std::uint64_t used = 0, failed = 0;  // an output without a valid sample: used = 0, no values
    double mean = 0, sd = 0, min = 0, max = 0;
    std::vector<double> percentiles;
    std::uint64_t histogramDigest = 0;
};

struct PinnedRun {
    std::string name;
    std::uint64_t samples = 0, failedSamples = 0;
    std::vector<PinnedOutput> outputs;
};

// The pins, in the order of mcpin::cases(); empty when the file is missing.
inline std::vector<PinnedRun> pinnedRuns() {
    QFile file(QStringLiteral(CRASHSPEED_SOURCE_DIR "/tests/data/mc_pin_values.json"));
    if (!file.open(QIODevice::ReadOnly)) {
        return {};
    }
    auto count = [](const QJsonValue& v) { return static_cast<std::uint64_t>(v.toInteger()); };
    std::vector<PinnedRun> runs;
    for (const QJsonValue& runValue : QJsonDocument::fromJson(file.readAll()).array()) {
        const QJsonObject run = runValue.toObject();
        PinnedRun& pin = runs.emplace_back();
        pin.name = run[QStringLiteral("case")].toString().toStdString();
        pin.samples = count(run[QStringLiteral("samples")]);
        pin.failedSamples = count(run[QStringLiteral("failed_samples")]);
        for (const QJsonValue& outputValue : run[QStringLiteral("outputs")].toArray()) {
            const QJsonObject o = outputValue.toObject();
            PinnedOutput& out = pin.outputs.emplace_back();
            out.id = o[QStringLiteral("id")].toString().toStdString();
            out.used = count(o[QStringLiteral("used")]);
            out.failed = count(o[QStringLiteral("failed")]);
            out.mean = o[QStringLiteral("mean")].toDouble();
            out.sd = o[QStringLiteral("sd")].toDouble();
            out.min = o[QStringLiteral("min")].toDouble();
            out.max = o[QStringLiteral("max")].toDouble();
            for (const QJsonValue& p : o[QStringLiteral("percentiles")].toArray()) {
                out.percentiles.push_back(p.toDouble());
            }
            out.histogramDigest = o[QStringLiteral("histogram_digest")].toString().toULongLong(nullptr, 16);
        }
    }
    return runs;
}

} // namespace crashspeed::testing::mcpin
