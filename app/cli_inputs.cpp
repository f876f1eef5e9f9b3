// A form and its inputs named on the command line (cli_inputs.h).
#include "cli_inputs.h"

#include "cli_montecarlo.h"

#include "registry.h"

namespace crashspeed::cli {

std::string utf8(const QString& text) {
    const QByteArray bytes = text.toUtf8();
    return std::string(bytes.constData(), static_cast<std::size_t>(bytes.size()));
}

std::string joinIds(const std::vector<InputSpec>& inputs) {
    std::string out;
    for (const auto& input : inputs) {
        out += (out.empty() ? "" : ", ") + input.id;
    }
    return out;
}

Message unknownFormMessage(std::string_view id) {
    std::string all;
    for (const auto& form : forms()) {
        all += (all.empty() ? "" : ", ") + form.id;
    }
    return makeMessage(code::unknownForm, "",
                       "form = \"%1\" is not a known form: the forms are %2 (see crashspeed-cli list)",
                       {excerpt(id), all});
}

Message unknownParameterMessage(const FormSpec& form, std::string_view name) {
    return makeMessage(code::unknownParameter, excerpt(name),
                       "\"%1\" is not a parameter of %2: its parameters are %3",
                       {excerpt(name), form.id, joinIds(form.inputs)});
}

ParsedValue parseValue(const InputSpec& input, std::string_view text) {
    if (!input.isChoice() && usesSamplingSyntax(text)) {
        ParsedValue out;
        out.error = makeMessage(
            code::invalidNumber, input.id,
            "%1 = \"%2\" is a distribution (MEAN~SD or tri:MIN,MODE,MAX), which needs Monte Carlo sampling: add --mc N, or write a number such as 0.6 or a range LO..HI",
            {input.id, excerpt(text)});
        return out;
    }
    return parseInputValue(input, text);
}

} // namespace crashspeed::cli
