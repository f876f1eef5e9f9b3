#include "panel/form_panel.h"

#include "casefile/derivation_text.h"
#include "derivation.h"
#include "typeset/plain_text.h"
#include "widgets/formula_view.h"

#include "widgets/action_icons.h"
#include "widgets/focus_ring.h"
#include "annex/annex_picker.h"
#include "panel/basis_dialog.h"
#include "models/case_document.h"
#include "widgets/cached_label.h"
#include "panel/chart_tabs.h"
#include "models/core_text.h"
#include "panel/input_row.h"
#include "panel/link_dialog.h"
#include "models/case_links.h"
#include "panel/message_view.h"
#include "widgets/panel_title.h"
#include "panel/result_view.h"
#include "models/results_text.h"
#include "panel/solutions_view.h"

#include <QApplication>
#include <QEvent>
#include <QFrame>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QScrollArea>
#include <QScrollBar>
#include <QShortcut>
#include <QSplitter>
#include <QToolButton>
#include <QUndoStack>
#include <QVBoxLayout>

#include <algorithm>
#include <cstring>

namespace crashspeed::ui {
namespace {

// The spreadsheets put their CONSTANTS first; otherwise sections keep the
// order in which the descriptor lists their inputs.
std::vector<const char*> inputSections(const FormSpec& form) {
    std::vector<const char*> sections;
    auto known = [&](const char* s) {
        return std::any_of(sections.begin(), sections.end(), [s](const char* t) { return std::strcmp(s, t) == 0; });
    };
    for (const auto& in : form.inputs) {
        if (std::strcmp(in.section, "CONSTANTS") == 0 && !known(in.section)) {
            sections.push_back(in.section);
        }
    }
    for (const auto& in : form.inputs) {
        if (!known(in.section)) {
            sections.push_back(in.section);
        }
    }
    return sections;
}

// The sheet's scroll area never takes less width than the sheet's minimum
// (every unit and name whole, the icon actions in view): the charts beside
// it give way instead, and no horizontal scroll bar appears.
class SheetScroll : public QScrollArea {
public:
    using QScrollArea::QScrollArea;

    QSize minimumSizeHint() const override {
        told_ = minimum();
        return told_;
    }

protected:
    bool eventFilter(QObject* watched, QEvent* event) override {
        // A font or a language changed the sheet's minimum: the layouts above
        // learn it. Only then: a keystroke lays the sheet out again (a result
        // a digit longer), and telling the window each time laid out the
        // splitters and the navigator at every keystroke.
        if (watched == widget() && event->type() == QEvent::LayoutRequest && minimum() != told_) {
            updateGeometry();
        }
        return QScrollArea::eventFilter(watched, event);
    }

private:
    QSize minimum() const {
        QSize size = QScrollArea::minimumSizeHint();
        if (widget() != nullptr) {
            size.setWidth(widget()->minimumSizeHint().width() + verticalScrollBar()->sizeHint().width() +
                          2 * frameWidth());
        }
        return size;
    }

