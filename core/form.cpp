#include "form.h"

#include "expr.h"
#include "tr.h"
#include "units.h"

#include <cmath>

namespace crashspeed {

double InputSpec::unitFactor(std::string_view unit) {
    if (unit == "deg") {
        return units::kRadiansPerDegree;
    }
    if (unit == "%") {
        return 0.01;
    }
    if (unit == "km/h") {
        return 1.0 / 3.6;
    }
    return 1.0;
}

double InputSpec::evaluationFactor(std::string_view unit) { return unit == "deg" ? 1.0 : unitFactor(unit); }

int InputSpec::choiceIndex(std::string_view choiceId) const {
    for (std::size_t i = 0; i < choices.size(); ++i) {
        if (choices[i].id == choiceId) {
            return static_cast<int>(i);
        }
    }
    return -1;
}

std::string InputSpec::texSymbol() const { return tex.empty() ? expr::texSymbol(symbol) : tex; }

std::string OutputSpec::texSymbol() const { return tex.empty() ? expr::texSymbol(symbol) : tex; }

int FormSpec::inputIndex(std::string_view inputId) const {
    for (std::size_t i = 0; i < inputs.size(); ++i) {
        if (inputs[i].id == inputId) {
            return static_cast<int>(i);
        }
    }
    return -1;
}

int FormSpec::mainOutputIndex() const {
    if (const int main = outputIndex(mainOutput); !mainOutput.empty() && main >= 0) {
        return main;
    }
    for (std::size_t k = 0; k < outputs.size(); ++k) {
        if (outputs[k].unit == "km/h") {
            return static_cast<int>(k);
        }
    }
    return 0;
}

std::vector<int> FormSpec::opinionOutputIndices() const {
    std::vector<int> indices;
    for (const std::string& output : opinionOutputs) {
        if (const int k = outputIndex(output); k >= 0) {
            indices.push_back(k);
        }
    }
    if (indices.empty()) {
        indices.push_back(mainOutputIndex());
    }
    return indices;
}

int FormSpec::outputIndex(std::string_view outputId) const {
    for (std::size_t i = 0; i < outputs.size(); ++i) {
        if (outputs[i].id == outputId) {
            return static_cast<int>(i);
        }
    }
    return -1;
}

std::vector<double> FormSpec::defaults() const {
    std::vector<double> values;
    values.reserve(inputs.size());
    for (const auto& input : inputs) {
        values.push_back(input.defaultValue);
    }
    return values;
}

std::optional<Message> validateInput(const InputSpec& input, double value) {
    if (input.contains(value)) {
        return std::nullopt;
    }
    if (!std::isfinite(value)) {
        return makeMessage(code::invalidNumber, input.id,
                           CS_TR("%1 = %2 is not a finite number"),
                           {input.id, formatNumber(value)});
    }
    if (input.isChoice()) {
        return makeMessage(code::invalidChoice, input.id,
                           CS_TR("%1: choice number %2 does not exist"),
                           {input.id, formatNumber(value)});
    }
    const std::string lower = (input.minOpen ? "> " : "≥ ") + formatNumber(input.min);
    const std::string upper = (input.maxOpen ? "< " : "≤ ") + formatNumber(input.max);
    const std::string unit = input.unit.empty() ? std::string() : " " + input.unit;
    const bool below = input.minOpen ? !(value > input.min) : !(value >= input.min);
    const char* text = below && *input.belowMinimum != '\0'
                           ? input.belowMinimum
                           : CS_TR("%1 = %2%3 is outside its valid range: it must be %4 and %5%3");
    return makeMessage(code::outOfRange, input.id, text, {input.id, formatNumber(value), unit, lower, upper});
}

Message invertedRange(const std::string& inputId, double lo, double hi) {
    return makeMessage(code::invalidNumber, inputId,
                       CS_TR("%1 = %2..%3 is not a valid range: its lower end %2 exceeds its upper end %3; write the lower end first, %3..%2"),
                       {inputId, formatNumber(lo), formatNumber(hi)});
}

// One string literal each, on one line: ui/extract_core_strings.cmake finds them so.
namespace belowMinimum {
const char* const slidingAdhesion = CS_TR("%1 = %2%3 is outside its valid range: it must be %4 and %5%3; with a sliding adhesion coefficient of 0 a sliding car would never stop, so a slide distance gives no speed (for a car that did not slide after the impact, enter its slide distance as 0)");
const char* const correctionFactor = CS_TR("%1 = %2%3 is outside its valid range: it must be %4 and %5%3; a correction factor of 0 would mean that no wheel brakes, so a slide distance gives no speed (for a car that did not slide after the impact, enter its slide distance as 0)");
const char* const friction = CS_TR("%1 = %2%3 is outside its valid range: it must be %4 and %5%3; with a friction coefficient of 0 a sliding body would not come to rest (on an uphill grade it would stop only for an instant and slide back), so the distance to its rest position gives no speed");
const char* const rollingResistance = CS_TR("%1 = %2%3 is outside its valid range: it must be %4 and %5%3; with a rolling resistance coefficient of 0 the car would roll on after landing without stopping, so the distance to its rest position gives no speed");
const char* const launchFactor = CS_TR("%1 = %2%3 is outside its valid range: it must be %4 and %5%3; η is the ratio of the pedestrian's launch speed to the common post-impact speed (eq. (4), about 1): at 0 the pedestrian would not be thrown and eq. (24) divides by η, and the model is not meant for η below 0.2");
} // namespace belowMinimum

EvalResult evaluate(const FormSpec& form, const std::vector<double>& values, bool wantSteps, bool quiet) {
    EvalResult result;
    result.quiet = quiet;
    if (values.size() != form.inputs.size()) {
        result.fail(makeMessage(code::unknownParameter, "",
                                CS_TR("%1 expects %2 inputs, got %3"),
                                {form.id, std::to_string(form.inputs.size()),
                                 std::to_string(values.size())}));
        return result;
    }
    std::array<double, 32> si;  // NOLINT: every used element is written below
    if (values.size() > si.size()) {
        result.fail(makeMessage(code::unknownParameter, "", CS_TR("too many inputs")));
        return result;
    }
    for (std::size_t i = 0; i < values.size(); ++i) {
        const InputSpec& input = form.inputs[i];
        if (!input.contains(values[i])) {
            result.fail(*validateInput(input, values[i]));
            return result;
        }
        si[i] = values[i] * input.toEvaluation();
    }
    form.evaluate(si.data(), result, wantSteps);
    // An intermediate quantity that overflows is left out of the steps.
    std::erase_if(result.steps, [](const Step& step) { return !std::isfinite(step.value); });
    if (!result.ok()) {
        result.definedMask = 0;
        return result;
    }
    const std::uint32_t all = form.outputs.size() >= 32 ? ~0U : (1U << form.outputs.size()) - 1U;
    for (std::size_t i = 0; i < form.outputs.size(); ++i) {
        const int index = static_cast<int>(i);
        if (result.defined(index) && !std::isfinite(result.values[i])) {
            result.definedMask = 0;
            result.fail(makeMessage(code::noSolution, "",
                                    CS_TR("%1 has no finite value for these inputs"),
                                    {form.outputs[i].id}));
            return result;
        }
        if (!quiet && result.definedMask != all && !result.defined(index)) {
            bool explained = false;
            for (const auto& w : result.warnings) {
                explained = explained || (w.code == code::undefinedOutput && w.parameter == form.outputs[i].id);
            }
            if (!explained) {
                result.warn(makeMessage(code::undefinedOutput, form.outputs[i].id,
                                        CS_TR("%1 is undefined for these inputs"),
                                        {form.outputs[i].id}));
            }
        }
    }
    return result;
}

} // namespace crashspeed
