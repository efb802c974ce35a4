// The two places a sweep runs: a pool of worker processes on this machine, or a Slurm job
// array (one array task per point). Both run each point in its own process as
// `EXECUTABLE sweep SWEEP.toml --folder FOLDER --point K`, so that a crash or a kill takes
// only its point down; the program passes its own path as EXECUTABLE (docs/sweeps.md).
#pragma once

#include "granclock/sweep.hpp"

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace granclock {

// The points with no whole outcome yet, or with a failed one (they run again).
std::vector<int> points_to_run(const Sweep& sweep);

// Gathers every point's outcome into the results table; returns how many points have one.
std::size_t gather_results(const Sweep& sweep);

// ---- The local pool -------------------------------------------------------------------

// One worker's job: a point run to its end, or, with continue_to > 0, its finished run
// continued to that length.
struct PointTask {
    int point = 0;
    double continue_to = 0;
};

// The worker's command line, `--continue-to T` added for a continuation.
std::vector<std::string> worker_command(const Sweep& sweep, const std::string& executable,
                                        const PointTask& task);

struct WorkerPool {
    std::string executable; // the granclock program, which runs one point with --point
    int jobs = 1;           // worker processes at a time
    // The progress line (done, running, failed, left, time left) whenever it changes; may
    // be empty. The sweep folder's progress.txt holds it too.
    std::function<void(const std::string&)> on_progress;
};

struct WorkersEnd {
    int failed = 0;       // tasks whose point ended with a failed outcome
    bool stopped = false; // interrupted: the runs still going were saved to resume
};

// Runs the tasks, each worker's output in its point's log. A worker that ends without
// an outcome (crashed, killed) gets a failed one. A stop request (Ctrl-C, SIGTERM) is
// passed on to the workers, which save their runs at the next boundary and exit; the
// workers die with this process.
WorkersEnd run_workers(const Sweep& sweep, const std::vector<PointTask>& tasks,
                       const WorkerPool& pool);

// ---- Slurm ------------------------------------------------------------------------------

struct SlurmOptions {
    std::string partition;
    std::string time_limit;
    std::vector<std::string> extra; // further sbatch options, e.g. "--account=phys"
};

// The job script of the points left, run from the current folder (the sweep file names
// its folder relative to it). InputError when every point has an outcome.
std::string slurm_job_script(const Sweep& sweep, const SlurmOptions& options,
                             const std::string& executable);

struct SlurmSubmission {
    std::string job;       // the job array's id, kept in the sweep folder's slurm/job-id
    std::size_t tasks = 0; // one per point left
};
// Writes the job script to slurm/job.sh and submits it with sbatch; RunError when sbatch
// fails.
SlurmSubmission submit_slurm_sweep(const Sweep& sweep, const SlurmOptions& options,
                                   const std::string& executable);

// Where a sweep stands, from its points' outcomes and, once submitted, the Slurm queue.
struct SweepStatus {
    std::string job;       // the submitted job array's id; empty: none (the sweep runs here)
    int done = 0;          // points with a whole outcome
    int failed = 0;        // with a failed one
    int running = 0;       // array tasks running (Slurm only)
    int pending = 0;       // array tasks waiting in the queue (Slurm only)
    int unfinished = 0;    // with no outcome: running or left here; under Slurm, tasks that
                           // left the queue without writing one
    bool gathered = false; // the results table was written (of the points so far here,
                           // or once no array task is left, the lost ones recorded failed)
};
SweepStatus sweep_status(const Sweep& sweep);

} // namespace granclock