    mutable QSize told_;  // the minimum the layouts above last asked for
};

// The first control inside `area` that takes the keyboard focus by Tab.
QWidget* firstFocusableIn(QWidget* area) {
    for (QWidget* w = area->nextInFocusChain(); w != nullptr && w != area; w = w->nextInFocusChain()) {
        if (area->isAncestorOf(w) && (w->focusPolicy() & Qt::TabFocus) != 0 && w->isVisibleTo(area) && w->isEnabled()) {
            return w;
        }
    }
    return nullptr;
}

QFrame* rule(QWidget* parent) {
    auto* line = new QFrame(parent);
    line->setFrameShape(QFrame::HLine);
    line->setFrameShadow(QFrame::Sunken);
    return line;
}

} // namespace

FormPanel::FormPanel(const FormSpec& form, QWidget* parent)
    : Retranslating(parent), ownDocument_(std::make_unique<CaseDocument>()), document_(ownDocument_.get()),
      formId_(QString::fromStdString(form.id)), model_(&document_->panel(formId_)->model) {
    init();
}

FormPanel::FormPanel(CaseDocument& document, const QString& formId, QWidget* parent)
    : Retranslating(parent), document_(&document), formId_(formId), model_(&document_->panel(formId_)->model) {
    init();
}

void FormPanel::init() {
    const FormSpec& form = model_->form();
    setObjectName(QStringLiteral("panel-") + QString::fromStdString(form.id));
    title_ = new PanelTitle(1.2, this);
    // The formula in a box: "Formula:" in bold, the formula (selectable),
    // and its source in italics below it.
    auto* formulaBox = new QFrame(this);
    formulaBox->setObjectName(QStringLiteral("formula-box"));
    formulaBox->setFrameShape(QFrame::StyledPanel);
    formulaHeading_ = new QLabel(formulaBox);
    formulaHeading_->setTextFormat(Qt::PlainText);
    setBold(formulaHeading_, true);
    // The formulas typeset from the derivation (the same trees the tests
    // prove equal to the core's evaluate), with their equation numbers.
    formula_ = new FormulaView(formulaBox);
    formula_->setObjectName(QStringLiteral("formula"));
    formulaSource_ = new CachedLabel(formulaBox);
    formulaSource_->setObjectName(QStringLiteral("formula-source"));
    setItalic(formulaSource_, true);
    formulaSource_->setTextFormat(Qt::PlainText);
    formulaSource_->setWordWrap(true);
    formulaSource_->setSelectableOnHover();
    auto* formulaGrid = new QGridLayout(formulaBox);
    formulaGrid->setContentsMargins(6, 6, 6, 6);
    formulaGrid->setHorizontalSpacing(4);
    formulaGrid->setVerticalSpacing(0);
    formulaGrid->addWidget(formulaHeading_, 0, 0, Qt::AlignTop);
    formulaGrid->addWidget(formula_, 0, 1);
    formulaGrid->addWidget(formulaSource_, 1, 0, 1, 2);
    formulaGrid->setColumnStretch(1, 1);

    auto* scroll = new SheetScroll(this);
    scroll->setObjectName(QStringLiteral("sheet-scroll"));
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setFocusPolicy(Qt::NoFocus);  // Tab goes through the fields, which the area scrolls into view
    scroll->setWidget(buildSheet());
    chainSheetTabOrder();  // once the sheet is in the panel (reparenting rebuilt its focus chain)

    charts_ = new ChartTabs(*document_, formId_, this);
    splitter_ = new QSplitter(Qt::Horizontal, this);
    splitter_->addWidget(scroll);
    // The charts take what the sheet leaves; below their own minimum they
    // scroll rather than squeeze the sheet or widen the window.
    auto* chartsScroll = new QScrollArea(this);
    chartsScroll->setObjectName(QStringLiteral("charts-scroll"));
    chartsScroll->setWidgetResizable(true);
    chartsScroll->setFrameShape(QFrame::NoFrame);
    chartsScroll->setFocusPolicy(Qt::NoFocus);
    chartsScroll->setWidget(charts_);
    chartsScroll->setMinimumWidth(fontMetrics().horizontalAdvance(QLatin1Char('x')) * 30);
    splitter_->addWidget(chartsScroll);
    splitter_->setStretchFactor(0, 3);
    splitter_->setStretchFactor(1, 2);
    splitter_->setChildrenCollapsible(false);
    splitter_->installEventFilter(this);
    installShortcuts();

    caseLabel_ = new CachedLabel(this);
    caseLabel_->setObjectName(QStringLiteral("case-binding"));
    caseLabel_->setTextFormat(Qt::PlainText);
    caseLabel_->setWordWrap(true);
    addButton_ = new QToolButton(this);
    addButton_->setObjectName(QStringLiteral("add-to-case"));
    addButton_->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    addButton_->setIcon(actionIcon(ActionIcon::addToCase));
    connect(addButton_, &QToolButton::clicked, this, &FormPanel::addToCaseRequested);
    caseLabel_->hide();  // shown once the panel belongs to a case document
    addButton_->hide();
    auto* caseLine = new QHBoxLayout;
    caseLine->setContentsMargins(0, 0, 0, 0);
    caseLine->addWidget(caseLabel_, 1);
    caseLine->addWidget(addButton_);

    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(8, 6, 8, 6);
    layout->addWidget(title_);
    layout->addLayout(caseLine);
    layout->addWidget(formulaBox);
    layout->addWidget(splitter_, 1);
    retranslate();
    showEvaluation();
    // The panel follows its model, whoever changed it (an edit, undo, redo,
    // opening a calculation).
    connect(model_, &FormModel::inputChanged, this, &FormPanel::showInput);
    connect(model_, &FormModel::evaluated, this, &FormPanel::showEvaluation);
}

FormPanel::~FormPanel() = default;

QWidget* FormPanel::buildSheet() {
    auto* sheet = new QWidget;
    sheet->setObjectName(QStringLiteral("sheet"));
    auto* layout = new QVBoxLayout(sheet);
    layout->setContentsMargins(0, 0, 6, 0);
    auto* inputs = new QWidget(sheet);
    auto* grid = new QGridLayout(inputs);
    grid->setContentsMargins(0, 0, 0, 0);
    grid->setHorizontalSpacing(6);
    grid->setVerticalSpacing(3);
    // The basis takes what the names leave; the icon actions stand close.
    grid->setColumnStretch(InputRow::basisColumn, 1);
    for (int c : {InputRow::rangeColumn, InputRow::basisActionColumn, InputRow::annexColumn}) {
        grid->setColumnMinimumWidth(c, 0);
    }
    const FormSpec& form = model_->form();
    rows_.assign(form.inputs.size(), nullptr);
    int line = 0;
    for (const char* section : inputSections(form)) {
        auto* heading = new QLabel(inputs);
        heading->setObjectName(QStringLiteral("section"));
        heading->setTextFormat(Qt::PlainText);
        setBold(heading, true);
        grid->addWidget(heading, line++, 0, 1, InputRow::columnCount);
        sectionLabels_.emplace_back(section, heading);
        for (std::size_t i = 0; i < form.inputs.size(); ++i) {
            if (std::strcmp(form.inputs[i].section, section) != 0) {
                continue;
            }
            auto* row = new InputRow(*model_, static_cast<int>(i), grid, line++, inputs);
            rows_[i] = row;
            connect(row, &InputRow::editRequested, this,
                    [this](int input, const InputState& after, InputEdit kind, int session) {
                        document_->editInput(formId_, input, after, kind, session);
                    });
            connect(row, &InputRow::annexRequested, this, [this](int input) { pickFromAnnex(input); });
            connect(row, &InputRow::basisRequested, this, [this](int input) { editBasis(input); });
            connect(row, &InputRow::linkRequested, this, [this](int input) { takeFromCalculation(input); });
            connect(row, &InputRow::unlinkRequested, this,
                    [this](int input) { document_->unlinkInput(formId_, input); });
            connect(row, &InputRow::undoRequested, document_->undoStack(), &QUndoStack::undo);
            connect(row, &InputRow::redoRequested, document_->undoStack(), &QUndoStack::redo);
        }
    }
    new FocusRing(inputs);
    layout->addWidget(inputs);
    layout->addWidget(rule(sheet));
    status_ = new CachedLabel(sheet);
    status_->setObjectName(QStringLiteral("status"));
    status_->setWordWrap(true);
    status_->setTextFormat(Qt::PlainText);
    status_->setMargin(4);
    layout->addWidget(status_);
    results_ = new ResultView(form, sheet);
    layout->addWidget(results_);
    if (formHasSolutions(form)) {
        layout->addWidget(rule(sheet));
        solutions_ = new SolutionsView(*model_, sheet);
        layout->addWidget(solutions_);
    }
    layout->addWidget(rule(sheet));
    messages_ = new MessageView(*model_, sheet);
    layout->addWidget(messages_);
    layout->addStretch(1);
    return sheet;
}

// Tab order follows the sheet, row by row, left to right.
void FormPanel::chainSheetTabOrder() {
    const FormSpec& form = model_->form();
    QWidget* previous = nullptr;
    for (const char* section : inputSections(form)) {
        for (std::size_t i = 0; i < form.inputs.size(); ++i) {
            if (std::strcmp(form.inputs[i].section, section) != 0) {
                continue;
            }
            for (QWidget* w : rows_[i]->tabOrder()) {
                if (previous != nullptr) {
                    QWidget::setTabOrder(previous, w);
                }
                previous = w;
            }
        }
    }
}

QLabel* FormPanel::status() const { return status_; }

QScrollArea* FormPanel::sheetScroll() const { return findChild<QScrollArea*>(QStringLiteral("sheet-scroll")); }

QWidget* FormPanel::firstInput() const {
    for (const char* section : inputSections(model_->form())) {
        for (InputRow* row : rows_) {
            if (std::strcmp(model_->spec(row->index()).section, section) != 0) {
                continue;
            }
            if (QWidget* w = row->focusWidget(); w != nullptr && w->isEnabled()) {
                return w;
            }
        }
    }
    return nullptr;
}

InputRow* FormPanel::focusedRow() const {
    const QWidget* focused = QApplication::focusWidget();
    for (InputRow* row : rows_) {
        if (row->owns(focused)) {
            return row;
        }
    }
    return nullptr;
}

// The keys of the focused row's actions, and Ctrl+Tab between the sheet
// and the charts; active while the focus is in this panel.
void FormPanel::installShortcuts() {
    auto add = [this](const QKeySequence& keys, auto slot) {
        auto* shortcut = new QShortcut(keys, this);
        shortcut->setContext(Qt::WidgetWithChildrenShortcut);
        connect(shortcut, &QShortcut::activated, this, slot);
    };
    add(InputRow::rangeShortcut(), [this] {
        if (InputRow* row = focusedRow()) {
            row->toggleRange();
        }
    });
    add(InputRow::basisShortcut(), [this] {
        if (InputRow* row = focusedRow()) {
            row->requestBasis();
        }
    });
    add(InputRow::annexShortcut(), [this] {
        if (InputRow* row = focusedRow()) {
            row->requestAnnex();
        }
    });
    add(InputRow::linkShortcut(), [this] {
        if (InputRow* row = focusedRow()) {
            row->requestLink();
        }
    });
    for (const QKeySequence& keys : {QKeySequence(Qt::CTRL | Qt::Key_Tab), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Backtab)}) {
        add(keys, [this] { switchSheetAndCharts(); });
    }
}

