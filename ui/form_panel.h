// The one generic form panel: built from a form descriptor of the registry,
// laid out as the spreadsheet or Table A.1 row its users know (sections of
// rows symbol | value | unit | description), with live results, bands,
// validation, solutions, notes and errata, and the charts as extensions.
#pragma once

#include "form_model.h"

#include <QWidget>

#include <memory>
#include <vector>

class QLabel;
class QSplitter;

namespace crashspeed::ui {

class ChartTabs;
class InputRow;
class MessageView;
class ResultView;
class SolutionsView;

class FormPanel : public QWidget {
    Q_OBJECT

public:
    explicit FormPanel(const FormSpec& form, QWidget* parent = nullptr);
    ~FormPanel() override;

    const FormSpec& form() const { return model_.form(); }
    FormModel& model() { return model_; }
    const FormModel& model() const { return model_; }

    InputRow* row(int input) const { return rows_[static_cast<std::size_t>(input)]; }
    InputRow* row(std::string_view inputId) const;
    ResultView* results() const { return results_; }
    ChartTabs* charts() const { return charts_; }
    SolutionsView* solutions() const { return solutions_; }
    MessageView* messages() const { return messages_; }
    QLabel* status() const { return status_; }
    QSplitter* splitter() const { return splitter_; }

    // Opens the Annex B picker for an input; true when a cell was chosen.
    bool pickFromAnnex(int input);
    void resetInputs();
    QString resultsText() const;

signals:
    // After every evaluation; current says whether results are shown.
    void evaluated(bool current);

protected:
    void changeEvent(QEvent* event) override;
    void showEvent(QShowEvent* event) override;

private:
    QWidget* buildSheet();
    void reevaluate();
    void showStatus();
    void retranslate();

    FormModel model_;
    std::vector<InputRow*> rows_;
    std::vector<std::pair<const char*, QLabel*>> sectionLabels_;
    QLabel* title_ = nullptr;
    QLabel* formula_ = nullptr;
    QLabel* status_ = nullptr;
    ResultView* results_ = nullptr;
    SolutionsView* solutions_ = nullptr;
    MessageView* messages_ = nullptr;
    ChartTabs* charts_ = nullptr;
    QSplitter* splitter_ = nullptr;
    bool sized_ = false;
};

} // namespace crashspeed::ui
