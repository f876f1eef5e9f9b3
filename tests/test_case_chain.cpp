// A case's chained calculations (issue #17, ui/casefile/case_chain.h): the
// example resources/examples/pedestrian-braking.json worked by hand (row 9 of
// Table A.1, then 5.2.1/5.2.2 over two braked segments), its joint bands
// against a brute-force search over the primary box, its chained Monte Carlo
// against the same samples pushed by hand, the file's links (version 3),
// their refusals and the chain order.
#include "casefile/case_chain.h"
#include "casefile/case_export.h"
#include "casefile/case_io.h"
#include "casefile/case_json.h"
#include "pedestrian_braking_by_hand.h"
#include "test_support.h"

#include "registry.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QtTest>

#include <cmath>

using namespace crashspeed;
using namespace crashspeed::casefile;

namespace {

const QString kExample = QStringLiteral(CRASHSPEED_SOURCE_DIR "/resources/examples/pedestrian-braking.json");

Case example() {
    ReadResult r = loadCase(kExample);
    if (!r.ok()) {
        qFatal("%s", qPrintable(r.error.text()));
    }
    return *r.value;
}

using test::row9;
using test::startOfBraking;
using crashspeed::testing::columns;

double outputOf(const CalculationOutcome& o, const char* id) {
    return o.result.nominal.output(o.form->outputIndex(id)).value();
}

const Band& bandOf(const CalculationOutcome& o, const char* id) {
    return o.result.bands.at(static_cast<std::size_t>(o.form->outputIndex(id))).value();
}

bool near(double a, double b, double relative = 1e-9) {
    return std::abs(a - b) <= relative * std::max(std::abs(a), std::abs(b));
}

} // namespace

class TestCaseChain : public QObject {
    Q_OBJECT
private slots:
    // v_end is row 9's v with its band; v0 follows by hand: with x at its
    // midpoint 18.9 m, μp 0.52, h 1 m: v = 11.766 m/s = 42.36 km/h; then
    // a2 = 9.8·(0.65 − 0.01) = 6.272 m/s², v1 = √(11.766² + 2·6.272·6.4)
    // = 14.79 m/s; a1 = 9.8·(0.625 − 0.01) = 6.027, v0 = √(14.79² +
    // 2·6.027·9.8) = 18.35 m/s = 66.07 km/h.
    void exampleWorkedByHand() {
        const Case c = example();
        QCOMPARE(formatVersionFor(c), 3);
        const InputEntry* vEnd = c.calculations[1].input(QStringLiteral("v_end"));
        QVERIFY(vEnd->link.has_value());
        QCOMPARE(vEnd->link->calculation, 0);
        QCOMPARE(vEnd->link->output, QStringLiteral("v"));
        const auto outcomes = evaluateCase(c);
        const double v = row9(0.52, 18.9, 1.0, 9.8);
        QVERIFY(near(outputOf(outcomes[0], "v"), v * 3.6));
        QVERIFY(std::abs(v * 3.6 - 42.36) < 0.005);
        // The linked entry (resolveLinks) and the evaluated input are row 9's v and band.
        const Band& vBand = bandOf(outcomes[0], "v");
        QCOMPARE(vEnd->value, outputOf(outcomes[0], "v"));
        QCOMPARE(vEnd->min, vBand.min);
        QCOMPARE(vEnd->max, vBand.max);
        const InputValue& linked = outcomes[1].values[0];
        QCOMPARE(linked.value, outputOf(outcomes[0], "v"));
        QCOMPARE(*linked.lo, vBand.min);
        QCOMPARE(*linked.hi, vBand.max);
        // Row 9 grows with x: the band's ends are at x = 18.2 and 19.6 m.
        QVERIFY(near(vBand.min, row9(0.52, 18.2, 1.0, 9.8) * 3.6));
        QVERIFY(near(vBand.max, row9(0.52, 19.6, 1.0, 9.8) * 3.6));
        const double v0 = startOfBraking(v, 0.625, 0.65);
        QVERIFY(near(outputOf(outcomes[1], "v0"), v0 * 3.6));
        QVERIFY(std::abs(v0 * 3.6 - 66.07) < 0.005);
        QVERIFY(near(outputOf(outcomes[1], "v2_end"), v * 3.6));
    }