void FormPanel::switchSheetAndCharts() {
    QWidget* focused = QApplication::focusWidget();
    if (focused != nullptr && charts_->isAncestorOf(focused)) {
        // Back to the field the sheet had, else its first input.
        QWidget* back = firstInput();
        if (QWidget* saved = lastSheetFocus_.data(); saved != nullptr && saved->isVisible()) {
            back = saved;
        }
        if (back != nullptr) {
            back->setFocus(Qt::TabFocusReason);
        }
        return;
    }
    if (focused != nullptr && isAncestorOf(focused)) {
        lastSheetFocus_ = focused;
    }
    if (QWidget* target = firstFocusableIn(charts_)) {
        target->setFocus(Qt::TabFocusReason);
    }
}

void FormPanel::placeInTabChainAfter(QWidget* previous) {
    // The panel's controls in their order, moved as one block behind
    // `previous`: Tab from the navigator reaches the first input next.
    QList<QWidget*> own;
    for (QWidget* w = nextInFocusChain(); w != nullptr && w != this; w = w->nextInFocusChain()) {
        if (isAncestorOf(w) && (w->focusPolicy() & Qt::TabFocus) != 0) {
            own << w;
        }
    }
    if (QWidget* first = firstInput(); first != nullptr && own.removeOne(first)) {
        own.prepend(first);  // the sheet's first input comes first
    }
    for (QWidget* w : own) {
        QWidget::setTabOrder(previous, w);
        previous = w;
    }
}

