// Continuing a sweep's undetermined grid points: their undetermined runs go on by exact
// resume, each step doubling their length up to a cap, until the grid point's majority
// is a state or every such run has reached the cap (docs/sweeps.md).
#pragma once

#include "granclock/sweep_results.hpp"

#include <string>
#include <vector>

namespace granclock {

// One run to continue, and the length it goes on to.
struct Continuation {
    int point = 0;
    double duration = 0;
};

// Throws InputError when the sweep's runs cannot be continued: output.duration is one of
// its axes, so a longer run would contradict the point it belongs to.
void check_continuable(const Sweep& sweep);

// The next step for the grid points whose majority is undetermined: each of their ok
// runs that is undetermined and shorter than `cap` goes on to twice its length, at most
// `cap`. Runs of decided grid points, failed runs and runs at the cap are left alone.
// `results` is in point order, as the results table takes it.
std::vector<Continuation> plan_continuations(const Sweep& sweep,
                                             const std::vector<PointResult>& results, double cap);

// Why each grid point still undetermined is so, one line each: its parameters, its
// votes and every run's length and reason.
std::vector<std::string> undetermined_report(const Sweep& sweep,
                                             const std::vector<PointResult>& results);

} // namespace granclock
