// What state a run's count series shows (the paper's HOM, ASC, OSC, d-OSC, s-HOM;
// docs/physics.md), from the fractions n_{i,l}(t) after a transient, with the period
// when it oscillates, how many oscillations it saw, "segregated" for the two species
// held in opposite compartments, and "no exchange" for a run in which no sphere ever
// went through the hole.
#pragma once

#include "granclock/engine_types.hpp"
#include "granclock/system.hpp"

#include <array>
#include <string>
#include <vector>

namespace granclock {

struct SpeciesSummary {
    double mean = 0.5;           // of n_{i,l}
    double mean_error = 0;       // its standard error by batch means (granclock/batch_means.hpp)
    double batch_time = 0;       // the batch length chosen, in sqrt(r1/g)
    int batches = 0;             // whole batches in the window (error 0 with fewer than 2)
    double correlation_time = 0; // integrated autocorrelation time of n_{i,l}, sqrt(r1/g)
    double min = 0.5;            // of the raw n_{i,l} over the window
    double max = 0.5;
    double low = 0.5;  // 5th percentile of the smoothed n_{i,l}
    double high = 0.5; // 95th percentile
    int crossings = 0; // of 1/2 by the smoothed n_{i,l}, with hysteresis
    double swing() const { return high - low; }
    double asymmetry() const { return mean > 0.5 ? mean - 0.5 : 0.5 - mean; }
};

// The orbit in the n_1r - n_2r plane. An OSC cycle crosses n_2r = 1/2 with every swing;
// a d-OSC orbit stays on one of two branches, n_2r above or below 1/2, while n_1r swings.
struct OrbitSummary {
    double branch_share = 0; // share of the window the smoothed n_2r spends on its usual side
    std::string branch;      // "large left" or "large right": where most large ones stay
};

struct StateRules {
    double transient = 0.2; // share of the run left out at the start
    int min_periods = 15;   // full oscillations needed to call OSC or d-OSC (the paper's 15)
};

struct PopulationSummary {
    // HOM, ASC, OSC, d-OSC, s-HOM, segregated, no exchange or undetermined
    std::string state = "undetermined";
    std::string reason;      // why it is undetermined, or what decided it
    std::string looks_like;  // undetermined for too few periods: "OSC" or "d-OSC"
    double period = 0;       // of n_{1,l}, in sqrt(r1/g); 0 if not oscillating
    double period_error = 0; // standard error of the mean period
    int oscillations = 0;    // full oscillations of n_{1,l} in the window
    double from = 0, to = 0; // the time window analysed
    std::array<SpeciesSummary, 2> species;
    OrbitSummary orbit;
};

// Analyses the samples after the first `rules.transient` share of the run. The
// thresholds (docs/states.md) work on a moving average over 1% of the window, which
// removes the binomial noise of a few tens of large spheres but keeps oscillations.
PopulationSummary summarize_populations(const std::vector<Counts>& series,
                                        const StateRules& rules = {});

// The state as a caption names it: the state, or "OSC-like (8 of 15 periods)" for an
// oscillation seen too few times to call; empty for any other undetermined run.
std::string state_label(const PopulationSummary& summary, const StateRules& rules = {});

} // namespace granclock
