// Bad input: exit code 2 and one line on stderr that names the file or key.
#include "cli_support.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <fstream>

using namespace granclock::test;

namespace {

void require_one_line_error(const Result& r, const std::string& named) {
    INFO("stderr: " << r.err);
    CHECK(r.exit_code == 2);
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    CHECK(r.err.back() == '\n');
    CHECK(r.err.find(named) != std::string::npos);
}

// A 20-time-unit run of the CI scene with one output switched off, e.g. "frame_interval".
std::string short_run_without(const std::string& output, const std::string& file) {
    const std::string run = in_scratch(file);
    REQUIRE(run_granclock("run '" + ci_scene() + "' --quiet --set output." + output +
                          "=0 --set output.duration=20 --out '" + run + "'")
                .exit_code == 0);
    return run;
}

} // namespace

TEST_CASE("an unknown scene key is refused by name", "[cli]") {
    std::string scene = read_file(ci_scene());
    const std::string table = "[output]\n";
    REQUIRE(scene.find(table) != std::string::npos);
    scene.replace(scene.find(table), table.size(), table + "frame_intervall = 5.0\n");
    const std::string path = in_scratch("typo.toml");
    std::ofstream(path) << scene;
    require_one_line_error(
        run_granclock("run '" + path + "' --out '" + in_scratch("typo.h5") + "'"),
        "output.frame_intervall");
}

TEST_CASE("a missing scene file is refused by name", "[cli]") {
    require_one_line_error(run_granclock("run '" + in_scratch("absent.toml") + "'"), "absent.toml");
}

TEST_CASE("a --set value of the wrong type names the key", "[cli]") {
    const Result r = run_granclock("run '" + ci_scene() + "' --set output.duration=long --out '" +
                                   in_scratch("type.h5") + "'");
    require_one_line_error(r, "output.duration");
    CHECK(r.err.find("ci-small.toml") != std::string::npos);
}

TEST_CASE("render and check-frame name a missing file", "[cli]") {
    const std::string run = in_scratch("absent.h5");
    require_one_line_error(run_granclock("render '" + run + "' --still 0 --out x.png"),
                           "absent.h5");
    require_one_line_error(run_granclock("render '" + run + "' --movie x.mp4"), "absent.h5");
    const std::string reference = in_scratch("absent.png");
    require_one_line_error(
        run_granclock("check-frame '" + ci_run() + "' --frame 0 --reference '" + reference + "'"),
        "absent.png");
}

TEST_CASE("render --movie refuses a run without frames", "[cli]") {
    const std::string run = short_run_without("frame_interval", "no-frames.h5");
    const Result r = run_granclock("render '" + run + "' --movie '" + in_scratch("none.mp4") + "'");
    require_one_line_error(r, "no-frames.h5");
    CHECK(r.err.find("no frames") != std::string::npos);
}

TEST_CASE("plot refuses --flow without the model and a run without counts", "[cli]") {
    const std::string run = short_run_without("count_interval", "no-counts.h5");
    require_one_line_error(run_granclock("plot '" + ci_run() + "' --flow x.pdf"), "--flow");
    require_one_line_error(run_granclock("plot '" + run + "' --counts x.pdf"), "no-counts.h5");
    require_one_line_error(run_granclock("plot '" + ci_run() + "' --counts x.gif"), "x.gif");
}

TEST_CASE("granclock --help lists every subcommand", "[cli]") {
    const Result r = run_granclock("--help");
    CHECK(r.exit_code == 0);
    for (const char* command :
         {"run", "model", "analyze", "sweep", "render", "check-frame", "plot"}) {
        INFO(command);
        CHECK(r.out.find(std::string("\n  ") + command + " ") != std::string::npos);
    }
}

TEST_CASE("a mistyped subcommand or key gets the nearest one suggested", "[cli]") {
    CHECK(run_granclock("rnu").err.find("did you mean run?") != std::string::npos);
    const Result key = run_granclock("run '" + ci_scene() + "' --set drive.vbb=0.5");
    require_one_line_error(key, "drive.vbb");
    CHECK(key.err.find("did you mean drive.vb?") != std::string::npos);
    CHECK(run_granclock("xyzzy").err.find("did you mean") == std::string::npos);
}

TEST_CASE("a run with --set overrides is named after them, not over the scene's run", "[cli]") {
    const std::string folder = in_scratch("named");
    std::filesystem::create_directories(folder);
    const std::string run = "cd '" + folder + "' && ";
    const auto ran = [&](const std::string& sets) {
        const Result r = run_granclock("run '" + ci_scene() + "' --quiet " + sets, run);
        INFO(r.err);
        REQUIRE(r.exit_code == 0);
        return r.out;
    };
    CHECK(ran("").find("wrote out/ci-small.h5") != std::string::npos);
    CHECK(ran("--set drive.vb=0.37 --set movie.width=640")
              .find("wrote out/ci-small+drive.vb=0.37.h5") != std::string::npos);
    CHECK(ran("--set drive.vb=0.37 --set 'name=\"mine\"'").find("wrote out/mine.h5") !=
          std::string::npos);
    CHECK(std::filesystem::exists(folder + "/out/ci-small.h5"));
}
