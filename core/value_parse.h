// Parses an input value as written on the command line or in a CSV cell:
// a C-locale number, a range LO..HI, or a choice word (INTERFACE.md).
#pragma once

#include "band.h"
#include "form.h"

#include <optional>
#include <string_view>

namespace crashspeed {

struct ParsedValue {
    std::optional<InputValue> value;
    std::optional<Message> error;  // invalid-number, invalid-choice or out-of-range
};

// Parses a C-locale floating-point number (no spaces, no locale separators,
// finite only). nullopt when the text is not such a number.
std::optional<double> parseNumber(std::string_view text);

ParsedValue parseInputValue(const InputSpec& input, std::string_view text);

} // namespace crashspeed
