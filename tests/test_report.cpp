// The speed identification report: the PDF's text (pdftotext) holds the case
// metadata, formulas, inputs with their bases, the km/h results, the software
// version and the canonical hash, in English and in Chinese; every page has
// its header and "page x of y". Runs on the offscreen platform.
#include "report/report.h"
#include "report/report_chart.h"
#include "report/report_checks.h"
#include "report/report_labels.h"
#include "report/report_opinion.h"

#include "casefile/case_eval.h"
#include "casefile/case_io.h"
#include "casefile/case_json.h"
#include "casefile/safe_file.h"

#include "registry.h"
#include "test_support.h"

#include <QBuffer>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QGuiApplication>
#include <QImageWriter>
#include <QPainter>
#include <QProcess>
#include <QRegularExpression>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QThread>
#include <QtTest>

#include <atomic>
#include <mutex>

using namespace crashspeed;
using namespace crashspeed::casefile;
using namespace crashspeed::testing;

namespace {

const QString kExamples = QStringLiteral(CRASHSPEED_SOURCE_DIR "/resources/examples");

Case example(const QString& name) {
    const ReadResult r = loadCase(kExamples + QLatin1Char('/') + name);
    if (!r.ok()) {
        qFatal("%s", qPrintable(r.error.text()));
    }
    return *r.value;
}


Attachment textAttachment(const QString& name, const QByteArray& text) {
    return {.role = Attachment::Role::Other, .name = name, .mimeType = QStringLiteral("text/plain"), .data = text};
}

// "line 0\nline 1\n…" with n lines.
QByteArray numberedLines(int n) {
    QByteArray text;
    text.reserve(static_cast<qsizetype>(n) * 12);
    for (int i = 0; i < n; ++i) {
        text += "line ";
        text += QByteArray::number(i);
        text += '\n';
    }
    return text;
}

// A PNG of size² pixels (a gradient with lines, so that it is an image worth decoding).
QByteArray pngOf(int size) {
    QImage image(size, size, QImage::Format_RGB32);
    image.fill(QColor(40, 90, 200));
    QPainter p(&image);
    p.setPen(QPen(Qt::white, 9));
    for (int x = 0; x < size; x += 250) {
        p.drawLine(x, 0, size - x, size);
    }
    p.end();
    QByteArray png;
    QBuffer buffer(&png);
    buffer.open(QIODevice::WriteOnly);
    QImageWriter writer(&buffer, "png");
    writer.write(image);
    return png;
}

// The words pdftotext -bbox finds on a page: text, xMin, yMin, xMax, yMax (points).
struct Word {
    QString text;
    double x0, y0, x1, y1;
};
std::vector<Word> pdfWords(const QString& pdf, int page) {
    const QString html = toolOutput(QStringLiteral("pdftotext"), {QStringLiteral("-bbox"), QStringLiteral("-f"), QString::number(page),
                                                                  QStringLiteral("-l"), QString::number(page), pdf, QStringLiteral("-")});
    std::vector<Word> words;
    static const QRegularExpression word(QStringLiteral(
        "<word xMin=\"([0-9.]+)\" yMin=\"([0-9.]+)\" xMax=\"([0-9.]+)\" yMax=\"([0-9.]+)\">([^<]*)</word>"));
    for (auto it = word.globalMatch(html); it.hasNext();) {
        const auto m = it.next();
        words.push_back({m.captured(5), m.captured(1).toDouble(), m.captured(2).toDouble(), m.captured(3).toDouble(),
                         m.captured(4).toDouble()});
    }
    return words;
}

// pdfimages -list: the pixel sizes of the images a PDF holds, in page order.
std::vector<QSize> pdfImageSizes(const QString& pdf) {
    const QStringList lines = toolOutput(QStringLiteral("pdfimages"), {QStringLiteral("-list"), pdf}).split(QLatin1Char('\n'));
    std::vector<QSize> sizes;
    for (qsizetype i = 2; i < lines.size(); ++i) {
        const QStringList f = lines[i].split(QLatin1Char(' '), Qt::SkipEmptyParts);
        if (f.size() > 4 && f[2] == QLatin1String("image")) {
            sizes.emplace_back(f[3].toInt(), f[4].toInt());
        }
    }
    return sizes;
}

// Runs this test executable as a child that only writes the report of a
// case file (main() below) and returns its peak resident memory in KiB
// (Linux: /proc/self/status); -1 on failure.
long childReportPeakKiB(const QString& casePath, const QString& pdf) {
    QProcess p;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(QStringLiteral("CRASHSPEED_REPORT_CHILD_CASE"), casePath);
    env.insert(QStringLiteral("CRASHSPEED_REPORT_CHILD_PDF"), pdf);
    p.setProcessEnvironment(env);
    p.start(QCoreApplication::applicationFilePath(), {});
    if (!p.waitForFinished(300000) || p.exitStatus() != QProcess::NormalExit || p.exitCode() != 0) {
        qWarning("child: %s", p.readAllStandardError().constData());
        return -1;
    }
    bool ok = false;
    const long kib = QString::fromLatin1(p.readAllStandardOutput()).trimmed().toLong(&ok);
    return ok ? kib : -1;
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
    void derivationWithTheCasesNumbers_data();
    void derivationWithTheCasesNumbers();
    void aDocumentNotProgramOutput_data();
    void aDocumentNotProgramOutput();
    void opinionDraftedFromResults_data();
    void opinionDraftedFromResults();
    void odtHoldsTheSameNumbers_data();
    void odtHoldsTheSameNumbers();
    void exportCheckListsWhatIsMissing();
    void failuresLeaveOldFile();
    void pagesAsPng();
    void millionLineAttachment();
    void partialTextInChinese();
    void longLinesWrappedOrMarked();
    void imagesDecodedOnceAtPrintedSize();
    void imagesWithinMemoryBound();
    void longCaseNumberElidedInHeader();
    void bidiOverrideShownInOrder();
    void workerThreadCompletes();
    void workerThreadCancelledAfterFirstProgress();
    void workerThreadCancelledDuringMonteCarlo();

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
    QCOMPARE(report::label("title", Language::Chinese), QStringLiteral("司法鉴定意见书"));
    QCOMPARE(report::label("derivation", Language::Chinese), QStringLiteral("推论过程"));       // GLOSSARY.md, 4.2.6 b)
    QCOMPARE(report::label("section.analysis", Language::Chinese), QStringLiteral("四、分析说明"));  // GLOSSARY.md
    QCOMPARE(report::label("section.opinion", Language::Chinese), QStringLiteral("五、鉴定意见"));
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
    // expected: white space ignored.
    columns<QString, QString, QStringList>("file", "lang", "expected");
    QTest::newRow("fig2-en") << "batista-fig2.json" << "en"
                             << QStringList{QStringLiteral("Vehicle speed identification report"), QStringLiteral("EXAMPLE-BATISTA-FIG2"),
                                            QStringLiteral("Commissioning party"), QStringLiteral("(example) Traffic police brigade"),
                                            QStringLiteral("Date of acceptance"), QStringLiteral("2024-05-06"),
                                            QStringLiteral("A. Examiner"), QStringLiteral("Batista (2008) Fig. 2, eqs. (3)-(20)"),
                                            QStringLiteral("Calculation principle and formulas"), QStringLiteral("Derivation"),
                                            QStringLiteral("Basis"), QStringLiteral("Batista (2008) Fig. 3"),
                                            QStringLiteral("B16"), QStringLiteral("km/h"), QStringLiteral("Errata of the reference applied")};
    QTest::newRow("frontal-zh") << "gbt-frontal.json" << "zh_CN"
                                << QStringList{QStringLiteral("司法鉴定意见书"), QStringLiteral("车速鉴定报告"), QStringLiteral("委托方"),
                                               QStringLiteral("某市公安局交通警察支队（示例）"), QStringLiteral("委托事项"),
                                               QStringLiteral("基本案情"), QStringLiteral("资料摘要"), QStringLiteral("分析说明"),
                                               QStringLiteral("推论过程"), QStringLiteral("受理时间"), QStringLiteral("2024-03-12"),
                                               QStringLiteral("鉴定人"), QStringLiteral("张三"), QStringLiteral("鉴定机构"),
                                               QStringLiteral("车辆相关技术参数"), QStringLiteral("损坏状况"), QStringLiteral("检材"),
                                               QStringLiteral("轿车与轿车正面碰撞"), QStringLiteral("表 A.1 序号 1"),
                                               QStringLiteral("计算原理及公式"), QStringLiteral("105.3"),
                                               // The choices in words, not their ids.
                                               QStringLiteral("2 车沿原方向运动"),
                                               QStringLiteral("取值依据"), QStringLiteral("实测：现场图：车1 碰撞后滑移痕迹"),
                                               QStringLiteral("GB/T 33195-2016 表 B.1（汽车滑动附着系数参考值）"), QStringLiteral("沥青路面"),
                                               QStringLiteral("0.6～0.7"), QStringLiteral("km/h"), QStringLiteral("道路交通事故现场图"),
                                               QStringLiteral("鉴定人（签字）"), QStringLiteral("鉴定机构（盖章）")};
    QTest::newRow("pedestrian-zh") << "pedestrian.json" << "zh_CN"
                                   << QStringList{QStringLiteral("汽车与行人碰撞且行人碰撞后被抛出"), QStringLiteral("表 A.1 序号 9"),
                                                  QStringLiteral("由抛距再现碰撞车速"), QStringLiteral("Searle"),
                                                  QStringLiteral("着装人体与地面摩擦系数参考值"), QStringLiteral("补充勘验信息数据"),
                                                  QStringLiteral("行人鞋底擦痕起点距碰撞点 11.2 m"),
                                                  QStringLiteral("不确定度分析（蒙特卡洛法）"), QStringLiteral("以随机种子 2024 抽取"),
                                                  QStringLiteral("三角分布"), QStringLiteral("最小 10，众数 16，最大 25"),
                                                  QStringLiteral("样本中 vC0 的分布")};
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
                                                  QStringLiteral("distribution of vC0 over the samples")};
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
            QVERIFY(page.contains(squeeze(c.metadata.institution)));
            QVERIFY(page.contains(softwareCommit()));
            QVERIFY(page.contains(r.sha256.left(16)));
        }
    }
}

