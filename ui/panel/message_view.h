// The warnings of the current evaluation, the notes of the form and the
// errata of its references that touch it, and the basis of its coefficients.
#pragma once

#include "widgets/cached_label.h"
#include "models/form_model.h"
#include "models/message_texts.h"

#include <QWidget>

#include <utility>
#include <vector>

class QGridLayout;
class QLabel;

namespace crashspeed::ui {

class MessageView : public QWidget {
    Q_OBJECT

public:
    explicit MessageView(const FormModel& model, QWidget* parent = nullptr);

    // Re-reads the model's evaluation (warnings) and bases.
    void refresh();
    // The warnings and the basis of the coefficients: headings and items,
    // one plain label each.
    QWidget* warnings() const { return warnings_; }
    // The notes and errata: headings and items, one plain label each.
    QWidget* notes() const { return notes_; }

protected:
    void changeEvent(QEvent* event) override;

private:
    void retranslateNotes();

    const FormModel& model_;
    QWidget* warnings_;
    std::vector<CachedLabel*> warningItems_;  // in the lists' order
    std::vector<std::pair<QString, qsizetype>> shown_;  // each list's heading and number of items
    QWidget* notes_;
};

} // namespace crashspeed::ui