    // The band of v0 is its extreme over the whole primary box (x of
    // calculation 1, φ1 and φ2 of calculation 2), found here by a 21³ grid
    // pushed by hand through both calculations.
    void jointBandEqualsBruteForce() {
        const Case c = example();
        const CalculationOutcome braking = evaluateInCase(c, 1);
        double lo = 1e300;
        double hi = -1e300;
        const int n = 20;
        for (int a = 0; a <= n; ++a) {
            for (int b = 0; b <= n; ++b) {
                for (int k = 0; k <= n; ++k) {
                    const double x = 18.2 + (19.6 - 18.2) * a / n;
                    const double phi1 = 0.55 + (0.70 - 0.55) * b / n;
                    const double phi2 = 0.55 + (0.75 - 0.55) * k / n;
                    const double v0 = startOfBraking(row9(0.52, x, 1.0, 9.8), phi1, phi2) * 3.6;
                    lo = std::min(lo, v0);
                    hi = std::max(hi, v0);
                }
            }
        }
        const Band& band = bandOf(braking, "v0");
        QVERIFY2(near(band.min, lo, 1e-9), qPrintable(QStringLiteral("%1 vs %2").arg(band.min, 0, 'g', 17).arg(lo, 0, 'g', 17)));
        QVERIFY2(near(band.max, hi, 1e-9), qPrintable(QStringLiteral("%1 vs %2").arg(band.max, 0, 'g', 17).arg(hi, 0, 'g', 17)));
        // An interval pushed step by step would be the same here (v0 grows
        // in every input); the third calculation is not linked and keeps its own band.
        const CalculationOutcome stopping = evaluateInCase(c, 2);
        QVERIFY(stopping.ok());
        QVERIFY(stopping.result.hasBands());
    }

    // The chained run draws x from calculation 1's set-up and φ1, φ2 from
    // calculation 2's with one generator; the same samples pushed through a
    // model written by hand give the same statistics to the last digit.
    void monteCarloEqualsSamplesPushedByHand() {
        const Case c = example();
        const auto chained = runChainUncertainty(c, 1, 2);
        QVERIFY(chained.has_value());
        QCOMPARE(chained->calculations, (std::vector<int>{0, 1}));
        const FormSpec& pedestrian = *findForm("gbt-pedestrian");
        const FormSpec& braking = *findForm("gbt-braking");
        SampledModel byHand;
        for (const auto& in : pedestrian.inputs) {
            byHand.inputs.push_back(&in);
        }
        for (const auto& in : braking.inputs) {
            byHand.inputs.push_back(&in);
        }
        byHand.outputs = 1;
        byHand.evaluate = [](const std::vector<double>& s, double* out) {
            // s: mup, x, h, g of calculation 1; then v_end, φ1, k1, s1, φ2, … of calculation 2.
            *out = startOfBraking(row9(s[0], s[1], s[2], s[3]), s[5], s[8]) * 3.6;
            return true;
        };
        MonteCarloSetup setup;
        setup.inputs.assign(byHand.inputs.size(), Distribution{});
        const double fixedAt[] = {0.52, 18.9, 1.0, 9.8, 0, 0.625, 1, 9.8, 0.65, 1, 6.4, 0.7, 1, 0, -1, 9.8};
        for (std::size_t i = 0; i < setup.inputs.size(); ++i) {
            setup.inputs[i] = Distribution::fixed(fixedAt[i]);
        }
        setup.inputs[1] = {Distribution::Kind::Uniform, 18.2, 19.6, 0};
        setup.inputs[5] = {Distribution::Kind::Uniform, 0.55, 0.70, 0};
        setup.inputs[8] = {Distribution::Kind::Uniform, 0.55, 0.75, 0};
        setup.samples = 20000;
        setup.seed = 2024;
        setup.percentiles = {2.5, 5, 50, 95, 97.5};
        setup.threads = 2;
        const MonteCarloResult hand = runMonteCarlo(byHand, setup);
        QVERIFY(!hand.error && !chained->result.error);
        const auto& v0 = chained->output(c, 1, static_cast<std::size_t>(braking.outputIndex("v0")));
        QVERIFY(v0 && hand.outputs[0]);
        QVERIFY(near(v0->mean, hand.outputs[0]->mean, 1e-12));
        QVERIFY(near(v0->sd, hand.outputs[0]->sd, 1e-12));
        for (std::size_t k = 0; k < setup.percentiles.size(); ++k) {
            QVERIFY(near(v0->percentiles[k], hand.outputs[0]->percentiles[k], 1e-12));
        }
        // The statistics of calculation 2's own outputs, as runUncertainty gives them.
        const auto own = runUncertainty(c, 1, 2);
        QVERIFY(own.has_value());
        QCOMPARE(own->outputs.size(), braking.outputs.size());
        QCOMPARE(own->outputs[static_cast<std::size_t>(braking.outputIndex("v0"))]->mean, v0->mean);
        // Every output of the chain has statistics: row 9's v too.
        QVERIFY(chained->output(c, 0, 0).has_value());
    }

