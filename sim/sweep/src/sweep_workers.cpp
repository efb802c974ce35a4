// The local pool of a sweep: one process per point, at most `jobs` at a time, so that a
// crash or a kill takes only its point down; that point is recorded as failed.
#include "granclock/sweep_executors.hpp"

#include "granclock/atomic_file.hpp"
#include "granclock/errors.hpp"
#include "granclock/interrupt.hpp"
#include "granclock/sweep_results.hpp"

#include <fcntl.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstring>
#include <fstream>
#include <map>
#include <optional>
#include <thread>

namespace granclock {
namespace {

using Clock = std::chrono::steady_clock;

// Starts the worker of `task` with its output in the point's log. The worker dies with
// the sweep (a sweep killed outright leaves no orphans running on).
pid_t start_worker(const Sweep& sweep, const PointTask& task, const std::string& executable) {
    const SweepPoint& point = sweep.points[static_cast<std::size_t>(task.point)];
    const std::string log = point_log_path(sweep, point);
    make_parent_folders(log);
    discard_file(point_result_path(sweep, point)); // a failed outcome of an earlier try
    std::vector<std::string> args = worker_command(sweep, executable, task);
    std::vector<char*> argv;
    for (std::string& arg : args)
        argv.push_back(arg.data());
    argv.push_back(nullptr);
    const pid_t parent = getpid();
    const pid_t pid = fork();
    if (pid < 0) throw RunError(std::string("cannot start a worker: ") + std::strerror(errno));
    if (pid > 0) return pid;
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (getppid() != parent) _exit(127);
    const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    if (fd >= 0) {
        dup2(fd, STDOUT_FILENO);
        dup2(fd, STDERR_FILENO);
        close(fd);
    }
    execv(executable.c_str(), argv.data());
    _exit(127);
}

std::string last_line(const std::string& path) {
    std::ifstream in(path);
    std::string line, last;
    while (std::getline(in, line))
        if (!line.empty()) last = line;
    return last;
}

// A worker that ended without writing its outcome, crashed or killed: the failed outcome
// recorded for it.
PointResult record_lost_worker(const Sweep& sweep, int index, int status) {
    const SweepPoint& point = sweep.points[static_cast<std::size_t>(index)];
    const PointResult result =
        WIFSIGNALED(status) ? failed_point(point, 128 + WTERMSIG(status),
                                           "killed by signal " + std::to_string(WTERMSIG(status)) +
                                               " (" + strsignal(WTERMSIG(status)) + ")")
                            : failed_point(point, WEXITSTATUS(status),
                                           "exit status " + std::to_string(WEXITSTATUS(status)) +
                                               ": " + last_line(point_log_path(sweep, point)));
    write_point_result(point_result_path(sweep, point), result);
    return result;
}

// The outcome a finished worker left; for a worker lost without one, a failed one
// recorded (none while stopping: a stopped worker saved its run to resume).
std::optional<PointResult> outcome_of(const Sweep& sweep, int index, int status, bool stopping) {
    auto result =
        read_point_result(point_result_path(sweep, sweep.points[static_cast<std::size_t>(index)]));
    if (!result && !stopping) result = record_lost_worker(sweep, index, status);
    return result;
}

class ProgressLine {
  public:
    ProgressLine(const Sweep& sweep, const WorkerPool& pool) : sweep_(sweep), pool_(pool) {}

    void finished_one(double seconds) { ++finished_, wall_ += seconds; }

    // "done, running, failed, left and time left" in progress.txt and to the pool's
    // on_progress.
    void show(int done, int running, int failed, int left) {
        const double per_point = finished_ > 0 ? wall_ / finished_ : 0;
        const double seconds_left = per_point * (left + 0.5 * running) / pool_.jobs;
        char line[200];
        std::snprintf(
            line, sizeof line, "sweep %s: %d done, %d running, %d failed, %d left; %s",
            sweep_.file.c_str(), done, running, failed, left,
            finished_ > 0
                ? ("about " + std::to_string(std::lround(seconds_left / 60)) + " min left").c_str()
                : "time left not known yet");
        if (line == last_) return;
        last_ = line;
        write_atomically(sweep_.folder + "/progress.txt", [&](const std::string& partial) {
            std::ofstream(partial) << line << "\n";
        });
        if (pool_.on_progress) pool_.on_progress(last_);
    }

  private:
    const Sweep& sweep_;
    const WorkerPool& pool_;
    int finished_ = 0;
    double wall_ = 0;
    std::string last_;
};

} // namespace

std::vector<int> points_to_run(const Sweep& sweep) {
    std::vector<int> out;
    for (const auto& point : sweep.points) {
        const auto result = read_point_result(point_result_path(sweep, point));
        if (!result || !result->ok) out.push_back(point.index);
    }
    return out;
}

std::size_t gather_results(const Sweep& sweep) {
    const std::vector<PointResult> results = read_point_results(sweep);
    write_results_table(sweep, results);
    return results.size();
}

std::vector<std::string> worker_command(const Sweep& sweep, const std::string& executable,
                                        const PointTask& task) {
    std::vector<std::string> args = {executable,
                                     "sweep",
                                     sweep.file,
                                     "--folder",
                                     sweep.folder,
                                     "--point",
                                     std::to_string(task.point)};
    if (task.continue_to > 0) {
        char duration[32];
        std::snprintf(duration, sizeof duration, "%.17g", task.continue_to);
        args.insert(args.end(), {"--continue-to", duration});
    }
    return args;
}

WorkersEnd run_workers(const Sweep& sweep, const std::vector<PointTask>& tasks,
                       const WorkerPool& pool) {
    const int total = static_cast<int>(tasks.size());
    int failed = 0;
    std::size_t next = 0;
    std::map<pid_t, std::pair<int, Clock::time_point>> running; // pid -> point, start
    ProgressLine progress(sweep, pool);
    const InterruptGuard interrupt_guard;
    bool stopping = false;
    const auto show_progress = [&] {
        const int started = static_cast<int>(next), busy = static_cast<int>(running.size());
        progress.show(started - busy - failed, busy, failed, total - started);
    };
    while ((!stopping && next < tasks.size()) || !running.empty()) {
        if (interrupted() && !stopping) {
            stopping = true; // each worker saves its run at the next boundary and exits
            for (const auto& [pid, point] : running)
                kill(pid, SIGTERM);
        }
        for (; !stopping && next < tasks.size() && static_cast<int>(running.size()) < pool.jobs;
             ++next)
            running[start_worker(sweep, tasks[next], pool.executable)] = {tasks[next].point,
                                                                          Clock::now()};
        int status = 0;
        const pid_t pid = waitpid(-1, &status, WNOHANG);
        if (pid <= 0) {
            show_progress();
            std::this_thread::sleep_for(std::chrono::milliseconds(500));
            continue;
        }
        const auto [index, start] = running.at(pid);
        running.erase(pid);
        const auto result = outcome_of(sweep, index, status, stopping);
        if (result && !result->ok) ++failed;
        if (result)
            progress.finished_one(std::chrono::duration<double>(Clock::now() - start).count());
    }
    show_progress();
    return {failed, stopping};
}

} // namespace granclock
