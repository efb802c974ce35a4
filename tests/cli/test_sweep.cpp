// granclock sweep end to end on this machine: the results table, a sweep killed and run
// again giving the uninterrupted sweep's table, a failing point recorded while the others
// finish, a bad sweep file refused in one line; and analyze on a run in which nothing
// reached the hole.
#include "cli_support.hpp"
#include "sweep_support.hpp"

#include "granclock/runfile.hpp"

#include <nlohmann/json.hpp>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <thread>

using namespace granclock;
using namespace granclock::test;
namespace fs = std::filesystem;

namespace {

const std::string kGrid = "\"drive.vb\" = [0.4, 0.5]\n";
const std::string kSeeds = "\"initial.seed\" = [1, 2, 3]\n";

std::size_t files_ending(const std::string& folder, const std::string& ending) {
    std::size_t n = 0;
    if (fs::exists(folder))
        for (const auto& entry : fs::directory_iterator(folder))
            n += entry.path().string().ends_with(ending) ? 1 : 0;
    return n;
}

// Starts the sweep and SIGKILLs it as soon as one point is complete while another run is
// part-way (its partial file there); returns whether it was caught so.
bool start_and_kill(const std::string& sweep, const std::string& folder) {
    const pid_t child = fork();
    REQUIRE(child >= 0);
    if (child == 0) {
        const std::string command = std::string("exec '") + GRANCLOCK_EXE + "' sweep '" + sweep +
                                    "' --jobs 2 --quiet >/dev/null 2>&1";
        execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
        _exit(127);
    }
    bool caught = false;
    for (int k = 0; k < 6000 && !caught; ++k) {
        caught = files_ending(folder + "/points", ".json") >= 1 &&
                 files_ending(folder + "/runs", ".h5.partial") >= 1;
        if (!caught) std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    kill(child, SIGKILL); // the sweep only: its workers die with it
    int status = 0;
    waitpid(child, &status, 0);
    return caught && WIFSIGNALED(status);
}

} // namespace

TEST_CASE("a sweep writes one run file and one table row per point", "[cli][sweep]") {
    const std::string sweep = write_sweep("table.toml", 200, kGrid, "\"initial.seed\" = [1, 2]");
    const Result r = run_granclock("sweep '" + sweep + "' --jobs 2 --quiet");
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    const std::string folder = in_scratch("table");
    const auto rows = read_csv(folder + "/results.csv");
    REQUIRE(rows.size() == 5);
    const auto& header = rows[0];
    for (const char* column :
         {"drive.vb", "initial.seed", "state", "period", "period_error", "oscillations", "n1l_mean",
          "n1l_min", "n1l_max", "n2l_mean", "simulated_time", "wall_seconds", "events",
          "exit_status", "message"})
        CHECK(std::find(header.begin(), header.end(), column) != header.end());
    // Each row is its run file's outcome: the run's own scene and its last state.
    const auto column = [&](const std::string& name) {
        return std::find(header.begin(), header.end(), name) - header.begin();
    };
    for (std::size_t k = 1; k < rows.size(); ++k) {
        const std::string name = rows[k][static_cast<std::size_t>(column("name"))];
        const RunReader run(folder + "/runs/" + name + ".h5");
        CHECK(run.header().scene.system.drive.vb() ==
              std::stod(rows[k][static_cast<std::size_t>(column("drive.vb"))]));
        CHECK(run.checkpoint().stats.total() ==
              std::stoull(rows[k][static_cast<std::size_t>(column("events"))]));
        CHECK(rows[k][static_cast<std::size_t>(column("simulated_time"))] == "200");
    }
    const auto cells = read_csv(folder + "/cells.csv");
    CHECK(cells.size() == 3); // header and two grid points
    CHECK(fs::exists(folder + "/results.h5"));
    CHECK(read_file(folder + "/progress.txt").find("4 done, 0 running, 0 failed, 0 left") !=
          std::string::npos);
}

TEST_CASE("a sweep killed and run again gives the uninterrupted sweep's table", "[cli][sweep]") {
    const std::string whole = write_sweep("whole.toml", 3000, kGrid, kSeeds);
    REQUIRE(run_granclock("sweep '" + whole + "' --jobs 2 --quiet").exit_code == 0);

    const std::string killed = write_sweep("killed.toml", 3000, kGrid, kSeeds);
    const std::string folder = in_scratch("killed");
    REQUIRE(start_and_kill(killed, folder));
    const std::size_t done_before = files_ending(folder + "/points", ".json");
    INFO(done_before << " points were done when the sweep was killed");
    CHECK(done_before < 6);
    const Result again = run_granclock("sweep '" + killed + "' --jobs 2 --quiet");
    INFO(again.err << read_file(folder + "/results.csv"));
    REQUIRE(again.exit_code == 0);
    CHECK(files_ending(folder + "/runs", ".h5.partial") == 0);

    CHECK(results_without_wall_time(folder) == results_without_wall_time(in_scratch("whole")));
    CHECK(read_file(folder + "/cells.csv") == read_file(in_scratch("whole") + "/cells.csv"));
    for (const auto& entry : fs::directory_iterator(folder + "/runs")) {
        CHECK(entry.path().extension() == ".h5"); // no lock or partial file left over
        const RunReader a(entry.path().string());
        const RunReader b(in_scratch("whole") + "/runs/" + entry.path().filename().string());
        CHECK(a.checkpoint().position == b.checkpoint().position); // bit for bit
        CHECK(a.checkpoint().velocity == b.checkpoint().velocity);
    }
}

TEST_CASE("a failing point is recorded with its message and the others finish", "[cli][sweep]") {
    // 5000 large spheres do not fit in the box: that point fails when its run starts.
    const std::string sweep = write_sweep("failing.toml", 200, "\"large.count\" = [10, 5000, 12]",
                                          "\"initial.seed\" = [1]");
    const Result r = run_granclock("sweep '" + sweep + "' --jobs 2 --quiet");
    CHECK(r.exit_code == 1);
    const auto rows = read_csv(in_scratch("failing") + "/results.csv");
    REQUIRE(rows.size() == 4);
    const auto& header = rows[0];
    const auto field = [&](std::size_t row, const std::string& name) {
        return rows[row][static_cast<std::size_t>(std::find(header.begin(), header.end(), name) -
                                                  header.begin())];
    };
    CHECK(field(2, "state") == "failed");
    CHECK(field(2, "exit_status") == "2");
    CHECK(field(2, "message").find("cannot place") != std::string::npos);
    for (std::size_t row : {1, 3}) {
        CHECK(field(row, "state") != "failed");
        CHECK(field(row, "exit_status") == "0");
        CHECK(field(row, "simulated_time") == "200");
    }
}

TEST_CASE("a bad sweep file is refused in one line naming the key", "[cli][sweep]") {
    const std::string sweep =
        write_sweep("bad.toml", 200, "\"drive.vb\" = { from = 0.5, to = 0.4, step = 0.1 }",
                    "\"initial.seed\" = [1]");
    const Result r = run_granclock("sweep '" + sweep + "'");
    INFO(r.err);
    CHECK(r.exit_code == 2);
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    CHECK(r.err.find("bad.toml: axes.drive.vb.to: must be >= from") != std::string::npos);
    CHECK_FALSE(fs::exists(in_scratch("bad")));
}

TEST_CASE("analyze calls a run in which no sphere reaches the hole 'no exchange'", "[cli]") {
    // e = 0.1 and V_b = 0.01: the gas collapses onto the floor, far below the hole.
    const std::string run = in_scratch("frozen.h5");
    REQUIRE(run_granclock("run '" + ci_scene() +
                          "' --quiet --set collisions.particle_restitution=0.1 "
                          "--set collisions.wall_restitution=0.1 --set drive.vb=0.01 --set "
                          "output.frame_interval=0 --out '" +
                          run + "'")
                .exit_code == 0);
    const Result r = run_granclock("analyze '" + run + "' --json");
    REQUIRE(r.exit_code == 0);
    const auto report = nlohmann::json::parse(r.out);
    CHECK(report["state"] == "no exchange");
    const auto counts = RunReader(run).counts();
    CHECK(counts.front().left == counts.back().left); // by the run itself, not only the label
}

TEST_CASE("plot --phase-diagram draws a sweep's results beside the model", "[cli][sweep]") {
    const std::string sweep =
        write_sweep("phases.toml", 200, "\"drive.vb\" = [0.4, 0.5]\nphi2 = [0.05, 0.3]",
                    "\"initial.seed\" = [1, 2]");
    REQUIRE(run_granclock("sweep '" + sweep + "' --jobs 2 --quiet").exit_code == 0);
    const std::string results = in_scratch("phases") + "/results.h5";
    const std::string model = std::string(GRANCLOCK_SOURCE_DIR) + "/scenes/fig5-point.toml";
    const std::map<std::string, std::string> magic{
        {".pdf", "%PDF"}, {".svg", "<?xml"}, {".png", "\x89PNG"}};
    for (const auto& [extension, start] : magic) {
        const std::string figure = in_scratch("fig5" + extension);
        const Result r = run_granclock("plot '" + results + "' --phase-diagram '" + figure +
                                       "' --model '" + model + "'");
        INFO(r.err);
        REQUIRE(r.exit_code == 0);
        CHECK(read_file(figure).rfind(start, 0) == 0);
    }
    // A sweep over one axis: its states and periods against that axis; the flux model's
    // phase diagram needs phi2, so --model is refused in one line.
    const std::string flat = write_sweep("flat.toml", 200, kGrid, "\"initial.seed\" = [1]");
    REQUIRE(run_granclock("sweep '" + flat + "' --quiet").exit_code == 0);
    const std::string line = in_scratch("flat.png");
    const Result drawn = run_granclock("plot '" + in_scratch("flat") +
                                       "/results.h5' --phase-diagram '" + line + "'");
    INFO(drawn.err);
    CHECK(drawn.exit_code == 0);
    CHECK(read_file(line).rfind("\x89PNG", 0) == 0);
    const Result r =
        run_granclock("plot '" + in_scratch("flat") + "/results.h5' --phase-diagram '" +
                      in_scratch("flat.pdf") + "' --model '" + model + "'");
    CHECK(r.exit_code == 2);
    CHECK(r.err.find("sweeps one axis") != std::string::npos);
    CHECK_FALSE(fs::exists(in_scratch("flat.pdf")));
}

TEST_CASE("a grid grown after a sweep keeps its points and runs only the new ones",
          "[cli][sweep]") {
    const std::string seeds = "\"initial.seed\" = [1, 2]";
    const std::string grown = write_sweep("grown.toml", 200, "\"drive.vb\" = [0.5]", seeds);
    REQUIRE(run_granclock("sweep '" + grown + "' --quiet").exit_code == 0);
    const auto first_run =
        fs::last_write_time(in_scratch("grown") + "/runs/vb0.5_duration200_seed2.h5");
    // The same file with a V_b before the old one: every old point gets a new number.
    write_sweep("grown.toml", 200, "\"drive.vb\" = [0.4, 0.5]", seeds);
    REQUIRE(run_granclock("sweep '" + grown + "' --quiet").exit_code == 0);
    CHECK(fs::last_write_time(in_scratch("grown") + "/runs/vb0.5_duration200_seed2.h5") ==
          first_run);
    const std::string fresh = write_sweep("fresh.toml", 200, "\"drive.vb\" = [0.4, 0.5]", seeds);
    REQUIRE(run_granclock("sweep '" + fresh + "' --quiet").exit_code == 0);
    CHECK(results_without_wall_time(in_scratch("grown")) ==
          results_without_wall_time(in_scratch("fresh")));
    CHECK(read_file(in_scratch("grown") + "/cells.csv") ==
          read_file(in_scratch("fresh") + "/cells.csv"));
}

TEST_CASE("undetermined grid points go on by exact resume until decided or at the cap",
          "[cli][sweep]") {
    // The CI scene itself as the base (its 200 units leave both grid points undetermined);
    // output.duration may not be an axis of a sweep whose runs are continued.
    const std::string path = in_scratch("continued.toml");
    std::ofstream(path) << "scene = \"" << ci_scene() << "\"\nfolder = \""
                        << in_scratch("continued") << "\"\n[axes]\n"
                        << kGrid << "[replicas]\n\"initial.seed\" = [1, 2]\n";
    REQUIRE(run_granclock("sweep '" + path + "' --quiet").exit_code == 0);
    const Result r = run_granclock("sweep '" + path + "' --quiet --continue-undetermined 1600");
    INFO(r.out << r.err);
    REQUIRE(r.exit_code == 0);
    CHECK_THAT(r.out, Catch::Contains("step 1: "));
    CHECK_THAT(r.out, Catch::Contains("grid points undetermined with runs of up to 1600"));

    // Each continued run is the run that long from the start, bit for bit.
    int continued = 0;
    for (const auto& entry : fs::directory_iterator(in_scratch("continued") + "/runs")) {
        const RunReader stretched(entry.path().string());
        const double length = stretched.header().scene.outputs.duration;
        CHECK(length <= 1600);
        if (length == 200) continue;
        ++continued;
        const std::string scene = in_scratch("continued-ref.toml");
        std::ofstream(scene) << stretched.header().scene_text;
        const std::string reference = in_scratch("continued-ref.h5");
        fs::remove(reference);
        REQUIRE(run_granclock("run '" + scene + "' --quiet --out '" + reference + "'").exit_code ==
                0);
        const RunReader whole(reference);
        INFO(entry.path().filename() << " continued to " << length);
        CHECK(stretched.checkpoint().position == whole.checkpoint().position);
        CHECK(stretched.checkpoint().velocity == whole.checkpoint().velocity);
        REQUIRE(stretched.counts().size() == whole.counts().size());
        CHECK(stretched.counts().back().left == whole.counts().back().left);
    }
    CHECK(continued > 0);

    const std::string with_duration_axis =
        write_sweep("duration-axis.toml", 200, "\"drive.vb\" = [0.5]", "\"initial.seed\" = [1]");
    const Result refused =
        run_granclock("sweep '" + with_duration_axis + "' --continue-undetermined 800");
    CHECK(refused.exit_code == 2);
    CHECK_THAT(refused.err, Catch::Contains("output.duration is an axis"));
}

TEST_CASE("a point killed between its run's end and its outcome leaves no lock file behind",
          "[cli][sweep]") {
    const std::string sweep =
        write_sweep("stale-lock.toml", 200, "\"drive.vb\" = [0.5]", "\"initial.seed\" = [1]");
    REQUIRE(run_granclock("sweep '" + sweep + "' --quiet").exit_code == 0);
    const std::string folder = in_scratch("stale-lock");
    const auto table = results_without_wall_time(folder);
    // What a kill in that moment leaves: the finished run, its lock file, no outcome.
    const std::string run = folder + "/runs/vb0.5_duration200_seed1.h5";
    std::ofstream(run + ".lock").close();
    for (const auto& entry : fs::directory_iterator(folder + "/points"))
        fs::remove(entry.path());
    REQUIRE(run_granclock("sweep '" + sweep + "' --quiet").exit_code == 0);
    CHECK_FALSE(fs::exists(run + ".lock"));
    CHECK(results_without_wall_time(folder) == table);
}

TEST_CASE("a sweep's base scene may hold the pictures' and the flux model's tables, as a run's",
          "[cli]") {
    const std::string sweep = write_sweep("tables.toml", 20, "", "\"initial.seed\" = [1]");
    // The base scene gets what `granclock run` accepts: [colours] and [model] too.
    std::ofstream(in_scratch("tables.toml.scene.toml"), std::ios::app)
        << "[colours]\nsmall = \"#202020\"\n[model]\nduration = 100.0\n";
    const Result run =
        run_granclock("run '" + in_scratch("tables.toml.scene.toml") +
                      "' --quiet --no-stills --out '" + in_scratch("tables.h5") + "'");
    INFO(run.err);
    CHECK(run.exit_code == 0);
    const Result swept = run_granclock("sweep '" + sweep + "' --quiet");
    INFO(swept.err);
    CHECK(swept.exit_code == 0);
}
