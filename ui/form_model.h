// The view-model of one form panel: the text of every input as typed, its
// parsed value or the reason it is invalid, its Annex B basis, and the last
// evaluation (with bands). No widgets: the tests drive it directly.
#pragma once

#include "annex_format.h"
#include "band.h"
#include "form.h"

#include <QCoreApplication>
#include <QString>

#include <optional>
#include <vector>

namespace crashspeed::ui {

enum class InputProblem { none, empty, notANumber, twoSeparators, outOfRange, inverted };

struct InputState {
    QString text;  // the fixed value as typed
    bool ranged = false;
    QString loText, hiText;  // the range as typed
    int choice = 0;          // choice parameters: index of the choice
    InputProblem problem = InputProblem::none;
    QString problemText;  // the offending text (for the message)
    InputValue value;     // the last valid value
    AnnexChoice basis;    // where the value came from, when from Annex B
    // The basis in words (取值依据) when it is not an Annex B cell: measured
    // (basisNote is then the optional note) or free text (basisNote).
    bool measured = false;
    QString basisNote;

    bool valid() const { return problem == InputProblem::none; }
};

// Which part of an input an edit changed (names and merges undo steps).
enum class InputEdit { text, low, high, range, choice, annex, basis };

class FormModel {
    Q_DECLARE_TR_FUNCTIONS(crashspeed::ui::FormModel)

public:
    explicit FormModel(const FormSpec& form);

    const FormSpec& form() const { return *form_; }
    int inputCount() const { return static_cast<int>(inputs_.size()); }
    const InputState& input(int i) const { return inputs_[static_cast<std::size_t>(i)]; }
    const InputSpec& spec(int i) const { return form_->inputs[static_cast<std::size_t>(i)]; }

    // Each setter re-validates the input; true when it is now valid.
    bool setText(int i, const QString& text);
    bool setRanged(int i, bool ranged);
    bool setRangeText(int i, const QString& lo, const QString& hi);
    void setChoice(int i, int index);
    // Fills the input from an Annex B cell (a range, or a value when the cell
    // holds one number) and records the cell as the value's basis.
    bool applyAnnexChoice(int i, const AnnexChoice& choice);
    // Sets the basis given in words: free text, or measured with a note; an
    // Annex B basis is dropped. measured false and an empty note: no basis.
    void setBasisNote(int i, bool measured, const QString& note);
    void resetDefaults();

    // Puts back what the user entered in input i (texts, range, choice,
    // basis) as recorded in state, and re-validates it (undo, opening a
    // case's calculation).
    void restoreInput(int i, const InputState& state);
    const std::vector<InputState>& inputs() const { return inputs_; }

    // Why input i is invalid, in the current language; empty when valid.
    QString problemMessage(int i) const;
    // The first invalid input, or -1.
    int firstInvalid() const;
    bool anyRanged() const;

    // Evaluates the form (with bands when any input is a range) if every
    // input is valid; otherwise the evaluation is marked not current.
    void evaluate();

    struct Evaluation {
        bool current = false;  // false: an input is invalid, nothing is shown
        BandedResult result;   // when current (result.nominal.error: no solution)
        bool ok() const { return current && result.nominal.ok(); }
    };
    const Evaluation& evaluation() const { return evaluation_; }
    // Why the results are not shown, in the current language; empty when ok.
    QString evaluationProblem() const;

    // The values used by the last evaluation (nominal, display units).
    std::vector<InputValue> values() const;
    std::vector<double> nominalValues() const;
    int indexOf(std::string_view inputId) const { return form_->inputIndex(inputId); }

private:
    void validate(int i);
    void dropStaleBasis(int i);

    const FormSpec* form_;
    std::vector<InputState> inputs_;
    Evaluation evaluation_;
};

} // namespace crashspeed::ui
