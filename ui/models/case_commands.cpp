#include "models/case_commands.h"

#include "models/case_document.h"

namespace crashspeed::ui {

bool sameUserState(const InputState& a, const InputState& b) {
    return a.text == b.text && a.ranged == b.ranged && a.loText == b.loText && a.hiText == b.hiText &&
           a.choice == b.choice && a.basis == b.basis && a.measured == b.measured && a.basisNote == b.basisNote && a.link == b.link;
}

void DocumentCommand::redo() {
    redo_();
    doc_->changed();
}

void DocumentCommand::undo() {
    undo_();
    doc_->changed();
}

void InputCommand::redo() { doc_->applyInput(formId_, input_, after_); }
void InputCommand::undo() { doc_->applyInput(formId_, input_, before_); }

void UncertaintyCommand::redo() { doc_->applyUncertainty(formId_, after_); }
void UncertaintyCommand::undo() { doc_->applyUncertainty(formId_, before_); }

bool InputCommand::mergeWith(const QUndoCommand* other) {
    const auto* o = static_cast<const InputCommand*>(other);  // same id: same class
    const bool typing = kind_ == InputEdit::text || kind_ == InputEdit::low || kind_ == InputEdit::high;
    if (!typing || session_ < 0 || o->formId_ != formId_ || o->input_ != input_ || o->kind_ != kind_ ||
        o->session_ != session_) {
        return false;
    }
    after_ = o->after_;
    setObsolete(sameUserState(before_, after_));
    return true;
}

bool UncertaintyCommand::mergeWith(const QUndoCommand* other) {
    const auto* o = static_cast<const UncertaintyCommand*>(other);
    if (what_.isEmpty() || o->formId_ != formId_ || o->what_ != what_) {
        return false;
    }
    after_ = o->after_;
    setObsolete(before_ == after_);
    return true;
}

} // namespace crashspeed::ui
