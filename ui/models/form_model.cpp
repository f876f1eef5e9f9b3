#include "models/form_model.h"

#include "models/core_text.h"
#include "models/number_format.h"
#include "models/number_parse.h"

#include "casefile/input_use.h"

namespace crashspeed::ui {
namespace {

struct Checked {
    std::optional<double> value;
    InputProblem problem = InputProblem::none;
};

InputProblem problemOf(ParseProblem problem) {
    switch (problem) {
    case ParseProblem::empty: return InputProblem::empty;
    case ParseProblem::notANumber: return InputProblem::notANumber;
    case ParseProblem::twoSeparators: return InputProblem::twoSeparators;
    case ParseProblem::none: break;
    }
    return InputProblem::none;
}

// One end of a range field (the Range button's minimum and maximum).
Checked check(const InputSpec& spec, const QString& text) {
    const ParsedNumber parsed = parseNumberText(text);
    if (parsed.problem != ParseProblem::none) {
        return {std::nullopt, problemOf(parsed.problem)};
    }
    if (!spec.contains(*parsed.value)) {
        return {parsed.value, InputProblem::outOfRange};
    }
    return {parsed.value, InputProblem::none};
}

} // namespace

FormModel::FormModel(const FormSpec& form) : form_(&form), inputs_(defaultInputs()) {
    evaluate();
}

std::vector<InputState> FormModel::defaultInputs() const {
    std::vector<InputState> out(form_->inputs.size());
    for (int i = 0; i < static_cast<int>(out.size()); ++i) {
        const InputSpec& s = spec(i);
        InputState& state = out[static_cast<std::size_t>(i)];
        if (s.isChoice()) {
            state.choice = static_cast<int>(s.defaultValue);
        } else {
            state.text = formatInput(s.defaultValue);
            state.loText = state.text;
            state.hiText = state.text;
        }
        state.value = InputValue::fixed(s.defaultValue);
    }
    return out;
}

void FormModel::validate(int i, InputState& state) const {
    const InputSpec& s = spec(i);
    state.problem = InputProblem::none;
    state.problemText.clear();
    if (s.isChoice()) {
        state.value = InputValue::fixed(state.choice);
        return;
    }
    if (state.link) {
        return;  // the upstream output's value and band, as the document resolved them
    }
    if (!state.ranged) {
        validateTyped(s, state);
        return;
    }
    const Checked lo = check(s, state.loText);
    const Checked hi = check(s, state.hiText);
    if (lo.problem != InputProblem::none) {
        state.problem = lo.problem;
        state.problemText = state.loText;
        return;
    }
    if (hi.problem != InputProblem::none) {
        state.problem = hi.problem;
        state.problemText = state.hiText;
        return;
    }
    if (*lo.value > *hi.value) {
        state.problem = InputProblem::inverted;
        return;
    }
    state.value = InputValue::range(*lo.value, *hi.value);
}

// The one field: a number, or a range in any notation (parseValueText),
// whose ends then also become the range fields' texts.
void FormModel::validateTyped(const InputSpec& s, InputState& state) {
    const ParsedValueText typed = parseValueText(state.text);
    state.problemText = state.text;
    if (typed.range) {
        const auto ends = splitRangeText(state.text);
        state.loText = ends->first.trimmed();
        state.hiText = ends->second.trimmed();
    }
    if (typed.problem != ParseProblem::none) {
        state.problem = typed.range && typed.problem == ParseProblem::empty ? InputProblem::incompleteRange
                                                                             : problemOf(typed.problem);
        if (typed.range && typed.problem != ParseProblem::empty) {
            state.problemText = typed.bad;
        }
        return;
    }
    for (const auto& [end, text] : {std::pair{*typed.lo, &state.loText}, std::pair{*typed.hi, &state.hiText}}) {
        if (!s.contains(end)) {
            state.problem = InputProblem::outOfRange;
            state.problemText = typed.range ? *text : state.text;
            return;
        }
    }
    if (!typed.range) {
        state.value = InputValue::fixed(*typed.lo);
    } else if (*typed.lo > *typed.hi) {
        state.problem = InputProblem::inverted;
    } else {
        state.value = InputValue::range(*typed.lo, *typed.hi);
    }
}

// An Annex B basis stays when the value is typed over: it then reads
// "modified from Table B.x …" (annexValueModified), and undo brings back
// the cell's value.
InputState FormModel::revalidated(int i, InputState state) const {
    validate(i, state);
    return state;
}

InputState FormModel::withText(int i, const QString& text) const {
    InputState state = input(i);
    state.text = text;
    return revalidated(i, std::move(state));
}

InputState FormModel::withRanged(int i, bool ranged) const {
    InputState state = input(i);
    if (ranged && !state.ranged && state.valid() && !state.value.ranged()) {
        // A new range starts as the current value at both ends (a range
        // typed in the field keeps its ends).
        state.loText = state.text;
        state.hiText = state.text;
    }
    if (!ranged && state.ranged && state.valid() && state.value.ranged()) {
        state.text = formatInput(state.value.value);  // the midpoint
    }
    state.ranged = ranged;
    return revalidated(i, std::move(state));
}

InputState FormModel::withRangeText(int i, const QString& lo, const QString& hi) const {
    InputState state = input(i);
    state.loText = lo;
    state.hiText = hi;
    return revalidated(i, std::move(state));
}

InputState FormModel::withChoice(int i, int index) const {
    InputState state = input(i);
    state.choice = index;
    validate(i, state);
    return state;
}

std::optional<InputState> FormModel::withAnnexChoice(int i, const AnnexChoice& choice) const {
    const auto* cell = annexCell(choice);
    if (cell == nullptr || !cell->has_value() || spec(i).isChoice()) {
        return std::nullopt;
    }
    InputState state = input(i);
    const AnnexValue v = **cell;
    state.loText = formatInput(v.min);
    state.hiText = formatInput(v.max);
    state.text = formatInput((v.min + v.max) / 2);
    state.ranged = v.min != v.max;
    validate(i, state);
    if (!state.valid()) {
        return std::nullopt;
    }
    state.basis = choice;
    state.measured = false;
    state.basisNote.clear();
    return state;
}

InputState FormModel::withBasisNote(int i, bool measured, const QString& note) const {
    InputState state = input(i);
    state.basis = AnnexChoice{};
    state.measured = measured;
    state.basisNote = note;
    return state;
}

void FormModel::store(int i, const InputState& from) {
    InputState& state = inputs_[static_cast<std::size_t>(i)];
    state.text = from.text;
    state.ranged = from.ranged;
    state.loText = from.loText;
    state.hiText = from.hiText;
    state.choice = from.choice;
    state.basis = from.basis;
    state.measured = from.measured;
    state.basisNote = from.basisNote;
    state.link = from.link;
    // The last valid value too, so that an invalid text keeps the value it
    // had (and the case keeps).
    state.value = from.value;
    validate(i, state);
}

void FormModel::setInput(int i, const InputState& state) {
    const std::vector<casefile::InputUse> usedBefore = use_;
    store(i, state);
    evaluate();
    // A choice that changes which inputs are used changes their rows too.
    emit inputChanged(usedBefore != use_ ? -1 : i);
    emit evaluated();
}

void FormModel::setInputs(const std::vector<InputState>& states) {
    for (int i = 0; i < inputCount() && i < static_cast<int>(states.size()); ++i) {
        store(i, states[static_cast<std::size_t>(i)]);
    }
    evaluate();
    emit inputChanged(-1);
    emit evaluated();
}

bool FormModel::setText(int i, const QString& text) {
    setInput(i, withText(i, text));
    return input(i).valid();
}

bool FormModel::setRanged(int i, bool ranged) {
    setInput(i, withRanged(i, ranged));
    return input(i).valid();
}

bool FormModel::setRangeText(int i, const QString& lo, const QString& hi) {
    setInput(i, withRangeText(i, lo, hi));
    return input(i).valid();
}

void FormModel::setChoice(int i, int index) { setInput(i, withChoice(i, index)); }

bool FormModel::applyAnnexChoice(int i, const AnnexChoice& choice) {
    const std::optional<InputState> state = withAnnexChoice(i, choice);
    if (state) {
        setInput(i, *state);
    }
    return state.has_value();
}

void FormModel::setBasisNote(int i, bool measured, const QString& note) { setInput(i, withBasisNote(i, measured, note)); }

void FormModel::resetDefaults() { setInputs(defaultInputs()); }

QString FormModel::problemMessage(int i) const {
    const InputState& state = input(i);
    const InputSpec& s = spec(i);
    const QString allowed = allowedRangeText(s);
    switch (state.problem) {
    case InputProblem::none:
        return {};
    case InputProblem::empty:
        return tr("%1 is empty: enter a number, allowed %2.").arg(displaySymbol(s), allowed);
    case InputProblem::notANumber:
        return tr("%1: “%2” is not a number. Allowed: %3; the decimal separator may be “.” or “,”; a range is written LO..HI, LO~HI or LO–HI.")
            .arg(displaySymbol(s), state.problemText, allowed);
    case InputProblem::incompleteRange:
        return tr("%1: the range “%2” lacks an end: write both, as LO..HI, LO~HI or LO–HI (allowed %3).")
            .arg(displaySymbol(s), state.problemText, allowed);
    case InputProblem::twoSeparators:
        return tr("%1: “%2” has more than one separator. Write one decimal separator (“.” or “,”) and no thousands separators.")
            .arg(displaySymbol(s), state.problemText);
    case InputProblem::outOfRange:
        // Below a minimum whose reason the core gives (why a coefficient
        // cannot be 0): the core's message, which says why.
        if (*s.belowMinimum != '\0') {
            if (const auto value = parseNumberText(state.problemText).value) {
                if (const auto m = validateInput(s, *value); m && m->text == s.belowMinimum) {
                    return messageText(*m, form_);
                }
            }
        }
        return tr("%1 = %2 is outside the allowed range %3.")
            .arg(displaySymbol(s), state.problemText, allowed);
    case InputProblem::inverted:
        return tr("%1: the range is inverted; the minimum %2 must not exceed the maximum %3.")
            .arg(displaySymbol(s), state.loText, state.hiText);
    }
    return {};
}

int FormModel::firstInvalid() const {
    for (int i = 0; i < inputCount(); ++i) {
        if (!input(i).valid() && isUsed(i)) {
            return i;
        }
    }
    return -1;
}

bool FormModel::anyRanged() const {
    for (int i = 0; i < inputCount(); ++i) {
        if (!spec(i).isChoice() && (input(i).ranged || input(i).value.ranged())) {
            return true;
        }
    }
    return false;
}

std::vector<InputValue> FormModel::values() const {
    std::vector<InputValue> out;
    out.reserve(inputs_.size());
    for (const auto& state : inputs_) {
        // A linked input's band is its upstream's: the chain's joint
        // evaluation and Monte Carlo draw it from there, so here it is
        // fixed at its nominal value (not a range of this form's own).
        out.push_back(state.link ? InputValue::fixed(state.value.value) : state.value);
    }
    return out;
}

std::vector<double> FormModel::nominalValues() const {
    std::vector<double> out;
    out.reserve(inputs_.size());
    for (const auto& state : inputs_) {
        out.push_back(state.value.value);
    }
    return out;
}

bool FormModel::isUsed(int i) const {
    return i < 0 || static_cast<std::size_t>(i) >= use_.size() || use_[static_cast<std::size_t>(i)].used;
}

QString FormModel::unusedReason(int i) const {
    if (isUsed(i)) {
        return {};
    }
    return casefile::unusedReason(*form_, useChoices_, use_[static_cast<std::size_t>(i)]);
}

// Which inputs the choices leave out, again only when a choice changed.
void FormModel::updateUse() {
    std::vector<double> choices = nominalValues();
    for (int i = 0; i < inputCount(); ++i) {
        if (!spec(i).isChoice()) {
            choices[static_cast<std::size_t>(i)] = spec(i).defaultValue;
        }
    }
    if (choices != useChoices_ || use_.empty()) {
        useChoices_ = std::move(choices);
        use_ = casefile::inputUse(*form_, useChoices_);
    }
}

void FormModel::evaluate() {
    updateUse();
    if (firstInvalid() >= 0) {
        evaluation_ = Evaluation{};
        return;
    }
    std::optional<BandedResult> joint = evaluator_ ? evaluator_(*this) : std::nullopt;
    evaluation_.result = joint ? std::move(*joint) : evaluateWithBands(*form_, values(), true);
    evaluation_.current = true;
}

void FormModel::reevaluate() {
    evaluate();
    emit evaluated();
}

QString FormModel::evaluationProblem() const {
    if (const int bad = firstInvalid(); bad >= 0) {
        return tr("Results are not current: %1").arg(problemMessage(bad));
    }
    if (evaluation_.current && evaluation_.result.nominal.error) {
        return tr("No result: %1").arg(messageText(*evaluation_.result.nominal.error, form_));
    }
    return {};
}

} // namespace crashspeed::ui
