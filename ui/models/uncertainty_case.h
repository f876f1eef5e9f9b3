// Between a panel's uncertainty set-up (UncertaintyModel, whose parameters
// may follow the panel's values) and the set-up a case calculation keeps
// (casefile::Uncertainty, every parameter written out).
#pragma once

#include "casefile/case_model.h"
#include "models/uncertainty_model.h"

#include <optional>
#include <vector>

namespace crashspeed::ui {

// The set-up as the case keeps it, for the panel's values: nullopt unless
// the model is kept. Lists every uncertain (not fixed) input with its
// parameters, and the correlations the Monte Carlo run uses (two different
// normal inputs, r strictly between −1 and 1, each pair once).
std::optional<casefile::Uncertainty> keptUncertainty(const UncertaintyModel& model, const std::vector<InputValue>& values);

// The model's state for a calculation's set-up (none: the default state).
// A listed distribution that equals what the model would suggest for the
// value follows the value again; any other is kept as typed; an input the
// set-up does not list is fixed at its value.
UncertaintyModel::State uncertaintyState(const FormSpec& form, const std::optional<casefile::Uncertainty>& kept,
                                         const std::vector<InputValue>& values);

} // namespace crashspeed::ui
