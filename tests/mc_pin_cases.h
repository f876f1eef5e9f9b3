// The Monte Carlo set-ups whose results tests/mc_pin_values.h pins (a
// regression guard: "the same N, seed and inputs give the same digits on
// every run and machine", INTERFACE.md). Pure core, no Qt: the same cases are
// built by the test and by the program that wrote the pinned values.
//
// The cases cover: every distribution kind and a correlation; samples without
// a solution (failed) and outputs undefined in only some samples; outputs
// that are constant, and outputs with a point mass (many equal values, e.g.
// s2 = 0 when the pedestrian stops at landing); sample counts around the
// generator's block (4096) and around the size at which the order statistics
// switch from direct selection to bins (4 × 4096); percentiles at 0 and 100.
// They avoid the throw-flight forms (whose roots are being reworked) and
// angles of 45° or more in the GB/T rows.
#pragma once

#include "montecarlo.h"
#include "registry.h"

#include <cstdint>
#include <string>
#include <vector>

namespace crashspeed::testing::mcpin {

struct Case {
    const char* name;
    const char* form;
    MonteCarloSetup setup;
};

inline MonteCarloSetup fixedSetup(const FormSpec& form, std::uint64_t n, std::uint64_t seed = 1) {
    MonteCarloSetup s;
    for (double v : form.defaults()) {
        s.inputs.push_back(Distribution::fixed(v));
    }
    s.samples = n;
    s.seed = seed;
    return s;
}

struct Builder {
    const FormSpec& form;
    MonteCarloSetup setup;
    Builder(const char* id, std::uint64_t n, std::uint64_t seed) : form(*findForm(id)), setup(fixedSetup(form, n, seed)) {}
    Builder& set(const char* input, Distribution d) {
        setup.inputs[static_cast<std::size_t>(form.inputIndex(input))] = d;
        return *this;
    }
    Builder& correlate(const char* a, const char* b, double r) {
        setup.correlations.push_back({form.inputIndex(a), form.inputIndex(b), r});
        return *this;
    }
    Builder& percentiles(std::vector<double> p) {
        setup.percentiles = std::move(p);
        return *this;
    }
    Case build(const char* name) const { return Case{name, form.id.c_str(), setup}; }
};

inline std::vector<Case> cases() {
    using D = Distribution;
    std::vector<Case> all;
    all.push_back(Builder("throw-reconstruction", 50000, 7)
                      .set("mu", D::normal(0.6, 0.05))
                      .set("sp", D::uniform(15, 17))
                      .set("theta", D::triangular(5, 16, 30))
                      .build("reconstruction-mixed"));
    all.push_back(Builder("throw-searle", 100000, 1)
                      .set("sp", D::uniform(1, 5))
                      .percentiles({0, 2.5, 50, 97.5, 100})
                      .build("searle-failures"));
    all.push_back(Builder("throw-searle", 40000, 3)
                      .set("sp", D::normal(16, 0.5))
                      .set("s0", D::normal(2, 0.5))
                      .correlate("sp", "s0", 0.9)
                      .set("mu", D::uniform(0.8, 1.2))
                      .build("searle-correlated-theta-crit-partly-undefined"));
    all.push_back(Builder("throw-analysis", 1, 1).set("vc0", D::uniform(40, 60)).build("analysis-one-sample"));
    all.push_back(Builder("throw-analysis", 4097, 2).set("vc0", D::uniform(40, 60)).build("analysis-4097"));
    all.push_back(Builder("throw-analysis", 16383, 2)
                      .set("vc0", D::uniform(40, 60))
                      .set("mu", D::normal(0.6, 0.1))
                      .build("analysis-16383"));
    all.push_back(Builder("throw-analysis", 16384, 2)
                      .set("vc0", D::uniform(40, 60))
                      .set("mu", D::normal(0.6, 0.1))
                      .build("analysis-16384"));
    all.push_back(Builder("throw-analysis", 60000, 9)
                      .set("vc0", D::uniform(20, 70))
                      .set("theta", D::uniform(20, 85))
                      .set("mu", D::uniform(0.4, 1.5))
                      .percentiles({1, 5, 25, 50, 75, 95, 99})
                      .build("analysis-stops-at-landing-point-mass"));
    all.push_back(Builder("gbt-two-wheeler-front-side", 30000, 5)
                      .set("theta", D::uniform(10, 40))
                      .set("s", D::normal(8, 1))
                      .set("phi", D::triangular(0.5, 0.7, 0.8))
                      .build("gbt-row7"));
    all.push_back(Builder("gbt-rear-end", 20000, 4)
                      .set("x2", D::uniform(0.1, 0.6))
                      .set("s2", D::uniform(0, 12))
                      .build("gbt-row2"));
    all.push_back(Builder("throw-searle", 1000000, 11)
                      .set("mu", D::uniform(0.5, 0.7))
                      .set("sp", D::uniform(15, 17))
                      .percentiles({0, 5, 50, 95, 99.9, 100})
                      .build("searle-million"));
    return all;
}

// FNV-1a over the histogram's counts: the pin of a histogram.
inline std::uint64_t histogramDigest(const Histogram& h) {
    std::uint64_t hash = 0xcbf29ce484222325ULL;
    for (const std::uint64_t c : h.counts) {
        for (int byte = 0; byte < 8; ++byte) {
            hash ^= (c >> (8 * byte)) & 0xFFU;
            hash *= 0x100000001b3ULL;
        }
    }
    return hash;
}

} // namespace crashspeed::testing::mcpin