InputRow* FormPanel::row(std::string_view inputId) const {
    const int i = model_->form().inputIndex(inputId);
    return i < 0 ? nullptr : rows_[static_cast<std::size_t>(i)];
}

void FormPanel::showInput(int input) {
    if (input >= 0 && input < static_cast<int>(rows_.size())) {
        showLinkSource(rows_[static_cast<std::size_t>(input)]);
        rows_[static_cast<std::size_t>(input)]->refreshFromModel();
    } else {
        for (InputRow* row : rows_) {
            showLinkSource(row);
            row->refreshFromModel();
        }
    }
}

// A linked row names its source in the case ("= v of calculation 1").
void FormPanel::showLinkSource(InputRow* row) {
    const auto& link = model_->input(row->index()).link;
    if (!link) {
        row->setLinkSource({}, {});
        return;
    }
    const casefile::Case& c = document_->caseData();
    row->setLinkSource(linkSourceText(c, *link), linkedFieldReason(c, *link));
}

bool FormPanel::takeFromCalculation(int input) {
    const int index = document_->panelCalculation(formId_);
    if (index < 0 || model_->spec(input).isChoice()) {
        return false;
    }
    const InputSpec& spec = model_->spec(input);
    LinkDialog dialog(displaySymbol(spec), unitText(spec.unit),
                      linkCandidates(document_->caseData(), index, spec), this);
    if (dialog.exec() != QDialog::Accepted) {
        return false;
    }
    const auto link = dialog.chosen();
    return link && document_->linkInput(formId_, input, *link);
}

