#include "panel/input_row.h"

#include "panel/link_dialog.h"

#include "widgets/action_icons.h"
#include "widgets/elided_label.h"
#include "widgets/symbol_label.h"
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
#include <QMenu>
#include <QRadioButton>
#include <QToolButton>
#include <QVBoxLayout>

#include <memory>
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

QString shortcutText(const QKeySequence& keys) { return keys.toString(QKeySequence::NativeText); }

} // namespace

InputRow::InputRow(const FormModel& model, int index, QGridLayout* grid, int row, QWidget* parent)
    : QObject(parent), model_(model), index_(index) {
    const InputSpec& spec = model_.spec(index_);
    const QString id = QString::fromStdString(spec.id);
    // The source's own symbol, typeset (none for a choice).
    symbol_ = new SymbolLabel(spec.isChoice() ? QString() : QString::fromStdString(spec.texSymbol()), parent);
    symbol_->setObjectName(QStringLiteral("symbol-") + id);
    unit_ = new QLabel(unitText(spec.unit), parent);
    unit_->setObjectName(QStringLiteral("unit-") + id);
    unit_->setTextFormat(Qt::PlainText);
    // The name on one line, whole: the sheet is as wide as its longest name.
    name_ = new QLabel(parent);
    name_->setObjectName(QStringLiteral("name-") + id);
    name_->setTextFormat(Qt::PlainText);
    basisLabel_ = new ElidedLabel(parent);
    basisLabel_->setObjectName(QStringLiteral("basis-text-") + id);
    basisLabel_->setTextColor(QColor(0x15, 0x65, 0xc0));
    editor_ = new QWidget(parent);
    editor_->setObjectName(QStringLiteral("editor-") + id);
    if (spec.isChoice()) {
        buildChoice(parent);
    } else {
        buildNumeric(parent);
    }
    basis_ = makeAction(parent, QStringLiteral("basis-") + id, ActionIcon::basis);
    connect(basis_, &QToolButton::clicked, this, [this] { emit basisRequested(index_); });
    grid->addWidget(symbol_, row, symbolColumn);
    if (spec.isChoice()) {
        // The choices take the value and unit columns.
        unit_->hide();
        grid->addWidget(editor_, row, editorColumn, 1, 2);
    } else {
        grid->addWidget(editor_, row, editorColumn);
        grid->addWidget(unit_, row, unitColumn);
        grid->addWidget(range_, row, rangeColumn);
    }
    grid->addWidget(name_, row, nameColumn);
    grid->addWidget(basisLabel_, row, basisColumn);
    grid->addWidget(basis_, row, basisActionColumn);
    if (annex_ != nullptr) {
        grid->addWidget(annex_, row, annexColumn);
    }
    retranslate();
    refreshFromModel();
}

QToolButton* InputRow::makeAction(QWidget* parent, const QString& objectName, ActionIcon icon) {
    auto* button = new QToolButton(parent);
    button->setObjectName(objectName);
    button->setAutoRaise(true);
    button->setToolButtonStyle(Qt::ToolButtonIconOnly);
    button->setIcon(actionIcon(icon));
    return button;
}

void InputRow::setInputUsed(bool used) {
    for (QWidget* w : {static_cast<QWidget*>(symbol_), editor_, static_cast<QWidget*>(unit_), static_cast<QWidget*>(name_),
                       static_cast<QWidget*>(basisLabel_), static_cast<QWidget*>(range_), static_cast<QWidget*>(basis_),
                       static_cast<QWidget*>(annex_)}) {
        if (w != nullptr) {
            w->setEnabled(used);
        }
    }
}

QList<QWidget*> InputRow::tabOrder() const {
    QList<QWidget*> order;
    if (value_ != nullptr) {
        order << value_ << low_ << high_;
    } else if (combo_ != nullptr) {
        order << combo_;
    } else if (group_ != nullptr) {
        for (QAbstractButton* b : group_->buttons()) {
            order << b;
        }
    }
    for (QWidget* w : {static_cast<QWidget*>(range_), static_cast<QWidget*>(basis_), static_cast<QWidget*>(annex_)}) {
        if (w != nullptr) {
            order << w;
        }
    }
    return order;
}

bool InputRow::owns(const QWidget* w) const {
    return w != nullptr && (w == range_ || w == basis_ || w == annex_ || editor_->isAncestorOf(w));
}

