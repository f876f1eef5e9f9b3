// Chained calculations in the report (issue #17) and the report's one
// notation (issue #14 item 4), on resources/examples/pedestrian-braking.json:
// calculation 2 (gbt-braking) takes calculation 1's v (Table A.1 row 9) as
// its v_end; calculation 3 is not linked. The PDF's text (pdftotext) holds
// the chain step with the numbers of the hand derivation below, the linked
// input's basis, the chain's Monte Carlo statistics and the typeset symbols;
// the .odt its sub- and superscripts. Runs on the offscreen platform.
//
// The hand derivation (as tests/test_case_chain.cpp):
//   row 9, μp = 0.52, h = 1 m, g = 9.8 m/s²: v = √(2g)·x/(√(h + x/μp) + √h) · 3.6;
//     x = 18.9 m (the midpoint of 18.2 … 19.6): 11.766 m/s = 42.36 km/h;
//     x = 18.2 m: 41.44 km/h; x = 19.6 m: 43.26 km/h (v grows with x: the band).
//   5.2.1/5.2.2, i = −1 %, k = 1: a2 = 9.8·(0.65 − 0.01) = 6.272 m/s²,
//     v1 = √(11.766² + 2·6.272·6.4) = 14.79 m/s = 53.24 km/h;
//     a1 = 9.8·(0.625 − 0.01) = 6.027 m/s², v0 = √(14.79² + 2·6.027·9.8)
//     = 18.35 m/s = 66.07 km/h. v0 grows with x, φ1 and φ2, so its joint band
//     is at the corners of the chain's box: (18.2, 0.55, 0.55) gives
//     62.76 km/h, (19.6, 0.70, 0.75) 69.23 km/h.
#include "report/report.h"
#include "report/report_checks.h"
#include "report/report_labels.h"
#include "report/report_opinion.h"
#include "report/report_symbol.h"

#include "casefile/case_chain.h"
#include "casefile/case_io.h"
#include "test_support.h"

#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

using namespace crashspeed;
using namespace crashspeed::casefile;
using namespace crashspeed::testing;

namespace {

Case chainExample() {
    const ReadResult r = loadCase(QStringLiteral(CRASHSPEED_SOURCE_DIR "/resources/examples/pedestrian-braking.json"));
    if (!r.ok()) {
        qFatal("%s", qPrintable(r.error.text()));
    }
    return *r.value;
}

QString dash(Language lang) { return lang == Language::Chinese ? QStringLiteral("～") : QStringLiteral("–"); }

} // namespace

class TestReportChain : public QObject {
    Q_OBJECT

private slots:
    void initTestCase() {
        QVERIFY(dir_.isValid());
        if (QStandardPaths::findExecutable(QStringLiteral("pdftotext")).isEmpty()) {
            QSKIP("pdftotext (poppler-utils) is not installed");
        }
    }

    void languages_data() {
        QTest::addColumn<int>("lang");
        QTest::newRow("zh_CN") << static_cast<int>(Language::Chinese);
        QTest::newRow("en") << static_cast<int>(Language::English);
    }

    // The drafted opinion states each calculation's result, not the
    // segments of 5.2.2: row 9's v (41.44–43.26 km/h), the speed at the start
    // of braking v0 (62.76–69.23 km/h) and the stopping distance of
    // calculation 3; the end of segment 2, which is row 9's v again, is not
    // stated a second time.
    void draftedOpinionStatesTheResults_data() { languages_data(); }
    void draftedOpinionStatesTheResults() {
        QFETCH(int, lang);
        const auto language = static_cast<Language>(lang);
        Case c = chainExample();
        c.metadata.opinion.clear();
        const QString draft = report::draftOpinion(c, language);
        QVERIFY2(draft.contains(QStringLiteral("41.44") + dash(language) + QStringLiteral("43.26 km/h")), qPrintable(draft));
        QVERIFY2(draft.contains(QStringLiteral("62.76") + dash(language) + QStringLiteral("69.23 km/h")), qPrintable(draft));
        QCOMPARE(draft.count(QStringLiteral("41.44")), 1);
        QCOMPARE(draft.count(language == Language::Chinese ? QStringLiteral("约为") : QStringLiteral(" was about ")), 3);
    }

