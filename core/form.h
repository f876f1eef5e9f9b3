// Form descriptors: each calculation form described once, as data, with one
// evaluate entry. The CLI, the GUI, case files, reports and tests use these.
#pragma once

#include "message.h"

#include <array>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace crashspeed {

inline constexpr int kMaxOutputs = 16;

struct Choice {
    std::string id;     // stable id, e.g. "a2"
    const char* label;  // English, CS_TR-marked
};

struct InputSpec {
    std::string id;          // stable parameter id (INTERFACE.md)
    std::string symbol;      // e.g. "μ", "v_C0"
    std::string tex;         // LaTeX symbol; empty: expr::texSymbol(symbol) (texSymbol() below)
    std::string unit;        // display unit: "km/h", "kg", "m", "s", "deg", "%", "m/s²", ""
    const char* name = "";         // English, CS_TR-marked
    const char* description = "";  // English, CS_TR-marked
    double defaultValue = 0;
    double min = 0;
    double max = 0;
    bool minOpen = false;  // true: the minimum itself is not allowed
    bool maxOpen = false;
    std::vector<Choice> choices;  // non-empty: a choice parameter (value = index)
    const char* section = "";     // spreadsheet section, e.g. "INPUT", CS_TR-marked
    bool used = true;             // false: kept for a uniform interface, no effect
    std::string source;           // where the parameter comes from (equation, row)
    std::string annexTable;       // GB/T 33195 Annex B table offering values ("B.1"…"B.5")
    // The out-of-range message for a value below the minimum (or at an open
    // one) when it should say why that bound is not lower, e.g. why a
    // coefficient cannot be 0 (belowMinimum:: below); empty: the plain one.
    // CS_TR-marked, with validateInput's arguments.
    const char* belowMinimum = "";

    bool isChoice() const { return !choices.empty(); }
    // Factor from the display unit to SI (deg -> rad, % -> fraction, km/h -> m/s).
    double toSI() const { return siFactor > 0 ? siFactor : unitFactor(unit); }
    static double unitFactor(std::string_view unit);
    double siFactor = 0;  // cached unitFactor(unit), filled in by the registry
    // Factor from the display unit to what a form's evaluate receives: SI,
    // except that angles stay in degrees, so that the forms' trigonometry
    // (units::sinDeg, cosDeg, tanDeg) is exact at multiples of 90°.
    double toEvaluation() const { return evalFactor > 0 ? evalFactor : evaluationFactor(unit); }
    static double evaluationFactor(std::string_view unit);
    double evalFactor = 0;  // cached evaluationFactor(unit), filled in by the registry
    // Inline: evaluate() checks every input of every evaluation with it.
    bool contains(double value) const {
        if (!std::isfinite(value)) {
            return false;
        }
        if (isChoice()) {
            return value >= 0 && value < static_cast<double>(choices.size()) &&
                   value == std::floor(value);
        }
        const bool aboveMin = minOpen ? value > min : value >= min;
        const bool belowMax = maxOpen ? value < max : value <= max;
        return aboveMin && belowMax;
    }
    int choiceIndex(std::string_view choiceId) const;  // -1 when unknown
    // The one display symbol in LaTeX: tex, or the default from symbol.
    std::string texSymbol() const;
};

struct OutputSpec {
    std::string id;
    std::string symbol;
    std::string tex;  // LaTeX symbol; empty: expr::texSymbol(symbol) (texSymbol() below)
    std::string unit;
    const char* name = "";
    const char* description = "";
    const char* section = "";

    std::string texSymbol() const;
};

// One intermediate quantity of a calculation, for the step-by-step view.
struct Step {
    // A root of an equation the form solves (the quadratic (39), the quartic
    // (45), eq. (43)) is listed with its status, for the panel's "Solutions":
    // usedRoot, the root the results use; root, another physical root (a
    // solution the results do not use, e.g. given as theta_alt); rejectedRoot,
    // a root that is no solution (extraneous, negative, outside the geometry:
    // ERRATA.md B17), with the reason in its status.
    enum class Kind { quantity, root, usedRoot, rejectedRoot };
    std::string symbol;
    const char* name;  // CS_TR-marked
    double value;
    std::string unit;
    Kind kind = Kind::quantity;
    Message status;  // a root's status in words ("used by the results", "extraneous: …")

    bool isRoot() const { return kind != Kind::quantity; }
};

// The result of one evaluation. Output values are in display units.
struct EvalResult {
    std::array<double, kMaxOutputs> values;  // zeroed by the constructor
    std::uint32_t definedMask = 0;
    std::vector<Message> warnings;
    std::vector<Step> steps;
    std::optional<Message> error;
    bool quiet = false;  // warnings are not collected (band search, Monte Carlo, batch)

    // Zeroes the values two at a time: a plain values{} becomes a `rep stos`
    // of the whole object, which cost about 8 % of a throw-searle evaluation.
    static_assert(kMaxOutputs % 2 == 0);
    EvalResult() noexcept {
        for (std::size_t i = 0; i < kMaxOutputs; i += 2) {
            values[i] = 0.0;
            values[i + 1] = 0.0;
        }
    }

