// Recomputing a case's results from its inputs, through the core.
#pragma once

#include "casefile/case_model.h"

#include "band.h"
#include "form.h"
#include "montecarlo.h"

#include <QStringList>

#include <functional>

#include <vector>

namespace crashspeed::casefile {

struct CalculationOutcome {
    const FormSpec* form = nullptr;  // null: unknown form (never for a validated case)
    std::vector<InputValue> values;  // in the form's input order
    BandedResult result;             // result.nominal.error set when it failed
    bool ok() const { return form != nullptr && result.nominal.ok(); }
};

// The core's input values of a calculation (choices as indices). Inputs that
// are missing or unknown take the form's defaults (never for a validated case).
std::vector<InputValue> inputValues(const Calculation& calculation, const FormSpec& form);

// Evaluates one calculation on its own (with bands when an input is a
// range); a linked input takes its entry's value (resolveLinks). A
// calculation of a case: evaluateInCase (case_chain.h).
CalculationOutcome evaluateCalculation(const Calculation& calculation, bool wantSteps = false);
// Every calculation of the case, in the case's order, each in its chain
// (case_chain.cpp: each calculation evaluated once).
std::vector<CalculationOutcome> evaluateCase(const Case& c, bool wantSteps = false);

// The Monte Carlo set-up of a calculation's uncertainty: its listed inputs
// with their distributions, the others fixed at their nominal values (a
// choice at its index, a range at its midpoint); correlations by input index.
// threads 0: every core. The result is the same for any thread count.
MonteCarloSetup monteCarloSetup(const Uncertainty& uncertainty, const FormSpec& form,
                                const std::vector<InputValue>& values, int threads = 0);
// Whether a list of percentiles can be reported and kept: 1 to
// limits::kMaxPercentiles of them, each 0 to 100 (core percentileProblem).
// Empty when it can; else what is wrong, as a sentence. The rule of case
// files and of the GUI's percentile field.
QString percentilesProblem(const std::vector<double>& percents);
// Runs the calculation's kept uncertainty set-up (nullopt: it keeps none, or
// its form is unknown). progress as runMonteCarlo takes it: called from the
// run's threads with the fraction done; returning false cancels the run.
std::optional<MonteCarloResult> runUncertainty(const Calculation& calculation, int threads = 0,
                                               const std::function<bool(double)>& progress = {});

// The results to record in a file.
RecordedResults recordResults(const CalculationOutcome& outcome, const QString& version,
                              const QString& commit);

// Differences between the recorded and today's results of calculation
// `index` (0-based), one sentence each. Values agree when they differ by at
// most 1e-9 relative (1e-12 absolute near zero).
QStringList compareWithRecorded(const Calculation& calculation, int index,
                                const CalculationOutcome& today);

} // namespace crashspeed::casefile
