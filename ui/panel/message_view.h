// The warnings of the current evaluation, the notes of the form and the
// errata of its references that touch it, and the basis of its coefficients.
#pragma once

#include "widgets/cached_label.h"
#include "models/form_model.h"
#include "models/message_texts.h"

#include <QWidget>

class QGridLayout;
class QLabel;

namespace crashspeed::ui {

class MessageView : public QWidget {
    Q_OBJECT

public:
    explicit MessageView(const FormModel& model, QWidget* parent = nullptr);

    // Re-reads the model's evaluation (warnings) and bases.
    void refresh();
    QLabel* warningsLabel() const { return warnings_; }
    // The notes and errata: headings and items, one plain label each.
    QWidget* notes() const { return notes_; }

protected:
    void changeEvent(QEvent* event) override;

private:
    void retranslateNotes();

    const FormModel& model_;
    CachedLabel* warnings_;
    LabelHolder* warningsHolder_ = nullptr;
    QWidget* notes_;
};

} // namespace crashspeed::ui
