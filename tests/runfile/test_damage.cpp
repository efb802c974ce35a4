// Damaged run files: every dataset and the file's structure carry checksums, so damage is
// reported with the dataset it hit, never read as data, and HDF5 itself prints nothing.
#include "test_support.hpp"

#include "granclock/errors.hpp"

#include <hdf5.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <functional>
#include <random>

using namespace granclock;
using Catch::Matchers::Contains;

namespace {

std::string write_run(const test::ScratchFolder& folder, const std::string& name) {
    const std::string path = folder.file(name);
    const RunHeader header = test::make_header();
    const std::size_t particles = header.species.size();
    RunWriter writer = RunWriter::create(path, header);
    for (int k = 0; k < 300; ++k)
        writer.append_counts(test::make_counts(k));
    FrameData frame;
    frame.positions.assign(3 * particles, 1.5f);
    for (int k = 0; k < 4; ++k) {
        frame.time = k;
        writer.append_frame(frame);
    }
    writer.write_checkpoint(test::make_state(particles, 299, 7));
    writer.finish();
    return path;
}

// Where the first chunk of a dataset lies in the file.
haddr_t first_chunk_address(const std::string& path, const char* dataset) {
    const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    const hid_t set = H5Dopen2(file, dataset, H5P_DEFAULT);
    const hid_t space = H5Dget_space(set);
    haddr_t address = HADDR_UNDEF;
    hsize_t size = 0;
    H5Dget_chunk_info(set, space, 0, nullptr, nullptr, &address, &size);
    H5Sclose(space);
    H5Dclose(set);
    H5Fclose(file);
    return address;
}

void flip_bit(const std::string& path, std::uint64_t byte, int bit) {
    std::fstream file(path, std::ios::in | std::ios::out | std::ios::binary);
    file.seekg(static_cast<std::streamoff>(byte));
    char value = 0;
    file.get(value);
    value = static_cast<char>(value ^ (1 << bit));
    file.seekp(static_cast<std::streamoff>(byte));
    file.put(value);
}

// Everything a reader can give, as one comparable record.
struct Contents {
    std::string scene_text;
    std::vector<double> count_times;
    std::vector<int> left;
    std::vector<float> frame;
    std::vector<double> position;
    std::string rng_state;
    bool operator==(const Contents&) const = default;
};

Contents read_all(const std::string& path) {
    const RunReader reader(path);
    Contents c;
    c.scene_text = reader.header().scene_text;
    for (const Counts& counts : reader.counts()) {
        c.count_times.push_back(counts.time);
        c.left.insert(c.left.end(), counts.left.begin(), counts.left.end());
    }
    c.frame = reader.frame(reader.frame_count() - 1).positions;
    const EngineState state = reader.checkpoint();
    c.position = state.position;
    c.rng_state = state.rng_state;
    return c;
}

} // namespace

TEST_CASE("a damaged dataset is named on reading, and HDF5 prints nothing", "[runfile]") {
    const test::ScratchFolder folder;
    const std::string path = write_run(folder, "run.h5");
    const haddr_t chunk = first_chunk_address(path, "/counts/time");
    REQUIRE(chunk != HADDR_UNDEF);
    flip_bit(path, chunk + 17, 3);
    const std::string printed = test::captured_stderr([&] {
        const RunReader reader(path);
        CHECK_THROWS_WITH(reader.counts(),
                          Contains(path) && Contains("/counts/time") && Contains("damaged"));
        CHECK_THROWS_AS(reader.counts(), RunError);
    });
    CHECK(printed.empty());
}