namespace {

// Every example in both languages.
void addEveryExample() {
    columns<QString, QString>("file", "lang");
    for (const char* file : {"gbt-frontal.json", "pedestrian.json", "batista-fig2.json"}) {
        for (const char* lang : {"en", "zh_CN"}) {
            QTest::newRow(qPrintable(QStringLiteral("%1-%2").arg(QLatin1String(file), QLatin1String(lang))))
                << QString::fromLatin1(file) << QString::fromLatin1(lang);
        }
    }
}

// The numbers of each example's derivation, by hand from the sources, as
// the report prints them (white space ignored):
// gbt-frontal, GB/T 33195-2016 Table A.1 row 1, Fig. A.2, car 2 in its own
// direction, φ at the midpoint 0.65 of 0.6..0.7:
//   x1 = (0.28 + 0.46)/2 = 0.37 m; u1 = √(2·0.65·9.8·3.2·1) = √40.768 = 6.385 m/s;
//   u2 = √(2·0.65·9.8·2.1·1) = √26.754 = 5.172 m/s;
//   v1 = 105.3·0.37 + (1520·6.385 − 1310·5.172)/2830·3.6 = 38.96 + 3.727 = 42.69 km/h,
//   band φ1 = 0.6, φ2 = 0.7 … φ1 = 0.7, φ2 = 0.6: 41.88 … 43.49 km/h;
//   v2 = 105.3·0.37·1520/1310 − 3.727 = 41.48 km/h.
// pedestrian, Table A.1 row 9: v0 = √(2·9.8)·16/(√(1 + 16/0.52) + 1) = 10.67 m/s,
//   v = 38.43 km/h; Batista (2008) eqs. (21), (23), μ = 0.52 (mid of 0.44..0.6), θ = 16°:
//   v_P0 = √(2·9.81·0.52·(1 + tan²16°)·(16 − 2 − 0.52))/(1 + 0.52·tan 16°) = 10.62 m/s,
//   v_C0 = (1 + 80/1460)·v_P0/0.9 = 44.79 km/h, band (μ 0.44 … 0.6) 42.17 … 47.03 km/h.
// batista-fig2, Batista (2008) Fig. 2: v_P0 = 0.9·50/(1 + 80/1460) = 42.66 km/h, the
//   total throw distance s_P = 16.00 m of Fig. 2; Fig. 3 reconstructs v_C0 = 49.99 km/h.
QStringList handNumbers(const QString& file) {
    if (file == QLatin1String("gbt-frontal.json")) {
        return {QStringLiteral("0.28"), QStringLiteral("0.46"), QStringLiteral("0.37"),
                QStringLiteral("6.385"), QStringLiteral("5.172"), QStringLiteral("105.3"), QStringLiteral("42.69"),
                QStringLiteral("41.48")};
    }
    if (file == QLatin1String("pedestrian.json")) {
        return {QStringLiteral("10.67"), QStringLiteral("38.43"), QStringLiteral("10.62"), QStringLiteral("44.79")};
    }
    return {QStringLiteral("42.66"), QStringLiteral("16.00"), QStringLiteral("49.99")};
}

// The bands of the drafted opinion (hand numbers above), per language: the
// vehicles' speeds (FormSpec::opinionOutputs), and for the forward model of
// Fig. 2 the total throw distance s_P it answers; one statement each, no
// intermediate quantity (a pedestrian's launch speed, v_x, a bound of c_v).
QStringList handBands(const QString& file, Language lang) {
    const QString dash = lang == Language::Chinese ? QStringLiteral("～") : QStringLiteral("–");
    if (file == QLatin1String("gbt-frontal.json")) {
        return {QStringLiteral("41.88") + dash + QStringLiteral("43.49 km/h")};
    }
    if (file == QLatin1String("pedestrian.json")) {
        return {QStringLiteral("38.43 km/h"), QStringLiteral("42.17") + dash + QStringLiteral("47.03 km/h")};
    }
    return {QStringLiteral("16.00 m"), QStringLiteral("49.99 km/h")};
}

QString writtenText(const Case& c, const QString& pdf, Language lang, report::ReportResult* result = nullptr) {
    report::ReportOptions options;
    options.language = lang;
    const report::ReportResult r = report::writeReportPdf(c, pdf, options);
    if (result != nullptr) {
        *result = r;
    }
    return r.ok ? pdfText(pdf) : QString();
}

} // namespace

