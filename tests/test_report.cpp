// The speed identification report: the PDF's text (pdftotext) holds the case
// metadata, formulas, inputs with their bases, the km/h results, the software
// version and the canonical hash, in English and in Chinese; every page has
// its header and "page x of y". Runs on the offscreen platform.
#include "report.h"
#include "report_chart.h"
#include "report_labels.h"

#include "case_eval.h"
#include "case_io.h"
#include "case_json.h"

#include "registry.h"

#include <QDir>
#include <QFile>
#include <QGuiApplication>
#include <QProcess>
#include <QRegularExpression>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

using namespace crashspeed;
using namespace crashspeed::casefile;

namespace {

const QString kExamples = QStringLiteral(CRASHSPEED_SOURCE_DIR "/resources/examples");

Case example(const QString& name) {
    const ReadResult r = loadCase(kExamples + QLatin1Char('/') + name);
    if (!r.ok()) {
        qFatal("%s", qPrintable(r.error.text()));
    }
    return *r.value;
}

// pdftotext -raw (text in the order it was painted) of the whole PDF, pages
// separated by form feeds; empty on failure.
QString pdfText(const QString& pdf) {
    QProcess p;
    p.start(QStringLiteral("pdftotext"), {QStringLiteral("-raw"), QStringLiteral("-enc"), QStringLiteral("UTF-8"), pdf, QStringLiteral("-")});
    if (!p.waitForFinished(60000) || p.exitCode() != 0) {
        return {};
    }
    return QString::fromUtf8(p.readAllStandardOutput());
}

// The text with all white space removed (pdftotext breaks lines and cells).
QString squeeze(QString s) {
    s.remove(QRegularExpression(QStringLiteral("\\s+")));
    return s;
}

} // namespace

class TestReport : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void labelsAreBilingual();
    void chartData();
    void reportText_data();
    void reportText();
    void everyPageHasHeaderAndFooter();
    void failuresLeaveOldFile();
    void pagesAsPng();

private:
    QTemporaryDir dir_;
};

void TestReport::initTestCase() {
    QVERIFY(dir_.isValid());
    if (QStandardPaths::findExecutable(QStringLiteral("pdftotext")).isEmpty()) {
        QSKIP("pdftotext (poppler-utils) is not installed");
    }
}

void TestReport::labelsAreBilingual() {
    for (const char* key : {"title", "commissioningParty", "summary", "accepted", "examiners", "institution", "basis",
                            "materials", "page", "examinerSignature", "institutionSeal", "role.scene-diagram"}) {
        QVERIFY2(report::hasLabel(key), key);
        QVERIFY(report::label(key, Language::English) != report::label(key, Language::Chinese));
    }
    // GLOSSARY.md terms.
    QCOMPARE(report::label("title", Language::Chinese), QStringLiteral("车速鉴定报告"));
    QCOMPARE(report::label("commissioningParty", Language::Chinese), QStringLiteral("委托方"));
    QCOMPARE(report::label("summary", Language::Chinese), QStringLiteral("简要案情"));
    QCOMPARE(report::label("accepted", Language::Chinese), QStringLiteral("受理时间"));
    QCOMPARE(report::label("examiners", Language::Chinese), QStringLiteral("鉴定人"));
    QCOMPARE(report::label("institution", Language::Chinese), QStringLiteral("鉴定机构"));
    QCOMPARE(report::label("basis", Language::Chinese), QStringLiteral("取值依据"));
    QCOMPARE(report::label("materials", Language::Chinese), QStringLiteral("检材"));
    QCOMPARE(report::label("role.scene-diagram", Language::Chinese), QStringLiteral("道路交通事故现场图"));
}

void TestReport::chartData() {
    const Case c = example(QStringLiteral("pedestrian.json"));
    for (const auto& calc : c.calculations) {
        const auto outcome = evaluateCalculation(calc);
        const report::ChartData d = report::chartData(outcome);
        QVERIFY2(d.valid(), qPrintable(calc.formId));
        // The curve passes through the calculation's own point.
        QVERIFY(d.currentX >= d.lo && d.currentX <= d.hi);
        QVERIFY(d.currentY[0].has_value());
        const QImage image = report::drawChart(d, *outcome.form, Language::Chinese, QSize(600, 320));
        QCOMPARE(image.size(), QSize(600, 320));
    }
}

