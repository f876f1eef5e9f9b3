// The typesetter (crashspeed_typeset alone, no widgets): the LaTeX subset
// parses, and what does not is an error with a position; plain text; the
// cache; painting gives ink on an image and vector drawing in a PDF. The
// layout's geometry: test_typeset_layout.cpp.
#include "typeset_tests/typeset_test.h"
#include "test_support.h"

#include "typeset/plain_text.h"
#include "typeset/tex_parser.h"
#include "typeset_tests/sample_formulas.h"

#include <QElapsedTimer>
#include <QPainter>
#include <QPdfWriter>
#include <QTemporaryDir>
#include <QtTest>

using namespace crashspeed::typeset;
using namespace crashspeed::typeset::testing;
using crashspeed::testing::columns;

namespace {

// The streams of a PDF that Qt compressed (/FlateDecode: zlib data, which
// qUncompress reads after a 4-byte size hint), inflated.
QByteArray pdfContent(const QByteArray& pdf) {
    QByteArray content;
    qsizetype at = 0;
    while ((at = pdf.indexOf("stream", at)) >= 0) {
        const qsizetype dictionary = pdf.lastIndexOf("<<", at);
        const bool flate = dictionary >= 0 && pdf.mid(dictionary, at - dictionary).contains("/FlateDecode");
        qsizetype start = at + 6;
        while (start < pdf.size() && (pdf.at(start) == '\r' || pdf.at(start) == '\n')) {
            ++start;
        }
        const qsizetype end = pdf.indexOf("endstream", start);
        if (end < 0) {
            break;
        }
        const QByteArray data = pdf.mid(start, end - start);
        content += (flate ? qUncompress(QByteArray::fromHex("01000000") + data) : data) + '\n';
        at = end + 9;
    }
    return content;
}

} // namespace

void TestTypeset::samplesParseAndLayOut() {
    for (const QString& tex : samples::formulas()) {
        const FormulaLayout layout = lay(tex);
        QVERIFY2(!layout.error, qPrintable(tex + QStringLiteral(": ") + (layout.error ? layout.error->message : QString())));
        QCOMPARE(layout.lineCount, 1);
        QVERIFY(layout.size.width() > 50);
        QVERIFY(layout.ascent > 0 && layout.ascent < layout.size.height());
        QVERIFY(!layout.overflow);
    }
}

void TestTypeset::parseErrorsHavePositionsAndMessages_data() {
    columns<QString, int>("tex", "position");
    QTest::newRow("frac without denominator") << QStringLiteral("\\frac{a}") << 8;
    QTest::newRow("unknown command") << QStringLiteral("x + \\foo") << 4;
    QTest::newRow("missing }") << QStringLiteral("x_{1") << 4;
    QTest::newRow("} without {") << QStringLiteral("x}") << 1;
    QTest::newRow("left without right") << QStringLiteral("\\left( a") << 8;
    QTest::newRow("right without left") << QStringLiteral("a \\right)") << 2;
    QTest::newRow("bad delimiter") << QStringLiteral("\\left\\{ a \\right)") << 5;
    QTest::newRow("double subscript") << QStringLiteral("x_1_2") << 3;
    QTest::newRow("script without base") << QStringLiteral("^2") << 0;
    QTest::newRow("script missing") << QStringLiteral("x^") << 2;
    QTest::newRow("nth root") << QStringLiteral("\\sqrt[3]{x}") << 5;
    QTest::newRow("command in text") << QStringLiteral("\\text{a\\b}") << 7;
    QTest::newRow("stray character") << QStringLiteral("a & b") << 2;
    QTest::newRow("backslash at end") << QStringLiteral("a\\") << 1;
    QTest::newRow("deep nesting") << QString(100, QLatin1Char('{')) + QString(100, QLatin1Char('}')) << kMaxTexNesting + 1;
    QTest::newRow("too long") << QString(kMaxTexLength + 1, QLatin1Char('x')) << kMaxTexLength;
}

