// The sweep's executors on their own, without the program's command line: the Slurm job
// script of a small sweep, the workers' command lines, a tiny sweep run by the worker
// pool with the program built beside these tests, a worker lost without an outcome, and
// where the sweep stands.
#include "granclock/errors.hpp"
#include "granclock/sweep_executors.hpp"
#include "granclock/sweep_results.hpp"

#include "scratch_folder.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

using namespace granclock;
using Catch::Contains;
using Catch::EndsWith;
using Catch::StartsWith;

namespace {

namespace fs = std::filesystem;

// Two short runs of the CI scene (V_b 0.4 and 0.5), their folder in `scratch`.
Sweep tiny_sweep(const test::ScratchFolder& scratch) {
    const std::string path = scratch.file("tiny.toml");
    std::ofstream(path) << "scene = \"" << GRANCLOCK_SOURCE_DIR << "/scenes/ci-small.toml\"\n"
                        << "folder = \"" << scratch.file("tiny") << "\"\n"
                        << "[axes]\n\"output.duration\" = [60]\n\"drive.vb\" = [0.4, 0.5]\n"
                        << "[replicas]\n\"initial.seed\" = [1]\n";
    return read_sweep(path);
}

std::vector<PointTask> whole_runs(const std::vector<int>& points) {
    std::vector<PointTask> tasks;
    for (int point : points)
        tasks.push_back({point, 0});
    return tasks;
}

std::string read_file(const std::string& path) {
    std::ostringstream text;
    text << std::ifstream(path).rdbuf();
    return text.str();
}

} // namespace

TEST_CASE("the Slurm job script runs each point left as one array task", "[sweep]") {
    const test::ScratchFolder scratch("sweep-job-script");
    const Sweep sweep = tiny_sweep(scratch);
    const SlurmOptions options{"short", "00:05:00", {"--mem=200M"}};
    const std::string script = slurm_job_script(sweep, options, "/opt/it's/granclock");
    CHECK_THAT(script, StartsWith("#!/bin/bash\n#SBATCH --job-name=granclock-tiny\n"
                                  "#SBATCH --array=0-1\n#SBATCH --ntasks=1\n"
                                  "#SBATCH --cpus-per-task=1\n"));
    CHECK_THAT(script, Contains("#SBATCH --output=" + fs::absolute(sweep.folder).string() +
                                "/logs/slurm-%A_%a.log\n#SBATCH --partition=short\n"
                                "#SBATCH --time=00:05:00\n#SBATCH --mem=200M\n"));
    // From where it was submitted, the program quoted for the shell.
    CHECK_THAT(script,
               EndsWith("cd '" + fs::current_path().string() + "'\n" +
                        "exec '/opt/it'\\''s/granclock' sweep '" + sweep.file + "' --folder '" +
                        sweep.folder + "' --point \"$SLURM_ARRAY_TASK_ID\"\n"));
    PointResult done;
    done.name = sweep.points[0].name;
    done.ok = true;
    write_point_result(point_result_path(sweep, sweep.points[0]), done);
    CHECK_THAT(slurm_job_script(sweep, {}, "granclock"),
               Contains("#SBATCH --array=1\n") && !Contains("--partition"));
    done.index = 1;
    done.name = sweep.points[1].name;
    write_point_result(point_result_path(sweep, sweep.points[1]), done);
    CHECK_THROWS_AS(slurm_job_script(sweep, {}, "granclock"), InputError);
}

TEST_CASE("a worker's command line names the sweep, its folder and its point", "[sweep]") {
    const test::ScratchFolder scratch("sweep-worker-command");
    const Sweep sweep = tiny_sweep(scratch);
    CHECK(worker_command(sweep, "/bin/granclock", {1, 0}) ==
          std::vector<std::string>{"/bin/granclock", "sweep", sweep.file, "--folder", sweep.folder,
                                   "--point", "1"});
    const auto continued = worker_command(sweep, "/bin/granclock", {0, 2500.5});
    CHECK(std::vector<std::string>(continued.end() - 2, continued.end()) ==
          std::vector<std::string>{"--continue-to", "2500.5"});
}

TEST_CASE("the worker pool runs a tiny sweep with the built program", "[sweep]") {
    const test::ScratchFolder scratch("sweep-worker-pool");
    const Sweep sweep = tiny_sweep(scratch);
    std::vector<std::string> progress;
    const WorkerPool pool{GRANCLOCK_EXE, 2,
                          [&](const std::string& line) { progress.push_back(line); }};
    const WorkersEnd end = run_workers(sweep, whole_runs(points_to_run(sweep)), pool);
    CHECK(end.failed == 0);
    CHECK_FALSE(end.stopped);
    CHECK(points_to_run(sweep).empty());
    for (const SweepPoint& point : sweep.points) {
        INFO(point.name);
        const auto outcome = read_point_result(point_result_path(sweep, point));
        REQUIRE(outcome);
        CHECK(outcome->ok);
        CHECK(outcome->simulated_time >= 60); // to its end, on the rebase grid
        CHECK_THAT(read_file(point_log_path(sweep, point)), Contains("granclock: point "));
    }
    REQUIRE_FALSE(progress.empty());
    CHECK_THAT(progress.back(),
               StartsWith("sweep " + sweep.file + ": 2 done, 0 running, 0 failed, 0 left; about "));
    CHECK(read_file(sweep.folder + "/progress.txt") == progress.back() + "\n");
    const SweepStatus status = sweep_status(sweep);
    CHECK(status.job.empty());
    CHECK(status.done == 2);
    CHECK(status.unfinished == 0);
    CHECK(status.gathered);
    CHECK(fs::exists(sweep.folder + "/results.h5"));
}

TEST_CASE("a worker that ends without an outcome gets a failed one", "[sweep]") {
    const test::ScratchFolder scratch("sweep-lost-worker");
    const Sweep sweep = tiny_sweep(scratch);
    // `false` takes the worker's arguments and exits 1 without writing anything.
    const WorkersEnd end = run_workers(sweep, {{1, 0}}, {"/bin/false", 1, {}});
    CHECK(end.failed == 1);
    const auto outcome = read_point_result(point_result_path(sweep, sweep.points[1]));
    REQUIRE(outcome);
    CHECK_FALSE(outcome->ok);
    CHECK(outcome->exit_status == 1);
    CHECK_THAT(outcome->message, StartsWith("exit status 1"));
    CHECK(points_to_run(sweep) == std::vector<int>{0, 1}); // a failed point runs again
    const SweepStatus status = sweep_status(sweep);
    CHECK(status.failed == 1);
    CHECK(status.unfinished == 1);
}
