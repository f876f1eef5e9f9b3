// Fuzzes parseNumber and parseInputValue (core/value_parse.h) for every input
// of every form. Byte 0 picks the form, byte 1 the input; the rest is the text.
// Invariants: a number is finite and reads back; a parsed value is inside its
// parameter's range (both ends of a range, and the nominal midpoint between
// them); an error names the parameter; valid UTF-8 in, valid UTF-8 out.
#include "fuzz_support.h"

#include "registry.h"
#include "value_parse.h"

#include <charconv>
#include <string>

using namespace crashspeed;
using crashspeed::fuzz::validUtf8;

namespace {

void checkNumber(std::string_view text) {
    const auto number = parseNumber(text);
    if (!number) {
        return;
    }
    FUZZ_CHECK(std::isfinite(*number), "parseNumber returned a non-finite value");
    FUZZ_CHECK(!text.empty() && text.size() <= 64, "parseNumber accepted an empty or over-long text");
    for (char c : text) {
        const bool allowed = (c >= '0' && c <= '9') || c == '.' || c == '-' || c == '+' || c == 'e' || c == 'E';
        FUZZ_CHECK(allowed, "parseNumber accepted a character that is not part of a C-locale number");
    }
    // The shortest form reads back to the same double.
    char buffer[64];
    const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, *number);
    FUZZ_CHECK(ec == std::errc(), "to_chars failed");
    const auto again = parseNumber(std::string_view(buffer, static_cast<std::size_t>(end - buffer)));
    FUZZ_CHECK(again && *again == *number, "a parsed number does not round-trip");
}

void checkInputValue(const InputSpec& input, std::string_view text) {
    const ParsedValue parsed = parseInputValue(input, text);
    FUZZ_CHECK(parsed.value.has_value() != parsed.error.has_value(), "exactly one of value and error");
    if (parsed.error) {
        const Message& m = *parsed.error;
        FUZZ_CHECK(m.code == code::invalidNumber || m.code == code::invalidChoice || m.code == code::outOfRange,
                   m.code.c_str());
        FUZZ_CHECK(m.parameter == input.id, "the error does not name the parameter");
        const std::string sentence = m.english();
        FUZZ_CHECK(!sentence.empty(), "empty error sentence");
        if (validUtf8(text)) {
            FUZZ_CHECK(validUtf8(sentence), "valid UTF-8 text gave an error sentence that is not valid UTF-8");
        }
        return;
    }
    const InputValue& v = *parsed.value;
    FUZZ_CHECK(std::isfinite(v.value), "non-finite nominal value");
    FUZZ_CHECK(input.contains(v.value), "nominal value outside the parameter's range");
    if (input.isChoice()) {
        FUZZ_CHECK(!v.ranged(), "a choice parsed as a range");
        FUZZ_CHECK(input.choices[static_cast<std::size_t>(v.value)].id == text, "wrong choice");
        return;
    }
    FUZZ_CHECK(v.lo.has_value() == v.hi.has_value(), "half a range");
    if (v.ranged()) {
        FUZZ_CHECK(*v.lo <= *v.hi, "inverted range accepted");
        FUZZ_CHECK(input.contains(*v.lo) && input.contains(*v.hi), "range end outside the parameter's range");
        FUZZ_CHECK(*v.lo <= v.value && v.value <= *v.hi, "the nominal value is not inside its range");
        // The midpoint is within a few ulps of (lo + hi)/2.
        const double mid = *v.lo / 2 + *v.hi / 2;
        FUZZ_CHECK(std::abs(v.value - mid) <= 8 * std::numeric_limits<double>::epsilon() * std::abs(mid) +
                                                   std::numeric_limits<double>::denorm_min(),
                   "the nominal value of a range is not its midpoint");
    } else {
        const auto number = parseNumber(text);
        FUZZ_CHECK(number && *number == v.value, "a fixed value differs from parseNumber");
    }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size < 2) {
        return 0;
    }
    const FormSpec& form = fuzz::formOf(data[0]);
    const InputSpec& input = form.inputs[data[1] % form.inputs.size()];
    const std::string_view text(reinterpret_cast<const char*>(data + 2), size - 2);
    checkNumber(text);
    checkInputValue(input, text);
    // The same text as every other kind of parameter of this form.
    for (const auto& other : form.inputs) {
        if (&other != &input && other.isChoice() != input.isChoice()) {
            checkInputValue(other, text);
            break;
        }
    }
    return 0;
}
