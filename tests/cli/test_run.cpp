// granclock run end to end: the run file it writes, and a killed run resumed through
// its files continuing exactly as an uninterrupted one.
#include "cli_support.hpp"

#include "granclock/runfile.hpp"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>
#include <thread>

using namespace granclock;
using namespace granclock::test;

TEST_CASE("granclock run writes a complete, readable run file", "[cli]") {
    const RunReader run(ci_run());
    const Outputs& o = run.header().scene.outputs;
    REQUIRE(o.duration == 200.0);
    // Samples at 0, interval, ..., duration.
    const auto counts = run.counts();
    REQUIRE(counts.size() == std::size_t(std::lround(o.duration / o.count_interval)) + 1);
    CHECK(counts.back().time == Approx(o.duration));
    const auto n = run.header().scene.system.species;
    for (const Counts& c : counts) {
        CHECK(c.left[kSmall] + c.right[kSmall] == n[kSmall].count);
        CHECK(c.left[kLarge] + c.right[kLarge] == n[kLarge].count);
    }
    CHECK(run.frame_count() == std::size_t(std::lround(o.duration / o.frame_interval)) + 1);
    CHECK(run.frame(run.frame_count() - 1).positions.size() == 3 * run.header().species.size());
    REQUIRE(run.has_checkpoint());
    CHECK(run.checkpoint().time == Approx(o.duration));
    CHECK_FALSE(std::filesystem::exists(ci_run() + ".partial"));
}