TEST_CASE("a bit flipped anywhere is detected or changes nothing that is read", "[runfile]") {
    const test::ScratchFolder folder;
    const std::string original = write_run(folder, "run.h5");
    const Contents expected = read_all(original);
    const auto size = std::filesystem::file_size(original);
    std::mt19937_64 rng(2026);
    int detected = 0, harmless = 0;
    for (int trial = 0; trial < 200; ++trial) {
        const std::string copy = folder.file("flipped.h5");
        std::filesystem::copy_file(original, copy,
                                   std::filesystem::copy_options::overwrite_existing);
        const std::uint64_t byte = rng() % size;
        flip_bit(copy, byte, static_cast<int>(rng() % 8));
        INFO("byte " << byte);
        try {
            const Contents read = read_all(copy);
            CHECK(read.scene_text == expected.scene_text);
            CHECK(read.count_times == expected.count_times);
            CHECK(read.left == expected.left);
            CHECK(read.frame == expected.frame);
            CHECK(read.position == expected.position);
            CHECK(read.rng_state == expected.rng_state);
            ++harmless;
        } catch (const RunError&) {
            ++detected;
        } catch (const InputError&) {
            ++detected; // the file no longer opens as a run file
        }
    }
    // Most bytes of the file are data or checked structure.
    WARN("detected " << detected << ", harmless " << harmless);
    CHECK(detected > 100);
    CHECK(detected + harmless == 200);
}

TEST_CASE("a resume reads what it keeps first, and refuses damage saying what can be saved",
          "[runfile]") {
    const test::ScratchFolder folder;
    for (const char* dataset : {"/frames/positions", "/counts/left", "/energy/time"}) {
        INFO(dataset);
        const std::string path = write_run(folder, "run.h5");
        const auto size_before = std::filesystem::file_size(path);
        const haddr_t chunk = first_chunk_address(path, dataset);
        if (chunk == HADDR_UNDEF) continue; // no samples stored: nothing to damage
        flip_bit(path, chunk + 5, 2);
        test::captured_stderr([&] {
            CHECK_THROWS_WITH(RunWriter::resume(path), Contains(dataset) && Contains("damaged") &&
                                                           Contains("run the scene again"));
            CHECK_THROWS_AS(RunWriter::resume(path), InputError);
        });
        // The finished file is left as it was, and the refused copy is gone.
        CHECK_FALSE(std::filesystem::exists(path + ".partial"));
        CHECK(std::filesystem::file_size(path) == size_before);
        std::filesystem::remove(path);
    }
}

TEST_CASE("contents no run writes are refused on reading, though their checksums hold",
          "[runfile]") {
    const test::ScratchFolder folder;
    const RunHeader header = test::make_header();
    const std::size_t particles = header.species.size();
    struct Forgery {
        const char* what;
        std::function<void(RunWriter&)> write;
        std::function<void(const RunReader&)> read;
        const char* named;
    };
    const auto frame_at = [&](double t, float x) {
        FrameData frame;
        frame.time = t;
        frame.positions.assign(3 * particles, x);
        return frame;
    };
    const std::vector<Forgery> forgeries = {
        {"a negative population",
         [](RunWriter& w) {
             w.append_counts({1, {-1, 0}, {31, 6}});
         },
         [](const RunReader& r) { r.counts(); }, "-1 left"},
        {"more spheres than the scene has",
         [](RunWriter& w) {
             w.append_counts({1, {30, 1}, {1, 5}});
         },
         [](const RunReader& r) { r.counts(); }, "30 small spheres"},
        {"decreasing times",
         [](RunWriter& w) {
             w.append_counts(test::make_counts(2));
             w.append_counts(test::make_counts(1));
         },
         [](const RunReader& r) { r.counts(); }, "sample 1 has the time 1"},
        {"a NaN coordinate", [&](RunWriter& w) { w.append_frame(frame_at(1, std::nanf(""))); },
         [](const RunReader& r) { r.frame(0); }, "not a finite number"},
        {"a species code other than 0 and 1",
         [](RunWriter& w) {
             w.append_crossing({1, 2, 0});
         },
         [](const RunReader& r) { r.crossings(); }, "species 2"},
    };
    for (const Forgery& f : forgeries) {
        INFO(f.what);
        const std::string path = folder.file("forged.h5");
        {
            RunWriter writer = RunWriter::create(path, header);
            f.write(writer);
            writer.write_checkpoint(test::make_state(particles, 10, 1));
            writer.finish();
        }
        const RunReader reader(path);
        CHECK_THROWS_WITH(f.read(reader),
                          Contains(path) && Contains(f.named) && Contains("no run writes that"));
        CHECK_THROWS_AS(f.read(reader), InputError);
        std::filesystem::remove(path);
    }
}
