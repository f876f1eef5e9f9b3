// Where a form solves an equation with several roots (the quadratic (39) of
// the known-flying-distance form, the quartic (45) and eq. (43) of its Searle
// form), lists every root with its status in words: used by the results,
// another physical root, or no solution and why (extraneous, negative,
// outside the geometry: ERRATA.md B17).
//
// A grid of plain labels, not one rich-text label: a rich-text QLabel lays
// its document out three times when it paints a new text, which was two
// fifths of a keystroke's repaint in the panels with solutions. The number
// cells keep their size (grow-only), so a new value repaints its cell only.
#pragma once

#include "models/form_model.h"

#include <QWidget>

#include <vector>

class QGridLayout;
class QLabel;

namespace crashspeed::ui {

class CachedLabel;
class LabelHolder;
class SymbolLabel;

// True when the form can have several solutions: it has "_alt" outputs or
// its evaluation reports roots among its steps.
bool formHasSolutions(const FormSpec& form);

class SolutionsView : public QWidget {
    Q_OBJECT

public:
    explicit SolutionsView(const FormModel& model, QWidget* parent = nullptr);

    void refresh();
    // What the view shows, as lines of text (cells separated by tabs).
    QString text() const;

protected:
    void changeEvent(QEvent* event) override;

private:
    // A root of the calculation: "tanθ =", its value, the equation it
    // solves, its status.
    struct RootRow {
        QLabel* symbol;
        CachedLabel* value;
        CachedLabel* equation;
        CachedLabel* status;
        // The status's cell: a status naming a number (an extraneous root's
        // v_x+) is new at every keystroke, and the holder keeps it from
        // laying the whole sheet out again while its size stays the same.
        LabelHolder* statusCell;
    };
    // A result and the other root's: "θ", used value, other value, unit;
    // the symbol typeset as the sheet's (v_P0, v_C0).
    struct PairRow {
        SymbolLabel* symbol;
        CachedLabel* used;
        CachedLabel* other;
        QLabel* unit;
    };
    RootRow& rootRow(int k);
    void setPairs();

    const FormModel& model_;
    QLabel* title_;
    QGridLayout* roots_;
    QGridLayout* pairs_;
    QLabel* usedHeader_;
    QLabel* otherHeader_;
    CachedLabel* note_;  // no value, no physical solution
    std::vector<RootRow> rootRows_;
    std::vector<std::pair<int, int>> pairOutputs_;  // (result, its "_alt") output indices
    std::vector<PairRow> pairRows_;
};

} // namespace crashspeed::ui
