#include "panel/input_row.h"

#include "widgets/cached_label.h"

#include "widgets/action_icons.h"
#include "models/annex_format.h"
#include "casefile/case_text.h"
#include "models/core_text.h"
#include "models/form_model.h"
#include "models/message_texts.h"
#include "models/number_format.h"

#include <QAction>
#include <QApplication>
#include <QButtonGroup>
#include <QComboBox>
#include <QEvent>
#include <QKeyEvent>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QRadioButton>
#include <QToolButton>
#include <QVBoxLayout>

#include <string>

namespace crashspeed::ui {
namespace {

constexpr int kRadioChoicesMax = 3;  // more choices than this: a combo box
constexpr std::size_t kLongChoiceLabels = 36;  // longer labels together: one choice a line
const char* const kWarningAction = "crashspeed-invalid";

QLineEdit* makeEdit(QWidget* parent, const QString& objectName) {
    auto* edit = new QLineEdit(parent);
    edit->setObjectName(objectName);
    edit->setAlignment(Qt::AlignRight | Qt::AlignVCenter);
    edit->setMinimumWidth(edit->fontMetrics().horizontalAdvance(QStringLiteral("00000.000")));
    edit->setClearButtonEnabled(false);
    return edit;
}

// Enter moves on to the next field that takes the keyboard focus.
void focusNext(QWidget* from) {
    for (QWidget* w = from->nextInFocusChain(); w != nullptr && w != from; w = w->nextInFocusChain()) {
        if ((w->focusPolicy() & Qt::TabFocus) != 0 && w->isVisible() && w->isEnabled() &&
            qobject_cast<QLineEdit*>(w) != nullptr) {
            w->setFocus(Qt::TabFocusReason);
            return;
        }
    }
}

} // namespace

InputRow::InputRow(const FormModel& model, int index, QGridLayout* grid, int row, QWidget* parent)
    : QObject(parent), model_(model), index_(index) {
    const InputSpec& spec = model_.spec(index_);
    const QString id = QString::fromStdString(spec.id);
    symbol_ = new QLabel(casefile::inputSymbol(spec), parent);  // none for a choice
    symbol_->setObjectName(QStringLiteral("symbol-") + id);
    unit_ = new QLabel(unitText(spec.unit), parent);
    name_ = new CachedLabel(parent);
    name_->setObjectName(QStringLiteral("name-") + id);
    name_->setWordWrap(true);
    name_->setMinimumWidth(name_->fontMetrics().horizontalAdvance(QLatin1Char('x')) * 16);
    editor_ = new QWidget(parent);
    editor_->setObjectName(QStringLiteral("editor-") + id);
    if (spec.isChoice()) {
        buildChoice(parent);
    } else {
        buildNumeric(parent);
    }
    symbol_->setBuddy(focusWidget());
    grid->addWidget(symbol_, row, 0);
    if (spec.isChoice()) {
        // The choices take the value and unit columns; the description
        // stays in its column.
        unit_->hide();
        grid->addWidget(editor_, row, 1);
        grid->addWidget(name_, row, 3);
    } else {
        grid->addWidget(editor_, row, 1);
        grid->addWidget(unit_, row, 2);
        grid->addWidget(name_, row, 3);
    }
    auto* actions = new QWidget(parent);
    auto* actionsLayout = new QHBoxLayout(actions);
    actionsLayout->setContentsMargins(0, 0, 0, 0);
    actionsLayout->setSpacing(2);
    // The basis first: it lines up in every row, choices included.
    basis_ = new QToolButton(parent);
    basis_->setObjectName(QStringLiteral("basis-") + id);
    basis_->setAutoRaise(true);
    connect(basis_, &QToolButton::clicked, this, [this] { emit basisRequested(index_); });
    actionsLayout->addWidget(basis_);
    if (range_ != nullptr) {
        actionsLayout->addWidget(range_);
    }
    if (annex_ != nullptr) {
        actionsLayout->addWidget(annex_);
    }
    actionsLayout->addStretch();
    grid->addWidget(actions, row, 4);
    retranslate();
    refreshFromModel();
}

void InputRow::buildNumeric(QWidget* parent) {
    const InputSpec& spec = model_.spec(index_);
    const QString id = QString::fromStdString(spec.id);
    auto* layout = new QHBoxLayout(editor_);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(4);
    value_ = makeEdit(editor_, QStringLiteral("value-") + id);
    low_ = makeEdit(editor_, QStringLiteral("min-") + id);
    high_ = makeEdit(editor_, QStringLiteral("max-") + id);
    dash_ = new QLabel(QStringLiteral("–"), editor_);
    layout->addWidget(value_);
    layout->addWidget(low_);
    layout->addWidget(dash_);
    layout->addWidget(high_);
    layout->addStretch();
    updateWidths();
    editor_->installEventFilter(this);
    for (QLineEdit* edit : {value_, low_, high_}) {
        connect(edit, &QLineEdit::textEdited, this, &InputRow::onTextEdited);
        // Enter moves on to the next field, as in a spreadsheet.
        connect(edit, &QLineEdit::returnPressed, edit, [edit] { focusNext(edit); });
        // Leaving the field ends the typing session (one undo step).
        connect(edit, &QLineEdit::editingFinished, this, [this] { ++session_; });
        edit->installEventFilter(this);
    }
    range_ = new QToolButton(parent);
    range_->setObjectName(QStringLiteral("range-") + id);
    range_->setCheckable(true);
    range_->setAutoRaise(true);
    connect(range_, &QToolButton::clicked, this, &InputRow::onRangeClicked);
    if (!spec.annexTable.empty()) {
        annex_ = new QToolButton(parent);
        annex_->setObjectName(QStringLiteral("annex-") + id);
        annex_->setAutoRaise(true);
        connect(annex_, &QToolButton::clicked, this, [this] { emit annexRequested(index_); });
    }
    showRangeFields(false);
}

void InputRow::buildChoice(QWidget* parent) {
    const InputSpec& spec = model_.spec(index_);
    const QString id = QString::fromStdString(spec.id);
    std::size_t labelLength = 0;
    for (const auto& choice : spec.choices) {
        labelLength += std::char_traits<char>::length(choice.label);
    }
    auto* layout = new QHBoxLayout(editor_);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(12);
    // Short labels: radio buttons; long ones (or many choices): a combo box
    // as wide as a field, whose list shows the whole labels.
    if (spec.choices.size() <= kRadioChoicesMax && labelLength <= kLongChoiceLabels) {
        group_ = new QButtonGroup(editor_);
        for (std::size_t c = 0; c < spec.choices.size(); ++c) {
            auto* radio = new QRadioButton(editor_);
            radio->setObjectName(QStringLiteral("choice-%1-%2").arg(id, QString::fromStdString(spec.choices[c].id)));
            group_->addButton(radio, static_cast<int>(c));
            layout->addWidget(radio);
        }
        connect(group_, &QButtonGroup::idClicked, this, &InputRow::onChoice);
    } else {
        combo_ = new QComboBox(editor_);
        combo_->setObjectName(QStringLiteral("choice-") + id);
        combo_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
        combo_->setMinimumContentsLength(18);
        for (std::size_t c = 0; c < spec.choices.size(); ++c) {
            combo_->addItem(QString());
        }
        layout->addWidget(combo_);
        connect(combo_, &QComboBox::activated, this, &InputRow::onChoice);
    }
    layout->addStretch();
    (void)parent;
}

// Fields keep a spreadsheet cell's width however wide the column, and follow
// the font (presentation zoom).
void InputRow::updateWidths() {
    const int cell = value_->fontMetrics().horizontalAdvance(QStringLiteral("000000.000")) + 16;
    value_->setFixedWidth(cell * 2 + dash_->sizeHint().width() + 4);
    low_->setFixedWidth(cell);
    high_->setFixedWidth(cell);
}

bool InputRow::eventFilter(QObject* watched, QEvent* event) {
    if (watched == editor_ && event->type() == QEvent::FontChange && value_ != nullptr) {
        updateWidths();
    }
    if (watched != editor_ &&
        (event->type() == QEvent::ShortcutOverride || event->type() == QEvent::KeyPress)) {
        auto* key = static_cast<QKeyEvent*>(event);
        const bool undo = key->matches(QKeySequence::Undo);
        const bool redo = key->matches(QKeySequence::Redo);
        if (undo || redo) {
            if (event->type() == QEvent::ShortcutOverride) {
                event->accept();  // the key press comes here, not to a window shortcut
                return true;
            }
            ++session_;
            emit undo ? undoRequested() : redoRequested();
            return true;
        }
    }
    if (event->type() == QEvent::FocusIn && watched != editor_) {
        ++session_;
    }
    return QObject::eventFilter(watched, event);
}

QWidget* InputRow::focusWidget() const {
    if (value_ != nullptr) {
        return model_.input(index_).ranged ? static_cast<QWidget*>(low_) : static_cast<QWidget*>(value_);
    }
    if (combo_ != nullptr) {
        return combo_;
    }
    return group_ != nullptr && !group_->buttons().isEmpty() ? group_->buttons().constFirst() : editor_;
}

void InputRow::showRangeFields(bool on) {
    value_->setVisible(!on);
    low_->setVisible(on);
    dash_->setVisible(on);
    high_->setVisible(on);
}

// Each edit asks for the state it gives; the row changes nothing itself and
// shows the model when its command has set it.
void InputRow::onTextEdited() {
    const InputState& now = model_.input(index_);
    if (now.ranged) {
        emit editRequested(index_, model_.withRangeText(index_, low_->text(), high_->text()),
                           sender() == high_ ? InputEdit::high : InputEdit::low, session_);
    } else {
        emit editRequested(index_, model_.withText(index_, value_->text()), InputEdit::text, session_);
    }
}

void InputRow::onRangeClicked(bool on) {
    if (model_.input(index_).ranged == on) {
        refreshFromModel();
        return;
    }
    ++session_;
    emit editRequested(index_, model_.withRanged(index_, on), InputEdit::range, session_);
    refreshFromModel();  // the button shows the model, also if nothing changed
    (model_.input(index_).ranged ? low_ : value_)->setFocus();
}

void InputRow::onChoice(int choice) {
    if (model_.input(index_).choice == choice) {
        return;
    }
    emit editRequested(index_, model_.withChoice(index_, choice), InputEdit::choice, session_);
}

void InputRow::refreshFromModel() {
    const InputState& state = model_.input(index_);
    for (QWidget* w : {static_cast<QWidget*>(symbol_), editor_, static_cast<QWidget*>(unit_), static_cast<QWidget*>(name_)}) {
        w->setEnabled(model_.isUsed(index_));  // the choices may leave it unused (FormModel::unusedReason)
    }
    if (value_ != nullptr) {
        // Only a text that differs is set: the field being typed in already
        // shows what it asked for, and keeps its cursor. setText() is not an
        // edit (textEdited is the user's only).
        for (auto [edit, text] : {std::pair{value_, &state.text}, std::pair{low_, &state.loText}, std::pair{high_, &state.hiText}}) {
            if (edit->text() != *text) {
                edit->setText(*text);
            }
        }
        range_->setChecked(state.ranged);  // clicked() is the user's only
        showRangeFields(state.ranged);
    } else if (combo_ != nullptr) {
        combo_->setCurrentIndex(state.choice);  // activated() is the user's only
    } else if (group_ != nullptr) {
        if (auto* button = group_->button(state.choice)) {
            button->setChecked(true);  // idClicked() is the user's only
        }
    }
    updateState();
    // The name's basis line and the choice's tooltip follow the state; the
    // rest of the texts only the language.
    if (const QString basis = basisText(state); basis != shownBasis_ || state.choice != shownChoice_) {
        retranslate();
    }
}

void InputRow::markInvalid(QLineEdit* edit, bool invalid, const QString& message) {
    QAction* marker = nullptr;
    for (QAction* a : edit->actions()) {
        if (a->objectName() == QLatin1String(kWarningAction)) {
            marker = a;
        }
    }
    if (invalid && marker == nullptr) {
        marker = edit->addAction(actionIcon(ActionIcon::warning), QLineEdit::LeadingPosition);
        marker->setObjectName(QLatin1String(kWarningAction));
    } else if (!invalid && marker != nullptr) {
        edit->removeAction(marker);
        delete marker;
        marker = nullptr;
    }
    if (marker != nullptr) {
        marker->setToolTip(message);
    }
    QPalette palette = edit->parentWidget()->palette();
    if (invalid) {
        palette.setColor(QPalette::Base, QColor(0xff, 0xeb, 0xee));
        palette.setColor(QPalette::Text, QColor(0xb7, 0x1c, 0x1c));
    }
    edit->setPalette(palette);
    edit->setProperty("invalid", invalid);
}

void InputRow::updateState() {
    if (value_ == nullptr) {
        return;
    }
    const InputState& state = model_.input(index_);
    const QString message = model_.problemMessage(index_);
    const bool invalid = !state.valid();
    if (!state.ranged) {
        markInvalid(value_, invalid, message);
        markInvalid(low_, false, {});
        markInvalid(high_, false, {});
    } else {
        const bool lowBad = invalid && (state.problem == InputProblem::inverted || state.problemText == state.loText);
        const bool highBad = invalid && (state.problem == InputProblem::inverted || !lowBad);
        markInvalid(low_, lowBad, message);
        markInvalid(high_, highBad, message);
        markInvalid(value_, false, {});
    }
    const QString tip = invalid ? message + QStringLiteral("<hr>") + tooltip() : tooltip();
    for (QLineEdit* edit : {value_, low_, high_}) {
        edit->setToolTip(tip);
    }
    retranslate();
}

QString InputRow::basisText(const InputState& state) { return inputBasisText(state); }

QString InputRow::tooltip() const {
    const InputSpec& spec = model_.spec(index_);
    QString tip = spec.isChoice() ? QStringLiteral("<b>%1</b>").arg(coreText(spec.name).toHtmlEscaped())
                                  : QStringLiteral("<b>%1</b> — %2").arg(symbolText(spec.symbol).toHtmlEscaped(),
                                                                       coreText(spec.name).toHtmlEscaped());
    if (!spec.unit.empty()) {
        tip += QStringLiteral(" [%1]").arg(unitText(spec.unit).toHtmlEscaped());
    }
    if (const QString d = coreText(spec.description); !d.isEmpty() && d != coreText(spec.name)) {
        tip += QStringLiteral("<br>") + d.toHtmlEscaped();
    }
    if (!spec.isChoice()) {
        tip += QStringLiteral("<br>") + tr("Allowed: %1").arg(allowedRangeText(spec).toHtmlEscaped());
        tip += QStringLiteral("<br>") + tr("Default: %1").arg(formatInput(spec.defaultValue));
    }
    if (!spec.source.empty()) {
        tip += QStringLiteral("<br>") + tr("Source: %1").arg(referenceText(spec.source).toHtmlEscaped());
    }
    if (!spec.annexTable.empty()) {
        tip += QStringLiteral("<br>") + tr("Reference values: GB/T 33195-2016 Table %1").arg(QString::fromStdString(spec.annexTable));
    }
    if (!model_.isUsed(index_)) {
        tip += QStringLiteral("<br>") + model_.unusedReason(index_).toHtmlEscaped();
    }
    tip += QStringLiteral("<br><i>") + tr("Parameter id: %1").arg(QString::fromStdString(spec.id)) + QStringLiteral("</i>");
    return tip;
}

void InputRow::retranslate() {
    const InputSpec& spec = model_.spec(index_);
    const InputState& state = model_.input(index_);
    // Plain text, unless a basis adds its small blue line: a rich-text label
    // builds and lays out a text document for every size question, and a
    // panel has a name in every row.
    QString name = coreText(spec.name);
    const QString basis = basisText(state);
    shownBasis_ = basis;
    shownChoice_ = state.choice;
    if (!basis.isEmpty()) {
        name = name.toHtmlEscaped() + QStringLiteral("<br><small style='color:#1565c0'>%1</small>")
                                          .arg(tr("Basis: %1").arg(basis).toHtmlEscaped());
    }
    name_->setTextFormat(basis.isEmpty() ? Qt::PlainText : Qt::RichText);
    basis_->setText(tr("Basis…"));
    basis_->setToolTip(tr("Record where the value of %1 comes from: a text, a measurement, or the Annex B cell")
                           .arg(symbolText(spec.symbol)));
    name_->setText(name);
    const QString tip = tooltip();
    symbol_->setToolTip(tip);
    name_->setToolTip(tip);
    unit_->setToolTip(tip);
    if (value_ == nullptr) {
        for (std::size_t c = 0; c < spec.choices.size(); ++c) {
            const QString label = coreText(spec.choices[c].label);
            if (combo_ != nullptr) {
                combo_->setItemText(static_cast<int>(c), label);
                combo_->setItemData(static_cast<int>(c), label, Qt::ToolTipRole);
            } else if (auto* button = group_->button(static_cast<int>(c))) {
                button->setText(label);
                button->setToolTip(tip);
            }
        }
        if (combo_ != nullptr) {
            combo_->setToolTip(combo_->currentText().toHtmlEscaped() + QStringLiteral("<hr>") + tip);
        }
        return;
    }
    if (!state.valid()) {
        // keep the tooltips with the message set by updateState()
    } else {
        for (QLineEdit* edit : {value_, low_, high_}) {
            edit->setToolTip(tip);
        }
    }
    value_->setAccessibleName(coreText(spec.name));
    low_->setAccessibleName(tr("%1, minimum").arg(coreText(spec.name)));
    high_->setAccessibleName(tr("%1, maximum").arg(coreText(spec.name)));
    low_->setPlaceholderText(tr("min"));
    high_->setPlaceholderText(tr("max"));
    range_->setText(tr("Range"));
    range_->setToolTip(tr("Enter %1 as a range (minimum and maximum); the results then show their band.")
                           .arg(symbolText(spec.symbol)));
    if (annex_ != nullptr) {
        annex_->setText(tr("From %1…").arg(QString::fromStdString(spec.annexTable)));
        annex_->setToolTip(tr("Choose %1 from GB/T 33195-2016 Table %2").arg(symbolText(spec.symbol), QString::fromStdString(spec.annexTable)));
    }
}

} // namespace crashspeed::ui
