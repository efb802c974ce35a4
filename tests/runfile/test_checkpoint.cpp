// Checkpoints: every field of the engine state comes back exactly, and replacing the
// checkpoint many times does not make the file grow.
#include "test_support.hpp"

#include <catch2/catch.hpp>
#include <hdf5.h>

#include <filesystem>
#include <random>
#include <sstream>

using namespace granclock;

namespace {

constexpr std::size_t kParticles = 36;

void check_states_equal(const EngineState& read, const EngineState& written) {
    CHECK(read.time == written.time);
    CHECK(read.species == written.species);
    CHECK(test::same_bits(read.position, written.position));
    CHECK(test::same_bits(read.velocity, written.velocity));
    CHECK(test::same_bits(read.since_last_collision, written.since_last_collision));
    CHECK(read.rng_state == written.rng_state);
    CHECK(read.stats.count == written.stats.count);
    CHECK(read.stats.stale == written.stats.stale);
}

} // namespace

TEST_CASE("a checkpoint comes back field for field", "[runfile]") {
    const test::ScratchFolder folder;
    const std::string path = folder.file("run.h5");
    const EngineState first = test::make_state(kParticles, 12.5, 1);
    const EngineState last = test::make_state(kParticles, 25.0, 2);
    {
        RunWriter writer = RunWriter::create(path, test::make_header());
        writer.write_checkpoint(first);
        writer.write_checkpoint(last);
        writer.finish();
    }
    const RunReader reader(path);
    REQUIRE(reader.has_checkpoint());
    const EngineState read = reader.checkpoint();
    check_states_equal(read, last);

    // The stored generator continues the sequence of the one it was saved from.
    std::mt19937_64 restored, original;
    std::istringstream(read.rng_state) >> restored;
    std::istringstream(last.rng_state) >> original;
    for (int i = 0; i < 1000; ++i)
        REQUIRE(restored() == original());
}

TEST_CASE("replacing the checkpoint keeps the file size bounded", "[runfile]") {
    const test::ScratchFolder folder;
    const std::string path = folder.file("run.h5");
    // RNG states of varying text length, as a real generator's are.
    const auto state_of = [](unsigned seed) {
        EngineState state = test::make_state(kParticles, seed, seed);
        state.rng_state.resize(state.rng_state.size() - seed % 50);
        return state;
    };
    RunWriter writer = RunWriter::create(path, test::make_header());
    const auto checkpoint_many = [&](unsigned first, unsigned count) {
        for (unsigned seed = first; seed < first + count; ++seed)
            writer.write_checkpoint(state_of(seed));
    };
    checkpoint_many(0, 10);
    const auto size_after_10 = std::filesystem::file_size(path + ".partial");
    checkpoint_many(10, 500);
    const auto size_after_510 = std::filesystem::file_size(path + ".partial");
    // One checkpoint is about 3 kB of arrays plus 6 kB of RNG text: 500 kept would be
    // megabytes. Allow a few kB for HDF5's bookkeeping.
    CHECK(size_after_510 <= size_after_10 + 8192);
    writer.finish();
    check_states_equal(RunReader(path).checkpoint(), state_of(509));
}

TEST_CASE("event statistics are stored by event name with the wall time", "[runfile]") {
    const test::ScratchFolder folder;
    const std::string path = folder.file("run.h5");
    const EventStats stats = test::make_state(kParticles, 0.0, 7).stats;
    {
        RunWriter writer = RunWriter::create(path, test::make_header());
        writer.write_event_stats(EventStats{}, 1.0);
        writer.write_event_stats(stats, 12.25); // the last one counts
        writer.finish();
    }
    const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    REQUIRE(file >= 0);
    const hid_t group = H5Gopen2(file, "statistics", H5P_DEFAULT);
    REQUIRE(group >= 0);
    const auto read = [&](const std::string& name, hid_t type, void* value) {
        const hid_t attribute = H5Aopen(group, name.c_str(), H5P_DEFAULT);
        REQUIRE(attribute >= 0);
        REQUIRE(H5Aread(attribute, type, value) >= 0);
        H5Aclose(attribute);
    };
    for (int type = 0; type < kEventTypeCount; ++type) {
        const std::string name(event_type_name(EventType(type)));
        INFO(name);
        std::uint64_t count = 0;
        read(name, H5T_NATIVE_UINT64, &count);
        CHECK(count == stats.count[type]);
    }
    std::uint64_t stale = 0;
    double wall = 0;
    read("stale", H5T_NATIVE_UINT64, &stale);
    read("wall_seconds", H5T_NATIVE_DOUBLE, &wall);
    CHECK(stale == stats.stale);
    CHECK(wall == 12.25);
    H5O_info_t info;
    H5Oget_info2(group, &info, H5O_INFO_NUM_ATTRS);
    CHECK(info.num_attrs == hsize_t(kEventTypeCount + 2));
    H5Gclose(group);
    H5Fclose(file);
}
