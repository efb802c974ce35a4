// Scenes: every bad key is refused with the file, the key and what is allowed.
#include "granclock/scene.hpp"
#include "granclock/scene_keys.hpp"
#include "granclock/simulator.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>

using namespace granclock;
using Catch::Matchers::Contains;

namespace {

Scene read(const std::string& text, const std::vector<std::string>& sets = {}) {
    SceneReader reader(text, "test.toml", sets);
    Scene scene = read_scene(reader);
    reader.finish();
    return scene;
}

void require_refused(const std::string& text, const std::string& key, const std::string& what,
                     const std::vector<std::string>& sets = {}) {
    CHECK_THROWS_WITH(read(text, sets), Contains("test.toml") && Contains(key) && Contains(what));
}

std::string read_text(const std::filesystem::path& path) {
    std::ifstream in(path);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

// A scene file as a program reads it: the simulator's tables, the tables of the parts
// this test does not link (the flux model, the renderer, movies) set aside, and then
// finish(), which is what refuses a key nobody read.
Scene read_file(const std::filesystem::path& path, const std::vector<std::string>& sets = {}) {
    SceneReader reader = SceneReader::from_file(path.string(), sets);
    Scene scene = read_scene(reader);
    skip_other_tables(reader);
    reader.finish();
    return scene;
}

} // namespace

TEST_CASE("the default scene reads with the paper's values", "[scene]") {
    const Scene s = read(default_scene_text());
    CHECK(s.system.species[kSmall].count == 380);
    CHECK(s.system.species[kLarge].count == 20);
    CHECK(s.system.species[kLarge].mass == 8.0); // same material, twice the radius
    CHECK(s.system.drive.floor_speed() == Approx(1.44));
    CHECK(s.system.container.hole_z_min() == 35.0);
    CHECK(s.system.restitution.particle == 0.9);
}

TEST_CASE("every scene in scenes/ reads and checks", "[scene]") {
    int n = 0;
    for (const auto& entry : std::filesystem::directory_iterator(GRANCLOCK_SOURCE_DIR "/scenes")) {
        if (entry.path().extension() != ".toml") continue;
        // Sweep files (docs/sweeps.md) are read by the sweep's tests.
        if (read_text(entry.path()).find("\n[axes]") != std::string::npos) continue;
        INFO(entry.path());
        CHECK_NOTHROW(read_file(entry.path()));
        // The same reading refuses a misspelt key in the same file, so the check above
        // would catch one.
        CHECK_THROWS_WITH(read_file(entry.path(), {"initial.sede=2"}),
                          Contains("initial.sede") && Contains("unknown key"));
        ++n;
    }
    CHECK(n >= 6);
}

TEST_CASE("a misspelt key passes read_scene and is refused by finish()", "[scene]") {
    // Why every test that reads a scene ends with finish(): read_scene takes the keys it
    // knows and falls back on defaults for the rest, so a misspelt key would go unseen.
    SceneReader reader("[drive]\nkind = \"zero-amplitude\"\nvbb = 0.5\n", "test.toml");
    const Scene scene = read_scene(reader);
    CHECK(scene.system.drive.vb() != 0.5); // the misspelt value was not taken
    CHECK_THROWS_WITH(reader.finish(),
                      Contains("test.toml") && Contains("drive.vbb") && Contains("unknown key"));
}

TEST_CASE("bad scenes are refused with the file, the key and what is allowed", "[scene]") {
    require_refused("[drive]\nvbb = 1.0\n", "drive.vbb", "unknown key");
    require_refused("[drive]\nvb = \"fast\"\n", "drive.vb", "expected a number");
    require_refused("[small]\nradius = -1.0\n", "small.radius", ">= 0.001");
    require_refused("[collisions]\nwall_restitution = 1.5\n", "collisions.wall_restitution",
                    "(0, 1]");
    require_refused("[container]\nhole_width = 60.0\n", "container.hole_width", "within the wall");
    require_refused("[drive]\nkind = \"sinus\"\n", "drive.kind",
                    "zero-amplitude, saw-tooth, thermal, sinusoidal");
    require_refused("[small]\ncount = 0\n[large]\ncount = 0\n", "small.count", "no spheres");
    require_refused("name = \"x\"\n[drive\n", "test.toml:2", "not valid TOML");
}

TEST_CASE("every sample interval is 0 or at least the duration x 1e-12", "[scene]") {
    int intervals = 0;
    for (const SceneKey& row : scene_keys()) {
        if (!is_sample_interval(row)) continue;
        ++intervals;
        const std::string key(row.key);
        CAPTURE(key);
        // 1e-12 (1e-13 of the duration) is lost in the round-off of the times; 0 and 1e-10 are not.
        const std::string duration = "output.duration=10";
        require_refused(default_scene_text(), key, ">= 1e-11", {duration, key + "=1e-12"});
        CHECK_NOTHROW(read(default_scene_text(), {duration, key + "=0"}));
        CHECK_NOTHROW(read(default_scene_text(), {duration, key + "=1e-10"}));
    }
    // count, frame, energy, checkpoint, profile
    CHECK(intervals == 5);
}

TEST_CASE("command-line overrides (--set) reach any key, and unknown ones are refused", "[scene]") {
    const Scene s = read(default_scene_text(), {"drive.vb=0.88", "large.count=40", "name=other"});
    CHECK(s.system.drive.vb() == 0.88);
    CHECK(s.system.species[kLarge].count == 40);
    CHECK(s.name == "other");
    require_refused(default_scene_text(), "drive.speed", "unknown key", {"drive.speed=3"});
    CHECK_THROWS_WITH(read(default_scene_text(), {"novalue"}), Contains("key=value"));
}

TEST_CASE("the default scene takes another drive by --set, and another drive's key is refused "
          "by name",
          "[scene]") {
    const Scene thermal =
        read(default_scene_text(), {"drive.kind=thermal", "drive.temperature=25"});
    CHECK(thermal.system.drive.kind() == DriveKind::Thermal);
    CHECK(thermal.system.drive.temperature() == 25.0);
    CHECK(read(default_scene_text()).system.drive.vb() == 0.72); // the paper's Fig. 2(a2)
    require_refused(
        "[drive]\nkind = \"thermal\"\nvb = 0.5\n", "drive.vb",
        "a key of drive.kind = zero-amplitude, saw-tooth, sinusoidal, triangle, not of thermal "
        "(which reads drive.temperature)");
    require_refused("[drive]\nkind = \"zero-amplitude\"\namplitude = 0.5\n", "drive.amplitude",
                    "not of zero-amplitude (which reads drive.vb)");
}

TEST_CASE("a sinusoidal floor takes drive.frequency or drive.vb, and each fixes the other",
          "[scene]") {
    const double pi = std::acos(-1.0);
    // V_b = A omega / 2 (the peak speed A omega is v_b = 2 V_b).
    const Scene by_frequency =
        read("[drive]\nkind = \"sinusoidal\"\namplitude = 0.5\nfrequency = 0.4\n");
    CHECK(by_frequency.system.drive.vb() == Approx(0.5 * 0.5 * 2 * pi * 0.4));
    const Scene by_speed = read("[drive]\nkind = \"sinusoidal\"\namplitude = 0.5\nvb = 1.0\n");
    CHECK(by_speed.system.drive.frequency() == Approx(2.0 / (2 * pi * 0.5)));
    require_refused("[drive]\nkind = \"sinusoidal\"\nvb = 1.0\nfrequency = 2.0\n",
                    "drive.frequency", "not both");
    require_refused("[drive]\nkind = \"sinusoidal\"\namplitude = 80.0\n", "drive.amplitude",
                    "no room below the ceiling");
    require_refused("[drive]\nkind = \"saw-tooth\"\nfrequency = 2.0\n", "drive.frequency",
                    "a key of drive.kind = sinusoidal, not of saw-tooth");
}

TEST_CASE("a missing scene file is a clear error", "[scene]") {
    CHECK_THROWS_AS(SceneReader::from_file("/nonexistent/scene.toml"), InputError);
    CHECK_THROWS_WITH(SceneReader::from_file("/nonexistent/scene.toml"),
                      Contains("/nonexistent/scene.toml"));
}

TEST_CASE("an initial state that cannot be placed is refused", "[scene]") {
    const Scene s = read(default_scene_text(), {"small.count=20000", "initial.fill_height=20.0"});
    CHECK_THROWS_AS(Simulator(s.system, s.engine, s.initial), InputError);
    CHECK_THROWS_WITH(Simulator(s.system, s.engine, s.initial), Contains("initial.fill_height"));
}
