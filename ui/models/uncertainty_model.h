// The uncertainty set-up of one form panel, without widgets: a distribution
// per input (fixed, uniform, normal truncated to the valid range, triangular),
// the correlations between normal inputs, N and the seed; the Monte Carlo
// set-up built from the panel's current values; and the tornado of each
// uncertain input's effect on one output (one input at a time).
#pragma once

#include "models/form_model.h"
#include "montecarlo.h"

#include <QCoreApplication>
#include <QString>

#include <optional>
#include <vector>

namespace crashspeed::ui {

using DistributionKind = Distribution::Kind;

// One input's uncertainty. Until the user types parameters, they follow the
// panel: a value is fixed, a range (LO..HI) is uniform on it, and a kind
// chosen without parameters is centred on the panel's value.
struct InputUncertainty {
    std::optional<DistributionKind> kind;  // nullopt: as the panel says (fixed or its range)
    std::optional<Distribution> custom;    // the parameters typed by the user
    friend bool operator==(const InputUncertainty& a, const InputUncertainty& b);
};

class UncertaintyModel {
    Q_DECLARE_TR_FUNCTIONS(crashspeed::ui::UncertaintyModel)

public:
    explicit UncertaintyModel(const FormSpec& form);

    const FormSpec& form() const { return *form_; }
    // Whether input i can be uncertain: a used numeric (not a choice) input.
    bool eligible(int i) const;
    std::vector<int> eligibleInputs() const;

    const InputUncertainty& input(int i) const { return inputs_[static_cast<std::size_t>(i)]; }
    // The kind of input i for the panel's value (its own, or the panel's).
    DistributionKind kind(int i, const InputValue& panel) const;
    // Chooses a kind; its parameters then follow the panel's value again.
    void setKind(int i, DistributionKind kind);
    // Parameters typed by the user (their kind is d.kind).
    void setCustom(int i, const Distribution& d);
    void resetInput(int i);  // back to the panel's value or range
    void resetAll();

    // The distribution of input i for the panel's value.
    Distribution distribution(int i, const InputValue& panel) const;
    // Parameters of a kind centred on the panel's value: a range gives the
    // uniform's and the triangular's ends and 4 standard deviations of the
    // normal; a single value ±10 % (5 % for the normal's sd), kept inside the
    // input's valid range.
    static Distribution suggested(DistributionKind kind, const InputSpec& spec, const InputValue& panel);

    struct Pair {
        int first = -1, second = -1;  // input indices
        double r = 0;
        friend bool operator==(const Pair&, const Pair&) = default;
    };
    std::vector<Pair> correlations;
    std::uint64_t samples = 20000;
    std::uint64_t seed = 1;
    int threads = 0;  // 0: every core
    // Whether the set-up is kept with the panel's case calculation (saved in
    // the case file and printed in the report).
    bool kept = false;

    // Everything the user set, for undo and for the case (not the threads).
    struct State {
        std::vector<InputUncertainty> inputs;
        std::vector<Pair> correlations;
        std::uint64_t samples = 20000;
        std::uint64_t seed = 1;
        bool kept = false;
        std::vector<double> percentiles = defaultPercentiles();
        friend bool operator==(const State&, const State&) = default;
    };
    State state() const { return {inputs_, correlations, samples, seed, kept, percentiles}; }
    void setState(const State& s);
    static std::vector<double> defaultPercentiles();  // 2.5, 5, 25, 50, 75, 95, 97.5
    std::vector<double> percentiles = defaultPercentiles();  // reported (a case file may keep others)

    struct Built {
        std::optional<MonteCarloSetup> setup;
        QString problem;  // why there is none, in the current language
    };
    // The set-up for the panel's current values (nominal, ranges, choices);
    // none while an input of the panel is invalid.
    Built build(const FormModel& panel) const;

private:
    static Distribution suggestedRaw(DistributionKind kind, const InputSpec& spec, const InputValue& panel);

    const FormSpec* form_;
    std::vector<InputUncertainty> inputs_;
};

// The 0..100 percentile of an input's distribution (the normal truncated to
// the input's valid range, as the Monte Carlo samples it).
double distributionPercentile(const Distribution& d, const InputSpec& spec, double percent);

// The percentiles typed into the panel's field: numbers separated by spaces
// or semicolons (a comma is a decimal separator, as in every field), by the
// case file's rule (casefile::percentilesProblem: 1 to 20, each 0 to 100).
// Either the values, in the order typed, or what is wrong as a sentence.
struct ParsedPercentiles {
    std::vector<double> values;
    QString problem;  // empty: the values are taken
};
ParsedPercentiles parsePercentiles(const QString& text);
// The field's text for a list: "2.5; 5; 25; 50" (the locale's decimal sign).
QString percentilesText(const std::vector<double>& values);


// One bar of the tornado: the output with input `input` at its low and high
// percentile, the other inputs at their nominal values.
struct TornadoBar {
    int input = -1;
    double low = 0, high = 0;          // the input's values
    std::optional<double> atLow, atHigh;  // the output there (none: no solution)
    double width() const;              // |atHigh − atLow|; 0 when either is missing
};

struct Tornado {
    int output = -1;
    double lowPercent = 5, highPercent = 95;
    std::optional<double> nominal;  // the output at every input's nominal value
    std::vector<TornadoBar> bars;   // the uncertain inputs, widest first
};

Tornado computeTornado(const FormSpec& form, const MonteCarloSetup& setup, int output,
                       double lowPercent = 5, double highPercent = 95);

} // namespace crashspeed::ui
