// The view-model of one form panel: the text of every input as typed, its
// parsed value or the reason it is invalid, its Annex B basis, and the last
// evaluation (with bands). No widgets: the tests drive it directly.
//
// Every change of an input re-evaluates the form and is announced
// (inputChanged, then evaluated), so that every view follows the model. The
// panel does not change the model itself: it computes the state an edit
// would give (withText, withRanged, …) and asks the case document, whose undo
// command sets it (setInput), the first time as every time.
#pragma once

#include "models/annex_format.h"
#include "casefile/case_model.h"
#include "casefile/input_use.h"
#include "band.h"
#include "form.h"

#include <QObject>
#include <QString>

#include <functional>
#include <optional>
#include <algorithm>
#include <vector>

namespace crashspeed::ui {

enum class InputProblem { none, empty, notANumber, twoSeparators, outOfRange, inverted, incompleteRange };

struct InputState {
    // The value as typed in the one field: a number, or a range in any
    // notation ("0.45..0.55", "0.45～0.55", …; models/number_parse.h), whose
    // ends are then also loText and hiText. `ranged`: the two range fields
    // (the Range button) hold the value instead.
    QString text;
    bool ranged = false;
    QString loText, hiText;  // the range as typed in the range fields
    int choice = 0;          // choice parameters: index of the choice
    InputProblem problem = InputProblem::none;
    QString problemText;  // the offending text (for the message)
    InputValue value;     // the last valid value
    // Where the value came from, when from Annex B. It stays when the value
    // is typed over, marked modified (annexValueModified(basis, value)).
    AnnexChoice basis;
    // The basis in words (取值依据) when it is not an Annex B cell: measured
    // (basisNote is then the optional note) or free text (basisNote).
    bool measured = false;
    QString basisNote;
    // Taken from another calculation's output (issue #17): `value` is then
    // that output's nominal value and band (derived state the document
    // keeps following), `text` its exact form, and nothing is typed.
    std::optional<casefile::InputLink> link;

    bool valid() const { return problem == InputProblem::none; }
};

// Whether any of the inputs takes its value from another calculation.
inline bool anyLinked(const std::vector<InputState>& states) {
    return std::any_of(states.begin(), states.end(), [](const InputState& s) { return s.link.has_value(); });
}

// Which part of an input an edit changed (names and merges undo steps).
enum class InputEdit { text, low, high, range, choice, annex, basis, link };

class FormModel : public QObject {
    Q_OBJECT

public:
    explicit FormModel(const FormSpec& form);

    const FormSpec& form() const { return *form_; }
    int inputCount() const { return static_cast<int>(inputs_.size()); }
    const InputState& input(int i) const { return inputs_[static_cast<std::size_t>(i)]; }
    const InputSpec& spec(int i) const { return form_->inputs[static_cast<std::size_t>(i)]; }
    const std::vector<InputState>& inputs() const { return inputs_; }

    // What input i would be after an edit (validated; an Annex B basis is
    // kept, "modified" once the value leaves its cell). Nothing changes here.
    InputState withText(int i, const QString& text) const;
    InputState withRanged(int i, bool ranged) const;
    InputState withRangeText(int i, const QString& lo, const QString& hi) const;
    InputState withChoice(int i, int index) const;
    // Filled from an Annex B cell (a range, or a value when the cell holds
    // one number) with the cell as its basis; nothing when the cell is empty
    // or its value not allowed here.
    std::optional<InputState> withAnnexChoice(int i, const AnnexChoice& choice) const;
    // The basis given in words: free text, or measured with a note (an Annex
    // B basis is dropped). measured false and an empty note: no basis.
    InputState withBasisNote(int i, bool measured, const QString& note) const;
    // Every input at its default.
    std::vector<InputState> defaultInputs() const;

    // Sets what the user entered in input i (texts, range, choice, basis,
    // the last valid value) as recorded in state, re-validates it,
    // re-evaluates the form and announces both.
    void setInput(int i, const InputState& state);
    // All inputs at once (undo of a reset, opening a calculation): one evaluation.
    void setInputs(const std::vector<InputState>& states);

    // Shorthands of setInput(i, withX(i, …)); true when the input is now valid.
    bool setText(int i, const QString& text);
    bool setRanged(int i, bool ranged);
    bool setRangeText(int i, const QString& lo, const QString& hi);
    void setChoice(int i, int index);
    bool applyAnnexChoice(int i, const AnnexChoice& choice);
    void setBasisNote(int i, bool measured, const QString& note);
    void resetDefaults();

    // Why input i is invalid, in the current language; empty when valid.
    QString problemMessage(int i) const;
    // The first invalid input the formula uses, or -1 (an unused input's
    // text does not hold the results back).
    int firstInvalid() const;
    // Whether the formula uses input i with the choices as they are (y10 and
    // y11 of gbt-frontal only with Fig. A.1; casefile/input_use.h), and if
    // not why, in the current language ("not used with “Fig. A.2: …”").
    bool isUsed(int i) const;
    QString unusedReason(int i) const;
    bool anyRanged() const;

    // Evaluates the form (with bands when any input is a range) if every
    // input is valid; otherwise the evaluation is marked not current. Every
    // change does it already.
    void evaluate();
    // Evaluates again and announces it (an upstream calculation changed).
    void reevaluate();
    // Who evaluates instead of the form alone: the case document, for a
    // calculation with linked inputs (joint bands over its chain). nullopt
    // from it: the form alone.
    using Evaluator = std::function<std::optional<BandedResult>(const FormModel&)>;
    void setEvaluator(Evaluator evaluator) { evaluator_ = std::move(evaluator); }

    struct Evaluation {
        bool current = false;  // false: an input is invalid, nothing is shown
        BandedResult result;   // when current (result.nominal.error: no solution)
        bool ok() const { return current && result.nominal.ok(); }
    };
    const Evaluation& evaluation() const { return evaluation_; }
    // Why the results are not shown, in the current language; empty when ok.
    QString evaluationProblem() const;

    // The values used by the last evaluation (nominal, display units); a
    // linked input at its nominal value, without its upstream band.
    std::vector<InputValue> values() const;
    std::vector<double> nominalValues() const;
    int indexOf(std::string_view inputId) const { return form_->inputIndex(inputId); }

signals:
    // Input `input` changed (-1: all of them, or a choice changed which
    // inputs are used); evaluated() follows.
    void inputChanged(int input);
    void evaluated();

private:
    void validate(int i, InputState& state) const;
    static void validateTyped(const InputSpec& spec, InputState& state);
    InputState revalidated(int i, InputState state) const;
    void updateUse();
    void store(int i, const InputState& state);

    const FormSpec* form_;
    std::vector<InputState> inputs_;
    Evaluation evaluation_;
    std::vector<double> useChoices_;  // the choices use_ is for (numeric inputs at their defaults)
    std::vector<casefile::InputUse> use_;
    Evaluator evaluator_;
};

} // namespace crashspeed::ui