    // The file keeps only the link, in format version 3; it reads back equal.
    void roundTrip() {
        const Case c = example();
        const QByteArray bytes = serializeCase(c, currentWriter());
        QVERIFY(bytes.contains("\"link\""));
        QVERIFY(bytes.contains("\"version\": 3"));
        const ReadResult back = readCase(bytes);
        QVERIFY2(back.ok(), qPrintable(back.error.text()));
        QCOMPARE(back.value->calculations[1].inputs, c.calculations[1].inputs);
        QCOMPARE(canonicalSha256(*back.value), canonicalSha256(c));
        // Unlinked, the case needs version 2 (a kept set-up) again.
        Case plain = c;
        plain.calculations[1].input(QStringLiteral("v_end"))->link.reset();
        QCOMPARE(formatVersionFor(plain), 2);
    }

    // Older versions cannot hold a link; newer versions are refused whole.
    void versions() {
        QByteArray bytes = serializeCase(example(), currentWriter());
        QByteArray v2 = bytes;
        v2.replace("\"version\": 3", "\"version\": 2");
        const ReadResult old = readCase(v2);
        QVERIFY(!old.ok());
        QVERIFY2(old.error.what.contains(QLatin1String("format version 3")), qPrintable(old.error.text()));
        QByteArray v4 = bytes;
        v4.replace("\"version\": 3", "\"version\": 4");
        const ReadResult newer = readCase(v4);
        QVERIFY(!newer.ok());
        QVERIFY2(newer.error.what.contains(QLatin1String("reads format version 3 and older")), qPrintable(newer.error.text()));
    }

    void refusals_data() {
        columns<int, QString, int, QString, QString>("calculation", "parameter", "from", "output",
                                                     "expected");
        QTest::newRow("unit") << 1 << "v_end" << 1 << "t" << "same unit";
        QTest::newRow("missing output") << 1 << "v_end" << 0 << "v0" << "has no output";
        QTest::newRow("missing calculation") << 1 << "v_end" << 7 << "v" << "1 to 3";
        QTest::newRow("itself") << 1 << "v_end" << 1 << "v0" << "not another calculation";
        QTest::newRow("cycle") << -1 << "" << -1 << "" << "cycle";
    }
    void refusals() {
        QFETCH(int, calculation);
        QFETCH(QString, parameter);
        QFETCH(int, from);
        QFETCH(QString, output);
        QFETCH(QString, expected);
        Case c = example();
        if (calculation < 0) {
            // 1 → 2 → 3 → 1: 3 takes v0 from 2's v0, 1 its h (m) from 3's s (m).
            c.calculations[2].input(QStringLiteral("v0"))->link = InputLink{1, QStringLiteral("v0")};
            c.calculations[0].input(QStringLiteral("h"))->link = InputLink{2, QStringLiteral("s")};
        } else {
            c.calculations[static_cast<std::size_t>(calculation)].input(parameter)->link = InputLink{from, output};
        }
        const CaseError e = validateCase(c);
        QVERIFY(e.isError());
        QVERIFY2(e.text().contains(expected), qPrintable(e.text()));
        // Saving refuses such a case (serializeCase writes only valid ones is
        // the document's rule; the reader refuses the same text).
        QVERIFY(!readCase(serializeCase(c, currentWriter())).ok());
    }

