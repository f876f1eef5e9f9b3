// The registry of all calculation forms, in navigator order.
#pragma once

#include "form.h"

#include <string_view>
#include <vector>

namespace crashspeed {

const std::vector<FormSpec>& forms();
const FormSpec* findForm(std::string_view id);

// Defined by each family of forms (forms_batista.cpp, forms_gbt.cpp: Table A.1).
std::vector<FormSpec> batistaForms();
std::vector<FormSpec> gbtForms();
std::vector<FormSpec> gbtBrakingForms();  // GB/T 33195 5.2, forms_gbt_braking.cpp

} // namespace crashspeed
