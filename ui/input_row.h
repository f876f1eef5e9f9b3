// One input of a form panel, laid out as a spreadsheet row: symbol, value,
// unit, description, then the range toggle and the Annex B action.
#pragma once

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

class FormModel;

class InputRow : public QObject {
    Q_OBJECT

public:
    // Adds the row's widgets to grid at row; parent owns them.
    InputRow(FormModel& model, int index, QGridLayout* grid, int row, QWidget* parent);

    int index() const { return index_; }
    // Re-reads texts and choices from the model (after a reset or an Annex B pick).
    void refreshFromModel();
    // Marks the field valid or invalid, as the model says.
    void updateState();
    void retranslate();

    QLineEdit* valueEdit() const { return value_; }
    QLineEdit* lowEdit() const { return low_; }
    QLineEdit* highEdit() const { return high_; }
    QToolButton* rangeButton() const { return range_; }
    QToolButton* annexButton() const { return annex_; }
    QComboBox* choiceCombo() const { return combo_; }
    QButtonGroup* choiceGroup() const { return group_; }
    QWidget* focusWidget() const;

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

signals:
    void changed(int index);
    void annexRequested(int index);

private:
    void buildNumeric(QWidget* parent);
    void buildChoice(QWidget* parent);
    void onTextEdited();
    void onRangeToggled(bool on);
    void onChoice(int choice);
    void showRangeFields(bool on);
    void updateWidths();
    static void markInvalid(QLineEdit* edit, bool invalid, const QString& message);
    QString tooltip() const;

    FormModel& model_;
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
    QComboBox* combo_ = nullptr;
    QButtonGroup* group_ = nullptr;
    bool filled_ = false;  // the fields have their first text
    bool refreshing_ = false;
};

} // namespace crashspeed::ui