void TestReport::derivationWithTheCasesNumbers_data() { addEveryExample(); }

void TestReport::derivationWithTheCasesNumbers() {
    QFETCH(QString, file);
    QFETCH(QString, lang);
    const Language language = *languageFromCode(lang);
    const QString flat = squeeze(writtenText(example(file), dir_.filePath(QStringLiteral("derivation.pdf")), language));
    QVERIFY(!flat.isEmpty());
    QVERIFY(flat.contains(squeeze(report::label("derivation", language))));
    for (const QString& number : handNumbers(file)) {
        QVERIFY2(flat.contains(number), qPrintable(QStringLiteral("missing: ") + number));
    }
    if (file == QLatin1String("gbt-frontal.json")) {
        // Each intermediate quantity is named, in the language.
        QVERIFY(flat.contains(squeeze(language == Language::Chinese ? QStringLiteral("1 车事故瞬间车速") : QStringLiteral("speed of car 1"))));
        QVERIFY(flat.contains(squeeze(language == Language::Chinese ? QStringLiteral("表 A.1 序号 1") : QStringLiteral("Table A.1 row 1"))));
    }
}

void TestReport::aDocumentNotProgramOutput_data() { addEveryExample(); }

void TestReport::aDocumentNotProgramOutput() {
    QFETCH(QString, file);
    QFETCH(QString, lang);
    const Language language = *languageFromCode(lang);
    const Case c = example(file);
    const QString pdf = dir_.filePath(QStringLiteral("document.pdf"));
    report::ReportResult r;
    const QString text = writtenText(c, pdf, language, &r);
    QVERIFY2(r.ok, qPrintable(r.error));
    // No internal ids: forms, choices; no formula in program syntax, file
    // names, command lines or Markdown.
    QStringList banned{QStringLiteral("sqrt("), QStringLiteral("`"), QStringLiteral(".json"), QStringLiteral(".md"),
                       QStringLiteral(".png"), QStringLiteral("docs/"), QStringLiteral("crashspeed-cli"), QStringLiteral("ERRATA")};
    for (const FormSpec& form : forms()) {
        banned << QString::fromStdString(form.id);
        for (const InputSpec& input : form.inputs) {
            for (const Choice& choice : input.choices) {
                // Ids like own-direction and with-car1; a short one (a2) is
                // also a symbol, banned as the old "a2 (图 A.2…)"; a plain word
                // (consistent) may be English.
                const QString id = QString::fromStdString(choice.id);
                if (id.size() <= 2) {
                    banned << id + QStringLiteral(" (");
                } else if (id.contains(QLatin1Char('-')) || id.contains(QRegularExpression(QStringLiteral("[0-9]")))) {
                    banned << id;
                }
            }
        }
    }
    for (const QString& word : banned) {
        QVERIFY2(!text.contains(word), qPrintable(QStringLiteral("the report holds \"%1\"").arg(word)));
    }
    // The institution and the case number head every page; the signature
    // block is whole on one page.
    const QStringList pages = text.split(QLatin1Char('\f'), Qt::SkipEmptyParts);
    QCOMPARE(pages.size(), r.pages);
    int signaturePage = -1;
    for (int i = 0; i < r.pages; ++i) {
        const QString page = squeeze(pages[i]);
        QVERIFY2(page.contains(squeeze(c.metadata.institution)), qPrintable(QStringLiteral("page %1").arg(i + 1)));
        QVERIFY(page.contains(squeeze(c.metadata.caseNumber)));
        if (page.contains(squeeze(report::label("section.signature", language)))) {
            signaturePage = i;
            QVERIFY(page.contains(squeeze(report::label("examinerSignature", language))));
            QVERIFY2(page.contains(squeeze(report::label("institutionSeal", language))), "the seal row on the signatures' page");
        }
    }
    QVERIFY(signaturePage >= 0);
    // The body in a serif face (GB/T reports are set in 宋体-like faces).
    if (!QStandardPaths::findExecutable(QStringLiteral("pdffonts")).isEmpty()) {
        const QString fonts = toolOutput(QStringLiteral("pdffonts"), {pdf});
        // Serif body: DejaVu Serif and, for Chinese, AR PL UMing (report_pages.cpp
        // says why not Noto Serif CJK); sans-serif headings.
        QVERIFY2(fonts.contains(QStringLiteral("DejaVuSerif ")), qPrintable(fonts));
        QVERIFY2(fonts.contains(QStringLiteral("DejaVuSans-Bold")), qPrintable(fonts));
        if (language == Language::Chinese) {
            QVERIFY2(fonts.contains(QStringLiteral("UMing")), qPrintable(fonts));
        }
    }
}

