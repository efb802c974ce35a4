// The scene schema (granclock/scene_keys.hpp): one row a key, and what comes from the
// rows: the resolved scene a run file stores, its /parameters, the other parts' tables
// and docs/scene-keys.md.
#include "granclock/drives.hpp"
#include "granclock/scene.hpp"
#include "granclock/scene_keys.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <set>

using namespace granclock;
using Catch::Matchers::Contains;

namespace {

struct ReadScene {
    Scene scene;
    std::string resolved;
};

ReadScene read(const std::string& text, const std::vector<std::string>& sets = {}) {
    SceneReader reader(text, "test.toml", sets);
    ReadScene out{read_scene(reader), ""};
    skip_other_tables(reader);
    reader.finish();
    out.resolved = resolved_scene_text(reader, out.scene);
    return out;
}

std::set<std::string> every_key(const Scene& scene) {
    std::set<std::string> keys;
    for (const SceneKey& k : scene_keys())
        keys.emplace(k.key);
    keys.emplace("drive.kind");
    for (const DriveParameter& p : drive_info(scene.system.drive.kind()).parameters)
        keys.emplace(p.key);
    return keys;
}

const std::vector<std::vector<std::string>> kScenes = {
    {},
    {"small.radius=0.5", "large.count=7", "container.depth=40", "initial.seed=12345678901"},
    {"drive.kind=sinusoidal", "drive.amplitude=0.5", "drive.frequency=0.4"},
    {"drive.kind=sinusoidal", "drive.amplitude=0.5", "drive.vb=0.61"},
    {"drive.kind=thermal", "drive.temperature=25", "output.file=\"out/a \\\"b\\\".h5\""},
    {"drive.kind=triangle", "drive.amplitude=0", "collisions.contact_duration=0"},
    {"camera.preset=\"side-ortho\"", "model.duration=5000", "movie.width=640"},
};

} // namespace

TEST_CASE("the resolved scene holds every key, and reads back as the same scene",
          "[scene][schema]") {
    for (const auto& sets : kScenes) {
        INFO(Catch::StringMaker<std::vector<std::string>>::convert(sets));
        const ReadScene first = read(default_scene_text(), sets);
        SceneReader stored(first.resolved, "stored");
        for (const std::string& key : every_key(first.scene))
            CHECK(stored.has(key));
        const ReadScene again = read(first.resolved);
        CHECK(again.resolved == first.resolved); // a fixed point
        CHECK(stored_values(again.scene) == stored_values(first.scene));
        CHECK(again.scene.system.drive.speed_scale() == first.scene.system.drive.speed_scale());
    }
}

TEST_CASE("a stored scene keeps its values where the defaults would give others",
          "[scene][schema]") {
    // The default mass follows the radius (radius^3); a stored scene has its mass written
    // out, so a changed radius leaves it as the run had it.
    const ReadScene first = read(default_scene_text());
    CHECK(read(first.resolved, {"small.radius=1.1"}).scene.system.species[kSmall].mass == 1.0);
    CHECK(read(default_scene_text(), {"small.radius=1.1"}).scene.system.species[kSmall].mass ==
          Approx(1.331));
    // Likewise the hole's centre, at half the depth by default.
    CHECK(read(first.resolved, {"container.depth=40"}).scene.system.container.hole_center_y ==
          25.0);
    // The sinusoid's frequency is left to its V_b, so that the two never both fix the speed.
    const ReadScene by_frequency =
        read(default_scene_text(),
             {"drive.kind=sinusoidal", "drive.amplitude=0.5", "drive.frequency=0.4"});
    CHECK_THAT(by_frequency.resolved, Contains("frequency = 0.0"));
    CHECK(read(by_frequency.resolved).scene.system.drive.frequency() ==
          Approx(by_frequency.scene.system.drive.frequency()).epsilon(1e-15));
}

TEST_CASE("the other parts' tables are kept as given, and skipped by owner", "[scene][schema]") {
    const ReadScene r =
        read(default_scene_text(), {"camera.preset=\"side-ortho\"", "model.duration=5000"});
    CHECK_THAT(r.resolved, Contains("[camera]") && Contains("side-ortho") && Contains("[model]"));
    SceneReader only_pictures(r.resolved, "stored");
    read_scene(only_pictures);
    skip_other_tables(only_pictures, "pictures");
    CHECK_THROWS_WITH(only_pictures.finish(), Contains("model.duration"));
    for (const OtherTable& t : other_tables())
        CHECK((t.owner == "pictures" || t.owner == "model"));
}

TEST_CASE("a run file stores the schema's stored keys and the drive's own", "[scene][schema]") {
    const ReadScene thermal = read(default_scene_text(), {"drive.kind=thermal"});
    std::set<std::string> stored;
    for (const auto& [key, value] : stored_values(thermal.scene))
        stored.insert(key);
    CHECK(stored.count("drive.temperature") == 1);
    CHECK(stored.count("drive.vb") == 0); // a thermal floor has none
    CHECK(stored.count("limits.max_wall_hours") == 0);
    CHECK(stored.count("container.hole_center_y") == 1);
    for (const SceneKey& k : scene_keys())
        CHECK(stored.count(std::string(k.key)) == (k.stored ? 1u : 0u));
}

TEST_CASE("docs/scene-keys.md's table is the schema's", "[scene][schema][docs]") {
    std::ifstream in(std::filesystem::path(GRANCLOCK_SOURCE_DIR) / "docs/scene-keys.md");
    const std::string doc(std::istreambuf_iterator<char>(in), {});
    const std::string table = scene_keys_markdown();
    INFO("the table from `granclock keys`:\n" << table);
    CHECK(doc.find(table) != std::string::npos);
}
