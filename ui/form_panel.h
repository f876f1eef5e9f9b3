// The one generic form panel: built from a form descriptor of the registry,
// laid out as the spreadsheet or Table A.1 row its users know (sections of
// rows symbol | value | unit | description), with live results, bands,
// validation, solutions, notes and errata, and the charts as extensions.
#pragma once

#include "form_model.h"

#include <QWidget>

#include <functional>
#include <memory>
#include <vector>

class QLabel;
class QSplitter;
class QToolButton;
class QUndoStack;

namespace crashspeed::ui {

class CachedLabel;
class ChartTabs;
class InputRow;
class MessageView;
class PanelTitle;
class ResultView;
class SolutionsView;

class FormPanel : public QWidget {
    Q_OBJECT

public:
    explicit FormPanel(const FormSpec& form, QWidget* parent = nullptr);
    // A panel of a model kept elsewhere (the case document's).
    explicit FormPanel(FormModel& model, QWidget* parent = nullptr);
    ~FormPanel() override;

    const FormSpec& form() const { return model_->form(); }
    FormModel& model() { return *model_; }
    const FormModel& model() const { return *model_; }

    // Where the panel's edits go: input edits with the state they replaced,
    // and resets with all the states before. Without them the panel just
    // edits its model (and the fields keep their own undo).
    struct Edits {
        std::function<void(int input, const InputState& before, InputEdit kind, int session)> input;
        std::function<void(const std::vector<InputState>& before)> reset;
        std::function<void(int input, const InputState& after)> basis;  // the basis dialog's result
    };
    void setEdits(Edits edits, QUndoStack* stack);
    // Re-reads input i (-1: all) from the model and re-evaluates.
    void refreshFromModel(int input = -1);
    // The line above the sheet saying which calculation of the case the
    // panel edits (empty: none), with the "Add to Case" button.
    void setCaseBinding(const QString& text, bool bound);
    QLabel* caseLabel() const { return caseLabel_; }
    QToolButton* addToCaseButton() const { return addButton_; }
    // Opens the basis dialog of an input; true when a basis was chosen.
    bool editBasis(int input);

    InputRow* row(int input) const { return rows_[static_cast<std::size_t>(input)]; }
    InputRow* row(std::string_view inputId) const;
    ResultView* results() const { return results_; }
    ChartTabs* charts() const { return charts_; }
    SolutionsView* solutions() const { return solutions_; }
    MessageView* messages() const { return messages_; }
    QLabel* status() const;
    QSplitter* splitter() const { return splitter_; }

    // Opens the Annex B picker for an input; true when a cell was chosen.
    bool pickFromAnnex(int input);
    void resetInputs();
    QString resultsText() const;

signals:
    // After every evaluation; current says whether results are shown.
    void evaluated(bool current);
    void addToCaseRequested();

protected:
    void changeEvent(QEvent* event) override;
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    QWidget* buildSheet();
    void reevaluate();
    void showStatus();
    void retranslate();
    void init();
    void recordInput(int input, const InputState& before, InputEdit kind, int session);

    std::unique_ptr<FormModel> ownModel_;
    FormModel* model_;
    Edits edits_;
    QUndoStack* stack_ = nullptr;
    QLabel* caseLabel_ = nullptr;
    QToolButton* addButton_ = nullptr;
    QString caseText_;
    bool bound_ = false;
    std::vector<InputRow*> rows_;
    std::vector<std::pair<const char*, QLabel*>> sectionLabels_;
    PanelTitle* title_ = nullptr;
    QLabel* formulaHeading_ = nullptr;
    CachedLabel* formula_ = nullptr;
    CachedLabel* formulaSource_ = nullptr;
    CachedLabel* status_ = nullptr;
    ResultView* results_ = nullptr;
    SolutionsView* solutions_ = nullptr;
    MessageView* messages_ = nullptr;
    ChartTabs* charts_ = nullptr;
    QSplitter* splitter_ = nullptr;
    bool sized_ = false;
};

} // namespace crashspeed::ui
