// granclock sweep: a base scene run over a grid of keys, here or as a Slurm job array
// (docs/sweeps.md). The sweep, its worker processes and its job array are granclock_sweep's;
// this file parses the flags and says what they did.
#include "commands.hpp"
#include "option_checks.hpp"
#include "granclock/text_format.hpp"

#include "granclock/errors.hpp"
#include "granclock/interrupt.hpp"
#include "granclock/sweep_continuation.hpp"
#include "granclock/sweep_executors.hpp"
#include "granclock/sweep_point.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <thread>

namespace granclock::cli {
namespace {

// This program's own path, for the processes and job scripts that run the points.
std::string own_executable() {
    return std::filesystem::read_symlink("/proc/self/exe").string();
}

struct SweepFlags {
    std::string file;
    std::string folder;
    int jobs = static_cast<int>(std::max(1U, std::thread::hardware_concurrency()));
    int point = -1;
    bool status = false;
    bool slurm = false;
    bool dry_run = false;
    bool quiet = false;
    bool reanalyse = false;
    double continue_to = 0;  // --continue-to: this point's run goes on to that length
    double continue_cap = 0; // --continue-undetermined: the longest a run may grow
    SlurmOptions slurm_options;
};

// One point in this process: a worker of the local pool, or a Slurm array task.
int run_one_point(const Sweep& sweep, int index, double continue_to) {
    if (index >= static_cast<int>(sweep.points.size()))
        throw InputError(sweep.file + ": --point " + std::to_string(index) +
                         ": the sweep has points 0 to " + std::to_string(sweep.points.size() - 1));
    const SweepPoint& point = sweep.points[static_cast<std::size_t>(index)];
    const InterruptGuard interrupt_guard;
    const auto result = run_point(sweep, point, interrupted, continue_to);
    if (!result) {
        std::fprintf(stderr, "granclock: point %s stopped; its run resumes next time\n",
                     point.name.c_str());
        return 1;
    }
    std::printf("granclock: point %d %s: %s%s%s\n", index, point.name.c_str(),
                result->ok ? result->summary.state.c_str() : "failed",
                result->message.empty() ? "" : "; ", result->message.c_str());
    return result->ok ? 0 : result->exit_status;
}

// The worker pool, its progress line on stderr (rewritten in place at a terminal) unless
// --quiet; the line is ended once the workers are.
WorkersEnd run_pool(const Sweep& sweep, const std::vector<PointTask>& tasks, int jobs, bool quiet) {
    const bool terminal = !quiet && isatty(STDERR_FILENO);
    WorkerPool pool{own_executable(), jobs, {}};
    if (!quiet)
        pool.on_progress = [terminal](const std::string& line) {
            std::fprintf(stderr, terminal ? "\r%s   " : "%s\n", line.c_str());
        };
    const WorkersEnd end = run_workers(sweep, tasks, pool);
    if (terminal) std::fprintf(stderr, "\n");
    return end;
}

// The points left, each to its end, then the results table. Exit code 0 when every point
// finished, 1 when some failed or the sweep was interrupted.
int run_local_sweep(const Sweep& sweep, int jobs, bool quiet) {
    std::vector<PointTask> tasks;
    for (int index : points_to_run(sweep))
        tasks.push_back({index, 0});
    const WorkersEnd end = run_pool(sweep, tasks, jobs, quiet);
    const std::size_t gathered = gather_results(sweep);
    if (!quiet)
        std::printf("granclock: sweep %s: %zu of %zu points have an outcome, %d failed; table in "
                    "%s/results.h5 and results.csv\n",
                    sweep.file.c_str(), gathered, sweep.points.size(), end.failed,
                    sweep.folder.c_str());
    return end.stopped || end.failed > 0 ? 1 : 0;
}

// --status: the points' outcomes, the job array's tasks once submitted. Exit code 1 when
// the array is done with points failed or lost.
int report_status(const Sweep& sweep) {
    const SweepStatus s = sweep_status(sweep);
    const char* file = sweep.file.c_str();
    if (s.job.empty()) {
        std::printf("sweep %s: %d done, %d failed, %d without an outcome (running or left)\n", file,
                    s.done, s.failed, s.unfinished);
        if (s.gathered)
            std::printf("granclock: table of the points done so far in %s/results.h5 and "
                        "results.csv\n",
                        sweep.folder.c_str());
        return 0;
    }
    std::printf("sweep %s, job %s: %d done, %d running, %d pending, %d failed, %d without an "
                "outcome\n",
                file, s.job.c_str(), s.done, s.running, s.pending, s.failed, s.unfinished);
    if (!s.gathered) return 0;
    std::printf("granclock: the array is done; table in %s/results.h5 and results.csv\n",
                sweep.folder.c_str());
    return s.failed + s.unfinished > 0 ? 1 : 0;
}

int submit(const Sweep& sweep, const SlurmOptions& options) {
    const SlurmSubmission submitted = submit_slurm_sweep(sweep, options, own_executable());
    std::printf("granclock: submitted job array %s (%s); follow it with: granclock sweep "
                "%s --status\n",
                submitted.job.c_str(),
                count_of(static_cast<long long>(submitted.tasks), "task").c_str(),
                sweep.file.c_str());
    return 0;
}

// --dry-run: the worker commands of the points left, one a line.
int print_workers(const Sweep& sweep) {
    for (int index : points_to_run(sweep)) {
        std::string line;
        for (const std::string& arg : worker_command(sweep, own_executable(), {index, 0}))
            line += (line.empty() ? "" : " ") + arg;
        std::printf("%s\n", line.c_str());
    }
    return 0;
}

// Steps of continuation until no undetermined grid point has a run left below the cap,
// then the results table and why each grid point still undetermined is so.
int continue_undetermined(const Sweep& sweep, double cap, int jobs, bool quiet) {
    check_continuable(sweep);
    int failed = 0;
    for (int step = 1;; ++step) {
        const std::vector<PointResult> results = read_point_results(sweep);
        if (results.size() < sweep.points.size())
            throw InputError(sweep.file + ": --continue-undetermined: " +
                             std::to_string(sweep.points.size() - results.size()) + " of " +
                             std::to_string(sweep.points.size()) +
                             " points have no outcome yet; run the sweep to its end first");
        std::vector<PointTask> tasks;
        double longest = 0;
        for (const Continuation& c : plan_continuations(sweep, results, cap)) {
            tasks.push_back({c.point, c.duration});
            longest = std::max(longest, c.duration);
        }
        if (tasks.empty()) break;
        std::printf("granclock: step %d: %s go on, to at most %.0f time units\n", step,
                    count_of(static_cast<long long>(tasks.size()), "undetermined run").c_str(),
                    longest);
        std::fflush(stdout);
        const WorkersEnd end = run_pool(sweep, tasks, jobs, quiet);
        failed += end.failed;
        if (end.stopped) {
            gather_results(sweep);
            std::fprintf(stderr, "granclock: stopped; the same command goes on where it was\n");
            return 1;
        }
    }
    gather_results(sweep);
    const std::vector<std::string> left = undetermined_report(sweep, read_point_results(sweep));
    std::printf("granclock: %zu of %d grid points undetermined with runs of up to %.0f time units "
                "(%d continuations failed); table in %s/results.h5 and results.csv\n",
                left.size(), sweep.cells, cap, failed, sweep.folder.c_str());
    for (const std::string& line : left)
        std::printf("  %s\n", line.c_str());
    return failed > 0 ? 1 : 0;
}

int sweep_with(const SweepFlags& flags) {
    Sweep sweep = read_sweep(flags.file);
    if (!flags.folder.empty()) sweep.folder = flags.folder;
    if (flags.point >= 0) return run_one_point(sweep, flags.point, flags.continue_to);
    if (flags.continue_cap > 0)
        return continue_undetermined(sweep, flags.continue_cap, flags.jobs, flags.quiet);
    if (flags.reanalyse) {
        int count = 0;
        for (const auto& point : sweep.points)
            count += reanalyse_point(sweep, point) ? 1 : 0;
        std::printf("granclock: analysed %s again\n", count_of(count, "finished point").c_str());
        gather_results(sweep);
        return 0;
    }
    if (flags.status) return report_status(sweep);
    if (flags.slurm && flags.dry_run) {
        std::printf("%s", slurm_job_script(sweep, flags.slurm_options, own_executable()).c_str());
        return 0;
    }
    if (flags.slurm) return submit(sweep, flags.slurm_options);
    if (flags.dry_run) return print_workers(sweep);
    return run_local_sweep(sweep, flags.jobs, flags.quiet);
}

} // namespace

void register_sweep(CLI::App& app, Command& chosen) {
    auto flags = std::make_shared<SweepFlags>();
    CLI::App* sweep = app.add_subcommand(
        "sweep", "Run a base scene at every point of a grid of scene keys, on this machine or "
                 "as a Slurm job array, and gather a results table (docs/sweeps.md)");
    sweep->add_option("sweep", flags->file, "sweep file (TOML)")->required();
    sweep->add_option("--folder", flags->folder,
                      "the sweep folder (default: the file's folder key)");
    sweep->add_option("--jobs", flags->jobs, "worker processes on this machine (default: cores)")
        ->check(CLI::Range(1, 1024));
    CLI::Option* point = sweep
                             ->add_option("--point", flags->point,
                                          "run only point K (what each worker and array task does)")
                             ->check(CLI::NonNegativeNumber);
    CLI::Option* slurm =
        sweep->add_flag("--slurm", flags->slurm, "submit the points left as one Slurm job array");
    sweep->add_option("--partition", flags->slurm_options.partition, "Slurm partition")
        ->needs(slurm);
    sweep
        ->add_option("--time", flags->slurm_options.time_limit,
                     "Slurm time limit of each array task, e.g. 02:00:00")
        ->needs(slurm);
    sweep
        ->add_option(
            "--sbatch-option", flags->slurm_options.extra,
            "a further sbatch option for the job script, e.g. --sbatch-option=--account=phys")
        ->check(one_line())
        ->needs(slurm);
    CLI::Option* status = sweep
                              ->add_flag("--status", flags->status,
                                         "where the sweep stands (its job array, if submitted); "
                                         "gathers the table of the points done")
                              ->excludes(point);
    CLI::Option* dry_run =
        sweep->add_flag("--dry-run", flags->dry_run,
                        "print the job script (with --slurm) or the worker commands, run nothing");
    sweep->add_flag("--quiet", flags->quiet, "no progress line");
    CLI::Option* reanalyse =
        sweep->add_flag("--reanalyse", flags->reanalyse,
                        "analyse the finished runs again with the sweep's rules of now and gather "
                        "the table (nothing is run)");
    CLI::Option* continue_to =
        sweep
            ->add_option("--continue-to", flags->continue_to,
                         "with --point: continue the point's finished run to this many time "
                         "units by exact resume, and analyse it again")
            ->check(finite_number() & CLI::PositiveNumber)
            ->needs(point);
    sweep
        ->add_option("--continue-undetermined", flags->continue_cap,
                     "continue the undetermined runs of every undetermined grid point by exact "
                     "resume, doubling their length each step up to this many time units, "
                     "until the point is decided; then report the points left and why")
        ->check(finite_number() & CLI::PositiveNumber)
        ->excludes(point)
        ->excludes(continue_to)
        ->excludes(slurm)
        ->excludes(status)
        ->excludes(dry_run)
        ->excludes(reanalyse);
    sweep->callback([&chosen, flags] { chosen = [flags] { return sweep_with(*flags); }; });
}

} // namespace granclock::cli
