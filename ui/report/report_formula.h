// The report's formulas: LaTeX (casefile/derivation_text.h) typeset by
// crashspeed_typeset. In the body's HTML a formula is an <img> named
// report://formula/N (N: its index in the builder's list); before the PDF is
// laid out each becomes a text object that the typesetter paints as text and
// filled paths (vector in the PDF); the .odt gets each as a picture instead,
// since an OpenDocument file carries no QPainter drawing.
#pragma once

#include <QFont>
#include <QObject>
#include <QSizeF>
#include <QString>
#include <QStringList>
#include <QTextFormat>
#include <QTextObjectInterface>

class QTextDocument;

namespace crashspeed::report {

inline constexpr int kFormulaObject = QTextFormat::UserObject + 1;
inline constexpr int kFormulaTexProperty = QTextFormat::UserProperty + 1;

// The <img> of formula N, and the index named by such an image (-1: none).
QString formulaImageName(qsizetype index);
qsizetype formulaIndex(const QString& imageName);

// The formulas' font: a serif with italic and Greek (math italic), 10 pt.
QFont formulaFont();

class FormulaObjectHandler : public QObject, public QTextObjectInterface {
    Q_OBJECT
    Q_INTERFACES(QTextObjectInterface)

public:
    // `maxWidth`: the body's width on the document's paint device, where
    // a long formula breaks (typeset line_breaking.cpp).
    explicit FormulaObjectHandler(double maxWidth) : maxWidth_(maxWidth) {}

    QSizeF intrinsicSize(QTextDocument* doc, int posInDocument, const QTextFormat& format) override;
    void drawObject(QPainter* painter, const QRectF& rect, QTextDocument* doc, int posInDocument,
                    const QTextFormat& format) override;

private:
    double maxWidth_;
};

// Turns every formula image of `doc` into a formula object holding its
// LaTeX (formulas[N]), for FormulaObjectHandler.
void embedFormulas(QTextDocument& doc, const QStringList& formulas);

// For the .odt: every formula image of `doc` becomes a picture resource,
// rendered at `dpi` and sized in the document's 96-dpi units, broken at
// `maxWidth` of those units.
void formulaPictures(QTextDocument& doc, const QStringList& formulas, double maxWidth, double dpi = 300);

} // namespace crashspeed::report
