// Chained calculations (issue #17): an input of one calculation may take its
// value from an output of another calculation of the same case (row 9's v →
// gbt-braking's v_end → gbt-time-distance's v0). The chain is evaluated in
// order, and its bands are joint: the band of a downstream output is its true
// minimum and maximum over the box of ALL primary ranged inputs of the chain
// (band_search.h, the search of every band), not an interval pushed from step
// to step, which would lose the correlation of inputs shared upstream.
#pragma once

#include "band.h"
#include "message.h"
#include "montecarlo.h"

#include <optional>
#include <variant>
#include <vector>

namespace crashspeed {

// Where a linked input takes its value: output `output` of calculation `from`
// (indices into the chain's steps).
struct ChainLink {
    int from = -1;
    int output = -1;
};

struct ChainStep {
    const FormSpec* form = nullptr;
    std::vector<InputValue> values;               // one per input; a linked input's entry is ignored
    std::vector<std::optional<ChainLink>> links;  // one per input, or empty (no links)
    int number = 0;  // the calculation's number in messages (1-based); 0: its place in the steps

    const std::optional<ChainLink>& link(std::size_t input) const;
};

struct ChainResult {
    std::optional<Message> error;         // a link that cannot be (cycle, unit, index)
    std::vector<int> order;               // the steps in chain order: each after those it takes from
    std::vector<BandedResult> results;    // per step (by step index): nominal, joint bands
    std::vector<std::vector<InputValue>> inputs;  // per step: the values evaluated, links resolved
    int samples = 0;                      // points of the joint search
    int failedSamples = 0;                // of those, points where some step had no solution
};

// Checks every link: to an existing calculation and output, onto a numeric
// input, with the same unit on both sides, and no cycle. Returns the chain
// order (stable: unlinked steps keep their places) or the first problem.
std::variant<std::vector<int>, Message> chainOrder(const std::vector<ChainStep>& steps);

// The primary ranged inputs one joint search takes at most (its grid has
// 2^k points beyond 12; band_search.h).
inline constexpr int kMaxJointRanges = 12;

// Evaluates the chain at its nominal values, in chain order (a linked input
// gets the upstream output's nominal value, and its band as the input's
// range for display), and, when any primary input is ranged, searches the
// joint box for every output's extremes. A step whose upstream has no value
// fails with a message naming the link; a chain with more than
// kMaxJointRanges primary ranged inputs fails whole, saying so.
ChainResult evaluateChain(const std::vector<ChainStep>& steps, bool wantSteps = false);

// The chain as one model for the Monte Carlo run (montecarlo.h): its inputs
// are every step's inputs, step by step (a linked input's distribution is
// ignored: it takes the value of the upstream output of the same sample), its
// outputs every step's outputs, step by step; each sample is drawn once and
// pushed through the whole chain. A step without a solution for a sample
// leaves its outputs (and those downstream) undefined for that sample. steps
// must be in a valid chain order (chainOrder) and outlive the model.
SampledModel chainModel(const std::vector<ChainStep>& steps, std::vector<int> order);

// Where input `input` / output `output` of step `step` stands in chainModel.
std::size_t chainInputIndex(const std::vector<ChainStep>& steps, std::size_t step, std::size_t input);
std::size_t chainOutputIndex(const std::vector<ChainStep>& steps, std::size_t step, std::size_t output);

} // namespace crashspeed
