// The typesetter's layout (part of test_typeset): the boxes stand where
// TeX's rules put them (numerator above the bar, denominator below, a
// radical's bar over its argument, scripts below and above the baseline in
// a smaller size, brackets grown to their content, spaces around operators);
// long formulas break before top-level operators only.
#include "typeset_tests/typeset_test.h"

#include "typeset_tests/sample_formulas.h"

#include <QFontMetricsF>
#include <QtTest>

#include <algorithm>

using namespace crashspeed::typeset;
using namespace crashspeed::typeset::testing;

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