    // Calculation 2's derivation starts with the step from calculation 1:
    // its v with the band of row 9 over x, as calculation 2's v_e; then its
    // own cells down to v0 with the joint band of the chain.
    void chainStepInTheDerivation_data() { languages_data(); }
    void chainStepInTheDerivation() {
        QFETCH(int, lang);
        const Language language = static_cast<Language>(lang);
        const QString flat = squeeze(pdfText(language));
        QVERIFY(!flat.isEmpty());
        const QString step = language == Language::Chinese
                                 ? QStringLiteral("1.由计算1得v=42.36km/h（41.44～43.26km/h），作为计算2的制动结束时车速ve")
                                 : QStringLiteral("1.Fromcalculation1,v=42.36km/h(41.44–43.26km/h),takenascalculation2'sspeedattheendofbrakingve");
        QVERIFY2(flat.contains(step), qPrintable(step));
        // The step stands in calculation 2's derivation, before its own cells.
        const qsizetype derivation = flat.indexOf(squeeze(report::label("derivation", language)), flat.indexOf(step) - 40);
        QVERIFY(derivation >= 0 && derivation < flat.indexOf(step));
        // v0 (its formula's fraction and radical read in pieces, then the value).
        const qsizetype v0 = flat.indexOf(QStringLiteral("=66.07km/h(62.76") + dash(language) + QStringLiteral("69.23km/h)"));
        QVERIFY(v0 > flat.indexOf(step));
        // Once: calculations 1 and 3 take no input from another.
        QCOMPARE(flat.count(language == Language::Chinese ? QStringLiteral("由计算1得") : QStringLiteral("Fromcalculation1,")), 1);
        // The heading's first line and the principle of a chain.
        const QString from = squeeze(report::label("chain.from", language).arg(report::label("calcRef", language).arg(1)));
        QCOMPARE(flat.count(from), 1);
        QVERIFY(flat.indexOf(from) < flat.indexOf(step));
        QVERIFY(flat.contains(squeeze(report::label("chain.principle", language)
                                          .arg(report::label("calcRefs", language)
                                                   .arg(language == Language::Chinese ? QStringLiteral("1、2") : QStringLiteral("1, 2"))))));
    }

    // The linked input: its value is calculation 1's v with its band, its
    // basis the link, then the examiner's own text.
    void linkedInputsBasis_data() { languages_data(); }
    void linkedInputsBasis() {
        QFETCH(int, lang);
        const Language language = static_cast<Language>(lang);
        const QString flat = squeeze(pdfText(language));
        // pdftotext -raw reads a row's wrapped cells line by line: check the cells' parts.
        for (const QString& part : language == Language::Chinese
                                       ? QStringList{QStringLiteral("制动结束时车速42.36（41.44"), QStringLiteral("～43.26）"),
                                                     QStringLiteral("取自计算1的输出v；计算1：行人被")}
                                       : QStringList{QStringLiteral("42.36(41.44–"), QStringLiteral("43.26)"),
                                                     QStringLiteral("takenfromoutputvofcalculation")}) {
            QVERIFY2(flat.contains(part), qPrintable(part));
        }
        // Not the unrounded 42.35966368982… of the entry.
        QVERIFY(!flat.contains(QStringLiteral("42.3596")));
    }

