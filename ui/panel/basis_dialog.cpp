#include "panel/basis_dialog.h"

#include "typeset/plain_text.h"

#include "models/annex_format.h"
#include "models/core_text.h"

#include <QButtonGroup>
#include <QDialogButtonBox>
#include <QEvent>
#include <QLabel>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QRadioButton>
#include <QVBoxLayout>

namespace crashspeed::ui {

BasisDialog::BasisDialog(const FormModel& model, int input, QWidget* parent)
    : Retranslating(parent), model_(model), input_(input), state_(model.input(input)), intro_(new QLabel(this)),
      group_(new QButtonGroup(this)), none_(new QRadioButton(this)), text_(new QRadioButton(this)),
      measured_(new QRadioButton(this)), annex_(new QRadioButton(this)), noteLabel_(new QLabel(this)),
      note_(new QPlainTextEdit(this)),
      buttons_(new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this)) {
    setObjectName(QStringLiteral("basis-dialog"));
    intro_->setWordWrap(true);
    intro_->setTextFormat(Qt::RichText);
    none_->setObjectName(QStringLiteral("basis-none"));
    text_->setObjectName(QStringLiteral("basis-text"));
    measured_->setObjectName(QStringLiteral("basis-measured"));
    annex_->setObjectName(QStringLiteral("basis-annex"));
    note_->setObjectName(QStringLiteral("basis-note"));
    note_->setTabChangesFocus(true);
    noteLabel_->setBuddy(note_);
    group_->addButton(none_, static_cast<int>(Kind::none));
    group_->addButton(text_, static_cast<int>(Kind::text));
    group_->addButton(measured_, static_cast<int>(Kind::measured));
    group_->addButton(annex_, static_cast<int>(Kind::annex));
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(intro_);
    for (QRadioButton* b : {none_, text_, measured_, annex_}) {
        layout->addWidget(b);
    }
    layout->addWidget(noteLabel_);
    layout->addWidget(note_, 1);
    layout->addWidget(buttons_);
    connect(buttons_, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons_, &QDialogButtonBox::rejected, this, &QDialog::reject);
    connect(group_, &QButtonGroup::idToggled, this, [this](int, bool on) {
        if (on) {
            updateEnabled();
        }
    });
    // An Annex B basis is chosen with the picker; here it can only be kept.
    annex_->setVisible(state_.basis.valid());
    note_->setPlainText(state_.basis.valid() ? QString() : state_.basisNote);
    if (state_.basis.valid()) {
        annex_->setChecked(true);
    } else if (state_.measured) {
        measured_->setChecked(true);
    } else if (!state_.basisNote.trimmed().isEmpty()) {
        text_->setChecked(true);
    } else {
        none_->setChecked(true);
    }
    retranslate();
    updateEnabled();
    resize(fontMetrics().height() * 32, fontMetrics().height() * 20);
}

BasisDialog::Kind BasisDialog::kind() const { return static_cast<Kind>(group_->checkedId()); }

void BasisDialog::setKind(Kind kind) {
    if (QAbstractButton* b = group_->button(static_cast<int>(kind)); b != nullptr && (kind != Kind::annex || state_.basis.valid())) {
        b->setChecked(true);
    }
}

void BasisDialog::setNote(const QString& note) { note_->setPlainText(note); }

InputState BasisDialog::result() const {
    InputState out = state_;
    switch (kind()) {
    case Kind::none:
        out.basis = AnnexChoice{};
        out.measured = false;
        out.basisNote.clear();
        break;
    case Kind::text:
        out.basis = AnnexChoice{};
        out.measured = false;
        out.basisNote = note_->toPlainText().trimmed();
        break;
    case Kind::measured:
        out.basis = AnnexChoice{};
        out.measured = true;
        out.basisNote = note_->toPlainText().trimmed();
        break;
    case Kind::annex:
        break;  // as it was
    }
    return out;
}

void BasisDialog::updateEnabled() {
    const Kind k = kind();
    note_->setEnabled(k == Kind::text || k == Kind::measured);
    noteLabel_->setEnabled(note_->isEnabled());
    noteLabel_->setText(k == Kind::measured ? tr("&Note on the measurement (optional):") : tr("&Basis:"));
    // A text basis needs its text.
    buttons_->button(QDialogButtonBox::Ok)->setEnabled(k != Kind::text || !note_->toPlainText().trimmed().isEmpty());
    if (k == Kind::text) {
        connect(note_, &QPlainTextEdit::textChanged, this, &BasisDialog::updateEnabled, Qt::UniqueConnection);
    }
}

void BasisDialog::retranslate() {
    const InputSpec& spec = model_.spec(input_);
    // The symbol in the source's notation, as the sheet shows it (v_C0, φ₁).
    const QString symbol = spec.isChoice() ? coreText(spec.name)
                                           : typeset::texToPlainText(QString::fromStdString(spec.texSymbol()));
    setWindowTitle(tr("Basis of %1").arg(symbol));
    const QString what = spec.isChoice() ? coreText(spec.name) : QStringLiteral("%1 — %2").arg(symbol, coreText(spec.name));
    const QString question = tr("Where does this value come from? The basis is saved with the case and printed in the report.");
    intro_->setText(QStringLiteral("<b>%1</b><br>%2").arg(what.toHtmlEscaped(), question.toHtmlEscaped()));
    intro_->setAccessibleName(what + QLatin1Char('\n') + question);
    none_->setText(tr("&Not given"));
    text_->setText(tr("&Text (a document, a record, a reference)"));
    measured_->setText(tr("&Measured"));
    annex_->setText(state_.basis.valid() ? tr("&Annex B: %1").arg(annexBasisText(state_.basis)) : tr("&Annex B"));
    buttons_->button(QDialogButtonBox::Cancel)->setText(tr("Cancel"));
    updateEnabled();
}

} // namespace crashspeed::ui
