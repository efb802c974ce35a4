// The outcome of each point of a sweep, kept as one JSON file per point while the sweep
// runs, and gathered into the results table (HDF5 and CSV) with the replicas of each
// grid point combined into a majority state (docs/sweeps.md).
#pragma once

#include "granclock/populations.hpp"
#include "granclock/sweep.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace granclock {

struct PointResult {
    int index = 0;
    std::string name;
    bool ok = false;     // the run finished and was analysed
    int exit_status = 0; // of the point's process (or 128 + signal)
    std::string message; // what ended a failed point, or the analysis's reason
    PopulationSummary summary;
    double simulated_time = 0;
    double wall_seconds = 0; // of the session that finished the run
    std::uint64_t events = 0;
};

// The outcome of a point that failed: its process's exit status and what ended it.
PointResult failed_point(const SweepPoint& point, int exit_status, const std::string& message);

// A point's outcome file: written atomically, so a point either has a whole one or none.
void write_point_result(const std::string& path, const PointResult& result);
// The point's outcome, or nothing when its file is missing or unreadable.
std::optional<PointResult> read_point_result(const std::string& path);

// The outcomes of the sweep's points that have one, in point order. Each carries this
// sweep file's numbering (a grid extended since an outcome was written numbers anew).
std::vector<PointResult> read_point_results(const Sweep& sweep);

// The replicas of one grid point, combined.
struct CellResult {
    int cell = 0;
    std::vector<std::pair<std::string, double>> parameters; // the grid axes only
    std::string state;      // the majority state; "undetermined" on a tie or with no votes
    std::string looks_like; // undetermined, but most replicas OSC- or d-OSC-like (too few periods)
    double agreement = 0;   // share of the replicas that voted for it
    int replicas = 0;       // runs at this grid point
    int failed = 0;         // of which failed (they do not vote)
    double period = 0;      // mean period of the replicas in the majority state (0: none)
    double period_error = 0;
    std::string votes; // e.g. "OSC 3, HOM 1"
};

std::vector<CellResult> combine_replicas(const Sweep& sweep,
                                         const std::vector<PointResult>& results);

// results.csv (one row per point), cells.csv (one per grid point) and results.h5 (both,
// a dataset per column) in the sweep folder. `results` is in point order.
void write_results_table(const Sweep& sweep, const std::vector<PointResult>& results);

// The grid points as the results file stores them (for plots), and its base scene.
std::vector<CellResult> read_cells(const std::string& results_h5);
std::string results_scene(const std::string& results_h5);

} // namespace granclock