void TestReport::opinionDraftedFromResults_data() { addEveryExample(); }

void TestReport::opinionDraftedFromResults() {
    QFETCH(QString, file);
    QFETCH(QString, lang);
    const Language language = *languageFromCode(lang);
    Case c = example(file);
    c.metadata.opinion.clear();  // none: the report drafts it
    const QString draft = report::draftOpinion(c, language);
    const QString flat = squeeze(writtenText(c, dir_.filePath(QStringLiteral("opinion.pdf")), language));
    QVERIFY(flat.contains(squeeze(draft)));
    for (const QString& band : handBands(file, language)) {
        QVERIFY2(draft.contains(band), qPrintable(draft));
    }
    const int statements = int(draft.count(language == Language::Chinese ? QStringLiteral("约为") : QStringLiteral(" was about ")));
    // v1, v2 of row 1; v of row 9, v_C0 and Searle's two bounds; s_P and v_C0.
    QCOMPARE(statements, file == QLatin1String("pedestrian.json") ? 4 : 2);
    if (file == QLatin1String("gbt-frontal.json")) {
        QVERIFY2(draft.contains(language == Language::Chinese ? QStringLiteral("1 车事故瞬间车速约为 41.88～43.49 km/h")
                                                           : QStringLiteral("the speed of car 1 at the instant of the accident was about 41.88–43.49 km/h")),
                 qPrintable(draft));
    }
    // An opinion the examiner wrote is printed as written, never the draft.
    c.metadata.opinion = QStringLiteral("OPINION-AS-WRITTEN");
    const QString written = squeeze(writtenText(c, dir_.filePath(QStringLiteral("opinion.pdf")), language));
    QVERIFY(written.contains(QStringLiteral("OPINION-AS-WRITTEN")));
    QVERIFY(!written.contains(squeeze(draft)));
}

void TestReport::odtHoldsTheSameNumbers_data() { addEveryExample(); }

