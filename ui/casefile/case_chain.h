// A case's chained calculations (issue #17): an input linked to an output of
// another calculation (InputEntry::link) takes that output's value, and the
// bands and Monte Carlo runs go through the chain jointly (core/chain.h).
// Every function here reads the whole case, because a calculation's results
// depend on those it takes inputs from.
#pragma once

#include "casefile/case_eval.h"

#include "message.h"

#include <optional>
#include <vector>

namespace crashspeed::casefile {

// The first link of the case that cannot be: to a calculation or output
// that does not exist, onto a choice, between different units, or a cycle.
std::optional<Message> linkProblem(const Case& c);

// The calculations in chain order (each after those it takes inputs from;
// otherwise in the case's order). With a broken link: the case's order.
std::vector<int> chainOrder(const Case& c);

// Calculation `index` and every calculation it takes inputs from, directly
// or not, in chain order; {index} for an unlinked calculation.
std::vector<int> upstreamOf(const Case& c, int index);

// Whether `downstream` may take an input from `upstream`: `upstream` takes
// none from `downstream`, directly or not (no cycle), and no chain grows
// beyond limits::kMaxChain calculations.
bool mayLink(const Case& c, int downstream, int upstream);

// Calculation `index` evaluated in its case: linked inputs take the nominal
// value of the upstream output, and every band is the true extreme over the
// box of all primary ranged inputs of its chain. The outcome's values show a
// linked input at the upstream output's value and band.
CalculationOutcome evaluateInCase(const Case& c, int index, bool wantSteps = false);

// Fills in every linked input's entry from the upstream output: kind Value
// at the output's nominal value, min and max its band (both the value when
// it has none). The file keeps only the link; an entry read alone
// (evaluateCalculation) then gives the nominal results. An upstream without
// a value leaves the entry as it is.
void resolveLinks(Case& c);

// A Monte Carlo run of calculation `index` through its chain: each sample
// draws the primary inputs of every calculation upstream (from that
// calculation's kept set-up; an input it does not list is fixed at its
// nominal value) and pushes them through the chain. N, the seed and the
// percentiles are those of calculation `index`'s set-up.
struct ChainUncertainty {
    std::vector<int> calculations;  // the chain, in chain order (the last is `index`)
    MonteCarloResult result;        // outputs of every calculation of the chain, in that order
    // The statistics of calculation `calculations[k]`'s output `output`.
    const std::optional<OutputStatistics>& output(const Case& c, std::size_t k, std::size_t output) const;
};
// nullopt: calculation `index` keeps no set-up, or its chain has a broken link.
std::optional<ChainUncertainty> runChainUncertainty(const Case& c, int index, int threads = 0,
                                                    const std::function<bool(double)>& progress = {});
// The same run, as the statistics of calculation `index`'s own outputs.
std::optional<MonteCarloResult> runUncertainty(const Case& c, int index, int threads = 0,
                                               const std::function<bool(double)>& progress = {});

} // namespace crashspeed::casefile
