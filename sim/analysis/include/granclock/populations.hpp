// What state a run's count series shows (the paper's HOM, ASC, OSC, d-OSC, s-HOM;
// docs/physics.md), from the fractions n_{i,l}(t) after a transient, with the period
// when it oscillates.
#pragma once

#include "granclock/simulator.hpp"

#include <array>
#include <string>
#include <vector>

namespace granclock {

struct SpeciesSummary {
    double mean = 0.5; // of n_{i,l}
    double low = 0.5;  // 5th percentile of the smoothed n_{i,l}
    double high = 0.5; // 95th percentile
    int crossings = 0; // of 1/2 by the smoothed n_{i,l}, with hysteresis
    double swing() const { return high - low; }
    double asymmetry() const { return mean > 0.5 ? mean - 0.5 : 0.5 - mean; }
};

struct PopulationSummary {
    std::string state = "undetermined"; // HOM, ASC, OSC, d-OSC, s-HOM or undetermined
    double period = 0;                  // of n_{1,l}, in sqrt(r1/g); 0 if not oscillating
    double from = 0, to = 0;            // the time window analysed
    std::array<SpeciesSummary, 2> species;
};

// Analyses the samples after the first `transient` share of the run. The thresholds
// (docs/states.md) work on a moving average over 1% of the window, which removes the
// binomial noise of a few tens of large spheres but keeps oscillations.
PopulationSummary summarize_populations(const std::vector<Counts>& series, double transient = 0.2);

} // namespace granclock
