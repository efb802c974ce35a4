// One point of a sweep run to its end: the run resumed from its checkpoint when a
// partial run file is there, skipped when the finished one is, then analysed; its
// outcome file written. Both `granclock sweep` workers and Slurm array tasks run this.
#pragma once

#include "granclock/sweep_results.hpp"

#include <functional>
#include <optional>

namespace granclock {

// Nothing when a stop was requested (the run stays resumable; a stopped continuation
// leaves the outcome of the finished, shorter run). A run that fails
// (RunError) or whose scene is refused (InputError) gives a failed result, recorded too.
// With `continue_to` > 0, a finished run shorter than that goes on to it by exact resume
// (extend_run_file), and is analysed again over its whole length.
std::optional<PointResult> run_point(const Sweep& sweep, const SweepPoint& point,
                                     const std::function<bool()>& stop_requested,
                                     double continue_to = 0);

// A finished point analysed again from its run file with the sweep's rules of now (its
// wall time kept); false when the point has no finished run.
bool reanalyse_point(const Sweep& sweep, const SweepPoint& point);

} // namespace granclock