bool InputRow::toggleRange() {
    if (range_ == nullptr || !range_->isEnabled()) {
        return false;
    }
    range_->click();
    return true;
}

bool InputRow::requestBasis() {
    if (!basis_->isEnabled()) {
        return false;
    }
    emit basisRequested(index_);
    return true;
}

bool InputRow::requestAnnex() {
    if (annex_ == nullptr || !annex_->isEnabled()) {
        return false;
    }
    emit annexRequested(index_);
    return true;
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
    range_ = makeAction(parent, QStringLiteral("range-") + id, ActionIcon::range);
    range_->setCheckable(true);
    connect(range_, &QToolButton::clicked, this, &InputRow::onRangeClicked);
    if (!spec.annexTable.empty()) {
        annex_ = makeAction(parent, QStringLiteral("annex-") + id, ActionIcon::annexTable);
        connect(annex_, &QToolButton::clicked, this, [this] { emit annexRequested(index_); });
    }
    buildLinkActions(parent);
    showRangeFields(false);
}

// "Take from Calculation…" and "Unlink": an icon in the fields (no column
// of its own: the sheet keeps its width) opening their menu, and the
// fields' context menu.
void InputRow::buildLinkActions(QWidget* parent) {
    linkAction_ = new QAction(this);
    linkAction_->setObjectName(QStringLiteral("take-from-calculation"));
    connect(linkAction_, &QAction::triggered, this, [this] { emit linkRequested(index_); });
    unlinkAction_ = new QAction(this);
    unlinkAction_->setObjectName(QStringLiteral("unlink"));
    connect(unlinkAction_, &QAction::triggered, this, [this] { emit unlinkRequested(index_); });
    linkButtonAction_ = new QAction(linkIcon(), QString(), this);
    linkButtonAction_->setObjectName(QStringLiteral("link-") + QString::fromStdString(model_.spec(index_).id));
    connect(linkButtonAction_, &QAction::triggered, this, [this] {
        QWidget* field = value_->isVisible() ? value_ : high_;
        showLinkMenu(field->mapToGlobal(QPoint(field->width(), field->height())));
    });
    for (QLineEdit* edit : {value_, low_, high_}) {
        edit->setContextMenuPolicy(Qt::CustomContextMenu);
        connect(edit, &QLineEdit::customContextMenuRequested, this, [this, edit](const QPoint& pos) {
            std::unique_ptr<QMenu> menu(edit->createStandardContextMenu());
            if (linkAvailable_) {
                menu->addSeparator();
                menu->addAction(linkAction_);
                menu->addAction(unlinkAction_);
            }
            menu->exec(edit->mapToGlobal(pos));
        });
    }
    (void)parent;
}

void InputRow::showLinkMenu(const QPoint& globalPos) {
    QMenu menu;
    menu.addAction(linkAction_);
    menu.addAction(unlinkAction_);
    menu.exec(globalPos);
}

void InputRow::setLinkAvailable(bool available) {
    if (linkAction_ == nullptr || linkAvailable_ == available) {
        return;
    }
    linkAvailable_ = available;
    for (QLineEdit* edit : {value_, low_, high_}) {
        if (available) {
            edit->addAction(linkButtonAction_, QLineEdit::TrailingPosition);
        } else {
            edit->removeAction(linkButtonAction_);
        }
    }
    refreshFromModel();
}

void InputRow::setLinkSource(const QString& source, const QString& reason) {
    if (source == linkSource_ && reason == linkReason_) {
        return;
    }
    linkSource_ = source;
    linkReason_ = reason;
    retranslate();
    updateState();
}

bool InputRow::requestLink() {
    if (linkAction_ == nullptr || !linkAvailable_ || !value_->isEnabled()) {
        return false;
    }
    emit linkRequested(index_);
    return true;
}