    bool ok() const { return !error.has_value(); }
    bool wantsWarnings() const { return !quiet; }
    bool defined(int i) const { return (definedMask >> i) & 1U; }
    std::optional<double> output(int i) const {
        return defined(i) ? std::optional<double>(values[static_cast<std::size_t>(i)])
                          : std::nullopt;
    }
    void set(int i, double v) {
        values[static_cast<std::size_t>(i)] = v;
        definedMask |= 1U << i;
    }
    void warn(Message m) {
        if (!quiet) {
            warnings.push_back(std::move(m));
        }
    }
    void fail(Message m) { error = std::move(m); }
    void step(std::string symbol, const char* name, double value, std::string unit,
              Step::Kind kind = Step::Kind::quantity) {
        steps.push_back(Step{std::move(symbol), name, value, std::move(unit), kind, {}});
    }
    // A root with its status in words (Step::Kind).
    void root(std::string symbol, const char* name, double value, Step::Kind kind, Message status) {
        steps.push_back(Step{std::move(symbol), name, value, "", kind, std::move(status)});
    }
};

// Adapter from SI inputs (in the descriptor's input order; angles in degrees,
// InputSpec::toEvaluation) to display outputs.
// wantSteps asks for the intermediate quantities (Step) as well.
using EvaluateFn = void (*)(const double* si, EvalResult& result, bool wantSteps);

// Writes a form's derivation (derivation.h): the cells after the inputs.
class DerivationBuilder;
using DeriveFn = void (*)(DerivationBuilder& builder);

struct FormSpec {
    std::string id;
    const char* title = "";  // English, CS_TR-marked
    std::string titleZh;     // the standard's / glossary's Chinese title
    // What the navigator shows (INTERFACE.md `short_title`, `short_title_zh`):
    // at most 32 and 14 characters, unique across forms, naming the figure or
    // the Table A.1 row.
    std::string shortTitle;
    std::string shortTitleZh;
    std::string reference;   // e.g. "GB/T 33195-2016 Table A.1 row 9"
    std::string group;       // "batista" or "gbt"
    const char* formula = "";  // the formula as text, CS_TR-marked
    std::vector<InputSpec> inputs;
    std::vector<OutputSpec> outputs;
    std::vector<const char*> notes;   // CS_TR-marked
    std::vector<std::string> errata;  // erratum ids (errata.h) that touch this form
    EvaluateFn evaluate = nullptr;
    DeriveFn derive = nullptr;  // nullptr: no derivation yet
    std::string mainInput;  // the main measured quantity (charts' default x)
    std::string mainOutput;  // the main result (the case list's); empty: the first speed, else the first output
    // What a drafted 鉴定意见 states (report_opinion.cpp): the speeds of the
    // vehicles, not the intermediate quantities; empty: the main result.
    std::vector<std::string> opinionOutputs;

    int mainOutputIndex() const;  // mainOutput's index, else the first output in km/h, else 0
    std::vector<int> opinionOutputIndices() const;  // opinionOutputs' indices, else {mainOutputIndex()}

    int inputIndex(std::string_view inputId) const;    // -1 when unknown
    int outputIndex(std::string_view outputId) const;  // -1 when unknown
    std::vector<double> defaults() const;
};

// Validates the inputs (display units, choices as indices) against their
// ranges, converts them to SI and evaluates. Never returns a non-finite output:
// a non-finite value becomes an error.
// quiet: warnings are not collected, for callers that evaluate many points
// and show none of them (the band search, Monte Carlo samples).
EvalResult evaluate(const FormSpec& form, const std::vector<double>& values,
                    bool wantSteps = false, bool quiet = false);

// Checks one input value against its parameter; nullopt when valid.
std::optional<Message> validateInput(const InputSpec& input, double value);

// An inverted range LO..HI (LO > HI) is a malformed range, whatever its ends
// (code invalid-number: exit 2 of the CLI, INTERFACE.md); the message names
// both ends. The one rule of the CLI's values, CSV cells, bands and the Monte
// Carlo's uniform inputs (and so of case files and the GUI's fields that
// check a distribution's shape).
Message invertedRange(const std::string& inputId, double lo, double hi);

// Out-of-range messages that say why a coefficient's 0 is refused (issue
// #12: zero is accepted only where it is a physical limit for which the
// formula still holds, e.g. no rolling resistance of the struck car in
// Table A.1 row 2). Arguments as validateInput's: %1 id, %2 value, %3 unit,
// %4 the lower and %5 the upper bound.
namespace belowMinimum {
extern const char* const slidingAdhesion;    // φ of a car that slid after the impact
extern const char* const correctionFactor;   // k, 7.5.2
extern const char* const friction;           // μ of a body that slid to rest
extern const char* const rollingResistance;  // f of a car that rolled to rest (row 11)
extern const char* const launchFactor;       // Batista's η
} // namespace belowMinimum

} // namespace crashspeed
