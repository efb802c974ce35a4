// The CI sweep as a Slurm job array on a real single-node Slurm (.ci/slurm-up): the job
// script, the submission, --status while it runs, and the gathered table, which must be
// the table of the same sweep run on this machine.
#include "cli_support.hpp"
#include "sweep_support.hpp"

#include <catch2/catch.hpp>

#include <chrono>
#include <filesystem>
#include <thread>

using namespace granclock::test;

TEST_CASE("the CI sweep as a Slurm job array gives the local sweep's table", "[slurm]") {
    const std::string ci_sweep = std::string(GRANCLOCK_SOURCE_DIR) + "/scenes/ci-sweep.toml";
    const std::string local = in_scratch("local"), array = in_scratch("array");
    REQUIRE(run_granclock("sweep '" + ci_sweep + "' --folder '" + local + "' --jobs 2 --quiet")
                .exit_code == 0);

    const Result script =
        run_granclock("sweep '" + ci_sweep + "' --folder '" + array +
                      "' --slurm --dry-run --time 00:05:00 --sbatch-option=--mem=200M");
    REQUIRE(script.exit_code == 0);
    CHECK(script.out.find("#SBATCH --array=0-3\n") != std::string::npos);
    CHECK(script.out.find("#SBATCH --time=00:05:00\n") != std::string::npos);
    CHECK(script.out.find("#SBATCH --mem=200M\n") != std::string::npos);
    CHECK(script.out.find("--point \"$SLURM_ARRAY_TASK_ID\"") != std::string::npos);
    CHECK_FALSE(std::filesystem::exists(array + "/slurm/job-id")); // a dry run submits nothing

    const Result submitted =
        run_granclock("sweep '" + ci_sweep + "' --folder '" + array + "' --slurm --time 00:05:00");
    INFO(submitted.out << submitted.err);
    REQUIRE(submitted.exit_code == 0);
    CHECK(submitted.out.find("submitted job array") != std::string::npos);

    Result status;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(90);
    do {
        std::this_thread::sleep_for(std::chrono::milliseconds(500));
        status = run_granclock("sweep '" + ci_sweep + "' --folder '" + array + "' --status");
        INFO(status.out << status.err);
        REQUIRE(status.exit_code == 0);
    } while (status.out.find("the array is done") == std::string::npos &&
             std::chrono::steady_clock::now() < deadline);
    INFO(status.out);
    REQUIRE(status.out.find("4 done, 0 running, 0 pending, 0 failed") != std::string::npos);
    std::string job = read_file(array + "/slurm/job-id");
    job.pop_back();                        // its newline
    for (int task = 0; task < 4; ++task) { // each point ran as its own array task
        const std::string log = array + "/logs/slurm-" + job + "_" + std::to_string(task) + ".log";
        CHECK(read_file(log).find("point " + std::to_string(task) + " ") != std::string::npos);
    }
    CHECK(results_without_wall_time(array) == results_without_wall_time(local));
    CHECK(read_file(array + "/cells.csv") == read_file(local + "/cells.csv"));
}
