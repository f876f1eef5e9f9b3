// The Steps tab: the form's derivation (core/derivation.h) at the panel's
// nominal values, as the rows of the paper's spreadsheets: the choices taken,
// the inputs, then one typeset line a cell, "symbol = formula = the numbers
// put in = value unit", under its name and source. Copy one cell (its
// context menu) or the whole derivation as LaTeX or as text. The rows are
// built again only when the cells change (a choice, another branch); a
// keystroke re-typesets the numbers.
#pragma once

#include "derivation.h"
#include "models/form_model.h"

#include <QWidget>

#include <string>
#include <vector>

class QTimer;
class QToolButton;
class QVBoxLayout;

namespace crashspeed::ui {

class CachedLabel;
class LabelHolder;
class FormulaView;

class DerivationView : public QWidget {
    Q_OBJECT

public:
    explicit DerivationView(const FormModel& model, QWidget* parent = nullptr);

    // Shows the derivation of the model's last evaluation.
    void refresh();

    const Derivation& derivation() const { return derivation_; }
    // The rows shown: one a computed cell, in order.
    const std::vector<FormulaView*>& rows() const { return rows_; }
    QString latex() const;
    QString text() const;
    // While one types, a row's height only grows (FormulaView::
    // setGrowOnlyHeight); a pause in the typing of kSettleMs, or this,
    // fits every row to its formula again.
    void settleRows();
    static constexpr int kSettleMs = 1000;

protected:
    void changeEvent(QEvent* event) override;

private:
    void rebuildRows();
    void retranslate();

    const FormModel& model_;
    Derivation derivation_;
    std::vector<std::string> cellIds_;  // the computed cells the rows show
    // Each row's symbolic formula (Derivation::tex), kept while its cell's
    // expression and the derivation's symbols stay the same (a keystroke).
    std::vector<QString> symbolic_;
    CachedLabel* problem_;
    CachedLabel* choices_;
    CachedLabel* inputs_;
    LabelHolder* inputsHolder_ = nullptr;
    QToolButton* copyLatex_;
    QToolButton* copyText_;
    QVBoxLayout* rowsLayout_;
    std::vector<CachedLabel*> captions_;
    std::vector<FormulaView*> rows_;
    QTimer* settle_;
};

} // namespace crashspeed::ui