    // Which links the panel may offer: none that closes a loop.
    void mayLinkRefusesLoops() {
        const Case c = example();
        QVERIFY(!mayLink(c, 0, 1));  // 2 takes from 1: 1 may not take from 2
        QVERIFY(!mayLink(c, 1, 1));
        QVERIFY(mayLink(c, 2, 1));
        QVERIFY(mayLink(c, 2, 0));
    }

    // crashspeed-cli case (INTERFACE.md): chain order; the linked input
    // carries "link" and the upstream output's value, min and max.
    void cliCaseCarriesTheLink() {
        const testing::ProgramRun cli = testing::runCli({QStringLiteral("case"), kExample});
        QCOMPARE(cli.code, 0);
        const QJsonObject doc = QJsonDocument::fromJson(cli.out).object();
        QCOMPARE(doc.value(QStringLiteral("version")).toInt(), 3);
        const QJsonArray calcs = doc.value(QStringLiteral("calculations")).toArray();
        QCOMPARE(calcs.size(), 3);
        QCOMPARE(calcs[0].toObject().value(QStringLiteral("index")).toInt(), 1);
        QCOMPARE(calcs[1].toObject().value(QStringLiteral("index")).toInt(), 2);
        const QJsonObject v = calcs[0].toObject().value(QStringLiteral("outputs")).toObject().value(QStringLiteral("v")).toObject();
        const QJsonObject vEnd = calcs[1].toObject().value(QStringLiteral("inputs")).toObject().value(QStringLiteral("v_end")).toObject();
        QCOMPARE(vEnd.value(QStringLiteral("link")).toObject(),
                 (QJsonObject{{QStringLiteral("calculation"), 1}, {QStringLiteral("output"), QStringLiteral("v")}}));
        for (const char* field : {"value", "min", "max"}) {
            QCOMPARE(vEnd.value(QLatin1String(field)).toDouble(), v.value(QLatin1String(field)).toDouble());
        }
        QVERIFY(!calcs[0].toObject().value(QStringLiteral("inputs")).toObject().value(QStringLiteral("x")).toObject().contains(QStringLiteral("link")));
        const double v0 = startOfBraking(row9(0.52, 18.9, 1.0, 9.8), 0.625, 0.65) * 3.6;
        const QJsonObject out = calcs[1].toObject().value(QStringLiteral("outputs")).toObject().value(QStringLiteral("v0")).toObject();
        QVERIFY(near(out.value(QStringLiteral("value")).toDouble(), v0, 1e-12));
        QVERIFY(out.value(QStringLiteral("mc")).toObject().value(QStringLiteral("n")).toInt() == 20000);
    }

    // The CSV export: a linked input with the upstream value, band and
    // origin; a range's value is its nominal midpoint (18.2..19.6 → 18.9).
    void csvCarriesTheLink() {
        const Case c = example();
        const QString csv = QString::fromUtf8(exportCsv(c));
        const auto outcomes = evaluateCase(c);
        const Band& v = bandOf(outcomes[0], "v");
        const QString vEnd = QStringLiteral("2,gbt-braking,开始制动时车速（5.2）,input,v_end,");
        const qsizetype at = csv.indexOf(vEnd);
        QVERIFY(at >= 0);
        const QStringList cells = csv.mid(at, csv.indexOf(QLatin1Char('\n'), at) - at).split(QLatin1Char(','));
        QCOMPARE(cells[6].toDouble(), outputOf(outcomes[0], "v"));
        QCOMPARE(cells[7].toDouble(), v.min);
        QCOMPARE(cells[8].toDouble(), v.max);
        QVERIFY2(cells[10].startsWith(QLatin1String("output v of calculation 1")), qPrintable(cells[10]));
        QVERIFY(csv.contains(QLatin1String("input,x,x,18.9,18.2,19.6,m,")));
    }