void TestReport::odtHoldsTheSameNumbers() {
    // The .odt read back by an independent reader (its content.xml through unzip).
    if (QStandardPaths::findExecutable(QStringLiteral("unzip")).isEmpty()) {
        QSKIP("unzip is not installed");
    }
    QFETCH(QString, file);
    QFETCH(QString, lang);
    const Language language = *languageFromCode(lang);
    Case c = example(file);
    c.metadata.opinion.clear();
    const QString odt = dir_.filePath(QStringLiteral("report.odt"));
    report::ReportOptions options;
    options.language = language;
    const report::ReportResult r = report::writeReportOdt(c, odt, options);
    QVERIFY2(r.ok, qPrintable(r.error));
    QCOMPARE(r.sha256, canonicalSha256(c));
    QCOMPARE(toolOutput(QStringLiteral("unzip"), {QStringLiteral("-p"), odt, QStringLiteral("mimetype")}),
             QStringLiteral("application/vnd.oasis.opendocument.text"));
    const QString xml = toolOutput(QStringLiteral("unzip"), {QStringLiteral("-p"), odt, QStringLiteral("content.xml")});
    QVERIFY(!xml.isEmpty());
    // The numbers of the PDF: its results and drafted opinion (the
    // derivation's formulas are pictures in the .odt).
    for (const QString& band : handBands(file, language)) {
        QVERIFY2(xml.contains(band), qPrintable(band));
    }
    QVERIFY(xml.contains(c.metadata.caseNumber.toHtmlEscaped()));
    QVERIFY(xml.contains(c.metadata.institution.toHtmlEscaped()));
    QVERIFY(xml.contains(canonicalSha256(c)));
    QVERIFY(!xml.contains(QStringLiteral("sqrt(")));
    // Formulas and charts as pictures inside the file.
    const QString listing = toolOutput(QStringLiteral("unzip"), {QStringLiteral("-l"), odt});
    QVERIFY2(listing.count(QStringLiteral("Pictures/")) >= 3, qPrintable(listing));
}

void TestReport::exportCheckListsWhatIsMissing() {
    // gbt-frontal: y10 and y11 have no basis but Fig. A.2 does not use them;
    // every input it uses has one. The draft opinion is listed when the case
    // has none.
    Case c = example(QStringLiteral("gbt-frontal.json"));
    c.metadata.opinion = QStringLiteral("written");
    report::ExportCheck check = report::exportCheck(c, Language::English);
    QVERIFY2(check.inputsWithoutBasis.isEmpty(), qPrintable(check.inputsWithoutBasis.join(QLatin1Char('\n'))));
    QVERIFY(check.notCurrent.isEmpty());
    QVERIFY(!check.opinionDrafted);
    QVERIFY(check.clean());
    c.metadata.opinion.clear();
    for (auto& e : c.calculations[0].inputs) {
        // car2_after: a choice the formula uses; s1: a distance.
        if (e.parameter == QLatin1String("s1") || e.parameter == QLatin1String("car2_after")) {
            e.basis = Basis::none();
        }
    }
    check = report::exportCheck(c, Language::English);
    QVERIFY(check.opinionDrafted);
    QCOMPARE(check.inputsWithoutBasis.size(), 2);
    QVERIFY2(check.inputsWithoutBasis.join(QLatin1Char('\n')).contains(QStringLiteral("s₁")), qPrintable(check.inputsWithoutBasis.join(QLatin1Char('\n'))));
    // A calculation whose recorded results differ from today's is not current.
    c.calculations[0].recorded->outputs[0].value = 1.0;
    check = report::exportCheck(c, Language::English);
    QCOMPARE(check.notCurrent.size(), 1);
}

