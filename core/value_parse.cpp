#include "value_parse.h"

#include "tr.h"

#include <charconv>
#include <cmath>
#include <string>

namespace crashspeed {

std::optional<double> parseNumber(std::string_view text) {
    if (text.empty() || text.size() > 64) {
        return std::nullopt;
    }
    // from_chars accepts "inf" and "nan"; only digits, sign, '.', 'e' are numbers here.
    for (char c : text) {
        const bool allowed = (c >= '0' && c <= '9') || c == '.' || c == '-' || c == '+' ||
                             c == 'e' || c == 'E';
        if (!allowed) {
            return std::nullopt;
        }
    }
    std::string_view body = text;
    if (body.front() == '+') {
        body.remove_prefix(1);  // from_chars rejects a leading '+'
        if (body.empty() || body.front() == '-' || body.front() == '+') {
            return std::nullopt;
        }
    }
    double value = 0;
    const auto [end, ec] = std::from_chars(body.data(), body.data() + body.size(), value);
    if (ec != std::errc() || end != body.data() + body.size() || !std::isfinite(value)) {
        return std::nullopt;
    }
    return value;
}

namespace {


Message notANumber(const InputSpec& input, std::string_view text) {
    const std::string unit = input.unit.empty() ? std::string() : " (" + input.unit + ")";
    return makeMessage(code::invalidNumber, input.id,
                       CS_TR("%1 = \"%2\" is not a number: write a number such as 0.6 or 1e3%3, or a range LO..HI"),
                       {input.id, excerpt(text), unit});
}

} // namespace

ParsedValue parseInputValue(const InputSpec& input, std::string_view text) {
    ParsedValue out;
    if (input.isChoice()) {
        const int index = input.choiceIndex(text);
        if (index < 0) {
            std::string allowed;
            for (const auto& choice : input.choices) {
                allowed += (allowed.empty() ? "" : ", ") + choice.id;
            }
            out.error = makeMessage(code::invalidChoice, input.id,
                                    CS_TR("%1 = \"%2\" is not one of the choices: %3"),
                                    {input.id, excerpt(text), allowed});
            return out;
        }
        out.value = InputValue::fixed(index);
        return out;
    }
    const auto dots = text.find("..");
    if (dots != std::string_view::npos) {
        const auto lo = parseNumber(text.substr(0, dots));
        const auto hi = parseNumber(text.substr(dots + 2));
        if (!lo || !hi) {
            out.error = notANumber(input, text);
            return out;
        }
        if (*lo > *hi) {  // malformed, before the ends are checked against the valid range
            out.error = invertedRange(input.id, *lo, *hi);
            return out;
        }
        for (double endpoint : {*lo, *hi}) {
            if (auto problem = validateInput(input, endpoint)) {
                out.error = std::move(problem);
                return out;
            }
        }
        out.value = InputValue::range(*lo, *hi);
        return out;
    }
    const auto number = parseNumber(text);
    if (!number) {
        out.error = notANumber(input, text);
        return out;
    }
    if (auto problem = validateInput(input, *number)) {
        out.error = std::move(problem);
        return out;
    }
    out.value = InputValue::fixed(*number);
    return out;
}

} // namespace crashspeed