    // A chain is at most limits::kMaxChain calculations long (a file error),
    // and its joint search takes at most kMaxJointRanges ranged inputs (the
    // calculation says so instead of searching a grid of 2^k points).
    void chainLimits() {
        Case c;
        for (int k = 0; k <= limits::kMaxChain; ++k) {
            c.calculations.push_back(newCalculation(*findForm("gbt-braking")));
            if (k > 0) {
                c.calculations.back().input(QStringLiteral("v_end"))->link = InputLink{k - 1, QStringLiteral("v0")};
            }
        }
        const CaseError e = validateCase(c);
        QVERIFY2(e.text().contains(QLatin1String("chain of 9 calculations; at most 8")), qPrintable(e.text()));
        c.calculations.resize(limits::kMaxChain);
        QVERIFY(!validateCase(c).isError());
        c.calculations.push_back(newCalculation(*findForm("gbt-braking")));
        QVERIFY(!mayLink(c, limits::kMaxChain, limits::kMaxChain - 1));  // a ninth in the chain
        QVERIFY(mayLink(c, limits::kMaxChain, 0));  // 1 then 9: two
        c.calculations.resize(2);
        for (auto& calc : c.calculations) {
            for (const char* id : {"phi1", "k1", "phi2", "k2", "phi3", "k3", "i"}) {
                InputEntry* in = calc.input(QLatin1String(id));
                *in = InputEntry::range(in->parameter, 0.5, 0.6);  // 14 ranged inputs in the chain
            }
        }
        const CalculationOutcome out = evaluateInCase(c, 1);
        QVERIFY(!out.ok());
        QVERIFY2(out.result.nominal.error->english().find("at most 12") != std::string::npos, out.result.nominal.error->english().c_str());
        QVERIFY(evaluateInCase(c, 0).ok());  // alone, seven ranges are searched
    }

    // The case list's main result: the stopping distance s of the 5.2
    // stopping form (its first output is the deceleration a), the speed at
    // the start of braking v0, and a form's first speed otherwise.
    void mainOutputs() {
        const FormSpec& stopping = *findForm("gbt-time-distance");
        QCOMPARE(stopping.mainOutputIndex(), stopping.outputIndex("s"));
        const FormSpec& braking = *findForm("gbt-braking");
        QCOMPARE(braking.mainOutputIndex(), braking.outputIndex("v0"));
        const FormSpec& analysis = *findForm("throw-analysis");
        QCOMPARE(analysis.outputs[static_cast<std::size_t>(analysis.mainOutputIndex())].unit, std::string("km/h"));
    }

    // A linked input cannot be uncertain, nor a choice linked.
    void linkedInputsAreNotUncertain() {
        Case c = example();
        c.calculations[1].uncertainty->inputs.insert(c.calculations[1].uncertainty->inputs.begin(),
                                                     UncertainInput{QStringLiteral("v_end"), Distribution::Kind::Uniform, 40, 44, 0});
        const CaseError e = validateCase(c);
        QVERIFY(e.isError());
        QVERIFY2(e.text().contains(QLatin1String("linked input cannot be uncertain")), qPrintable(e.text()));
    }

    // Calculations are evaluated in chain order whatever their order in the case.
    void chainOrderFollowsTheLinks() {
        Case c = example();
        std::swap(c.calculations[0], c.calculations[1]);  // the braking first, taking from the second
        c.calculations[0].input(QStringLiteral("v_end"))->link = InputLink{1, QStringLiteral("v")};
        QVERIFY2(!validateCase(c).isError(), qPrintable(validateCase(c).text()));
        QCOMPARE(chainOrder(c), (std::vector<int>{1, 0, 2}));
        QCOMPARE(upstreamOf(c, 0), (std::vector<int>{1, 0}));
        const double v0 = startOfBraking(row9(0.52, 18.9, 1.0, 9.8), 0.625, 0.65) * 3.6;
        QVERIFY(near(outputOf(evaluateInCase(c, 0), "v0"), v0));
    }

    // An upstream calculation without a result leaves the linked one with a
    // message that names the link, not a number.
    void upstreamWithoutResult() {
        Case c = example();
        InputEntry* x = c.calculations[0].input(QStringLiteral("x"));
        x->kind = InputEntry::Kind::Value;
        x->value = -5;  // outside 0 … 200
        const CalculationOutcome braking = evaluateInCase(c, 1);
        QVERIFY(!braking.ok());
        QVERIFY2(QString::fromStdString(braking.result.nominal.error->english()).contains(QLatin1String("calculation 1")),
                 braking.result.nominal.error->english().c_str());
    }
};

QTEST_GUILESS_MAIN(TestCaseChain)
#include "test_case_chain.moc"