void TestReport::failuresLeaveOldFile() {
    const Case c = example(QStringLiteral("gbt-frontal.json"));
    const QString pdf = dir_.filePath(QStringLiteral("keep.pdf"));
    QVERIFY(testing::writeAll(pdf, "old"));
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

void TestReport::millionLineAttachment() {
    // A million short lines (within the 16 MiB limit) once gave one blank
    // page with success; 700,000 gave 9,596 pages. Now: the first lines and a
    // note saying how much is left out, in a few pages.
    Case c = example(QStringLiteral("gbt-frontal.json"));
    c.attachments = {textAttachment(QStringLiteral("million.txt"), numberedLines(1000000))};
    QVERIFY(!validateCase(c).isError());
    const QString pdf = dir_.filePath(QStringLiteral("million.pdf"));
    QElapsedTimer timer;
    timer.start();
    const report::ReportResult r = report::writeReportPdf(c, pdf);
    QVERIFY2(r.ok, qPrintable(r.error));
    QVERIFY2(timer.elapsed() < 20000, "the million-line report took more than 20 s");
    QVERIFY2(r.pages >= 5 && r.pages <= 12, qPrintable(QString::number(r.pages)));
    const QString text = pdfText(pdf);
    QCOMPARE(text.split(QLatin1Char('\f'), Qt::SkipEmptyParts).size(), r.pages);  // no blank page
    const QString flat = squeeze(text);
    QVERIFY2(flat.contains(squeeze(report::label("text.partial", Language::English)
                                       .arg(QStringLiteral("1,000,000"), QStringLiteral("11,888,890"), QStringLiteral("200")))),
             "the note on what is left out");
    QVERIFY(flat.contains(squeeze(report::label("text.fullInCase", Language::English))));
    QVERIFY(text.contains(QStringLiteral("line 0\n")));
    QVERIFY(text.contains(QStringLiteral("line 199\n")));
    QVERIFY(!text.contains(QStringLiteral("line 200\n")));
    // The size and hash of the whole attachment, and the end of the report.
    QVERIFY(flat.contains(QString::fromLatin1(QCryptographicHash::hash(c.attachments[0].data, QCryptographicHash::Sha256).toHex())));
    QVERIFY(flat.contains(squeeze(report::label("endOfReport", Language::English))));
}

void TestReport::partialTextInChinese() {
    Case c = example(QStringLiteral("gbt-frontal.json"));
    QByteArray text = numberedLines(1000);
    text += QByteArray(2500, 'x') + "\n";
    c.attachments = {textAttachment(QStringLiteral("log.txt"), text)};
    const QString pdf = dir_.filePath(QStringLiteral("partial-zh.pdf"));
    report::ReportOptions options;
    options.language = Language::Chinese;
    const report::ReportResult r = report::writeReportPdf(c, pdf, options);
    QVERIFY2(r.ok, qPrintable(r.error));
    const QString flat = squeeze(pdfText(pdf));
    QCOMPARE(text.size(), 11391);
    QVERIFY(flat.contains(squeeze(QStringLiteral("本文本共 1,001 行（11,391 个字符），仅打印前 200 行。"))));
    QVERIFY(flat.contains(squeeze(report::label("text.fullInCase", Language::Chinese))));
    // Every new label is in both languages.
    for (const char* key : {"text.partial", "text.whole", "text.cutLines", "text.fullInCase", "text.lineCut"}) {
        QVERIFY2(report::hasLabel(key), key);
        QVERIFY(report::label(key, Language::English) != report::label(key, Language::Chinese));
    }
}

void TestReport::longLinesWrappedOrMarked() {
    // A long line was cut at the page's edge while its hash was printed as
    // if it were shown. Now a line is wrapped; past 2,000 characters it is
    // cut, and the cut is marked with what is left out.
    Case c = example(QStringLiteral("gbt-frontal.json"));
    QByteArray wrapped;
    for (int i = 0; i < 150; ++i) {
        wrapped += QByteArray::number(100000 + i);  // 1,050 characters, no space
    }
    const QByteArray cut = QByteArray("ABCDEFGHIJ").repeated(500);  // 5,000 characters
    c.attachments = {textAttachment(QStringLiteral("long.txt"), "first\n" + wrapped + "\n" + cut + "\nlast\n")};
    const QString pdf = dir_.filePath(QStringLiteral("long-lines.pdf"));
    const report::ReportResult r = report::writeReportPdf(c, pdf);
    QVERIFY2(r.ok, qPrintable(r.error));
    const QString flat = squeeze(pdfText(pdf));
    QVERIFY2(flat.contains(QString::fromLatin1(wrapped)), "the 1,050-character line, whole");
    QVERIFY2(flat.contains(QString::fromLatin1(cut.left(2000))), "the first 2,000 characters of the long line");
    QVERIFY(!flat.contains(QString::fromLatin1(cut.left(2010))));
    QVERIFY(flat.contains(squeeze(report::label("text.lineCut", Language::English).arg(QStringLiteral("3,000")))));
    QVERIFY(flat.contains(squeeze(report::label("text.cutLines", Language::English).arg(QStringLiteral("1"), QStringLiteral("2,000")))));
    QVERIFY(flat.contains(QStringLiteral("last")));
}

void TestReport::imagesDecodedOnceAtPrintedSize() {
    if (QStandardPaths::findExecutable(QStringLiteral("pdfimages")).isEmpty()) {
        QSKIP("pdfimages is not installed");
    }
    Case c = example(QStringLiteral("batista-fig2.json"));
    c.attachments.clear();
    const report::ReportResult none = report::writeReportPdf(c, dir_.filePath(QStringLiteral("no-images.pdf")));
    QVERIFY(none.ok);
    const QByteArray png = pngOf(3000);
    for (int i = 0; i < 4; ++i) {
        c.attachments.push_back({.role = Attachment::Role::SceneDiagram, .name = QStringLiteral("photo-%1.png").arg(i),
                                 .mimeType = QStringLiteral("image/png"), .data = png});
    }
    QVERIFY(!validateCase(c).isError());
    const QString pdf = dir_.filePath(QStringLiteral("images.pdf"));
    const report::ReportResult r = report::writeReportPdf(c, pdf);
    QVERIFY2(r.ok, qPrintable(r.error));
    QCOMPARE(r.images - none.images, 4);  // each attachment made once
    QCOMPARE(r.unreadableImages, 0);
    // Printed at 300 dpi on 85 % of the body's width: 1,703 pixels, not 3,000.
    int attachments = 0;
    for (const QSize& size : pdfImageSizes(pdf)) {
        if (size.width() == size.height()) {
            ++attachments;
            QVERIFY2(std::abs(size.width() - 1703) <= 2, qPrintable(QStringLiteral("%1x%2").arg(size.width()).arg(size.height())));
        }
    }
    QVERIFY(attachments >= 4);
}

void TestReport::imagesWithinMemoryBound() {
    // 32 photographs of 5600² pixels took 4.26 GB: each was decoded twice and
    // all were kept. Eight of 3000² (36 MB each decoded) in a child process:
    // the old way held them all (> 290 MB); now one at a time.
#if defined(__SANITIZE_ADDRESS__)
    QSKIP("AddressSanitizer keeps freed memory in quarantine: the peak says nothing about what is held");
#endif
    Case c = example(QStringLiteral("batista-fig2.json"));
    c.attachments.clear();
    const QByteArray png = pngOf(3000);
    for (int i = 0; i < 8; ++i) {
        c.attachments.push_back({.role = Attachment::Role::Other, .name = QStringLiteral("photo-%1.png").arg(i),
                                 .mimeType = QStringLiteral("image/png"), .data = png});
    }
    const QString casePath = dir_.filePath(QStringLiteral("eight-images.json"));
    const SaveResult saved = saveCase(c, casePath);
    QVERIFY2(saved.ok, qPrintable(saved.error));
    const long baseline = childReportPeakKiB(kExamples + QStringLiteral("/batista-fig2.json"), dir_.filePath(QStringLiteral("base.pdf")));
    const long peak = childReportPeakKiB(casePath, dir_.filePath(QStringLiteral("eight-images.pdf")));
    QVERIFY(baseline > 0 && peak > 0);
    qInfo("peak resident memory: %ld KiB for the example, %ld KiB with 8 images of 3000² pixels", baseline, peak);
    QVERIFY2(peak - baseline < 120 * 1024, qPrintable(QStringLiteral("%1 KiB more than the example").arg(peak - baseline)));
}

void TestReport::longCaseNumberElidedInHeader() {
    // A 500-character case number overprinted the page header.
    Case c = example(QStringLiteral("gbt-frontal.json"));
    c.metadata.caseNumber = QStringLiteral("CASE-") + QString(495, QLatin1Char('7'));
    QVERIFY(!validateCase(c).isError());
    const QString pdf = dir_.filePath(QStringLiteral("long-number.pdf"));
    const report::ReportResult r = report::writeReportPdf(c, pdf);
    QVERIFY2(r.ok, qPrintable(r.error));
    const double pageWidth = 595.3, margin = 20 / 25.4 * 72, headerBottom = 19 / 25.4 * 72;
    for (int page = 1; page <= r.pages; ++page) {
        std::vector<Word> header;
        for (const Word& w : pdfWords(pdf, page)) {
            if (w.y1 < headerBottom) {
                header.push_back(w);
            }
        }
        QVERIFY(header.size() >= 2);  // the institution, the case number
        std::sort(header.begin(), header.end(), [](const Word& a, const Word& b) { return a.x0 < b.x0; });
        for (std::size_t i = 0; i < header.size(); ++i) {
            QVERIFY2(header[i].x0 >= margin - 1 && header[i].x1 <= pageWidth - margin + 1, qPrintable(header[i].text));
            if (i > 0) {
                QVERIFY2(header[i].x0 >= header[i - 1].x1 - 0.5,
                         qPrintable(QStringLiteral("page %1: \"%2\" overprints \"%3\"").arg(page).arg(header[i].text, header[i - 1].text)));
            }
        }
        QVERIFY2(header.back().text.endsWith(QChar(0x2026)), qPrintable(header.back().text));  // elided
    }
    // The first page's table holds the whole number.
    QVERIFY(squeeze(pdfText(pdf)).contains(c.metadata.caseNumber));
}

void TestReport::bidiOverrideShownInOrder() {
    // U+202E (right-to-left override) in a case number printed its digits
    // in the reverse order. Now the control is shown and the digits are in
    // the order the case holds them; user text is isolated (FSI … PDI).
    Case c = example(QStringLiteral("gbt-frontal.json"));
    c.metadata.caseNumber = QStringLiteral("CASE-") + QChar(0x202E) + QStringLiteral("12345");
    c.metadata.institution = QStringLiteral("Institute ") + QChar(0x202E) + QStringLiteral("2024-07");
    const QString pdf = dir_.filePath(QStringLiteral("bidi.pdf"));
    const report::ReportResult r = report::writeReportPdf(c, pdf);
    QVERIFY2(r.ok, qPrintable(r.error));
    const QStringList pages = pdfText(pdf).split(QLatin1Char('\f'), Qt::SkipEmptyParts);
    QCOMPARE(pages.size(), r.pages);
    for (const QString& page : pages) {
        QVERIFY2(squeeze(page).contains(QStringLiteral("CASE-[U+202E]12345")), "every page's header");
        QVERIFY(!page.contains(QStringLiteral("54321")));
    }
    QVERIFY(squeeze(pages[0]).contains(QStringLiteral("Institute[U+202E]2024-07")));
    const QString html = report::reportHtml(c);
    QVERIFY(html.contains(QChar(0x2068) + QStringLiteral("CASE-[U+202E]12345") + QChar(0x2069)));
    QVERIFY(!html.contains(QChar(0x202E)));
}

namespace {
// Counts LanguageChange events the application receives (from any thread).
class LanguageChanges : public QObject {
public:
    std::atomic<int> count{0};
    bool eventFilter(QObject* watched, QEvent* event) override {
        if (watched == QCoreApplication::instance() && event->type() == QEvent::LanguageChange) {
            ++count;
        }
        return false;
    }
};

// Runs f on a new thread and waits for it.
bool onWorkerThread(const std::function<void()>& f) {
    std::unique_ptr<QThread> thread(QThread::create(f));
    thread->start();
    return thread->wait(300000);
}
} // namespace

void TestReport::workerThreadCompletes() {
    // The GUI runs the report off its thread: a Chinese report there installs
    // no translator in the application (that would retranslate every
    // window, from the wrong thread), reports progress from 0 to 1 never
    // going back, and gives the same pages as on the main thread.
    const Case c = example(QStringLiteral("pedestrian.json"));
    report::ReportOptions options;
    options.language = Language::Chinese;
    const report::ReportResult here = report::writeReportPdf(c, dir_.filePath(QStringLiteral("main-thread.pdf")), options);
    QVERIFY(here.ok);

    LanguageChanges changes;
    qApp->installEventFilter(&changes);
    std::mutex mutex;
    std::vector<double> seen;
    options.progress = [&](double f) {
        const std::lock_guard lock(mutex);
        seen.push_back(f);
    };
    const QString pdf = dir_.filePath(QStringLiteral("worker-thread.pdf"));
    report::ReportResult r;
    QVERIFY(onWorkerThread([&] { r = report::writeReportPdf(c, pdf, options); }));
    qApp->removeEventFilter(&changes);
    QVERIFY2(r.ok, qPrintable(r.error));
    QCOMPARE(r.pages, here.pages);
    QCOMPARE(changes.count.load(), 0);
    QVERIFY(seen.size() >= 5);
    QCOMPARE(seen.front(), 0.0);
    QCOMPARE(seen.back(), 1.0);
    QVERIFY(std::is_sorted(seen.begin(), seen.end()));
    // Progress came during the Monte Carlo run too (not only between steps).
    QVERIFY(std::count_if(seen.begin(), seen.end(), [](double f) { return f > 0.3 && f < 0.7; }) >= 3);
    const QString flat = squeeze(pdfText(pdf));
    QVERIFY(flat.contains(squeeze(QStringLiteral("不确定度分析（蒙特卡洛法）"))));
    QVERIFY(flat.contains(squeeze(QStringLiteral("汽车与行人碰撞且行人碰撞后被抛出"))));  // the core's texts in Chinese
}

void TestReport::workerThreadCancelledAfterFirstProgress() {
    const Case c = example(QStringLiteral("pedestrian.json"));
    const QString pdf = dir_.filePath(QStringLiteral("cancelled.pdf"));
    QVERIFY(testing::writeAll(pdf, "old"));
    std::atomic<bool> cancel{false};
    std::atomic<int> calls{0};
    report::ReportOptions options;
    options.cancel = &cancel;
    options.progress = [&](double) {
        ++calls;
        cancel = true;
    };
    report::ReportResult r;
    QVERIFY(onWorkerThread([&] { r = report::writeReportPdf(c, pdf, options); }));
    QVERIFY(r.cancelled);
    QVERIFY(!r.ok);
    QVERIFY(r.error.contains(QStringLiteral("cancelled")));
    QCOMPARE(calls.load(), 1);
    QFile old(pdf);
    QVERIFY(old.open(QIODevice::ReadOnly));
    QCOMPARE(old.readAll(), QByteArray("old"));  // nothing written
    QVERIFY(SafeFile::leftovers(pdf).isEmpty());
    // A new file is not created either.
    const QString fresh = dir_.filePath(QStringLiteral("cancelled-new.pdf"));
    cancel = false;
    QVERIFY(onWorkerThread([&] { r = report::writeReportPdf(c, fresh, options); }));
    QVERIFY(r.cancelled);
    QVERIFY(!QFile::exists(fresh));
    QVERIFY(SafeFile::leftovers(fresh).isEmpty());
}

void TestReport::workerThreadCancelledDuringMonteCarlo() {
    // pedestrian.json keeps a 100,000-sample set-up: cancelled within it,
    // the report stops there.
    const Case c = example(QStringLiteral("pedestrian.json"));
    const QString pdf = dir_.filePath(QStringLiteral("cancelled-mc.pdf"));
    std::atomic<bool> cancel{false};
    std::atomic<double> last{0};
    report::ReportOptions options;
    options.cancel = &cancel;
    options.progress = [&](double f) {
        last = f;
        if (f > 0.35) {
            cancel = true;
        }
    };
    report::ReportResult r;
    QVERIFY(onWorkerThread([&] { r = report::writeReportPdf(c, pdf, options); }));
    QVERIFY(r.cancelled);
    QVERIFY2(last.load() < 0.8, qPrintable(QString::number(last.load())));  // it did not go on to the pages
    QVERIFY(!QFile::exists(pdf));
    QVERIFY(SafeFile::leftovers(pdf).isEmpty());
}

int main(int argc, char** argv) {
    QGuiApplication app(argc, argv);
    // The child of imagesWithinMemoryBound: one report, then its peak memory.
    if (const QString casePath = qEnvironmentVariable("CRASHSPEED_REPORT_CHILD_CASE"); !casePath.isEmpty()) {
        const ReadResult opened = loadCase(casePath);
        if (!opened.ok()) {
            std::fprintf(stderr, "%s\n", qPrintable(opened.error.text()));
            return 1;
        }
        const report::ReportResult r = report::writeReportPdf(*opened.value, qEnvironmentVariable("CRASHSPEED_REPORT_CHILD_PDF"));
        if (!r.ok) {
            std::fprintf(stderr, "%s\n", qPrintable(r.error));
            return 1;
        }
        // VmHWM: this process image's own peak (getrusage's ru_maxrss keeps
        // the parent's across fork and exec).
        QFile status(QStringLiteral("/proc/self/status"));
        if (!status.open(QIODevice::ReadOnly)) {
            return 1;
        }
        for (const QByteArray& line : status.readAll().split('\n')) {
            if (line.startsWith("VmHWM:")) {
                std::printf("%s\n", line.mid(6).trimmed().split(' ').value(0).constData());
                return 0;
            }
        }
        return 1;
    }
    TestReport test;
    return QTest::qExec(&test, argc, argv);
}

#include "test_report.moc"
