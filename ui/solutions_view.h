// Where a form has more than one solution (the two admissible roots of the
// known-flying-distance form, the real roots of the quartic), lists all of
// them and says which one the results use.
#pragma once

#include "cached_label.h"
#include "form_model.h"

#include <QWidget>

class QLabel;

namespace crashspeed::ui {

// True when the form can have several solutions: it has "_alt" outputs or
// its evaluation reports roots among its steps.
bool formHasSolutions(const FormSpec& form);

class SolutionsView : public QWidget {
    Q_OBJECT

public:
    explicit SolutionsView(const FormModel& model, QWidget* parent = nullptr);

    void refresh();
    QLabel* label() const { return label_; }

protected:
    void changeEvent(QEvent* event) override;

private:
    const FormModel& model_;
    CachedLabel* label_;
    LabelHolder* holder_ = nullptr;
};

} // namespace crashspeed::ui
