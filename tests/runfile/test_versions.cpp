// Run files that outlive the code: a file written by an earlier granclock still reads,
// event counts go by name, and the format's major.minor version decides what is read.
#include "test_support.hpp"

#include <catch2/catch.hpp>
#include <hdf5.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <type_traits>

using namespace granclock;
using Catch::Matchers::Contains;

namespace {

// Written by granclock 0.1.0 (format 1.0) from scenes/ci-small.toml; the values checked
// below were read from it with h5dump, not with RunReader.
const std::string kOldFile = GRANCLOCK_SOURCE_DIR "/tests/runfile/data/v1-ci-small.h5";

bool all_finite(const std::vector<double>& values) {
    return std::all_of(values.begin(), values.end(), [](double v) { return std::isfinite(v); });
}

// A finished run file with one checkpoint (in slot0) of the test header's spheres.
std::string write_run(const test::ScratchFolder& folder, const std::string& name) {
    const std::string path = folder.file(name);
    const RunHeader header = test::make_header();
    RunWriter writer = RunWriter::create(path, header);
    writer.append_counts(test::make_counts(0.0));
    writer.write_checkpoint(test::make_state(header.species.size(), 0.0, 7));
    writer.finish();
    return path;
}

// Replaces (or adds) an int64 or uint64 attribute of `object` with the HDF5 C API.
template <class T>
void set_attribute(const std::string& path, const char* object, const char* name, T value) {
    const hid_t type = std::is_signed_v<T> ? H5T_NATIVE_INT64 : H5T_NATIVE_UINT64;
    const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    REQUIRE(file >= 0);
    if (H5Aexists_by_name(file, object, name, H5P_DEFAULT) > 0)
        H5Adelete_by_name(file, object, name, H5P_DEFAULT);
    const hid_t space = H5Screate(H5S_SCALAR);
    const hid_t attribute =
        H5Acreate_by_name(file, object, name, type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    REQUIRE(attribute >= 0);
    CHECK(H5Awrite(attribute, type, &value) >= 0);
    H5Aclose(attribute);
    H5Sclose(space);
    H5Fclose(file);
}

void remove_attribute(const std::string& path, const char* object, const char* name) {
    const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    REQUIRE(file >= 0);
    CHECK(H5Adelete_by_name(file, object, name, H5P_DEFAULT) >= 0);
    H5Fclose(file);
}

} // namespace

TEST_CASE("a run file of format 1.0 reads: header, counts, frames, checkpoint", "[runfile]") {
    // A copy, so that nothing done here can touch the file in the source tree.
    const test::ScratchFolder folder;
    const std::string path = folder.file("old.h5");
    std::filesystem::copy_file(kOldFile, path);
    const RunReader reader(path);

    const RunHeader& header = reader.header();
    CHECK(header.scene.name == "ci-small");
    CHECK(header.program_version == "0.1.0");
    const auto& species = header.scene.system.species;
    CHECK(species[kSmall].count == 12);
    CHECK(species[kLarge].count == 3);
    REQUIRE(header.species.size() == 15);
    CHECK(std::count(header.species.begin(), header.species.end(), kLarge) == 3);

    const std::vector<Counts> counts = reader.counts();
    REQUIRE(counts.size() == 13);
    for (std::size_t i = 0; i < counts.size(); ++i) {
        CHECK(counts[i].time == 5.0 * static_cast<double>(i));
        CHECK(counts[i].left[kSmall] + counts[i].right[kSmall] == 12);
        CHECK(counts[i].left[kLarge] + counts[i].right[kLarge] == 3);
    }
    CHECK(counts.back().left == std::array<int, 2>{10, 1});

    REQUIRE(reader.frame_count() == 4);
    CHECK(reader.frame_times() == std::vector<double>{0, 20, 40, 60});
    const FrameData first = reader.frame(0);
    REQUIRE(first.positions.size() == 45);
    CHECK(first.positions[0] == Approx(36.7372).epsilon(1e-5));
    CHECK(first.positions[2] == Approx(5.00858).epsilon(1e-5));
    CHECK(reader.energies().size() == 4);

    REQUIRE(reader.has_checkpoint());
    const EngineState state = reader.checkpoint();
    CHECK(state.time == 60);
    CHECK(state.species == header.species);
    REQUIRE(state.position.size() == 45);
    REQUIRE(state.velocity.size() == 45);
    REQUIRE(state.since_last_collision.size() == 15);
    CHECK(all_finite(state.position));
    CHECK(all_finite(state.velocity));
    CHECK(all_finite(state.since_last_collision));
    CHECK(state.position[0] == Approx(36.7053).epsilon(1e-5));
    CHECK(state.velocity[5] == Approx(-6.55109).epsilon(1e-5));
    CHECK(state.rng_state.starts_with("1055123393008601592 16494353071800214793 "));
    CHECK(state.stats.of(EventType::Pair) == 6);
    CHECK(state.stats.of(EventType::Floor) == 73);
    CHECK(state.stats.of(EventType::SideWall) == 26);
    CHECK(state.stats.of(EventType::CellCrossing) == 1071);
    CHECK(state.stats.stale == 0);
    // Passages through the hole came with format 1.1.
    CHECK_FALSE(reader.has_crossings());
    CHECK(reader.crossings().empty());
}

TEST_CASE("a resumed run file of format 1.0 gets no passages, so never a part of them",
          "[runfile]") {
    const test::ScratchFolder folder;
    const std::string path = folder.file("old.h5");
    std::filesystem::copy_file(kOldFile, path);
    RunWriter resumed = RunWriter::resume(path);
    resumed.append_counts({65.0, {10, 1}, {2, 2}});
    resumed.append_crossing({61.0, kSmall, kLeftSide});
    resumed.finish();
    const RunReader reader(path);
    CHECK(reader.counts().size() == 14);
    CHECK_FALSE(reader.has_crossings());
}

TEST_CASE("event counts go by name: missing ones read as 0, unknown ones are ignored",
          "[runfile]") {
    const test::ScratchFolder folder;
    const std::string path = write_run(folder, "run.h5");
    const EngineState written = RunReader(path).checkpoint();
    const std::string pair(event_type_name(EventType::Pair));
    remove_attribute(path, "/checkpoint/slot0/events", pair.c_str());
    set_attribute(path, "/checkpoint/slot0/events", "warp_jump", std::uint64_t{99});

    const EngineState read = RunReader(path).checkpoint();
    for (int type = 0; type < kEventTypeCount; ++type) {
        INFO(event_type_name(EventType(type)));
        CHECK(read.stats.count[type] ==
              (EventType(type) == EventType::Pair ? 0 : written.stats.count[type]));
    }
    CHECK(read.stats.stale == written.stats.stale);
}

TEST_CASE("a run file of a newer major version is refused, a newer minor is read", "[runfile]") {
    const test::ScratchFolder folder;
    const std::string newer_major = write_run(folder, "major.h5");
    set_attribute(newer_major, "/", "format_version", std::int64_t{2});
    const std::string printed = test::captured_stderr([&] {
        CHECK_THROWS_WITH(RunReader(newer_major), Contains(newer_major) && Contains("format 2.2") &&
                                                      Contains("(1.2)") &&
                                                      Contains("upgrade granclock"));
        CHECK_THROWS_AS(RunReader(newer_major), InputError);
        CHECK_THROWS_AS(RunWriter::resume(newer_major), InputError);
    });
    CHECK(printed.empty());

    const std::string newer_minor = write_run(folder, "minor.h5");
    set_attribute(newer_minor, "/", "format_minor", std::int64_t{7});
    const RunReader reader(newer_minor);
    CHECK(reader.counts().size() == 1);
    CHECK(reader.has_checkpoint());
    // Resuming would extend the file without what that minor adds.
    CHECK_THROWS_WITH(RunWriter::resume(newer_minor),
                      Contains(newer_minor) && Contains("format 1.7") && Contains("upgrade"));
}

TEST_CASE("a new run file says format 1.2", "[runfile]") {
    const test::ScratchFolder folder;
    const std::string path = write_run(folder, "run.h5");
    const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    REQUIRE(file >= 0);
    std::int64_t major = 0, minor = -1;
    const hid_t major_attribute = H5Aopen(file, "format_version", H5P_DEFAULT);
    const hid_t minor_attribute = H5Aopen(file, "format_minor", H5P_DEFAULT);
    REQUIRE(major_attribute >= 0);
    REQUIRE(minor_attribute >= 0);
    H5Aread(major_attribute, H5T_NATIVE_INT64, &major);
    H5Aread(minor_attribute, H5T_NATIVE_INT64, &minor);
    H5Aclose(major_attribute);
    H5Aclose(minor_attribute);
    H5Fclose(file);
    CHECK(major == 1);
    CHECK(minor == 2);
}