// The formulas depend on the choices, on which outputs are defined and on
// which root of an equation the results use (the branch a derivation
// writes), not on the other values: derive() runs only when these change.
QString FormPanel::formulaKey() const {
    const auto& ev = model_->evaluation();
    QString key = QString::number(ev.ok() ? ev.result.nominal.definedMask : 0U);
    for (std::size_t i = 0; i < model_->form().inputs.size(); ++i) {
        if (model_->form().inputs[i].isChoice()) {
            key += QLatin1Char(',') + QString::number(model_->input(static_cast<int>(i)).choice);
        }
    }
    if (ev.ok()) {
        for (const Step& step : ev.result.nominal.steps) {
            if (step.isRoot()) {
                key += QLatin1Char(';') + QString::number(static_cast<int>(step.kind));
            }
        }
    }
    return key;
}

void FormPanel::showFormulas() {
    const FormSpec& form = model_->form();
    // The branch of the current values; while an input is invalid, the
    // formulas stay those of the last valid values (no number is shown).
    const QString key = formulaKey();
    if (key == formulaKey_ && !formula_->formulas().isEmpty()) {
        return;
    }
    formulaKey_ = key;
    if (model_->evaluation().ok() || formula_->formulas().isEmpty()) {
        const Derivation d = derive(form, model_->evaluation().ok() ? model_->nominalValues() : form.defaults());
        QList<FormulaView::Formula> formulas;
        for (const DerivationCell* cell : casefile::formulaBoxCells(form, d)) {
            formulas.push_back({casefile::formulaBoxTex(d, *cell), casefile::equationLabel(form, cell->source)});
        }
        if (formulas.isEmpty()) {
            formulas.push_back({QStringLiteral("\\text{") + coreText(form.formula) + QLatin1Char('}'), {}});
        }
        const bool same = std::equal(formulas.begin(), formulas.end(), formula_->formulas().begin(),
                                     formula_->formulas().end(), [](const auto& a, const auto& b) {
                                         return a.tex == b.tex && a.label == b.label;
                                     });
        if (!same) {
            formula_->setFormulas(formulas);
        }
    }
}

void FormPanel::showEvaluation() {
    results_->showEvaluation(model_->evaluation());
    showFormulas();
    if (solutions_ != nullptr) {
        solutions_->refresh();
    }
    messages_->refresh();
    showStatus();
    charts_->refresh();
    emit evaluated(model_->evaluation().ok());
}

