// One input of a form panel, laid out as a spreadsheet row: symbol, value,
// unit, description, then the range toggle, the Annex B action and the
// basis (取值依据). An edit is asked for (editRequested, with the state it
// gives); the row shows the model, whoever set it.
#pragma once

#include "models/form_model.h"

#include <QObject>
#include <QPointer>

class QAbstractButton;
class QButtonGroup;
class QComboBox;
class QGridLayout;
class QLabel;
class QLineEdit;
class QToolButton;
class QWidget;

namespace crashspeed::ui {

class InputRow : public QObject {
    Q_OBJECT

public:
    // Adds the row's widgets to grid at row; parent owns them.
    InputRow(const FormModel& model, int index, QGridLayout* grid, int row, QWidget* parent);

    int index() const { return index_; }
    // Shows the input as the model has it.
    void refreshFromModel();
    // Marks the field valid or invalid, as the model says.
    void updateState();
    void retranslate();
    // The basis as the row shows it ("measured: tape, 3 readings"); empty for none.
    static QString basisText(const InputState& state);

    QLineEdit* valueEdit() const { return value_; }
    QLineEdit* lowEdit() const { return low_; }
    QLineEdit* highEdit() const { return high_; }
    QToolButton* rangeButton() const { return range_; }
    QToolButton* annexButton() const { return annex_; }
    QToolButton* basisButton() const { return basis_; }
    QComboBox* choiceCombo() const { return combo_; }
    QButtonGroup* choiceGroup() const { return group_; }
    QWidget* focusWidget() const;
    // Ctrl+Z / Ctrl+Shift+Z in the fields ask for undoRequested() and
    // redoRequested() (the document's stack) instead of the field's own undo.

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

signals:
    // The user edited the input, which would become `after`. Keystrokes of
    // one typing session (until the field is left or Enter) share `session`.
    void editRequested(int index, const crashspeed::ui::InputState& after, crashspeed::ui::InputEdit kind, int session);
    void annexRequested(int index);
    void basisRequested(int index);
    void undoRequested();
    void redoRequested();

private:
    void buildNumeric(QWidget* parent);
    void buildChoice(QWidget* parent);
    void onTextEdited();
    void onRangeClicked(bool on);
    void onChoice(int choice);
    void showRangeFields(bool on);
    void updateWidths();
    static void markInvalid(QLineEdit* edit, bool invalid, const QString& message);
    QString tooltip() const;

    const FormModel& model_;
    int index_;
    QLabel* symbol_ = nullptr;
    QWidget* editor_ = nullptr;
    QLineEdit* value_ = nullptr;
    QLineEdit* low_ = nullptr;
    QLineEdit* high_ = nullptr;
    QLabel* dash_ = nullptr;
    QLabel* unit_ = nullptr;
    QLabel* name_ = nullptr;
    QToolButton* range_ = nullptr;
    QToolButton* annex_ = nullptr;
    QToolButton* basis_ = nullptr;
    QComboBox* combo_ = nullptr;
    QButtonGroup* group_ = nullptr;
    int session_ = 0;
    QString shownBasis_;  // as retranslate() last showed them
    int shownChoice_ = -1;
};

} // namespace crashspeed::ui
