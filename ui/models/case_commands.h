// The undo commands of the case document. Each redo() applies its change
// (through the document, which announces it), the first time as every time;
// undo() applies the state before. Typing in one field merges into one step.
#pragma once

#include "models/form_model.h"
#include "models/uncertainty_model.h"

#include <QString>
#include <QUndoCommand>

#include <functional>

namespace crashspeed::ui {

class CaseDocument;

// What the user entered in an input (not its validation): equal states are
// one undo step of nothing.
bool sameUserState(const InputState& a, const InputState& b);

// A command of the document: what redo and undo do, as functions.
class DocumentCommand : public QUndoCommand {
public:
    DocumentCommand(CaseDocument* doc, const QString& text, std::function<void()> redo, std::function<void()> undo)
        : QUndoCommand(text), doc_(doc), redo_(std::move(redo)), undo_(std::move(undo)) {}
    void redo() override;
    void undo() override;

private:
    CaseDocument* doc_;
    std::function<void()> redo_, undo_;
};

// An edit of one input of a panel (and of the calculation it is bound to):
// redo sets the input as edited, undo as it was, each time the same way.
// Consecutive keystrokes in one field merge into one step.
class InputCommand : public QUndoCommand {
public:
    InputCommand(CaseDocument* doc, QString formId, int input, InputState before, InputState after, InputEdit kind,
                 int session, const QString& text)
        : QUndoCommand(text), doc_(doc), formId_(std::move(formId)), input_(input), before_(std::move(before)),
          after_(std::move(after)), kind_(kind), session_(session) {}

    void redo() override;
    void undo() override;
    int id() const override { return 1; }
    bool mergeWith(const QUndoCommand* other) override;

private:
    CaseDocument* doc_;
    QString formId_;
    int input_;
    InputState before_, after_;
    InputEdit kind_;
    int session_;
};

// An edit of a panel's uncertainty set-up (and of its calculation's).
class UncertaintyCommand : public QUndoCommand {
public:
    UncertaintyCommand(CaseDocument* doc, QString formId, UncertaintyModel::State before, UncertaintyModel::State after,
                       QString what, const QString& text)
        : QUndoCommand(text), doc_(doc), formId_(std::move(formId)), before_(std::move(before)), after_(std::move(after)),
          what_(std::move(what)) {}
    void redo() override;
    void undo() override;
    int id() const override { return 2; }
    bool mergeWith(const QUndoCommand* other) override;

private:
    CaseDocument* doc_;
    QString formId_;
    UncertaintyModel::State before_, after_;
    QString what_;
};

} // namespace crashspeed::ui