    // The export checks ask no basis of a linked input: its link is its
    // basis. The other inputs without one are still listed.
    void exportCheckTakesTheLinkAsBasis() {
        Case c = chainExample();
        const QStringList before = report::exportCheck(c, Language::English).inputsWithoutBasis;
        InputEntry* vEnd = c.calculations[1].input(QStringLiteral("v_end"));
        vEnd->basis = Basis::none();
        const report::ExportCheck check = report::exportCheck(c, Language::English);
        const QString listed = check.inputsWithoutBasis.join(QLatin1Char('\n'));
        QVERIFY2(!listed.contains(QStringLiteral("speed at the end of braking")), qPrintable(listed));
        QCOMPARE(check.inputsWithoutBasis, before);
        // An unlinked input without a basis is still asked for.
        c.calculations[1].input(QStringLiteral("s1"))->basis = Basis::none();
        const QString now = report::exportCheck(c, Language::English).inputsWithoutBasis.join(QLatin1Char('\n'));
        QVERIFY2(now.contains(QStringLiteral("Calculation 2")) && now.contains(QStringLiteral("s₁ (length of segment 1)")), qPrintable(now));
        // The report prints the link alone as the basis.
        report::ReportOptions options;
        options.language = Language::English;
        const QString pdf = dir_.filePath(QStringLiteral("nobasis.pdf"));
        QVERIFY(report::writeReportPdf(c, pdf, options).ok);
        const QString flat = squeeze(toolOutput(QStringLiteral("pdftotext"), {QStringLiteral("-raw"), pdf, QStringLiteral("-")}));
        QVERIFY(flat.contains(QStringLiteral("takenfromoutputvofcalculation1")));
    }

    // Calculation 2 keeps a set-up: its run draws calculation 1's x and its
    // own φ1, φ2 once per sample, and the report gives the statistics of
    // every output of the chain, calculation 1's v as well as its own v0,
    // equal to runChainUncertainty's (whose samples tests/test_case_chain.cpp
    // checks against the forms pushed by hand).
    void chainMonteCarloStatistics_data() { languages_data(); }
    void chainMonteCarloStatistics() {
        QFETCH(int, lang);
        const Language language = static_cast<Language>(lang);
        const Case c = chainExample();
        const auto chain = runChainUncertainty(c, 1);
        QVERIFY(chain && !chain->result.error);
        QCOMPARE(chain->calculations, (std::vector<int>{0, 1}));
        const auto row = [&](std::size_t k, std::size_t o, const char* symbol, const char* unit) {
            const auto& st = chain->output(c, k, o);
            QString text = QString::number(k + 1) + QLatin1String(symbol) + roundedResult(st->mean, unit) + roundedResult(st->sd, unit);
            for (const double p : st->percentiles) {
                text += roundedResult(p, unit);
            }
            return text + QLatin1String(unit);
        };
        const QString flat = squeeze(pdfText(language));
        const QString v = row(0, 0, "v", "km/h");   // calculation 1's v
        const QString v0 = row(1, 0, "v0", "km/h");  // calculation 2's v0
        QVERIFY2(flat.contains(v), qPrintable(v));
        QVERIFY2(flat.contains(v0), qPrintable(v0));
        // The chain's run is printed once, in calculation 2; around 42.36
        // and 66.07 km/h, the hand values above.
        QCOMPARE(flat.count(squeeze(report::label("mc.chainStatistics", language))), 1);
        QVERIFY(std::abs(chain->output(c, 0, 0)->percentiles[2] - 42.36) < 0.1);  // P50 of the example's set-up
        QVERIFY(std::abs(chain->output(c, 1, 0)->percentiles[2] - 66.07) < 0.2);
        // The uncertain inputs of both calculations, numbered.
        const QString uniform = squeeze(report::label("mc.uniform", language));
        QVERIFY(flat.contains(QStringLiteral("1x") + squeeze(language == Language::Chinese ? QStringLiteral("抛距") : QStringLiteral("throw distance"))));
        QVERIFY(flat.contains(QStringLiteral("2φ1")));
        QVERIFY(flat.contains(QStringLiteral("2φ2")));
        QVERIFY(flat.contains(uniform));
    }

