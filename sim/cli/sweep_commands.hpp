// The two places a sweep runs: a pool of worker processes on this machine, or a Slurm
// job array (one array task per point). Both run each point as
// `granclock sweep SWEEP.toml --point K` in its own process.
#pragma once

#include "granclock/sweep.hpp"

#include <string>
#include <vector>

namespace granclock::cli {

// This program's own path, for the processes and job scripts that run the points.
std::string own_executable();

// The points with no whole outcome yet, or with a failed one (they run again).
std::vector<int> points_to_run(const Sweep& sweep);

// One worker's job: a point run to its end, or, with continue_to > 0, its finished run
// continued to that length.
struct PointTask {
    int point = 0;
    double continue_to = 0;
};
struct WorkersEnd {
    int failed = 0;       // tasks whose point ended with a failed outcome
    bool stopped = false; // interrupted: the runs still going were saved to resume
};
// Runs the tasks with at most `jobs` worker processes at a time, with a progress line.
WorkersEnd run_workers(const Sweep& sweep, const std::vector<PointTask>& tasks, int jobs,
                       bool quiet);

// Runs the points left with `jobs` workers, then writes the results table. Exit code 0
// when every point finished, 1 when some failed or the sweep was interrupted.
int run_local_sweep(const Sweep& sweep, int jobs, bool quiet);

struct SlurmOptions {
    std::string partition;
    std::string time_limit;
    std::vector<std::string> extra; // further sbatch options, e.g. "--account=phys"
};

// The job script of the points left (what --dry-run prints).
std::string slurm_job_script(const Sweep& sweep, const SlurmOptions& options);
// Submits it with sbatch and remembers the job id in the sweep folder.
int submit_slurm_sweep(const Sweep& sweep, const SlurmOptions& options);
// Where the array stands; gathers the table when no task is left. Without a submitted
// array: local_sweep_status.
int slurm_sweep_status(const Sweep& sweep);
// How many points have an outcome; gathers the table of those so far.
int local_sweep_status(const Sweep& sweep);

// Gathers every point's outcome into the results table; returns how many points have one.
std::size_t gather_results(const Sweep& sweep);

} // namespace granclock::cli
