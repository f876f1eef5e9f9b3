// One or more formulas, each typeset from the LaTeX the core writes
// (typeset/formula_layout.h) with an optional label on the right, such as
// "(24)" or "Table A.1 row 1". The formulas break into lines at the widget's
// width (height for width), follow its font (the application's zoom) and
// its palette's text colour. The accessible name is the formulas as plain
// text; the context menu copies a formula (the one under the mouse, else
// all) as LaTeX or as text. A formula that does not parse shows its LaTeX.
#pragma once

#include <QColor>
#include <QList>
#include <QStringList>
#include <QPixmap>
#include <QWidget>

#include <memory>
#include <optional>
#include <utility>
#include <vector>

class QAction;
class QPainter;

namespace crashspeed::typeset {
struct FormulaLayout;
}

namespace crashspeed::ui {

class FormulaView : public QWidget {
    Q_OBJECT

public:
    struct Formula {
        QString tex;
        QString label;  // right-aligned beside the formula; may be empty
    };

    explicit FormulaView(QWidget* parent = nullptr);

    void setFormulas(const QList<Formula>& formulas);
    void setFormula(const QString& tex, const QString& label = {});
    // The formulas last set (those still pending typesetting too).
    const QList<Formula>& formulas() const { return pending_ ? *pending_ : formulas_; }

    // Formula `index` (-1: all, one a line) as LaTeX, or as plain text with
    // its label: what the context menu copies.
    QString latex(int index = -1) const;
    QString text(int index = -1) const;
    // The formula at `position` in the widget, or -1.
    int formulaAt(const QPoint& position) const;
    // "Copy as LaTeX" and "Copy as text": they copy the formula the context
    // menu was opened on (all when it was opened elsewhere or not at all).
    QAction* copyLatexAction() const { return copyLatex_; }
    QAction* copyTextAction() const { return copyText_; }

    // Heights that only grow while one types (the rows of a derivation): a
    // number a digit longer that breaks a formula onto another line keeps
    // that line when the digit goes again, so that the rows below neither
    // jump nor are laid out and painted again at every keystroke.
    // settleHeight() fits the height to the formulas again.
    void setGrowOnlyHeight(bool on);
    void settleHeight();

    bool hasHeightForWidth() const override { return true; }
    int heightForWidth(int width) const override;
    QSize sizeHint() const override;
    QSize minimumSizeHint() const override;

protected:
    void paintEvent(QPaintEvent* event) override;
    void changeEvent(QEvent* event) override;
    void contextMenuEvent(QContextMenuEvent* event) override;

private:
    // A formula laid out for a width of the contents: its layout (nullptr
    // when it does not parse) and where it and its label stand.
    struct Placed {
        std::shared_ptr<const typeset::FormulaLayout> layout;
        QRectF rect;        // the formula, in widget coordinates
        qreal labelBaseline = 0;
    };
    const std::vector<Placed>& arrange(int width) const;
    std::vector<Placed> arrangeFor(int width) const;
    qreal labelColumn() const;  // the labels' width and the gap before them, 0 without labels
    QMarginsF frame() const;
    qreal spacing() const;
    QSizeF formulaSize(const Placed& placed, const Formula& formula) const;
    std::shared_ptr<const typeset::FormulaLayout> layoutOf(const Formula& formula, qreal maxWidth) const;
    QString plainTextOf(int index) const;
    void retranslate();
    void paintFormulas(QPainter& painter) const;
    void apply(QList<Formula> formulas);

    QList<Formula> formulas_;
    std::optional<QList<Formula>> pending_;  // set while out of sight (setFormulas)
    QAction* copyLatex_;
    QAction* copyText_;
    int menuFormula_ = -1;
    void forgetArrangements() const { arranged_.clear(); }
    bool isArrangedFor(int width) const;

    QPixmap cache_;  // the formulas as last painted, at the widget's size
    bool cacheValid_ = false;
    // What the cache shows: the arrangement and labels painted into it
    // (empty: nothing to compare with, as after a font or palette change).
    // New formulas repaint only the part of the cache right of the leftmost
    // change (a keystroke changes the numbers, not the symbols before them).
    struct Painted {
        std::vector<Placed> placed;
        QStringList labels;
        QColor color;
    };
    std::optional<Painted> painted_;
    Painted toPaint() const;
    std::optional<int> unchangedUpTo(const Painted& now) const;
    void paintCache();
    // The formulas arranged for the last few widths asked: a layout pass asks
    // the height for several widths (a scroll area with and without its
    // scroll bar, the size hint's, the widget's), again and again.
    struct Arrangement {
        int width = -1;
        std::vector<Placed> placed;
    };
    mutable std::vector<Arrangement> arranged_;  // the most recent last
    bool growOnly_ = false;
    // The greatest height given for each of the last few widths (growOnly_).
    mutable std::vector<std::pair<int, int>> heightFloors_;
    int fittedHeight(int width) const;
};

} // namespace crashspeed::ui
