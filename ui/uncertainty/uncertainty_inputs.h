// The set-up part of the uncertainty section: per numeric input its
// distribution (fixed at the panel's value, uniform, normal, triangular) and
// parameters, and the correlations between normal inputs. It edits an
// UncertaintyModel; the panel's values are read from its FormModel.
#pragma once

#include "models/uncertainty_model.h"
#include "widgets/retranslating.h"

#include <QWidget>

#include <vector>

class QComboBox;
class QGridLayout;
class QLabel;
class QLineEdit;
class QPushButton;
class QToolButton;
class QVBoxLayout;

namespace crashspeed::ui {

// Marks a field of the uncertainty set-up whose entry is not taken (or
// clears the mark), with the reason as its tooltip when marked.
void markSetupField(QWidget* field, bool marked, const QString& reason = {});

class UncertaintyInputs : public Retranslating<QWidget> {
    Q_OBJECT

public:
    UncertaintyInputs(UncertaintyModel& model, const FormModel& panel, QWidget* parent = nullptr);

    // The panel's values changed: the parameters that follow them are redrawn.
    void refresh();
    // The model was changed from outside: rows and correlations show it again
    // (without emitting changed()).
    void reload();

    struct Row {
        int input = -1;
        QLabel* label = nullptr;
        QComboBox* kind = nullptr;
        QLineEdit* fields[3] = {nullptr, nullptr, nullptr};
        // What each field holds ("mean", "sd", "min", …), beside it: a
        // placeholder goes as soon as the field has a value.
        QLabel* captions[3] = {nullptr, nullptr, nullptr};
        QToolButton* reset = nullptr;
    };
    const std::vector<Row>& rows() const { return rows_; }
    const Row* row(std::string_view inputId) const;
    // Adds a correlation row (both inputs are then chosen in its combos).
    void addCorrelation(int first, int second, double r);
    int correlationCount() const { return static_cast<int>(pairs_.size()); }

signals:
    void changed();

private:
    struct PairRow {
        QWidget* box = nullptr;
        QComboBox* first = nullptr;
        QComboBox* second = nullptr;
        QLineEdit* r = nullptr;
    };
    void buildRow(int input);
    void refreshRow(const Row& row);
    void fieldsEdited(const Row& row);
    void pairEdited();
    void removePair(QWidget* box);
    void addPairRow(int first, int second, double r);
    void retranslate() override;
    InputValue panelValue(int input) const;

    UncertaintyModel& model_;
    const FormModel& panel_;
    QGridLayout* grid_;
    std::vector<Row> rows_;
    QLabel* header_[3] = {nullptr, nullptr, nullptr};
    QLabel* corrTitle_;
    QVBoxLayout* pairsLayout_;
    QPushButton* addPair_;
    std::vector<PairRow> pairs_;
    bool loading_ = false;  // reload(): no changed()
};

} // namespace crashspeed::ui
