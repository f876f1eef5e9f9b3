// One input of a form panel, laid out as one line of a spreadsheet: the
// symbol (typeset, in the source's notation), the value (or its minimum and
// maximum), the unit, the name, the basis (取值依据, one elided line, the
// whole text in its tooltip), then three icon actions in fixed columns:
// range, basis, Annex B table. The row never changes height: a basis set
// changes one line's text. An edit is asked for (editRequested, with the
// state it gives); the row shows the model, whoever set it.
#pragma once

#include "models/form_model.h"

#include <QKeySequence>
#include <QObject>
#include <QPointer>

class QAbstractButton;
class QAction;
class QPoint;
class QButtonGroup;
class QComboBox;
class QGridLayout;
class QLabel;
class QLineEdit;
class QToolButton;
class QWidget;

namespace crashspeed::ui {

enum class ActionIcon;
class ElidedLabel;
class SymbolLabel;

class InputRow : public QObject {
    Q_OBJECT

public:
    // The grid's columns, shared by every row of a sheet.
    enum Column { symbolColumn, editorColumn, unitColumn, nameColumn, basisColumn, rangeColumn, basisActionColumn, annexColumn, columnCount };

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
    // Enables or disables the whole row (an input the form or the current
    // choice does not use).
    void setInputUsed(bool used);

    QLineEdit* valueEdit() const { return value_; }
    QLineEdit* lowEdit() const { return low_; }
    QLineEdit* highEdit() const { return high_; }
    QToolButton* rangeButton() const { return range_; }
    QToolButton* annexButton() const { return annex_; }
    QToolButton* basisButton() const { return basis_; }
    QComboBox* choiceCombo() const { return combo_; }
    QButtonGroup* choiceGroup() const { return group_; }
    QWidget* focusWidget() const;
    SymbolLabel* symbolLabel() const { return symbol_; }
    QLabel* unitLabel() const { return unit_; }
    QLabel* nameLabel() const { return name_; }
    ElidedLabel* basisLabel() const { return basisLabel_; }
    // The row's controls in Tab order, left to right: the field(s) or
    // choices, then range, basis and Annex table.
    QList<QWidget*> tabOrder() const;
    // True when w is one of the row's controls (or inside its editor).
    bool owns(const QWidget* w) const;
    // The keyboard's actions on the focused row (FormPanel's shortcuts):
    // each does what its button does, if the row has it and it is enabled.
    bool toggleRange();
    bool requestBasis();
    bool requestAnnex();
    bool requestLink();  // "Take from Calculation…" (a numeric input of a bound panel)
    // Linked inputs (issue #17). Whether the row offers "Take from
    // Calculation…" (its panel is bound to a calculation of the case).
    void setLinkAvailable(bool available);
    // What a linked row shows of its source ("= v of calculation 1") and
    // why its fields take no typing (their tooltip and description).
    void setLinkSource(const QString& source, const QString& reason);
    QAction* linkAction() const { return linkAction_; }
    QAction* unlinkAction() const { return unlinkAction_; }
    // The menu of the link button and of the fields' context menu.
    void showLinkMenu(const QPoint& globalPos);
    // Their keys (none is taken by a menu: main_window_menus.cpp).
    static QKeySequence rangeShortcut();   // Ctrl+R
    static QKeySequence basisShortcut();   // Ctrl+Shift+B
    static QKeySequence annexShortcut();   // Ctrl+T
    static QKeySequence linkShortcut();    // Ctrl+L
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
    void linkRequested(int index);    // "Take from Calculation…"
    void unlinkRequested(int index);
    void undoRequested();
    void redoRequested();

private:
    void buildNumeric(QWidget* parent);
    void buildChoice(QWidget* parent);
    void onTextEdited();
    void onRangeClicked(bool on);
    void onChoice(int choice);
    void showRangeFields(bool on);
    void buildLinkActions(QWidget* parent);
    void showLinked(const InputState& state);
    QString shownBasisText(const InputState& state) const;
    void updateWidths();
    static void markInvalid(QLineEdit* edit, bool invalid, const QString& message);
    QToolButton* makeAction(QWidget* parent, const QString& objectName, ActionIcon icon);
    // The input described, as rich text for the tooltips and as plain text
    // for the screen readers' accessible descriptions.
    struct Description {
        QString html;
        QString plain;
    };
    Description describe() const;
    void setDescriptions(const Description& tip, const QString& problem);

    const FormModel& model_;
    int index_;
    SymbolLabel* symbol_ = nullptr;
    QWidget* editor_ = nullptr;
    QLineEdit* value_ = nullptr;
    QLineEdit* low_ = nullptr;
    QLineEdit* high_ = nullptr;
    QLabel* dash_ = nullptr;
    QLabel* unit_ = nullptr;
    QLabel* name_ = nullptr;
    ElidedLabel* basisLabel_ = nullptr;
    QToolButton* range_ = nullptr;
    QToolButton* annex_ = nullptr;
    QToolButton* basis_ = nullptr;
    QComboBox* combo_ = nullptr;
    QButtonGroup* group_ = nullptr;
    QAction* linkButtonAction_ = nullptr;  // the icon in the fields
    QAction* linkAction_ = nullptr;
    QAction* unlinkAction_ = nullptr;
    bool linkAvailable_ = false;
    QString linkSource_, linkReason_;
    int session_ = 0;
    QString shownBasis_;  // as retranslate() last showed them
    int shownChoice_ = -1;
};

} // namespace crashspeed::ui