void TestReport::reportText_data() {
    QTest::addColumn<QString>("file");
    QTest::addColumn<QString>("lang");
    QTest::addColumn<QStringList>("expected");  // white space ignored
    QTest::newRow("fig2-en") << "batista-fig2.json" << "en"
                             << QStringList{QStringLiteral("Vehicle speed identification report"), QStringLiteral("EXAMPLE-BATISTA-FIG2"),
                                            QStringLiteral("Commissioning party"), QStringLiteral("(example) Traffic police brigade"),
                                            QStringLiteral("Date of acceptance"), QStringLiteral("2024-05-06"),
                                            QStringLiteral("A. Examiner"), QStringLiteral("Batista (2008) Fig. 2, eqs. (3)-(20)"),
                                            QStringLiteral("Calculation principle and formula"), QStringLiteral("v_P0 = η·v_C0/(1 + m_P/m_C)"),
                                            QStringLiteral("Basis"), QStringLiteral("Batista (2008) Fig. 3"),
                                            QStringLiteral("erratum B16"), QStringLiteral("km/h"), QStringLiteral("Errata of the reference applied")};
    QTest::newRow("frontal-zh") << "gbt-frontal.json" << "zh_CN"
                                << QStringList{QStringLiteral("车速鉴定报告"), QStringLiteral("委托方"), QStringLiteral("某市公安局交通警察支队（示例）"),
                                               QStringLiteral("简要案情"), QStringLiteral("受理时间"), QStringLiteral("2024-03-12"),
                                               QStringLiteral("鉴定人"), QStringLiteral("张三"), QStringLiteral("鉴定机构"),
                                               QStringLiteral("车辆相关技术参数"), QStringLiteral("损坏状况"), QStringLiteral("检材"),
                                               QStringLiteral("轿车与轿车正面碰撞"), QStringLiteral("表 A.1 序号 1"),
                                               QStringLiteral("计算原理及公式"), QStringLiteral("105.3·x1"),
                                               QStringLiteral("取值依据"), QStringLiteral("实测：现场图：车1 碰撞后滑移痕迹"),
                                               QStringLiteral("GB/T 33195-2016 表 B.1（汽车滑动附着系数参考值）"), QStringLiteral("沥青路面"),
                                               QStringLiteral("0.6..0.7"), QStringLiteral("km/h"), QStringLiteral("道路交通事故现场图"),
                                               QStringLiteral("鉴定人（签字）"), QStringLiteral("鉴定机构（盖章）")};
    QTest::newRow("pedestrian-zh") << "pedestrian.json" << "zh_CN"
                                   << QStringList{QStringLiteral("汽车与行人碰撞且行人碰撞后被抛出"), QStringLiteral("表 A.1 序号 9"),
                                                  QStringLiteral("由抛距再现碰撞车速"), QStringLiteral("Searle"),
                                                  QStringLiteral("着装人体与地面摩擦系数参考值"), QStringLiteral("补充勘验信息数据"),
                                                  QStringLiteral("行人鞋底擦痕起点距碰撞点 11.2 m"),
                                                  QStringLiteral("不确定度分析（蒙特卡洛法）"), QStringLiteral("以随机种子 2024 抽取"),
                                                  QStringLiteral("三角分布"), QStringLiteral("最小 10，众数 16，最大 25"),
                                                  QStringLiteral("样本中 vc0 的分布")};
    QTest::newRow("pedestrian-en") << "pedestrian.json" << "en"
                                   << QStringList{QStringLiteral("Vehicle strikes a pedestrian, pedestrian thrown"),
                                                  QStringLiteral("GB/T 33195-2016 Table A.1 row 9"),
                                                  QStringLiteral("Table B.4 (Friction coefficients between a clothed body and the ground)"),
                                                  QStringLiteral("Supplementary survey data"), QStringLiteral("Examiner (signature)"),
                                                  // The kept uncertainty set-up of calculation 2 (format version 2).
                                                  QStringLiteral("Uncertainty (Monte Carlo)"),
                                                  QStringLiteral("100,000 samples drawn with seed 2024"),
                                                  QStringLiteral("normal, truncated to the valid range"),
                                                  QStringLiteral("min 10, mode 16, max 25"), QStringLiteral("P97.5"),
                                                  QStringLiteral("Every sample has a physical solution."),
                                                  QStringLiteral("distribution of vc0 over the samples")};
}

