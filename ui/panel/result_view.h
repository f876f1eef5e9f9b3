// The outputs of a form as spreadsheet rows, one line each (symbol typeset
// in the source's notation, value, unit, name), grouped in the form's
// sections, each with its min–max band.
#pragma once

#include "widgets/retranslating.h"

#include "models/form_model.h"

#include <QWidget>

#include <vector>

class QGridLayout;
class QLabel;

namespace crashspeed::ui {

class BandBar;
class CachedLabel;
class SymbolLabel;

class ResultView : public Retranslating<QWidget> {
    Q_OBJECT

public:
    explicit ResultView(const FormSpec& form, QWidget* parent = nullptr);

    void showEvaluation(const FormModel::Evaluation& evaluation);
    void retranslate() override;

    QLabel* valueLabel(int output) const;
    QLabel* bandLabel(int output) const;
    BandBar* bandBar(int output) const { return rows_[static_cast<std::size_t>(output)].bar; }
    SymbolLabel* symbolLabel(int output) const { return rows_[static_cast<std::size_t>(output)].symbol; }
    QLabel* nameLabel(int output) const { return rows_[static_cast<std::size_t>(output)].name; }
    QLabel* unitLabel(int output) const { return rows_[static_cast<std::size_t>(output)].unit; }

private:
    struct Row {
        SymbolLabel* symbol = nullptr;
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
