// granclock sweep: a base scene run over a grid of keys, here or as a Slurm job array
// (docs/sweeps.md). The sweep's parts are granclock_sweep's; the processes and the job
// array are in sweep_local.cpp and sweep_slurm.cpp.
#include "commands.hpp"
#include "option_checks.hpp"
#include "sweep_commands.hpp"

#include "granclock/errors.hpp"
#include "granclock/interrupt.hpp"
#include "granclock/sweep_point.hpp"

#include <cstdio>
#include <memory>
#include <thread>

namespace granclock::cli {
namespace {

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
    SlurmOptions slurm_options;
};

// One point in this process: a worker of the local pool, or a Slurm array task.
int run_one_point(const Sweep& sweep, int index) {
    if (index >= static_cast<int>(sweep.points.size()))
        throw InputError(sweep.file + ": --point " + std::to_string(index) +
                         ": the sweep has points 0 to " + std::to_string(sweep.points.size() - 1));
    const SweepPoint& point = sweep.points[static_cast<std::size_t>(index)];
    const InterruptGuard interrupt_guard;
    const auto result = run_point(sweep, point, interrupted);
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

int sweep_with(const SweepFlags& flags) {
    Sweep sweep = read_sweep(flags.file);
    if (!flags.folder.empty()) sweep.folder = flags.folder;
    if (flags.point >= 0) return run_one_point(sweep, flags.point);
    if (flags.reanalyse) {
        int count = 0;
        for (const auto& point : sweep.points)
            count += reanalyse_point(sweep, point) ? 1 : 0;
        std::printf("granclock: analysed %d finished points again\n", count);
        gather_results(sweep);
        return 0;
    }
    if (flags.status) return slurm_sweep_status(sweep);
    if (flags.slurm && flags.dry_run) {
        std::printf("%s", slurm_job_script(sweep, flags.slurm_options).c_str());
        return 0;
    }
    if (flags.slurm) return submit_slurm_sweep(sweep, flags.slurm_options);
    if (flags.dry_run) {
        for (int index : points_to_run(sweep))
            std::printf("%s sweep %s --folder %s --point %d\n", own_executable().c_str(),
                        sweep.file.c_str(), sweep.folder.c_str(), index);
        return 0;
    }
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
    sweep
        ->add_option("--point", flags->point,
                     "run only point K (what each worker and array task does)")
        ->check(CLI::NonNegativeNumber);
    sweep->add_flag("--slurm", flags->slurm, "submit the points left as one Slurm job array");
    sweep->add_option("--partition", flags->slurm_options.partition, "Slurm partition");
    sweep->add_option("--time", flags->slurm_options.time_limit,
                      "Slurm time limit of each array task, e.g. 02:00:00");
    sweep
        ->add_option(
            "--sbatch-option", flags->slurm_options.extra,
            "a further sbatch option for the job script, e.g. --sbatch-option=--account=phys")
        ->check(one_line());
    sweep->add_flag("--status", flags->status,
                    "where the sweep stands (its job array, if submitted); gathers the table of "
                    "the points done");
    sweep->add_flag("--dry-run", flags->dry_run,
                    "print the job script (with --slurm) or the worker commands, run nothing");
    sweep->add_flag("--quiet", flags->quiet, "no progress line");
    sweep->add_flag("--reanalyse", flags->reanalyse,
                    "analyse the finished runs again with the sweep's rules of now and gather "
                    "the table (nothing is run)");
    sweep->callback([&chosen, flags] { chosen = [flags] { return sweep_with(*flags); }; });
}

} // namespace granclock::cli
