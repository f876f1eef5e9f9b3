#include "models/case_bridge.h"

#include "models/number_format.h"

#include <cmath>

namespace crashspeed::ui {

casefile::Basis basisFromState(const InputState& state) {
    if (state.basis.valid()) {
        return casefile::Basis::annex(QString::fromStdString(state.basis.table), state.basis.row, state.basis.column);
    }
    if (state.measured) {
        return casefile::Basis::measured(state.basisNote);
    }
    if (!state.basisNote.trimmed().isEmpty()) {
        return casefile::Basis::fromText(state.basisNote);
    }
    return casefile::Basis::none();
}

void setStateBasis(InputState& state, const casefile::Basis& basis) {
    state.basis = AnnexChoice{};
    state.measured = false;
    state.basisNote.clear();
    switch (basis.kind) {
    case casefile::Basis::Kind::None:
        break;
    case casefile::Basis::Kind::Text:
        state.basisNote = basis.text;
        break;
    case casefile::Basis::Kind::Measured:
        state.measured = true;
        state.basisNote = basis.text;
        break;
    case casefile::Basis::Kind::Annex:
        state.basis = AnnexChoice{basis.table.toStdString(), basis.row, basis.column};
        break;
    }
}

casefile::InputEntry entryFromState(const InputSpec& spec, const InputState& state) {
    const QString id = QString::fromStdString(spec.id);
    const casefile::Basis basis = basisFromState(state);
    if (spec.isChoice()) {
        const auto index = static_cast<std::size_t>(std::max(0, state.choice));
        const QString choice = index < spec.choices.size() ? QString::fromStdString(spec.choices[index].id) : QString();
        return casefile::InputEntry::choiceOf(id, choice, basis);
    }
    if (state.link) {
        // As resolveLinks fills it in: the upstream output's value, min and
        // max its band (both the value without one).
        casefile::InputEntry e = casefile::InputEntry::linked(id, state.link->calculation, state.link->output, basis);
        e.value = state.value.value;
        e.min = state.value.ranged() ? *state.value.lo : state.value.value;
        e.max = state.value.ranged() ? *state.value.hi : state.value.value;
        return e;
    }
    // The last valid value: while a field holds an unfinished text, the case
    // keeps what it had.
    if (state.value.ranged()) {
        return casefile::InputEntry::range(id, *state.value.lo, *state.value.hi, basis);
    }
    return casefile::InputEntry::number(id, state.value.value, basis);
}

InputState stateFromEntry(const InputSpec& spec, const casefile::InputEntry& entry) {
    InputState state;
    setStateBasis(state, entry.basis);
    if (spec.isChoice()) {
        state.choice = std::max(0, spec.choiceIndex(entry.choice.toStdString()));
        state.value = InputValue::fixed(state.choice);
        return state;
    }
    if (entry.link) {
        state.link = entry.link;
        state.text = formatInput(entry.value);
        state.loText = formatInput(entry.min);
        state.hiText = formatInput(entry.max);
        state.value = InputValue::fixed(entry.value);
        if (entry.min != entry.max) {
            state.value.lo = entry.min;
            state.value.hi = entry.max;
        }
        return state;
    }
    switch (entry.kind) {
    case casefile::InputEntry::Kind::Range:
        state.ranged = true;
        state.loText = formatInput(entry.min);
        state.hiText = formatInput(entry.max);
        state.value = InputValue::range(entry.min, entry.max);
        state.text = formatInput(state.value.value);
        break;
    case casefile::InputEntry::Kind::Value:
    case casefile::InputEntry::Kind::Choice:
        state.text = formatInput(entry.value);
        state.loText = state.text;
        state.hiText = state.text;
        state.value = InputValue::fixed(entry.value);
        break;
    }
    return state;
}

casefile::Calculation calculationFromModel(const FormModel& model) {
    casefile::Calculation c;
    c.formId = QString::fromStdString(model.form().id);
    for (int i = 0; i < model.inputCount(); ++i) {
        c.inputs.push_back(entryFromState(model.spec(i), model.input(i)));
    }
    return c;
}

std::vector<InputState> statesFromCalculation(const FormSpec& form, const casefile::Calculation& calculation) {
    std::vector<InputState> states;
    states.reserve(form.inputs.size());
    const casefile::Calculation defaults = casefile::newCalculation(form);
    for (std::size_t i = 0; i < form.inputs.size(); ++i) {
        const QString id = QString::fromStdString(form.inputs[i].id);
        const casefile::InputEntry* entry = calculation.input(id);
        states.push_back(stateFromEntry(form.inputs[i], entry != nullptr ? *entry : defaults.inputs[i]));
    }
    return states;
}

} // namespace crashspeed::ui
