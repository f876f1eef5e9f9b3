// The formula view (crashspeed_ui): height for width with line breaking,
// the widget's font and palette, the accessible name, the labels and the
// context menu's copies.
#include "widgets/formula_view.h"

#include "typeset_tests/sample_formulas.h"

#include <QAction>
#include <QApplication>
#include <QClipboard>
#include <QImage>
#include <QtTest>

using namespace crashspeed;
using crashspeed::ui::FormulaView;

namespace {

QFont viewFont(qreal points) {
    QFont font(QStringLiteral("DejaVu Sans"));
    font.setPointSizeF(points);
    return font;
}

// The pixels of `image` whose colour is near `color`.
int pixelsLike(const QImage& image, const QColor& color) {
    int count = 0;
    for (int y = 0; y < image.height(); ++y) {
        for (int x = 0; x < image.width(); ++x) {
            const QColor c = image.pixelColor(x, y);
            if (std::abs(c.red() - color.red()) + std::abs(c.green() - color.green()) + std::abs(c.blue() - color.blue()) < 90) {
                ++count;
            }
        }
    }
    return count;
}

} // namespace

class TestFormulaView : public QObject {
    Q_OBJECT

private slots:
    void breaksLinesAtItsWidth();
    void followsFontAndPalette();
    void accessibleNameAndCopies();
    void showsTheLatexOfAFormulaThatDoesNotParse();
};

void TestFormulaView::breaksLinesAtItsWidth() {
    FormulaView view;
    view.setFont(viewFont(10));
    view.setFormulas({{typeset::samples::formulas().at(0), QStringLiteral("(24)")},
                      {typeset::samples::formulas().at(1), QStringLiteral("Table A.1 row 1")}});
    const QSize hint = view.sizeHint();
    QVERIFY(view.hasHeightForWidth());
    QCOMPARE(view.heightForWidth(hint.width()), hint.height());
    const int narrow = view.minimumSizeHint().width();
    QVERIFY(narrow < hint.width());
    QVERIFY(view.heightForWidth(narrow) > hint.height());  // more lines
    QVERIFY(view.heightForWidth(hint.width() * 2) == hint.height());
    view.resize(hint);
    QCOMPARE(view.formulaAt(QPoint(10, 5)), 0);
    QCOMPARE(view.formulaAt(QPoint(10, hint.height() - 5)), 1);
}

void TestFormulaView::followsFontAndPalette() {
    FormulaView view;
    view.setFont(viewFont(10));
    view.setFormula(typeset::samples::formulas().at(3), QStringLiteral("(39)"));
    const QSize small = view.sizeHint();
    view.setFont(viewFont(20));  // the application's zoom changes the font
    const QSize large = view.sizeHint();
    QVERIFY(large.width() > small.width() * 1.8 && large.height() > small.height() * 1.8);

    QPalette palette = view.palette();
    palette.setColor(QPalette::Window, Qt::white);
    palette.setColor(QPalette::WindowText, QColor(200, 0, 0));
    view.setPalette(palette);
    view.setAutoFillBackground(true);
    view.resize(large);
    const QImage image = view.grab().toImage();
    // To look at: CRASHSPEED_FORMULA_VIEW_PNG=/tmp/view.png (never the source tree).
    if (const QString png = qEnvironmentVariable("CRASHSPEED_FORMULA_VIEW_PNG"); !png.isEmpty()) {
        view.setFormulas({{typeset::samples::formulas().at(0), QStringLiteral("(24)")},
                          {typeset::samples::formulas().at(2), QStringLiteral("Table A.1 row 1")},
                          {typeset::samples::formulas().at(5), {}}});
        const int width = view.minimumSizeHint().width() + 40;
        view.resize(width, view.heightForWidth(width));
        view.grab().save(png);
    }
    QVERIFY(pixelsLike(image, QColor(200, 0, 0)) > 200);
    QCOMPARE(pixelsLike(image, Qt::black), 0);
}

void TestFormulaView::accessibleNameAndCopies() {
    FormulaView view;
    view.setFormulas({{QStringLiteral("x_{1} = \\frac{y_{10}}{y_{11}}"), QStringLiteral("(24)")},
                      {QStringLiteral("v = \\sqrt{2gh}"), {}}});
    QCOMPARE(view.accessibleName(), QStringLiteral("x₁ = y₁₀/y₁₁   (24)\nv = √(2gh)"));
    QVERIFY(view.copyLatexAction() && view.copyTextAction());
    QCOMPARE(view.copyLatexAction()->text(), QStringLiteral("Copy as LaTeX"));
    view.copyLatexAction()->trigger();  // the menu not open: every formula
    QCOMPARE(QApplication::clipboard()->text(), QStringLiteral("x_{1} = \\frac{y_{10}}{y_{11}}\nv = \\sqrt{2gh}"));
    view.copyTextAction()->trigger();
    QCOMPARE(QApplication::clipboard()->text(), view.accessibleName());
    QCOMPARE(view.latex(1), QStringLiteral("v = \\sqrt{2gh}"));
    QCOMPARE(view.text(0), QStringLiteral("x₁ = y₁₀/y₁₁   (24)"));
}

void TestFormulaView::showsTheLatexOfAFormulaThatDoesNotParse() {
    FormulaView view;
    view.setFormula(QStringLiteral("\\frac{a}"));
    QCOMPARE(view.accessibleName(), QStringLiteral("\\frac{a}"));
    QVERIFY(view.sizeHint().width() > 20);
    view.resize(view.sizeHint());
    QVERIFY(!view.grab().isNull());
}

QTEST_MAIN(TestFormulaView)
#include "test_formula_view.moc"
