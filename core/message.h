// A user-visible message: a stable code, the parameter it concerns, and an
// English template with %1..%n arguments that the UI may translate.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace crashspeed {

// Stable error and warning codes (INTERFACE.md "Errors and exit codes").
namespace code {
inline constexpr const char* unknownForm = "unknown-form";
inline constexpr const char* unknownParameter = "unknown-parameter";
inline constexpr const char* invalidNumber = "invalid-number";
inline constexpr const char* invalidChoice = "invalid-choice";
inline constexpr const char* outOfRange = "out-of-range";
inline constexpr const char* noSolution = "no-solution";
inline constexpr const char* invalidLink = "invalid-link";  // a chained input's link (chain.h)
// warning codes
inline constexpr const char* applicability = "applicability";
inline constexpr const char* bound = "bound";
inline constexpr const char* printedReading = "printed-reading";
inline constexpr const char* undefinedOutput = "undefined-output";
inline constexpr const char* bandPartial = "band-partial";
inline constexpr const char* erratum = "erratum";
} // namespace code

struct Message {
    std::string code;
    std::string parameter;          // parameter id, or empty
    const char* text = "";          // English template, marked with CS_TR
    std::vector<std::string> args;  // substituted for %1, %2, ...

    // The English sentence with its arguments substituted.
    std::string english() const;
};

// Formats a double for messages: shortest round-trip form, C locale.
std::string formatNumber(double value);

Message makeMessage(std::string code, std::string parameter, const char* text,
                    std::vector<std::string> args = {});

// At most 40 bytes of a user-supplied text for a message, cut at a UTF-8
// character boundary ("…" marks the cut).
std::string excerpt(std::string_view text);

// Substitutes %1..%9 in a template (shared by english() and the UI).
std::string substitute(const std::string& pattern, const std::vector<std::string>& args);

} // namespace crashspeed
