// The typesetter's test suite (test_typeset.cpp, test_typeset_layout.cpp):
// one QtTest class in two files, and the helpers both use.
#pragma once

#include "typeset/formula_layout.h"

#include <QImage>
#include <QObject>

namespace crashspeed::typeset::testing {

inline QFont testFont(qreal points = 10) {
    QFont font(QStringLiteral("DejaVu Sans"));
    font.setPointSizeF(points);
    return font;
}

// Every layout of these tests is for a 96 dpi image.
inline const QImage& screenImage() {
    static const QImage image(8, 8, QImage::Format_ARGB32);
    return image;
}

inline FormulaLayout lay(const QString& tex, qreal maxWidth = kNoLineBreaking) {
    return layoutFormula(tex, testFont(), maxWidth, &screenImage());
}

inline const Box& only(const FormulaLayout& layout, Box::Kind kind) {
    const auto boxes = layout.boxesOfKind(kind);
    if (boxes.size() != 1) {
        qFatal("expected one box of kind %d, found %zu", static_cast<int>(kind), boxes.size());
    }
    return *boxes.front();
}

// The glyph-run box of the node whose text is `text`.
inline const Box& glyphBox(const FormulaLayout& layout, const QString& text) {
    for (const Box* box : layout.boxesOfKind(Box::Kind::glyphRun)) {
        if (layout.tree.node(box->node).text == text) {
            return *box;
        }
    }
    qFatal("no glyph run %s", qPrintable(text));
}

inline const GlyphItem& glyphItem(const FormulaLayout& layout, const QString& text) {
    for (const GlyphItem& glyph : layout.glyphs) {
        if (glyph.text == text) {
            return glyph;
        }
    }
    qFatal("no glyph item %s", qPrintable(text));
}

} // namespace crashspeed::typeset::testing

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
