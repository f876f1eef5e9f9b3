// Which inputs of a calculation its formula uses with the choices as they
// are: y10 and y11 of Table A.1 row 1 count only with Fig. A.1 (x1 = y10/y11
// × (x10 + x11)/2), not with Fig. A.2 (x1 = (x10 + x11)/2). The panel
// disables the others and says why; the report leaves them out.
//
// The rule reads the form's derivation (core/derivation.h), the second
// statement of its calculation that tests/test_derivation.cpp proves equal
// to evaluate: an input no cell refers to (a choice input: that selects
// nothing) is unused when another option of one choice input brings it in,
// and that choice is the reason. An input unused with every option is one
// the form never uses (InputSpec::used false) or one only a value's branch
// leaves out: it stays used (never disabled on a guess).
#pragma once

#include "casefile/case_model.h"
#include "casefile/case_text.h"

#include "form.h"

#include <QString>

#include <vector>

namespace crashspeed::casefile {

struct InputUse {
    bool used = true;
    // Unused: the choice input whose option leaves it out; -1 when the form
    // never uses it (InputSpec::used false).
    int because = -1;
    friend bool operator==(const InputUse&, const InputUse&) = default;
};

// One entry per input of the form, for these values (display units, choices
// as indices, InputValue::value of each input).
std::vector<InputUse> inputUse(const FormSpec& form, const std::vector<double>& values);
std::vector<InputUse> inputUse(const Calculation& calculation, const FormSpec& form);

// Why an input is unused, as a sentence ("not used with “Fig. A.2: x1 = (x10
// + x11)/2”" / "选择“图 A.2：…”时不使用"); empty when it is used.
QString unusedReason(const FormSpec& form, const std::vector<double>& values, const InputUse& use,
                     Language lang = interfaceLanguage());

} // namespace crashspeed::casefile
