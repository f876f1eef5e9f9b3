// Between a panel's view-model and a case's calculation: an input as typed
// (InputState) and as stored in the case file (casefile::InputEntry).
#pragma once

#include "casefile/case_model.h"
#include "models/form_model.h"

#include <vector>

namespace crashspeed::ui {

// The stored form of an input: its last valid value (a number, a range or a
// choice) and its basis.
casefile::InputEntry entryFromState(const InputSpec& spec, const InputState& state);
// The input as a panel shows it: texts in the shortest exact form.
InputState stateFromEntry(const InputSpec& spec, const casefile::InputEntry& entry);

casefile::Basis basisFromState(const InputState& state);
void setStateBasis(InputState& state, const casefile::Basis& basis);

// A whole calculation from a panel's model (label and notes empty).
casefile::Calculation calculationFromModel(const FormModel& model);
// The panel states of a calculation, one per input of the form.
std::vector<InputState> statesFromCalculation(const FormSpec& form, const casefile::Calculation& calculation);

} // namespace crashspeed::ui
