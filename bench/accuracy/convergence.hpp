// The convergence report: one run per seed, analysed at each simulated duration as
// `granclock analyze` would analyse a run of that length, with the wall time and events
// it took to get there.
#pragma once

#include "granclock/populations.hpp"
#include "granclock/scene.hpp"

#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace granclock::accuracy {

struct Checkpoint {
    double duration = 0; // simulated
    double wall = 0;     // seconds of simulation to get there (analysis not counted)
    std::uint64_t events = 0;
    PopulationSummary summary;
};

// Simulates `scene` with `seed` to the last of `durations` (increasing), sampling the
// counts every output.count_interval, and analyses the series up to each duration.
std::vector<Checkpoint> converge(const Scene& scene, std::uint64_t seed,
                                 const std::vector<double>& durations);

// A quantity measured by several seeds at one duration: the mean of their estimates,
// the spread of the estimates (standard deviation across seeds) and the mean of the
// errors each run gave itself. The spread is the truth the errors are checked against.
struct AcrossSeeds {
    int seeds = 0; // seeds that gave an estimate
    double mean = 0, spread = 0, estimated_error = 0;
    double relative_spread() const { return mean != 0 ? spread / std::abs(mean) : 0; }
    double relative_error() const { return mean != 0 ? estimated_error / std::abs(mean) : 0; }
};

struct ConvergenceRow {
    double duration = 0, wall = 0, events = 0; // wall and events: means over seeds
    AcrossSeeds period;
    std::array<AcrossSeeds, 2> mean_left; // n_{1,l}, n_{2,l}
};

// runs[seed][duration]
std::vector<ConvergenceRow> combine(const std::vector<std::vector<Checkpoint>>& runs);

// The simulated duration and the wall time at which `relative(row)` falls to `level`,
// interpolated on log-log axes between the rows that bracket it; 0, 0 when none does.
struct Crossing {
    double duration = 0, wall = 0;
};
Crossing reaching(const std::vector<ConvergenceRow>& rows, double level,
                  double (*relative)(const ConvergenceRow&));

std::string markdown_table(const std::vector<ConvergenceRow>& rows, int seeds);

} // namespace granclock::accuracy