namespace {

// The scene of the resume tests: long enough to be stopped on the way. Each stop is set
// off by the run itself, its file grown to a given size, not by a clock: the tests hold
// for an engine or a machine of any speed.
constexpr double kLongDuration = 24000;
const std::string kLongRun =
    " --quiet --set output.duration=" + std::to_string(static_cast<int>(kLongDuration)) +
    " --set output.checkpoint_interval=20";

// Starts `granclock run` in its own process and sends it `signal` once its partial file
// holds `bytes` (the run's samples reach the file at each checkpoint); returns its exit
// status.
int run_and_signal(const std::string& out, int signal, std::uintmax_t bytes) {
    const pid_t child = fork();
    REQUIRE(child >= 0);
    if (child == 0) {
        const std::string command = std::string("exec '") + GRANCLOCK_EXE + "' run '" + ci_scene() +
                                    "'" + kLongRun + " --out '" + out + "' >/dev/null 2>&1";
        execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
        _exit(127);
    }
    const auto partial = out + ".partial";
    std::error_code missing;
    while (std::filesystem::file_size(partial, missing) < bytes || missing) {
        if (waitpid(child, nullptr, WNOHANG) == child) FAIL("the run ended before its stop");
        std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
    kill(child, signal);
    int status = 0;
    waitpid(child, &status, 0);
    return status;
}

// A size the file of the run of kLongRun passes a `share` of the way through.
std::uintmax_t size_on_the_way(const std::string& whole, double share) {
    return static_cast<std::uintmax_t>(share *
                                       static_cast<double>(std::filesystem::file_size(whole)));
}

void run_and_kill(const std::string& out, std::uintmax_t bytes) {
    const int status = run_and_signal(out, SIGKILL, bytes);
    REQUIRE(WIFSIGNALED(status)); // killed, not finished
}

// The same run, bit for bit: counts, the last frame and the final state.
void require_same_run(const std::string& a_path, const std::string& b_path);

void require_same_counts(const std::vector<Counts>& a, const std::vector<Counts>& b) {
    REQUIRE(a.size() == b.size());
    for (std::size_t k = 0; k < a.size(); ++k) {
        INFO("sample " << k);
        REQUIRE(a[k].time == b[k].time);
        REQUIRE(a[k].left == b[k].left);
        REQUIRE(a[k].right == b[k].right);
    }
}

} // namespace

TEST_CASE("a killed run resumed from its file ends as the uninterrupted run", "[cli]") {
    const std::string whole = in_scratch("whole.h5"), killed = in_scratch("killed.h5");
    REQUIRE(
        run_granclock("run '" + ci_scene() + "'" + kLongRun + " --out '" + whole + "'").exit_code ==
        0);
    run_and_kill(killed, size_on_the_way(whole, 0.4));

    REQUIRE_FALSE(std::filesystem::exists(killed));
    double stopped = 0;
    {
        const RunReader partial(killed); // opens killed.h5.partial
        REQUIRE(partial.has_checkpoint());
        const EngineState saved = partial.checkpoint();
        stopped = saved.time;
        INFO("killed at t = " << stopped);
        CHECK(stopped > 0);
        CHECK(stopped < kLongDuration);
        CHECK(partial.counts().back().time >= stopped);
        // The checkpoint is the state at its time: the uninterrupted run's frame then.
        const RunReader reference(whole);
        const auto times = reference.frame_times();
        const auto at = std::find(times.begin(), times.end(), stopped);
        REQUIRE(at != times.end());
        const FrameData frame = reference.frame(std::size_t(at - times.begin()));
        const std::vector<float> saved_positions(saved.position.begin(), saved.position.end());
        CHECK(saved_positions == frame.positions);
    }
    const Result resumed = run_granclock("run --quiet --resume '" + killed + "'");
    INFO(resumed.err);
    REQUIRE(resumed.exit_code == 0);
    REQUIRE(std::filesystem::exists(killed));

    INFO("killed at t = " << stopped);
    require_same_run(whole, killed);
}

namespace {

void require_same_run(const std::string& a_path, const std::string& b_path) {
    const RunReader a(a_path), b(b_path);
    require_same_counts(a.counts(), b.counts());
    REQUIRE(a.frame_count() == b.frame_count());
    const FrameData last_a = a.frame(a.frame_count() - 1), last_b = b.frame(b.frame_count() - 1);
    CHECK(last_a.time == last_b.time);
    CHECK(last_a.floor_height == last_b.floor_height);
    CHECK(last_a.positions == last_b.positions); // bit for bit
    CHECK(a.checkpoint().position == b.checkpoint().position);
    CHECK(a.checkpoint().velocity == b.checkpoint().velocity);
    const auto passages_a = a.crossings(), passages_b = b.crossings();
    REQUIRE(passages_a.size() == passages_b.size());
    for (std::size_t k = 0; k < passages_a.size(); ++k) {
        INFO("passage " << k);
        REQUIRE(passages_a[k].time == passages_b[k].time);
        REQUIRE(passages_a[k].species == passages_b[k].species);
        REQUIRE(passages_a[k].from == passages_b[k].from);
    }
}

} // namespace

TEST_CASE("SIGINT and SIGTERM at any moment, then --resume, give the uninterrupted run", "[cli]") {
    const std::string whole = in_scratch("whole-signals.h5");
    REQUIRE(
        run_granclock("run '" + ci_scene() + "'" + kLongRun + " --out '" + whole + "'").exit_code ==
        0);
    std::mt19937 pick(2026); // eight moments, the same in every test run
    for (int k = 0; k < 8; ++k) {
        const int signal = k % 2 ? SIGTERM : SIGINT;
        const double share = 0.02 + 0.6 * static_cast<double>(pick() % 1000) / 1000;
        const std::string stopped = in_scratch("stopped-" + std::to_string(k) + ".h5");
        INFO((signal == SIGINT ? "SIGINT" : "SIGTERM") << " at " << share << " of the file");
        const int status = run_and_signal(stopped, signal, size_on_the_way(whole, share));
        // Stopped cleanly at the next boundary: exit 1, its state saved.
        REQUIRE(WIFEXITED(status));
        REQUIRE(WEXITSTATUS(status) == 1);
        REQUIRE_FALSE(std::filesystem::exists(stopped));
        const Result resumed = run_granclock("run --quiet --resume '" + stopped + "'");
        INFO(resumed.err);
        REQUIRE(resumed.exit_code == 0);
        require_same_run(whole, stopped);
    }
}

TEST_CASE("output intervals do not change the trajectory", "[cli]") {
    const std::string reference = in_scratch("intervals-reference.h5");
    REQUIRE(run_granclock("run --quiet '" + ci_scene() + "' --out '" + reference + "'").exit_code ==
            0);
    const RunReader a(reference);
    for (const std::string sets :
         {"--set output.count_interval=0.3 --set output.energy_interval=0",
          "--set output.frame_interval=1.7 --set output.checkpoint_interval=7",
          "--set output.count_interval=13 --set output.energy_interval=0.1 "
          "--set output.frame_interval=0 --set output.checkpoint_interval=0"}) {
        INFO(sets);
        const std::string other = in_scratch("intervals-other.h5");
        REQUIRE(run_granclock("run --quiet '" + ci_scene() + "' " + sets + " --out '" + other + "'")
                    .exit_code == 0);
        const RunReader b(other);
        CHECK(a.checkpoint().time == b.checkpoint().time);
        CHECK(a.checkpoint().position == b.checkpoint().position); // bit for bit
        CHECK(a.checkpoint().velocity == b.checkpoint().velocity);
        CHECK(a.checkpoint().stats.total() == b.checkpoint().stats.total());
    }
}

TEST_CASE("run --resume --until continues a finished run to the longer run, bit for bit", "[cli]") {
    const std::string longer = in_scratch("until-reference.h5");
    REQUIRE(run_granclock("run --quiet '" + ci_scene() + "' --set output.duration=400 --out '" +
                          longer + "'")
                .exit_code == 0);
    const std::string continued = in_scratch("until-continued.h5");
    REQUIRE(run_granclock("run --quiet '" + ci_scene() + "' --out '" + continued + "'").exit_code ==
            0);
    const Result r = run_granclock("run --quiet --resume '" + continued + "' --until 400");
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    CHECK_THAT(r.out, Catch::Contains("to t = 400.0"));
    const RunReader a(longer), b(continued);
    CHECK(b.header().scene.outputs.duration == 400);
    REQUIRE(a.counts().size() == b.counts().size());
    CHECK(a.counts().back().left == b.counts().back().left);
    CHECK(a.frame_count() == b.frame_count());
    CHECK(a.checkpoint().position == b.checkpoint().position); // bit for bit
    CHECK(a.checkpoint().velocity == b.checkpoint().velocity);
}

TEST_CASE("a second run onto the same --out is refused and removes nothing of the first", "[cli]") {
    // The first run is long enough never to finish here: it is stopped by SIGINT once the
    // second has been refused, so nothing depends on how fast either runs.
    const std::string out = in_scratch("same-out.h5");
    const pid_t first = fork();
    REQUIRE(first >= 0);
    if (first == 0) {
        const std::string command = std::string("exec '") + GRANCLOCK_EXE + "' run '" + ci_scene() +
                                    "' --quiet --set output.duration=10000000" +
                                    " --set output.checkpoint_interval=50 --out '" + out +
                                    "' >/dev/null 2>&1";
        execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
        _exit(127);
    }
    const std::string partial = out + ".partial";
    for (int k = 0; k < 3000 && !std::filesystem::exists(partial); ++k)
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    REQUIRE(std::filesystem::exists(partial));

    const Result second = run_granclock("run --quiet '" + ci_scene() + "' --out '" + out + "'");
    CHECK(second.exit_code == 2);
    CHECK(second.err.find("another granclock process is writing it") != std::string::npos);
    CHECK(std::count(second.err.begin(), second.err.end(), '\n') == 1);
    CHECK(std::filesystem::exists(partial)); // the first run's file, untouched

    kill(first, SIGINT);
    int status = 0;
    waitpid(first, &status, 0);
    REQUIRE(WIFEXITED(status));
    CHECK(WEXITSTATUS(status) == 1); // stopped at a boundary, resumable
    const RunReader kept(out);       // opens the .partial
    CHECK(kept.has_checkpoint());
    CHECK_FALSE(std::filesystem::exists(out + ".lock")); // given up with the run
}
