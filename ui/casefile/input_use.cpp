#include "casefile/input_use.h"

#include "casefile/case_eval.h"

#include "derivation.h"

#include <set>
#include <string>

namespace crashspeed::casefile {
namespace {

// The inputs the derivation at these values refers to (numeric inputs by
// its cells, choice inputs by the options taken); nullopt when it has no
// cells (an error at these values).
std::optional<std::set<std::string>> referenced(const FormSpec& form, const std::vector<double>& values) {
    const Derivation d = derive(form, values);
    if (!d.ok() || d.cells.empty()) {
        return std::nullopt;
    }
    std::set<std::string> ids;
    for (const auto& cell : d.cells) {
        if (!cell.isInput()) {
            for (auto& id : cell.expr.references()) {
                ids.insert(std::move(id));
            }
        }
    }
    for (const auto& choice : d.choices) {
        ids.insert(choice.input);
    }
    return ids;
}

// The references at these choices: at the form's defaults first (the rule
// then depends on the choices alone), else at the values themselves.
std::optional<std::set<std::string>> referencedWith(const FormSpec& form, const std::vector<double>& values) {
    std::vector<double> atDefaults = form.defaults();
    for (std::size_t i = 0; i < form.inputs.size() && i < values.size(); ++i) {
        if (form.inputs[i].isChoice()) {
            atDefaults[i] = values[i];
        }
    }
    if (auto ids = referenced(form, atDefaults)) {
        return ids;
    }
    return referenced(form, values);
}

bool isChoiceIndex(const InputSpec& spec, double value) {
    return value >= 0 && value < static_cast<double>(spec.choices.size());
}

} // namespace

std::vector<InputUse> inputUse(const FormSpec& form, const std::vector<double>& values) {
    std::vector<InputUse> use(form.inputs.size());
    for (std::size_t i = 0; i < form.inputs.size(); ++i) {
        use[i].used = form.inputs[i].used;
    }
    if (values.size() != form.inputs.size()) {
        return use;
    }
    const auto now = referencedWith(form, values);
    if (!now) {
        return use;
    }
    for (std::size_t i = 0; i < form.inputs.size(); ++i) {
        if (!use[i].used || now->contains(form.inputs[i].id)) {
            continue;
        }
        // Which choice's other option brings it in.
        for (std::size_t c = 0; c < form.inputs.size() && use[i].used; ++c) {
            const InputSpec& choice = form.inputs[c];
            if (c == i || !choice.isChoice() || !isChoiceIndex(choice, values[c])) {
                continue;
            }
            for (std::size_t option = 0; option < choice.choices.size(); ++option) {
                if (static_cast<double>(option) == values[c]) {
                    continue;
                }
                std::vector<double> other = values;
                other[c] = static_cast<double>(option);
                if (const auto then = referencedWith(form, other); then && then->contains(form.inputs[i].id)) {
                    use[i] = InputUse{false, static_cast<int>(c)};
                    break;
                }
            }
        }
    }
    return use;
}

std::vector<InputUse> inputUse(const Calculation& calculation, const FormSpec& form) {
    std::vector<double> values;
    for (const auto& v : inputValues(calculation, form)) {
        values.push_back(v.value);
    }
    return inputUse(form, values);
}

QString unusedReason(const FormSpec& form, const std::vector<double>& values, const InputUse& use, Language lang) {
    const bool zh = lang == Language::Chinese;
    if (use.used) {
        return {};
    }
    const auto c = static_cast<std::size_t>(use.because);
    if (use.because < 0 || c >= form.inputs.size() || c >= values.size() ||
        !isChoiceIndex(form.inputs[c], values[c])) {
        return zh ? QStringLiteral("本计算式不使用此参数") : QStringLiteral("not used by this form's formula");
    }
    const QString option = coreText(form.inputs[c].choices[static_cast<std::size_t>(values[c])].label, lang);
    return zh ? QStringLiteral("选择“%1”时不使用").arg(option) : QStringLiteral("not used with “%1”").arg(option);
}

} // namespace crashspeed::casefile