void TestReport::reportText() {
    QFETCH(QString, file);
    QFETCH(QString, lang);
    QFETCH(QStringList, expected);
    const Case c = example(file);
    const QString pdf = dir_.filePath(file + QLatin1Char('.') + lang + QStringLiteral(".pdf"));
    report::ReportOptions options;
    options.language = *languageFromCode(lang);
    const report::ReportResult r = report::writeReportPdf(c, pdf, options);
    QVERIFY2(r.ok, qPrintable(r.error));
    QVERIFY(r.pages >= 2);
    QCOMPARE(r.sha256, canonicalSha256(c));
    const QString text = pdfText(pdf);
    QVERIFY(!text.isEmpty());
    const QString flat = squeeze(text);
    for (const auto& e : expected) {
        QVERIFY2(flat.contains(squeeze(e)), qPrintable(QStringLiteral("missing: ") + e));
    }
    // Always to the end: a long document laid out incrementally once lost its last pages.
    QVERIFY2(flat.contains(squeeze(report::label("endOfReport", options.language))), "the end of the report");
    QVERIFY(flat.contains(squeeze(report::label("section.integrity", options.language))));
    // Always: the version, the commit, the hash, every input's basis, every km/h result.
    QVERIFY(flat.contains(squeeze(QStringLiteral("CrashSpeed %1").arg(softwareVersion()))));
    QVERIFY(flat.contains(softwareCommit()));
    QVERIFY2(flat.contains(canonicalSha256(c)), "the full SHA-256");
    const Language language = options.language;
    for (const auto& calc : c.calculations) {
        const auto outcome = evaluateCalculation(calc);
        QVERIFY(outcome.ok());
        for (const auto& e : calc.inputs) {
            if (e.basis.kind != Basis::Kind::None) {
                QVERIFY2(flat.contains(squeeze(basisText(e.basis, language))), qPrintable(basisText(e.basis, language)));
            }
        }
        for (std::size_t k = 0; k < outcome.form->outputs.size(); ++k) {
            const auto& o = outcome.form->outputs[k];
            const auto v = outcome.result.nominal.output(static_cast<int>(k));
            if (o.unit == "km/h" && v) {
                QVERIFY2(flat.contains(roundedResult(*v, o.unit)), qPrintable(QString::fromStdString(o.id)));
            }
        }
    }
}

void TestReport::everyPageHasHeaderAndFooter() {
    const Case c = example(QStringLiteral("pedestrian.json"));
    for (const Language lang : {Language::English, Language::Chinese}) {
        const QString pdf = dir_.filePath(QStringLiteral("pages.pdf"));
        report::ReportOptions options;
        options.language = lang;
        const report::ReportResult r = report::writeReportPdf(c, pdf, options);
        QVERIFY(r.ok);
        const QStringList pages = pdfText(pdf).split(QLatin1Char('\f'), Qt::SkipEmptyParts);
        QCOMPARE(pages.size(), r.pages);
        for (int i = 0; i < r.pages; ++i) {
            const QString page = squeeze(pages[i]);
            const QString pageOf = squeeze(report::label("page", lang).arg(i + 1).arg(r.pages));
            QVERIFY2(page.contains(pageOf), qPrintable(pageOf));
            QVERIFY(page.contains(squeeze(c.metadata.caseNumber)));
            QVERIFY(page.contains(softwareCommit()));
            QVERIFY(page.contains(r.sha256.left(16)));
        }
    }
}

void TestReport::failuresLeaveOldFile() {
    const Case c = example(QStringLiteral("gbt-frontal.json"));
    const QString pdf = dir_.filePath(QStringLiteral("keep.pdf"));
    {
        QFile f(pdf);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("old");
    }
    Case bad = c;
    bad.calculations[0].inputs[0].value = std::numeric_limits<double>::infinity();
    const report::ReportResult r = report::writeReportPdf(bad, pdf);
    QVERIFY(!r.ok);
    QVERIFY2(r.error.contains(QStringLiteral("finite")), qPrintable(r.error));
    QFile f(pdf);
    QVERIFY(f.open(QIODevice::ReadOnly));
    QCOMPARE(f.readAll(), QByteArray("old"));
    QVERIFY(!report::writeReportPdf(c, pdf + QStringLiteral("/x/y.pdf")).ok);
}

void TestReport::pagesAsPng() {
    // Renders the example report's pages (pdftoppm) so that they can be looked
    // at; CRASHSPEED_REPORT_PNG_DIR keeps them.
    if (QStandardPaths::findExecutable(QStringLiteral("pdftoppm")).isEmpty()) {
        QSKIP("pdftoppm is not installed");
    }
    const QString out = qEnvironmentVariable("CRASHSPEED_REPORT_PNG_DIR", dir_.path());
    for (const auto& [file, lang] : {std::pair{QStringLiteral("gbt-frontal.json"), Language::Chinese},
                                     std::pair{QStringLiteral("pedestrian.json"), Language::English}}) {
        const QString stem = QFileInfo(file).completeBaseName() + (lang == Language::Chinese ? QStringLiteral("-zh") : QStringLiteral("-en"));
        const QString pdf = QDir(out).filePath(stem + QStringLiteral(".pdf"));
        report::ReportOptions options;
        options.language = lang;
        QVERIFY(report::writeReportPdf(example(file), pdf, options).ok);
        QProcess p;
        p.start(QStringLiteral("pdftoppm"), {QStringLiteral("-png"), QStringLiteral("-r"), QStringLiteral("60"), pdf,
                                              QDir(out).filePath(stem)});
        QVERIFY(p.waitForFinished(60000));
        QCOMPARE(p.exitCode(), 0);
        QVERIFY(!QDir(out).entryList({stem + QStringLiteral("-*.png")}).isEmpty());
    }
}

int main(int argc, char** argv) {
    QGuiApplication app(argc, argv);
    TestReport test;
    return QTest::qExec(&test, argc, argv);
}

#include "test_report.moc"
