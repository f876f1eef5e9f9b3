// The one generic form panel: built from a form descriptor of the registry,
// laid out as the spreadsheet or Table A.1 row its users know (sections of
// rows symbol | value | unit | description), with live results, bands,
// validation, solutions, notes and errata, and the charts as extensions.
#pragma once

#include "widgets/retranslating.h"

#include "models/form_model.h"

#include <QPointer>
#include <QWidget>

#include <memory>
#include <vector>

class QLabel;
class QScrollArea;
class QSplitter;
class QToolButton;
class QUndoStack;

namespace crashspeed::ui {

class CachedLabel;
class CaseDocument;
class FormulaView;
class ChartTabs;
class InputRow;
class MessageView;
class PanelTitle;
class ResultView;
class SolutionsView;

class FormPanel : public Retranslating<QWidget> {
    Q_OBJECT

public:
    // A panel of its own (a scratch document nobody saves).
    explicit FormPanel(const FormSpec& form, QWidget* parent = nullptr);
    // The panel of the document's state of form `formId`: its edits are the
    // document's undoable commands, and it shows whatever they set.
    FormPanel(CaseDocument& document, const QString& formId, QWidget* parent = nullptr);
    ~FormPanel() override;

    const FormSpec& form() const { return model_->form(); }
    FormModel& model() { return *model_; }
    const FormModel& model() const { return *model_; }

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
    QScrollArea* sheetScroll() const;
    // The first input of the sheet that takes the focus.
    QWidget* firstInput() const;
    // The row whose control has the keyboard focus, or nullptr.
    InputRow* focusedRow() const;
    // Puts the panel's controls in the window's Tab chain right after
    // `previous` (the navigator), the sheet's first input first.
    void placeInTabChainAfter(QWidget* previous);
    // Ctrl+Tab: from the sheet to the charts, from the charts back.
    void switchSheetAndCharts();

    // "Take from Calculation…": the dialog of the outputs input `input` may
    // take; true when one was chosen and linked (issue #17).
    bool takeFromCalculation(int input);
    // Opens the Annex B picker for an input; true when a cell was chosen.
    bool pickFromAnnex(int input);
    void resetInputs();
    QString resultsText() const;

signals:
    // After every evaluation; current says whether results are shown.
    void evaluated(bool current);
    void addToCaseRequested();

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    QWidget* buildSheet();
    void showInput(int input);  // -1: all
    void showLinkSource(InputRow* row);
    void showEvaluation();
    void showStatus();
    void showFormulas();
    QString formulaKey() const;
    void retranslate() override;
    void init();
    void installShortcuts();
    void chainSheetTabOrder();

    std::unique_ptr<CaseDocument> ownDocument_;  // a panel of its own
    CaseDocument* document_;
    QString formId_;
    FormModel* model_;
    QLabel* caseLabel_ = nullptr;
    QToolButton* addButton_ = nullptr;
    QString caseText_;
    bool bound_ = false;
    std::vector<InputRow*> rows_;
    std::vector<std::pair<const char*, QLabel*>> sectionLabels_;
    PanelTitle* title_ = nullptr;
    QLabel* formulaHeading_ = nullptr;
    FormulaView* formula_ = nullptr;
    QString formulaKey_;  // what the formulas shown were derived for
    CachedLabel* formulaSource_ = nullptr;
    CachedLabel* status_ = nullptr;
    ResultView* results_ = nullptr;
    SolutionsView* solutions_ = nullptr;
    MessageView* messages_ = nullptr;
    ChartTabs* charts_ = nullptr;
    QSplitter* splitter_ = nullptr;
    bool sized_ = false;
    QPointer<QWidget> lastSheetFocus_;  // where Ctrl+Tab from the charts returns
};

} // namespace crashspeed::ui
