// The outputs of a form as spreadsheet rows (symbol, value, unit,
// description), grouped in the form's sections, each with its min–max band.
#pragma once

#include "models/form_model.h"

#include <QWidget>

#include <vector>

class QGridLayout;
class QLabel;

namespace crashspeed::ui {

class BandBar;
class CachedLabel;

class ResultView : public QWidget {
    Q_OBJECT

public:
    explicit ResultView(const FormSpec& form, QWidget* parent = nullptr);

    void showEvaluation(const FormModel::Evaluation& evaluation);
    void retranslate();

    QLabel* valueLabel(int output) const;
    QLabel* bandLabel(int output) const;
    BandBar* bandBar(int output) const { return rows_[static_cast<std::size_t>(output)].bar; }

protected:
    void changeEvent(QEvent* event) override;

private:
    struct Row {
        QLabel* symbol = nullptr;
        CachedLabel* value = nullptr;
        QLabel* unit = nullptr;
        QLabel* name = nullptr;
        CachedLabel* band = nullptr;
        BandBar* bar = nullptr;
    };
    struct Section {
        const char* title;
        QLabel* label;
    };
    const FormSpec& form_;
    std::vector<Row> rows_;
    std::vector<Section> sections_;
    QLabel* bandHeader_ = nullptr;
    FormModel::Evaluation last_;
};

} // namespace crashspeed::ui
