// `eval ... --mc N`: Monte Carlo value syntax and the "mc" statistics of
// every output (INTERFACE.md "Monte Carlo").
#pragma once

#include "band.h"
#include "form.h"
#include "montecarlo.h"

#include <QJsonObject>

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace crashspeed::cli {

struct McOptions {
    std::uint64_t samples = 0;  // 0: no Monte Carlo
    std::uint64_t seed = 1;
    std::vector<std::string> correlations;  // "A,B=R"
    std::vector<double> extraPercentiles;   // besides 5, 50, 95
};

// Parses a value that may use the sampling syntax: LO..HI (uniform),
// MEAN~SD (normal, truncated to the valid range), tri:MIN,MODE,MAX
// (triangular); anything else is parsed as usual and stays fixed.
// Fills the nominal value/range for the ordinary evaluation as well.
struct McParsed {
    std::optional<Distribution> distribution;
    std::optional<InputValue> value;
    std::optional<Message> error;
};
McParsed parseMcValue(const InputSpec& input, std::string_view text);

// True when the text uses a sampling-only syntax (MEAN~SD or tri:).
bool usesSamplingSyntax(std::string_view text);

// Runs the Monte Carlo analysis and adds "mc" to every output of the eval
// document (and "distribution" to every sampled input). On an invalid set-up,
// returns the error.
std::optional<Message> addMonteCarlo(const FormSpec& form, const std::vector<Distribution>& distributions,
                                     const McOptions& options, QJsonObject& document);
// Adds a finished run's "mc" statistics, "distribution"s and "monte_carlo"
// to an eval document (shared by eval --mc and case).
void addMonteCarloResult(const FormSpec& form, const MonteCarloSetup& setup, const MonteCarloResult& result,
                         QJsonObject& document);

} // namespace crashspeed::cli
