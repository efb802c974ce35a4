// Sweep files: lists and ranges of scene keys, phi2, tables of keys set together, the
// points they give, and a one-line error naming the key for each kind of bad input.
#include "granclock/errors.hpp"
#include "granclock/sweep.hpp"

#include "scratch_folder.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

using namespace granclock;

namespace {

// A sweep file over the CI scene, written in this process's own folder.
std::string sweep_file(const std::string& body, const std::string& name = "sweep.toml") {
    static const test::ScratchFolder folder("sweep");
    const std::string path = folder.file(name);
    std::ofstream(path) << "scene = \"" << GRANCLOCK_SOURCE_DIR << "/scenes/ci-small.toml\"\n"
                        << body;
    return path;
}

// The message of the InputError reading `body` gives (empty if none).
std::string error_of(const std::string& body) {
    try {
        read_sweep(sweep_file(body));
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

void require_error(const std::string& body, const std::string& key, const std::string& says) {
    const std::string message = error_of(body);
    INFO(body << "\n -> " << message);
    REQUIRE(!message.empty());
    CHECK(message.find("sweep.toml") != std::string::npos);
    CHECK(message.find(key) != std::string::npos);
    CHECK(message.find(says) != std::string::npos);
    CHECK(message.find('\n') == std::string::npos);
}

std::vector<double> values_of(const Sweep& sweep, const std::string& key) {
    std::vector<double> out;
    for (const auto& point : sweep.points)
        for (const auto& [name, value] : point.parameters)
            if (name == key) out.push_back(value);
    return out;
}

} // namespace

TEST_CASE("a range with step or count gives its values, end included", "[sweep]") {
    const Sweep step =
        read_sweep(sweep_file("[axes]\n\"drive.vb\" = { from = 0.4, to = 0.6, step = 0.05 }\n"));
    CHECK(values_of(step, "drive.vb") == std::vector<double>{0.4, 0.45, 0.5, 0.55, 0.6});
    CHECK(step.points[1].assignments == std::vector<std::string>{"drive.vb=0.45"});
    CHECK(step.points[1].name == "vb0.45");
    const Sweep count =
        read_sweep(sweep_file("[axes]\n\"drive.vb\" = { from = 0.3, to = 0.9, count = 4 }\n"));
    CHECK(values_of(count, "drive.vb") == std::vector<double>{0.3, 0.5, 0.7, 0.9});
}

TEST_CASE("axes multiply, and replicas share their grid point", "[sweep]") {
    const Sweep sweep = read_sweep(sweep_file(R"(folder = "somewhere"
[axes]
"drive.vb" = [0.4, 0.5, 0.6]
phi2 = [0.1, 0.25]
[replicas]
"initial.seed" = [1, 2]
initial = [{ small_left_fraction = 0.5, large_left_fraction = 0.5 },
           { small_left_fraction = 1.0, large_left_fraction = 0.0 }]
)"));
    REQUIRE(sweep.points.size() == 3 * 2 * 4);
    CHECK(sweep.cells == 6);
    CHECK(sweep.folder == "somewhere");
    // Grid outside, replicas inside: the first four points are one grid point's replicas.
    for (int k = 0; k < 4; ++k)
        CHECK(sweep.points[static_cast<std::size_t>(k)].cell == 0);
    CHECK(sweep.points[4].cell == 1);
    const SweepPoint& last = sweep.points.back();
    CHECK(last.name == "vb0.6_phi2-0.25_initial1_seed2");
    // phi2 of the CI scene's 100 spheres: 25 large, 75 small.
    const std::vector<std::string> expected{"drive.vb=0.6",
                                            "large.count=25",
                                            "small.count=75",
                                            "initial.large_left_fraction=0",
                                            "initial.small_left_fraction=1",
                                            "initial.seed=2"};
    CHECK(last.assignments == expected);
}

TEST_CASE("the base scene is found beside the sweep file and every point is checked", "[sweep]") {
    const auto folder = std::filesystem::path(GRANCLOCK_SOURCE_DIR) / "scenes";
    const Sweep ci = read_sweep((folder / "ci-sweep.toml").string());
    CHECK(ci.scene == (folder / "ci-small.toml").string());
    CHECK(ci.points.size() == 4);
    CHECK(read_sweep((folder / "fig5-phase-diagram.toml").string()).points.size() == 273);
    const Sweep fig5 = read_sweep((folder / "fig5-phase-diagram-coarse.toml").string());
    CHECK(fig5.points.size() == 120);
    CHECK(fig5.cells == 40);
    CHECK(fig5.analysis.min_periods == 15);
}

TEST_CASE("unknown keys and bad values are refused by name", "[sweep]") {
    require_error("colour = 1\n[axes]\n\"drive.vb\" = [0.5]\n", "colour", "unknown key");
    require_error("[axes]\n\"drive.vbb\" = [0.5]\n", "drive.vbb", "unknown key");
    require_error("[axes]\ndrive.vb = [0.5]\n", "axes.drive", "quote a scene key");
    require_error("[axes]\n\"drive.vb\" = [-0.5]\n", "point vb-0.5: ", "drive.vb: value -0.5");
    require_error("[axes]\n\"drive.vb\" = [\"fast\"]\n", "axes.drive.vb[0]", "must be a number");
    require_error("[axes]\n\"drive.vb\" = []\n", "axes.drive.vb", "has no values");
    require_error("[axes]\n\"drive.vb\" = 0.5\n", "axes.drive.vb", "list of values or a range");
    require_error("[axes]\n\"drive.vb\" = { from = 0.6, to = 0.4, step = 0.1 }\n",
                  "axes.drive.vb.to", ">= from");
    require_error("[axes]\n\"drive.vb\" = { from = 0.4, to = 0.6, step = 0 }\n",
                  "axes.drive.vb.step", "> 0");
    require_error("[axes]\n\"drive.vb\" = { from = 0.4, to = 0.6 }\n", "axes.drive.vb",
                  "either step or count");
    require_error("[axes]\n\"drive.vb\" = { from = 0.4, to = 0.6, step = 0.1, count = 3 }\n",
                  "axes.drive.vb", "either step or count");
    require_error("[axes]\n\"drive.vb\" = { from = 0.4, to = 0.6, by = 0.1 }\n", "axes.drive.vb.by",
                  "unknown key");
    require_error("[axes]\nphi2 = [1.5]\n", "axes.phi2", "[0, 1]");
    require_error("[axes]\n\"drive.vb\" = [0.5, 0.5]\n", "vb0.5", "repeats a value");
    require_error("[axes]\n\"drive.vb\" = [0.5]\n[analysis]\nmin_periods = 0\n",
                  "analysis.min_periods", "integer from 1");
    require_error("[replicas]\ninitial = [{ seed = 1 }, 3]\n", "initial[1]",
                  "only non-empty tables");
    require_error("", "axes", "at least one axis");
    const std::string bad_toml = error_of("[axes\n");
    CHECK(bad_toml.find("not valid TOML") != std::string::npos);
    // A sweep file without its base scene.
    const std::string no_scene = sweep_file("", "no-scene.toml");
    std::ofstream(no_scene) << "[axes]\n\"drive.vb\" = [0.5]\n";
    CHECK_THROWS_WITH(read_sweep(no_scene), Catch::Contains("no-scene.toml: scene: missing"));
}