    // One notation: the forms' typeset symbols (φ₁, μ_p, t_r), never the
    // program's ids or the plain v_e, t_r, s_b of the symbols' text.
    void typesetSymbols_data() { languages_data(); }
    void typesetSymbols() {
        QFETCH(int, lang);
        const Language language = static_cast<Language>(lang);
        const QString raw = pdfText(language);
        for (const QString& id : {QStringLiteral("phi1"), QStringLiteral("phi2"), QStringLiteral("mup"), QStringLiteral("v_end")}) {
            // v_end: also a core note's word ("the speed v_end"); not in a table or a step.
            if (id == QLatin1String("v_end")) {
                continue;
            }
            QVERIFY2(!raw.contains(id), qPrintable(id));
        }
        const QString flat = squeeze(raw);
        QVERIFY(flat.contains(QStringLiteral("φ1")));
        QVERIFY(flat.contains(QStringLiteral("μp")));
        // Table rows start with the typeset symbol: "t_r" would read "t_r".
        const QString reaction = language == Language::Chinese ? QStringLiteral("反应时间") : QStringLiteral("reactiontime");
        QVERIFY(flat.contains(QStringLiteral("tr") + reaction));
        QVERIFY(!flat.contains(QStringLiteral("t_r") + reaction));
        const QString braking = language == Language::Chinese ? QStringLiteral("制动距离") : QStringLiteral("brakingdistance");
        QVERIFY(flat.contains(QStringLiteral("sb") + braking));
        QVERIFY(!flat.contains(QStringLiteral("s_b") + braking));
    }

    // The symbols' HTML: italic letters (Latin, lowercase Greek), upright
    // digits and capitals' Greek, scripts as <sub>/<sup>.
    void symbolHtml() {
        using report::detail::symbolHtml;
        QCOMPARE(symbolHtml(QStringLiteral("\\mu_{p}")), QStringLiteral("<i>μ</i><sub><i>p</i></sub>"));
        QCOMPARE(symbolHtml(QStringLiteral("\\varphi_{1}")), QStringLiteral("<i>φ</i><sub>1</sub>"));
        QCOMPARE(symbolHtml(QStringLiteral("v_{C0}")), QStringLiteral("<i>v</i><sub><i>C</i>0</sub>"));
        QCOMPARE(symbolHtml(QStringLiteral("v^{2}")), QStringLiteral("<i>v</i><sup>2</sup>"));
        QCOMPARE(symbolHtml(QStringLiteral("\\Delta")), QStringLiteral("Δ"));
        // What the parser refuses is printed as it is, escaped.
        QCOMPARE(symbolHtml(QStringLiteral("\\unknown<")), QStringLiteral("\\unknown&lt;"));
    }

    // The .odt holds the same table as text with sub- and superscripts.
    void odtKeepsSubscripts() {
        if (QStandardPaths::findExecutable(QStringLiteral("unzip")).isEmpty()) {
            QSKIP("unzip is not installed");
        }
        report::ReportOptions options;
        options.language = Language::Chinese;
        const QString odt = dir_.filePath(QStringLiteral("chain.odt"));
        QVERIFY(report::writeReportOdt(chainExample(), odt, options).ok);
        const QString xml = toolOutput(QStringLiteral("unzip"), {QStringLiteral("-p"), odt, QStringLiteral("content.xml")});
        QVERIFY(xml.contains(QStringLiteral("style:text-position=\"sub\"")));
        QVERIFY(xml.contains(QStringLiteral("取自计算 1 的输出 ")));
        QVERIFY(xml.contains(QStringLiteral("42.36（41.44～43.26）")));
        QVERIFY(!xml.contains(QStringLiteral(">phi1<")));
    }

private:
    // The example's report in the language, written once per language.
    QString pdfText(Language lang) {
        QString& text = texts_[lang == Language::Chinese ? 1 : 0];
        if (text.isEmpty()) {
            report::ReportOptions options;
            options.language = lang;
            const QString pdf = dir_.filePath(lang == Language::Chinese ? QStringLiteral("zh.pdf") : QStringLiteral("en.pdf"));
            const report::ReportResult r = report::writeReportPdf(chainExample(), pdf, options);
            if (r.ok) {
                text = testing::pdfText(pdf);
            }
        }
        return text;
    }

    QTemporaryDir dir_;
    QString texts_[2];
};

QTEST_MAIN(TestReportChain)
#include "test_report_chain.moc"
