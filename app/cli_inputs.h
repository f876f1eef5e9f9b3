// A form and its inputs named on the command line, for eval and batch alike:
// the messages for an unknown form or parameter, and the parsing of a value.
#pragma once

#include "form.h"
#include "message.h"
#include "value_parse.h"

#include <QString>

#include <string>
#include <string_view>
#include <vector>

namespace crashspeed::cli {

// The UTF-8 bytes of a text.
std::string utf8(const QString& text);

// "mu, sp, h": the ids of the inputs.
std::string joinIds(const std::vector<InputSpec>& inputs);

// "form = "x" is not a known form: the forms are …"; "…" is not a parameter of ….
Message unknownFormMessage(std::string_view id);
Message unknownParameterMessage(const FormSpec& form, std::string_view name);

// parseInputValue, plus a clear message for the Monte Carlo syntax MEAN~SD.
ParsedValue parseValue(const InputSpec& input, std::string_view text);

} // namespace crashspeed::cli
