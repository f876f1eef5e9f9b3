// Where a form has more than one solution (the two admissible roots of the
// known-flying-distance form, the real roots of the quartic), lists all of
// them and says which one the results use.
//
// A grid of plain labels, not one rich-text label: a rich-text QLabel lays
// its document out three times when it paints a new text, which was two
// fifths of a keystroke's repaint in the panels with solutions. The number
// cells keep their size (grow-only), so a new value repaints its cell only.
#pragma once

#include "form_model.h"

#include <QWidget>

#include <vector>

class QGridLayout;
class QLabel;

namespace crashspeed::ui {

class CachedLabel;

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
    // A root of the calculation: "tanθ =", its value, its status.
    struct RootRow {
        QLabel* symbol;
        CachedLabel* value;
        CachedLabel* status;
    };
    // A result and the other root's: "θ", used value, other value, unit.
    struct PairRow {
        QLabel* symbol;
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
    CachedLabel* note_;  // no value, no admissible solution
    std::vector<RootRow> rootRows_;
    std::vector<std::pair<int, int>> pairOutputs_;  // (result, its "_alt") output indices
    std::vector<PairRow> pairRows_;
};

} // namespace crashspeed::ui
