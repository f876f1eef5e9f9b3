// The texts of a panel's messages, for its message view and the copied
// results: the warnings of the current evaluation, the form's notes and
// errata, and the Annex B bases of its inputs.
#pragma once

#include "models/form_model.h"

#include <QStringList>

namespace crashspeed::ui {

QStringList warningTexts(const FormModel& model);
QStringList noteTexts(const FormSpec& form);
QStringList errataTexts(const FormSpec& form);
QStringList basisTexts(const FormModel& model);

// The basis of an input as the panel shows it: the Annex B cell ("modified
// from …" once typed over), "measured: tape, 3 readings", or the free text;
// empty for none.
QString inputBasisText(const InputState& state);

} // namespace crashspeed::ui