void TestTypeset::parseErrorsHavePositionsAndMessages() {
    QFETCH(QString, tex);
    QFETCH(int, position);
    const ParseResult parsed = parseTex(tex);
    QVERIFY(!parsed.ok());
    QVERIFY(!parsed.error->message.isEmpty());
    QCOMPARE(parsed.error->position, position);
    const FormulaLayout layout = lay(tex);
    QVERIFY(layout.error);
    QCOMPARE(layout.size, QSizeF(0, 0));
    QImage image(20, 20, QImage::Format_ARGB32);
    QPainter painter(&image);
    paintFormula(painter, layout, QPointF(0, 0), Qt::black);  // nothing, and no crash
}

// Cut anywhere, a formula is an error or a layout, never a crash.
void TestTypeset::everyPrefixOfTheSamplesIsSafe() {
    for (const QString& tex : samples::formulas()) {
        for (qsizetype n = 0; n <= tex.size(); ++n) {
            const FormulaLayout layout = lay(tex.left(n), 100);
            QVERIFY(layout.error || layout.lineCount >= 0);
        }
    }
}

// The longest input the parser takes, broken into many lines, and the
// deepest nesting it takes, lay out in a bounded time.
void TestTypeset::longestAndDeepestInputsLayOut() {
    QString longest;
    while (longest.size() + 5 <= kMaxTexLength) {
        longest += QStringLiteral("x_1+");
    }
    longest += QLatin1Char('y');
    QElapsedTimer timer;
    timer.start();
    const FormulaLayout lines = lay(longest, 300);
    QVERIFY(!lines.error);
    QVERIFY(lines.lineCount > 100);
    QVERIFY(!lines.overflow);
    QVERIFY(timer.elapsed() < 5000);

    QString deep = QStringLiteral("x");
    for (int i = 0; i < kMaxTexNesting / 2 - 1; ++i) {
        deep = QStringLiteral("\\sqrt{\\frac{%1}{2}}").arg(deep);
    }
    const FormulaLayout nested = lay(deep);
    QVERIFY2(!nested.error, qPrintable(nested.error ? nested.error->message : QString()));
    QVERIFY(nested.size.height() > 50);
}

void TestTypeset::cacheReusesALayout() {
    clearLayoutCache();
    const QString tex = samples::formulas().at(1);
    const auto first = cachedLayout(tex, testFont(), 300, &screenImage());
    const auto again = cachedLayout(tex, testFont(), 300, &screenImage());
    QCOMPARE(first.get(), again.get());
    QVERIFY(cachedLayout(tex, testFont(), 100, &screenImage()).get() != first.get());
    QVERIFY(cachedLayout(tex, testFont(12), 300, &screenImage()).get() != first.get());
    clearLayoutCache();
    QVERIFY(cachedLayout(tex, testFont(), 300, &screenImage()).get() != first.get());
    QCOMPARE(first->size, lay(tex, 300).size);
}

void TestTypeset::plainText_data() {
    columns<QString, QString>("tex", "text");
    QTest::newRow("subscripts") << QStringLiteral("x_{10} + v_{P0}") << QStringLiteral("x₁₀ + v_P0");
    QTest::newRow("superscripts") << QStringLiteral("B^{2} - 4AC") << QStringLiteral("B² − 4AC");
    QTest::newRow("fraction") << QStringLiteral("\\frac{a + b}{2}") << QStringLiteral("(a + b)/2");
    QTest::newRow("fraction of atoms") << QStringLiteral("\\frac{y_{10}}{y_{11}}") << QStringLiteral("y₁₀/y₁₁");
    QTest::newRow("radical") << QStringLiteral("\\sqrt{2gh}") << QStringLiteral("√(2gh)");
    QTest::newRow("unary minus") << QStringLiteral("-B") << QStringLiteral("−B");
    QTest::newRow("function") << QStringLiteral("\\cos^{2}\\theta") << QStringLiteral("cos² θ");
    QTest::newRow("units") << QStringLiteral("9.8\\,\\mathrm{m/s^{2}}") << QStringLiteral("9.8 m/s²");
    QTest::newRow("brackets") << QStringLiteral("\\left(1 + \\frac{m_{P}}{m_{C}}\\right)") << QStringLiteral("(1 + m_P/m_C)");
    QTest::newRow("sample 2") << samples::formulas().at(1) << QStringLiteral("x₁ = y₁₀/y₁₁ · (x₁₀ + x₁₁)/2");
    QTest::newRow("sample 7") << samples::formulas().at(6) << QStringLiteral("车 1 碰撞瞬间车速 ≈ 41.9～43.5 km/h");
    QTest::newRow("parse error") << QStringLiteral("\\frac{a}") << QStringLiteral("\\frac{a}");
}

