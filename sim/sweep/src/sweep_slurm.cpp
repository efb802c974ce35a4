// A sweep as one Slurm job array: one array task per point left; the status reads the
// queue and the points' outcome files, and gathers the table once no task is left.
#include "granclock/sweep_executors.hpp"

#include "granclock/atomic_file.hpp"
#include "granclock/errors.hpp"
#include "granclock/sweep_results.hpp"

#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace granclock {
namespace {

namespace fs = std::filesystem;

std::string job_id_path(const Sweep& sweep) {
    return sweep.folder + "/slurm/job-id";
}

// "0-3,7,9-10": the array's task ids.
std::string array_ranges(const std::vector<int>& ids) {
    std::string out;
    for (std::size_t i = 0; i < ids.size();) {
        std::size_t j = i;
        while (j + 1 < ids.size() && ids[j + 1] == ids[j] + 1)
            ++j;
        if (!out.empty()) out += ',';
        out += std::to_string(ids[i]);
        if (j > i) out.append("-").append(std::to_string(ids[j]));
        i = j + 1;
    }
    return out;
}

std::string quoted(const std::string& text) {
    std::string out = "'";
    for (char c : text)
        out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return out + "'";
}

struct Command {
    int status = -1;
    std::string output; // stdout and stderr
};

Command run_command(const std::string& command) {
    Command result;
    FILE* pipe = popen((command + " 2>&1").c_str(), "r");
    if (pipe == nullptr) return result;
    char buffer[4096];
    for (std::size_t n; (n = fread(buffer, 1, sizeof buffer, pipe)) > 0;)
        result.output.append(buffer, n);
    const int status = pclose(pipe);
    result.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return result;
}

std::string trimmed(std::string text) {
    while (!text.empty() && (text.back() == '\n' || text.back() == ' '))
        text.pop_back();
    return text;
}

// Array task id -> its Slurm state (PENDING, RUNNING, ...), for the tasks still queued.
std::map<int, std::string> queued_tasks(const std::string& job) {
    const Command squeue = run_command("squeue -h -r -j " + job + " -o '%K %T'");
    std::map<int, std::string> tasks;
    if (squeue.status != 0) {
        // A job that left the queue is no error: its tasks are done.
        if (squeue.output.find("Invalid job id") != std::string::npos) return tasks;
        throw RunError("squeue -j " + job + " failed: " + trimmed(squeue.output));
    }
    std::istringstream lines(squeue.output);
    std::string id, state;
    while (lines >> id >> state)
        if (id.find_first_not_of("0123456789") == std::string::npos) tasks[std::stoi(id)] = state;
    return tasks;
}

// Without a submitted array: the points with an outcome, the table of those gathered.
SweepStatus local_status(const Sweep& sweep) {
    SweepStatus status;
    for (const auto& point : sweep.points)
        if (const auto result = read_point_result(point_result_path(sweep, point)))
            (result->ok ? status.done : status.failed) += 1;
    status.unfinished = static_cast<int>(sweep.points.size()) - status.done - status.failed;
    if (status.done + status.failed == 0) return status;
    gather_results(sweep);
    status.gathered = true;
    return status;
}

// Tasks that left the queue without an outcome (a time limit, a node failure) get a
// failed one that names their log.
void record_lost_tasks(const Sweep& sweep, const std::string& job) {
    for (const auto& point : sweep.points) {
        const std::string path = point_result_path(sweep, point);
        if (read_point_result(path)) continue;
        write_point_result(path, failed_point(point, 1,
                                              "the Slurm task ended without an outcome (see " +
                                                  sweep.folder + "/logs/slurm-" + job + "_" +
                                                  std::to_string(point.index) + ".log)"));
    }
}

} // namespace

std::string slurm_job_script(const Sweep& sweep, const SlurmOptions& options,
                             const std::string& executable) {
    const std::vector<int> points = points_to_run(sweep);
    if (points.empty())
        throw InputError(sweep.file + ": every point has an outcome already; nothing to submit");
    const fs::path folder = fs::absolute(sweep.folder);
    std::ostringstream script;
    script << "#!/bin/bash\n"
           << "#SBATCH --job-name=granclock-" << fs::path(sweep.file).stem().string() << "\n"
           << "#SBATCH --array=" << array_ranges(points) << "\n"
           << "#SBATCH --ntasks=1\n#SBATCH --cpus-per-task=1\n"
           << "#SBATCH --output=" << (folder / "logs" / "slurm-%A_%a.log").string() << "\n";
    if (!options.partition.empty()) script << "#SBATCH --partition=" << options.partition << "\n";
    if (!options.time_limit.empty()) script << "#SBATCH --time=" << options.time_limit << "\n";
    for (const auto& extra : options.extra)
        script << "#SBATCH " << extra << "\n";
    // The sweep file names its folder relative to where it was submitted from.
    script << "cd " << quoted(fs::current_path().string()) << "\n"
           << "exec " << quoted(executable) << " sweep " << quoted(sweep.file) << " --folder "
           << quoted(sweep.folder) << " --point \"$SLURM_ARRAY_TASK_ID\"\n";
    return script.str();
}

SlurmSubmission submit_slurm_sweep(const Sweep& sweep, const SlurmOptions& options,
                                   const std::string& executable) {
    const std::string script_path = sweep.folder + "/slurm/job.sh";
    const std::string script = slurm_job_script(sweep, options, executable);
    write_atomically(script_path,
                     [&](const std::string& partial) { std::ofstream(partial) << script; });
    fs::create_directories(sweep.folder + "/logs"); // Slurm makes no folders for its logs
    const Command sbatch = run_command("sbatch --parsable " + quoted(script_path));
    const std::string job = trimmed(sbatch.output.substr(0, sbatch.output.find(';')));
    if (sbatch.status != 0 || job.empty() ||
        job.find_first_not_of("0123456789") != std::string::npos)
        throw RunError("sbatch " + script_path + " failed: " + trimmed(sbatch.output));
    write_atomically(job_id_path(sweep),
                     [&](const std::string& partial) { std::ofstream(partial) << job << "\n"; });
    return {job, points_to_run(sweep).size()};
}

SweepStatus sweep_status(const Sweep& sweep) {
    std::ifstream in(job_id_path(sweep));
    SweepStatus status;
    if (!(in >> status.job)) return local_status(sweep);
    const std::map<int, std::string> queued = queued_tasks(status.job);
    for (const auto& point : sweep.points) {
        const auto result = read_point_result(point_result_path(sweep, point));
        const auto task = queued.find(point.index);
        if (task != queued.end()) {
            (task->second == "RUNNING" ? status.running : status.pending) += 1;
        } else if (result) {
            (result->ok ? status.done : status.failed) += 1;
        } else {
            ++status.unfinished; // not queued, no outcome: the task ended before it wrote one
        }
    }
    if (status.running + status.pending > 0) return status;
    record_lost_tasks(sweep, status.job);
    gather_results(sweep);
    status.gathered = true;
    return status;
}

} // namespace granclock
