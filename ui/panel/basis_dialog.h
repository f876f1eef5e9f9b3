// The basis (取值依据) of one input: none, a text, measured with a note, or
// the GB/T 33195 Annex B cell it was taken from (set by the picker).
#pragma once

#include "widgets/retranslating.h"

#include "models/form_model.h"

#include <QDialog>

class QButtonGroup;
class QDialogButtonBox;
class QLabel;
class QPlainTextEdit;
class QRadioButton;

namespace crashspeed::ui {

class BasisDialog : public Retranslating<QDialog> {
    Q_OBJECT

public:
    enum class Kind { none, text, measured, annex };

    BasisDialog(const FormModel& model, int input, QWidget* parent = nullptr);

    // The input with the chosen basis (its value unchanged).
    InputState result() const;
    Kind kind() const;
    void setKind(Kind kind);
    void setNote(const QString& note);
    QPlainTextEdit* noteEdit() const { return note_; }

private:
    void retranslate() override;
    void updateEnabled();

    const FormModel& model_;
    int input_;
    InputState state_;
    QLabel* intro_;
    QButtonGroup* group_;
    QRadioButton* none_;
    QRadioButton* text_;
    QRadioButton* measured_;
    QRadioButton* annex_;
    QLabel* noteLabel_;
    QPlainTextEdit* note_;
    QDialogButtonBox* buttons_;
};

} // namespace crashspeed::ui
