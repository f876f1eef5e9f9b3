#include "registry.h"

#include "find_by.h"

namespace crashspeed {

const std::vector<FormSpec>& forms() {
    static const std::vector<FormSpec> all = [] {
        std::vector<FormSpec> list = batistaForms();
        for (auto* family : {gbtForms, gbtBrakingForms}) {
            for (auto& form : family()) {
                list.push_back(std::move(form));
            }
        }
        for (auto& form : list) {
            for (auto& input : form.inputs) {
                input.siFactor = InputSpec::unitFactor(input.unit);
                input.evalFactor = InputSpec::evaluationFactor(input.unit);
            }
        }
        return list;
    }();
    return all;
}

const FormSpec* findForm(std::string_view id) { return findBy(forms(), &FormSpec::id, id); }

} // namespace crashspeed