void FormPanel::showStatus() {
    const QString problem = model_->evaluationProblem();
    const bool failed = !problem.isEmpty();
    if (status_->property("problem").toBool() != failed) {
        status_->setStyleSheet(
            failed ? QStringLiteral("QLabel { background: #ffebee; border: 1px solid #e57373; color: #b71c1c; font-weight: bold; }")
                   : QString());
        status_->setProperty("problem", failed);
    }
    if (!failed) {
        setTextColor(status_, QColor(0x1b, 0x5e, 0x20));
    }
    status_->setTextCached(failed ? problem
                                  : (model_->anyRanged() ? tr("Results are current, with bands over the ranges.")
                                                         : tr("Results are current.")));
}

bool FormPanel::pickFromAnnex(int input) {
    const InputSpec& spec = model_->spec(input);
    const AnnexTable* table = findAnnexTable(spec.annexTable);
    if (table == nullptr) {
        return false;
    }
    AnnexPicker picker(*table, typeset::texToPlainText(QString::fromStdString(spec.texSymbol())), this);
    if (model_->input(input).basis.valid() && model_->input(input).basis.table == table->id) {
        picker.selectCell(model_->input(input).basis.row, model_->input(input).basis.column);
    }
    if (picker.exec() != QDialog::Accepted || !picker.choice().valid()) {
        return false;
    }
    const std::optional<InputState> after = model_->withAnnexChoice(input, picker.choice());
    if (!after) {
        return false;
    }
    document_->editInput(formId_, input, *after, InputEdit::annex);
    return true;
}

bool FormPanel::editBasis(int input) {
    BasisDialog dialog(*model_, input, this);
    if (dialog.exec() != QDialog::Accepted) {
        return false;
    }
    document_->editInput(formId_, input, dialog.result(), InputEdit::basis);
    return true;
}

void FormPanel::resetInputs() { document_->resetInputs(formId_); }

void FormPanel::setCaseBinding(const QString& text, bool bound) {
    caseText_ = text;
    bound_ = bound;
    for (InputRow* row : rows_) {
        row->setLinkAvailable(bound);
    }
    caseLabel_->show();
    addButton_->show();
    retranslate();
}

QString FormPanel::resultsText() const { return crashspeed::ui::resultsText(*model_); }

// The sheet takes a little more than half, the charts the rest: set at the
// splitter's first real size, before it lays its two sides out (set when
// the panel is shown, it laid the whole sheet out a second time).
bool FormPanel::eventFilter(QObject* watched, QEvent* event) {
    if (watched == splitter_ && event->type() == QEvent::Resize && !sized_ && splitter_->width() > 0) {
        sized_ = true;
        const int total = splitter_->width();
        splitter_->setSizes({total * 60 / 100, total - total * 60 / 100});
    }
    return QWidget::eventFilter(watched, event);
}

void FormPanel::retranslate() {
    const FormSpec& form = model_->form();
    title_->setTexts(formTitle(form), formReference(form));
    formulaHeading_->setText(tr("Formula:"));
    formulaKey_.clear();  // the labels anew
    showFormulas();
    formulaSource_->setText(formReference(form));
    for (auto& [section, label] : sectionLabels_) {
        const QString text = *section != '\0' ? coreText(section) : tr("INPUT");
        label->setText(text);
    }
    for (InputRow* row : rows_) {
        showLinkSource(row);
        row->retranslate();
        row->updateState();
    }
    if (caseLabel_ != nullptr) {
        setTextColor(caseLabel_, bound_ ? QColor(0x15, 0x65, 0xc0) : QColor(0x55, 0x55, 0x55));
        caseLabel_->setText(bound_ ? caseText_ : tr("Not in the case: these values are not saved until you add them to the case."));
        addButton_->setText(bound_ ? tr("Add as New Calculation") : tr("Add to Case"));
        addButton_->setToolTip(bound_ ? tr("Store these values as another calculation of the case, and edit that one")
                                      : tr("Store these values as a calculation of the case"));
    }
    if (status_ != nullptr) {
        showStatus();
    }
}

} // namespace crashspeed::ui