// A linked row: the upstream output's value (or its band, in the range
// fields) as the results round it, read-only; no range or Annex B cell.
void InputRow::showLinked(const InputState& state) {
    const std::string& unit = model_.spec(index_).unit;
    const bool band = state.value.ranged();
    const QString value = casefile::roundedResult(state.value.value, unit);
    const QString lo = band ? casefile::roundedResult(*state.value.lo, unit) : value;
    const QString hi = band ? casefile::roundedResult(*state.value.hi, unit) : value;
    for (auto [edit, text] : {std::pair{value_, value}, std::pair{low_, lo}, std::pair{high_, hi}}) {
        if (edit->text() != text) {
            edit->setText(text);
        }
    }
    range_->setChecked(false);
    range_->setEnabled(false);
    if (annex_ != nullptr) {
        annex_->setEnabled(false);
    }
    showRangeFields(band);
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
    const int cell = value_->fontMetrics().horizontalAdvance(QStringLiteral("00000.000")) + 14;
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
    setInputUsed(model_.isUsed(index_));  // the choices may leave it unused (FormModel::unusedReason)
    const bool linked = state.link.has_value();
    for (QLineEdit* edit : {value_, low_, high_}) {
        if (edit != nullptr) {
            edit->setReadOnly(linked);
        }
    }
    if (linkAction_ != nullptr) {
        linkAction_->setEnabled(linkAvailable_);
        unlinkAction_->setEnabled(linked);
    }
    if (linked && value_ != nullptr) {
        showLinked(state);
    } else if (value_ != nullptr) {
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
    if (const QString basis = shownBasisText(state); basis != shownBasis_ || state.choice != shownChoice_) {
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
    setDescriptions(describe(), invalid ? message : (state.link ? linkReason_ : QString()));
}

QString InputRow::basisText(const InputState& state) { return inputBasisText(state); }

// The basis column (a linked input's source is beside its name, where the
// narrow column does not elide it).
QString InputRow::shownBasisText(const InputState& state) const { return basisText(state); }

InputRow::Description InputRow::describe() const {
    const InputSpec& spec = model_.spec(index_);
    const QString name = coreText(spec.name);
    const QString unit = spec.unit.empty() ? QString() : QStringLiteral(" [%1]").arg(unitText(spec.unit));
    Description d;
    if (spec.isChoice()) {
        d.html = QStringLiteral("<b>%1</b>").arg(name.toHtmlEscaped());
        d.plain = name;
    } else {
        const QString symbol = symbol_->text();
        d.html = QStringLiteral("<b>%1</b> — %2").arg(symbol.toHtmlEscaped(), (name + unit).toHtmlEscaped());
        d.plain = QStringLiteral("%1 — %2").arg(symbol, name + unit);
    }
    QStringList lines;
    if (const QString text = coreText(spec.description); !text.isEmpty() && text != name) {
        lines << text;
    }
    if (!spec.isChoice()) {
        lines << tr("Allowed: %1").arg(allowedRangeText(spec)) << tr("Default: %1").arg(formatInput(spec.defaultValue));
    }
    if (!spec.source.empty()) {
        lines << tr("Source: %1").arg(referenceText(spec.source));
    }
    if (!spec.annexTable.empty()) {
        lines << tr("Reference values: GB/T 33195-2016 Table %1").arg(QString::fromStdString(spec.annexTable));
    }
    if (const QString basis = basisText(model_.input(index_)); !basis.isEmpty()) {
        lines << tr("Basis: %1").arg(basis);
    }
    if (!model_.isUsed(index_)) {
        lines << model_.unusedReason(index_);
    }
    for (const QString& line : lines) {
        d.html += QStringLiteral("<br>") + line.toHtmlEscaped();
        d.plain += QLatin1Char('\n') + line;
    }
    const QString idLine = tr("Parameter id: %1").arg(QString::fromStdString(spec.id));
    d.html += QStringLiteral("<br><i>") + idLine.toHtmlEscaped() + QStringLiteral("</i>");
    d.plain += QLatin1Char('\n') + idLine;
    return d;
}

// Tooltips in rich text; the accessible descriptions the same in plain
// text (a screen reader reads a tooltip's tags out otherwise). A problem
// with the value leads the fields' texts.
void InputRow::setDescriptions(const Description& tip, const QString& problem) {
    for (QWidget* w : {static_cast<QWidget*>(symbol_), static_cast<QWidget*>(name_), static_cast<QWidget*>(unit_)}) {
        w->setToolTip(tip.html);
        w->setAccessibleDescription(tip.plain);
    }
    QList<QWidget*> controls;
    if (value_ != nullptr) {
        controls << value_ << low_ << high_;
    } else if (combo_ != nullptr) {
        controls << combo_;
    } else if (group_ != nullptr) {
        for (QAbstractButton* b : group_->buttons()) {
            controls << b;
        }
    }
    const QString html = problem.isEmpty() ? tip.html : problem.toHtmlEscaped() + QStringLiteral("<hr>") + tip.html;
    const QString plain = problem.isEmpty() ? tip.plain : problem + QLatin1Char('\n') + tip.plain;
    for (QWidget* w : controls) {
        if (w->toolTip() != html) {
            w->setToolTip(html);
            w->setAccessibleDescription(plain);
        }
    }
    if (combo_ != nullptr) {
        combo_->setToolTip(combo_->currentText().toHtmlEscaped() + QStringLiteral("<hr>") + tip.html);
    }
}

void InputRow::retranslate() {
    const InputSpec& spec = model_.spec(index_);
    const InputState& state = model_.input(index_);
    const QString name = coreText(spec.name);
    const QString basis = shownBasisText(state);
    shownBasis_ = basis;
    shownChoice_ = state.choice;
    // A linked input says where its value comes from: "… = v of calculation 1".
    name_->setText(state.link && !linkSource_.isEmpty() ? name + QStringLiteral("  ") + linkSource_ : name);
    basisLabel_->setText(basis);  // its column says what it is; the tooltip says it in words
    basisLabel_->setToolTip(basis.isEmpty() ? QString() : tr("Basis: %1").arg(basis));
    const QString symbol = spec.isChoice() ? name : symbol_->text();
    // Icon-only buttons: their names say what they do, for screen readers.
    basis_->setAccessibleName(tr("Basis of %1").arg(symbol));
    basis_->setToolTip(tr("Record where the value of %1 comes from: a text, a measurement, or the Annex B cell (%2)")
                           .arg(symbol, shortcutText(basisShortcut())));
    basis_->setAccessibleDescription(basis_->toolTip());
    if (value_ == nullptr) {
        for (std::size_t c = 0; c < spec.choices.size(); ++c) {
            const QString label = coreText(spec.choices[c].label);
            if (combo_ != nullptr) {
                combo_->setItemText(static_cast<int>(c), label);
                combo_->setItemData(static_cast<int>(c), label, Qt::ToolTipRole);
            } else if (auto* button = group_->button(static_cast<int>(c))) {
                button->setText(label);
            }
        }
        if (combo_ != nullptr) {
            combo_->setAccessibleName(name);
        }
        setDescriptions(describe(), QString());
        return;
    }
    setDescriptions(describe(), !state.valid() ? model_.problemMessage(index_) : (state.link ? linkReason_ : QString()));
    linkAction_->setText(tr("&Take from Calculation…"));
    linkAction_->setToolTip(tr("Take %1 from an output of another calculation of the case (%2)")
                                .arg(symbol, shortcutText(linkShortcut())));
    unlinkAction_->setText(tr("&Unlink"));
    unlinkAction_->setToolTip(tr("Keep the current value of %1 as a typed value (its band as a range)").arg(symbol));
    linkButtonAction_->setText(tr("Take %1 from a calculation or unlink it").arg(symbol));
    linkButtonAction_->setToolTip(linkButtonAction_->text());
    value_->setAccessibleName(QStringLiteral("%1 (%2)").arg(name, symbol));
    low_->setAccessibleName(tr("%1, minimum").arg(QStringLiteral("%1 (%2)").arg(name, symbol)));
    high_->setAccessibleName(tr("%1, maximum").arg(QStringLiteral("%1 (%2)").arg(name, symbol)));
    low_->setPlaceholderText(tr("min"));
    high_->setPlaceholderText(tr("max"));
    range_->setAccessibleName(tr("Range of %1").arg(symbol));
    range_->setToolTip(tr("Enter %1 as a range (minimum and maximum); the results then show their band (%2).")
                           .arg(symbol, shortcutText(rangeShortcut())));
    range_->setAccessibleDescription(range_->toolTip());
    if (annex_ != nullptr) {
        const QString table = QString::fromStdString(spec.annexTable);
        annex_->setAccessibleName(tr("%1 from Table %2").arg(symbol, table));
        annex_->setToolTip(tr("Choose %1 from GB/T 33195-2016 Table %2 (%3)").arg(symbol, table, shortcutText(annexShortcut())));
        annex_->setAccessibleDescription(annex_->toolTip());
    }
}

QKeySequence InputRow::rangeShortcut() { return QKeySequence(Qt::CTRL | Qt::Key_R); }
QKeySequence InputRow::basisShortcut() { return QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_B); }
QKeySequence InputRow::annexShortcut() { return QKeySequence(Qt::CTRL | Qt::Key_T); }
QKeySequence InputRow::linkShortcut() { return QKeySequence(Qt::CTRL | Qt::Key_L); }

} // namespace crashspeed::ui