void TestTypeset::plainText() {
    QFETCH(QString, tex);
    QFETCH(QString, text);
    QCOMPARE(texToPlainText(tex), text);
}

void TestTypeset::paintsInkInsideTheLayoutRect() {
    for (const QString& tex : samples::formulas()) {
        const FormulaLayout layout = lay(tex);
        const QPoint offset(10, 10);
        QImage image(static_cast<int>(layout.size.width()) + 20, static_cast<int>(layout.size.height()) + 20,
                     QImage::Format_ARGB32);
        image.fill(Qt::white);
        QPainter painter(&image);
        paintFormula(painter, layout, offset, Qt::red);
        painter.end();
        const QRect inside = QRectF(offset, layout.size).toAlignedRect().adjusted(-2, -2, 2, 2);
        int dark = 0;
        int outside = 0;
        for (int y = 0; y < image.height(); ++y) {
            for (int x = 0; x < image.width(); ++x) {
                const QColor c = image.pixelColor(x, y);
                if (c.green() < 128) {
                    ++(inside.contains(x, y) ? dark : outside);
                    QVERIFY(c.red() > 200);  // in the colour asked
                }
            }
        }
        QVERIFY2(dark > 100, qPrintable(tex));
        QCOMPARE(outside, 0);
    }
}

void TestTypeset::paintsVectorDrawingIntoAPdf() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString path = dir.filePath(QStringLiteral("formula.pdf"));
    {
        QPdfWriter writer(path);
        QPainter painter(&writer);
        const FormulaLayout layout = layoutFormula(samples::formulas().at(5), testFont(), kNoLineBreaking, &writer);
        QVERIFY(layout.size.width() > 1000);  // at the writer's 1200 dpi
        paintFormula(painter, layout, QPointF(100, 100), Qt::black);
    }
    QFile file(path);
    QVERIFY(file.open(QIODevice::ReadOnly));
    const QByteArray pdf = file.readAll();
    QVERIFY(pdf.startsWith("%PDF"));
    const QByteArray content = pdfContent(pdf);
    QVERIFY(content.contains(" c\n") || content.contains(" c "));  // curves: the brackets
    QVERIFY(content.contains(" l\n") || content.contains(" l "));  // lines: the radical sign
    QVERIFY(content.contains(" re\n") || content.contains(" re "));  // rectangles: the bars
    QVERIFY(content.contains("Tj") || content.contains("TJ"));  // text, not pictures of it
    QVERIFY(!content.contains("/Image") && !pdf.contains("/Subtype /Image"));
}

void TestTypeset::longestSampleLaysOutQuickly() {
    const QString tex = samples::longest();
    lay(tex);
    QElapsedTimer timer;
    timer.start();
    constexpr int runs = 50;
    for (int i = 0; i < runs; ++i) {
        lay(tex);
    }
    const double ms = static_cast<double>(timer.nsecsElapsed()) / 1e6 / runs;
    qInfo("layout of the longest sample: %.3f ms", ms);
    QVERIFY(ms < 20);  // loose: the figure is bench_typeset's; this catches a blunder
}

QTEST_MAIN(TestTypeset)
