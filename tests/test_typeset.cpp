// The typesetter (crashspeed_typeset alone, no widgets): the LaTeX subset
// parses, and what does not is an error with a position; the layout's boxes
// stand where TeX's rules put them (numerator above the bar, denominator
// below, a radical's bar over its argument, scripts below and above the
// baseline in a smaller size, brackets grown to their content); long
// formulas break before top-level operators only; painting gives ink on an
// image and vector drawing in a PDF.
#include "typeset/formula_layout.h"
#include "typeset/plain_text.h"
#include "typeset/tex_parser.h"

#include "typeset/sample_formulas.h"

#include <QElapsedTimer>
#include <QImage>
#include <QPainter>
#include <QPdfWriter>
#include <QTemporaryDir>
#include <QtTest>

using namespace crashspeed::typeset;

namespace {

QFont testFont(qreal points = 10) {
    QFont font(QStringLiteral("DejaVu Sans"));
    font.setPointSizeF(points);
    return font;
}

// Every layout of these tests is for a 96 dpi image.
const QImage& screenImage() {
    static const QImage image(8, 8, QImage::Format_ARGB32);
    return image;
}

FormulaLayout lay(const QString& tex, qreal maxWidth = kNoLineBreaking) {
    return layoutFormula(tex, testFont(), maxWidth, &screenImage());
}

const Box& only(const FormulaLayout& layout, Box::Kind kind) {
    const auto boxes = layout.boxesOfKind(kind);
    if (boxes.size() != 1) {
        qFatal("expected one box of kind %d, found %zu", static_cast<int>(kind), boxes.size());
    }
    return *boxes.front();
}

// The glyph-run box of the node whose text is `text`.
const Box& glyphBox(const FormulaLayout& layout, const QString& text) {
    for (const Box* box : layout.boxesOfKind(Box::Kind::glyphRun)) {
        if (layout.tree.node(box->node).text == text) {
            return *box;
        }
    }
    qFatal("no glyph run %s", qPrintable(text));
}

const GlyphItem& glyphItem(const FormulaLayout& layout, const QString& text) {
    for (const GlyphItem& glyph : layout.glyphs) {
        if (glyph.text == text) {
            return glyph;
        }
    }
    qFatal("no glyph item %s", qPrintable(text));
}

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

class TestTypeset : public QObject {
    Q_OBJECT

private slots:
    void samplesParseAndLayOut();
    void parseErrorsHavePositionsAndMessages_data();
    void parseErrorsHavePositionsAndMessages();
    void everyPrefixOfTheSamplesIsSafe();
    void longestAndDeepestInputsLayOut();
    void fractionNumeratorAboveDenominatorBelowTheBar();
    void radicalBarSpansItsArgumentAbove();
    void scriptsSmallerBelowAndAboveTheBaseline();
    void nestedScriptsStopAtHalfSize();
    void superscriptOnAFunctionName();
    void leftRightBracketsGrowWithTheirContent();
    void operatorSpacingAndUnaryMinus();
    void lettersItalicNumbersAndFunctionsUpright();
    void chineseTextHasWidth();
    void narrowWidthBreaksAtTopLevelOperatorsOnly();
    void unbreakablePieceOverflowsAndIsFlagged();
    void cacheReusesALayout();
    void plainText_data();
    void plainText();
    void paintsInkInsideTheLayoutRect();
    void paintsVectorDrawingIntoAPdf();
    void longestSampleLaysOutQuickly();
};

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
    QTest::addColumn<QString>("tex");
    QTest::addColumn<int>("position");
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

void TestTypeset::fractionNumeratorAboveDenominatorBelowTheBar() {
    for (const QString& tex : {QStringLiteral("\\frac{a}{b}"), QStringLiteral("\\frac{y_{10}}{g}"),
                               QStringLiteral("\\frac{1}{x_{1} + \\frac{2}{3}}")}) {
        const FormulaLayout layout = lay(tex);
        const Box& numerator = *layout.boxesOfKind(Box::Kind::fractionNumerator).front();
        const Box& denominator = *layout.boxesOfKind(Box::Kind::fractionDenominator).front();
        const Box& bar = *layout.boxesOfKind(Box::Kind::fractionBar).front();
        QVERIFY2(numerator.rect.bottom() <= bar.rect.top(), qPrintable(tex));
        QVERIFY2(denominator.rect.top() >= bar.rect.bottom(), qPrintable(tex));
        QVERIFY(bar.rect.width() > numerator.rect.width() && bar.rect.width() > denominator.rect.width());
        QVERIFY(bar.rect.left() < numerator.rect.left() && bar.rect.right() > numerator.rect.right());
        QVERIFY(bar.rect.left() < denominator.rect.left() && bar.rect.right() > denominator.rect.right());
        QVERIFY(bar.rect.height() >= 1);
        // Centred, and the bar on the math axis: at the height of a minus sign's middle.
        QVERIFY(std::abs(numerator.rect.center().x() - bar.rect.center().x()) < 0.5);
        QVERIFY(bar.rect.bottom() < layout.ascent);
    }
    // The bar through the middle of a minus sign's ink.
    const FormulaLayout withMinus = lay(QStringLiteral("- \\frac{a}{b}"));
    const QRectF minusInk = QFontMetricsF(testFont(), &screenImage()).boundingRect(QChar(0x2212));
    const Box& minus = glyphBox(withMinus, QStringLiteral("−"));
    const Box& bar = only(withMinus, Box::Kind::fractionBar);
    QVERIFY(std::abs(minus.baseline + minusInk.center().y() - bar.rect.center().y()) <= 1);
}

void TestTypeset::radicalBarSpansItsArgumentAbove() {
    for (const QString& tex : {QStringLiteral("\\sqrt{x + 1}"), QStringLiteral("\\sqrt{2 g h}"),
                               QStringLiteral("\\sqrt{\\frac{2gh}{v^{2}}}")}) {
        const FormulaLayout layout = lay(tex);
        const Box& sign = only(layout, Box::Kind::radicalSign);
        const Box& bar = only(layout, Box::Kind::radicalBar);
        const Box& argument = only(layout, Box::Kind::radicalArgument);
        QVERIFY2(bar.rect.left() <= argument.rect.left() && bar.rect.right() >= argument.rect.right(), qPrintable(tex));
        QVERIFY2(bar.rect.bottom() <= argument.rect.top(), qPrintable(tex));
        QVERIFY(sign.rect.right() <= argument.rect.left());
        QVERIFY(sign.rect.height() >= argument.rect.height());
        QVERIFY(sign.rect.bottom() >= argument.rect.bottom());
        QCOMPARE(layout.paths.size(), std::size_t{1});  // the sign, drawn as a path
    }
    // The sign grows with its argument.
    const qreal small = only(lay(QStringLiteral("\\sqrt{x}")), Box::Kind::radicalSign).rect.height();
    const qreal tall = only(lay(QStringLiteral("\\sqrt{\\frac{a}{b}}")), Box::Kind::radicalSign).rect.height();
    QVERIFY(tall > 1.5 * small);
}

void TestTypeset::scriptsSmallerBelowAndAboveTheBaseline() {
    const FormulaLayout sub = lay(QStringLiteral("x_{1}"));
    const Box& base = glyphBox(sub, QStringLiteral("x"));
    const Box& subscript = only(sub, Box::Kind::subscript);
    QVERIFY(subscript.baseline > base.baseline);
    QVERIFY(subscript.em < base.em);
    QVERIFY(std::abs(subscript.em / base.em - 0.7) < 0.05);
    QVERIFY(subscript.rect.left() >= base.rect.right() - 0.01);

    const FormulaLayout sup = lay(QStringLiteral("x^2"));
    const Box& supBase = glyphBox(sup, QStringLiteral("x"));
    const Box& superscript = only(sup, Box::Kind::superscript);
    QVERIFY(superscript.baseline < supBase.baseline);
    QVERIFY(superscript.em < supBase.em);

    // Both: the subscript below, the superscript above, apart.
    const FormulaLayout both = lay(QStringLiteral("v_{P0}^{2}"));
    QVERIFY(only(both, Box::Kind::superscript).rect.bottom() < only(both, Box::Kind::subscript).rect.top());
    QVERIFY(only(both, Box::Kind::subscript).baseline > glyphBox(both, QStringLiteral("v")).baseline);
}

void TestTypeset::nestedScriptsStopAtHalfSize() {
    const FormulaLayout layout = lay(QStringLiteral("e^{x^{y^{z}}}"));
    const Box& e = glyphBox(layout, QStringLiteral("e"));
    const Box& x = glyphBox(layout, QStringLiteral("x"));
    const Box& y = glyphBox(layout, QStringLiteral("y"));
    const Box& z = glyphBox(layout, QStringLiteral("z"));
    QVERIFY(x.em < e.em && y.em < x.em);
    QVERIFY(std::abs(y.em / e.em - 0.5) < 0.05);
    QCOMPARE(z.em, y.em);
    QVERIFY(x.baseline < e.baseline && y.baseline < x.baseline && z.baseline < y.baseline);
}

void TestTypeset::superscriptOnAFunctionName() {
    const FormulaLayout layout = lay(QStringLiteral("\\cos^{2}\\theta"));
    const Box& cos = glyphBox(layout, QStringLiteral("cos"));
    const Box& two = only(layout, Box::Kind::superscript);
    const Box& theta = glyphBox(layout, QStringLiteral("θ"));
    QVERIFY(two.baseline < cos.baseline && two.rect.left() >= cos.rect.right() - 0.01);
    QVERIFY(theta.rect.left() > two.rect.right());  // the thin space after the operator
    QVERIFY(!layout.fonts[static_cast<std::size_t>(glyphItem(layout, QStringLiteral("cos")).font)].italic());
}

void TestTypeset::leftRightBracketsGrowWithTheirContent() {
    const FormulaLayout layout = lay(QStringLiteral("\\left( \\frac{a}{b} \\right)"));
    const Box& left = only(layout, Box::Kind::bracketLeft);
    const Box& right = only(layout, Box::Kind::bracketRight);
    const QRectF fraction = only(layout, Box::Kind::fractionNumerator).rect.united(only(layout, Box::Kind::fractionDenominator).rect);
    for (const Box* bracket : {&left, &right}) {
        QVERIFY(bracket->rect.height() > fraction.height());
        QVERIFY(bracket->rect.top() <= fraction.top() && bracket->rect.bottom() >= fraction.bottom());
    }
    QVERIFY(left.rect.right() <= fraction.left() && right.rect.left() >= fraction.right());
    QCOMPARE(layout.paths.size(), std::size_t{2});  // both drawn as paths

    // Small content keeps the font's brackets; square brackets and bars grow too.
    const FormulaLayout plain = lay(QStringLiteral("\\left( x \\right)"));
    QVERIFY(plain.paths.empty());
    QCOMPARE(plain.boxesOfKind(Box::Kind::bracketLeft).size(), std::size_t{1});
    for (const QString& tex : {QStringLiteral("\\left[ \\frac{a}{b} \\right]"), QStringLiteral("\\left| \\frac{a}{b} \\right|")}) {
        const FormulaLayout grown = lay(tex);
        QCOMPARE(grown.paths.size(), std::size_t{2});
        QVERIFY(only(grown, Box::Kind::bracketLeft).rect.height() > only(grown, Box::Kind::fractionNumerator).rect.height() * 2);
    }
}

void TestTypeset::operatorSpacingAndUnaryMinus() {
    const FormulaLayout binary = lay(QStringLiteral("a - b"));
    const Box& minus = glyphBox(binary, QStringLiteral("−"));  // a real minus sign
    QVERIFY(minus.rect.left() - glyphBox(binary, QStringLiteral("a")).rect.right() > 1.5);
    QVERIFY(glyphBox(binary, QStringLiteral("b")).rect.left() - minus.rect.right() > 1.5);

    const FormulaLayout unary = lay(QStringLiteral("= -b"));
    QCOMPARE(glyphBox(unary, QStringLiteral("b")).rect.left(), glyphBox(unary, QStringLiteral("−")).rect.right());

    const FormulaLayout relation = lay(QStringLiteral("a=b"));
    const Box& equals = glyphBox(relation, QStringLiteral("="));
    QVERIFY(equals.rect.left() - glyphBox(relation, QStringLiteral("a")).rect.right() > 2);

    const FormulaLayout thin = lay(QStringLiteral("105.3\\,x"));
    QVERIFY(glyphBox(thin, QStringLiteral("x")).rect.left() > glyphBox(thin, QStringLiteral("105.3")).rect.right() + 1);
}

void TestTypeset::lettersItalicNumbersAndFunctionsUpright() {
    const FormulaLayout layout = lay(QStringLiteral("2.5 x \\sin \\theta \\Delta \\mathrm{km/h} \\text{ab}"));
    const auto italic = [&layout](const QString& text) {
        return layout.fonts[static_cast<std::size_t>(glyphItem(layout, text).font)].italic();
    };
    QVERIFY(italic(QStringLiteral("x")));
    QVERIFY(italic(QStringLiteral("θ")));
    QVERIFY(!italic(QStringLiteral("2.5")));
    QVERIFY(!italic(QStringLiteral("sin")));
    QVERIFY(!italic(QStringLiteral("Δ")));
    QVERIFY(!italic(QStringLiteral("k")));
    QVERIFY(!italic(QStringLiteral("ab")));
}

void TestTypeset::chineseTextHasWidth() {
    const FormulaLayout layout = lay(QStringLiteral("\\text{车 1}"));
    QVERIFY(!layout.error);
    QVERIFY(glyphBox(layout, QStringLiteral("车 1")).rect.width() > 10);
    QVERIFY(layout.size.height() > 5);
    const FormulaLayout sample = lay(samples::formulas().at(6));
    QVERIFY(glyphBox(sample, QStringLiteral("～")).rect.width() > 3);
}

void TestTypeset::narrowWidthBreaksAtTopLevelOperatorsOnly() {
    const QString tex = samples::formulas().at(0);
    const qreal natural = lay(tex).size.width();
    // At 75 % the fraction fits a line; at 50 % it overflows its own line.
    for (const qreal width : {natural * 0.75, natural * 0.5}) {
        const FormulaLayout layout = lay(tex, width);
        QVERIFY(layout.lineCount >= 2);
        QCOMPARE(layout.overflow, width < natural * 0.6);
        const auto lines = layout.boxesOfKind(Box::Kind::line);
        QCOMPARE(static_cast<int>(lines.size()), layout.lineCount);
        const std::vector<int>& topLevel = layout.tree.node(layout.tree.root).children;
        for (std::size_t l = 0; l < lines.size(); ++l) {
            QVERIFY(lines[l]->rect.right() <= width + 0.01 || layout.overflow);
            if (l > 0) {
                QVERIFY(lines[l]->rect.top() >= lines[l - 1]->rect.bottom());
                QVERIFY(lines[l]->rect.left() > 0 || layout.overflow);  // indented, unless that overflows
            }
        }
        // Each line after the first starts with a top-level operator.
        for (std::size_t l = 1; l < lines.size(); ++l) {
            const Box* first = nullptr;
            for (const Box* box : layout.boxesOfKind(Box::Kind::glyphRun)) {
                if (lines[l]->rect.contains(box->rect.center()) && (!first || box->rect.left() < first->rect.left())) {
                    first = box;
                }
            }
            QVERIFY(first);
            QVERIFY(std::find(topLevel.begin(), topLevel.end(), first->node) != topLevel.end());
            const QString op = layout.tree.node(first->node).text;
            QVERIFY2(QStringList({QStringLiteral("="), QStringLiteral("+"), QStringLiteral("−"), QStringLiteral("×"),
                                  QStringLiteral("·")}).contains(op), qPrintable(op));
        }
        // Nothing inside the fraction moved to a line of its own.
        QCOMPARE(layout.boxesOfKind(Box::Kind::fractionBar).size(), std::size_t{1});
    }
    QCOMPARE(lay(tex, natural + 1).lineCount, 1);
}

void TestTypeset::unbreakablePieceOverflowsAndIsFlagged() {
    const QString tex = QStringLiteral("\\sqrt{a + b + c + d}");
    const FormulaLayout layout = lay(tex, 20);
    QCOMPARE(layout.lineCount, 1);
    QVERIFY(layout.overflow);
    QVERIFY(layout.size.width() > 20);
    const FormulaLayout sample = lay(samples::formulas().at(0), 60);
    QVERIFY(sample.overflow);
    QVERIFY(sample.lineCount >= 3);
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
    QTest::addColumn<QString>("tex");
    QTest::addColumn<QString>("text");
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
#include "test_typeset.moc"
