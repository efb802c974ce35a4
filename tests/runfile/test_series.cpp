// Time series (counts, energies, frames, passages through the hole): bit-identical round trips, the
// .partial file of an unfinished run, and resuming from a checkpoint.
#include "test_support.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <random>

using namespace granclock;
namespace fs = std::filesystem;

namespace {

constexpr std::size_t kParticles = 36; // the test scene's 30 small + 6 large

FrameData make_frame(double time, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> uniform(0.0f, 120.0f);
    FrameData frame{time, 0.3 * std::sin(time), {}};
    for (std::size_t i = 0; i < 3 * kParticles; ++i)
        frame.positions.push_back(uniform(rng));
    return frame;
}

// A time just off the sampling grid, so that rounding of the time would show.
double sample_time(int i) {
    return 0.5 * i + std::ldexp(1.0, -40);
}

void check_counts_equal(const std::vector<Counts>& read, const std::vector<Counts>& written) {
    REQUIRE(read.size() == written.size());
    for (std::size_t i = 0; i < read.size(); ++i) {
        INFO("sample " << i);
        REQUIRE(std::memcmp(&read[i].time, &written[i].time, sizeof(double)) == 0);
        REQUIRE(read[i].left == written[i].left);
        REQUIRE(read[i].right == written[i].right);
    }
}

void check_frames_equal(const FrameData& read, const FrameData& written) {
    CHECK(std::memcmp(&read.time, &written.time, sizeof(double)) == 0);
    CHECK(std::memcmp(&read.floor_height, &written.floor_height, sizeof(double)) == 0);
    REQUIRE(read.positions.size() == written.positions.size());
    CHECK(std::memcmp(read.positions.data(), written.positions.data(),
                      read.positions.size() * sizeof(float)) == 0);
}

std::vector<double> count_times(const RunReader& reader) {
    std::vector<double> times;
    for (const Counts& c : reader.counts())
        times.push_back(c.time);
    return times;
}

} // namespace

TEST_CASE("counts, energies and frames come back bit for bit", "[runfile]") {
    const test::ScratchFolder folder;
    const std::string path = folder.file("nested/folder/run.h5");
    std::vector<Counts> counts;
    std::vector<Energy> energies;
    std::vector<FrameData> frames;
    {
        RunWriter writer = RunWriter::create(path, test::make_header());
        // More samples than one buffer holds, and not a multiple of it.
        for (int i = 0; i < 20'001; ++i) {
            counts.push_back(test::make_counts(sample_time(i)));
            writer.append_counts(counts.back());
        }
        for (int i = 0; i < 9'000; ++i) {
            energies.push_back({sample_time(i), 1.0 / (i + 1), -std::exp(-i * 1e-3)});
            writer.append_energy(energies.back());
        }
        for (int i = 0; i < 7; ++i) {
            frames.push_back(make_frame(2.0 * i, static_cast<unsigned>(i)));
            writer.append_frame(frames.back());
        }
        CHECK(fs::exists(path + ".partial"));
        CHECK_FALSE(fs::exists(path));
        writer.finish();
    }
    CHECK(fs::exists(path));
    CHECK_FALSE(fs::exists(path + ".partial"));

    const RunReader reader(path);
    check_counts_equal(reader.counts(), counts);
    const std::vector<Energy> read_energies = reader.energies();
    REQUIRE(read_energies.size() == energies.size());
    for (std::size_t i = 0; i < energies.size(); ++i) {
        REQUIRE(std::memcmp(&read_energies[i], &energies[i], sizeof(Energy)) == 0);
    }
    REQUIRE(reader.frame_count() == frames.size());
    std::vector<double> times;
    for (const FrameData& f : frames)
        times.push_back(f.time);
    CHECK(test::same_bits(reader.frame_times(), times));
    for (std::size_t i = 0; i < frames.size(); ++i)
        check_frames_equal(reader.frame(i), frames[i]);
    CHECK_THROWS_AS(reader.frame(frames.size()), InputError);
    CHECK_FALSE(reader.has_checkpoint());
}

TEST_CASE("a writer dropped without finish leaves a readable .partial file", "[runfile]") {
    const test::ScratchFolder folder;
    const std::string path = folder.file("run.h5");
    std::vector<Counts> counts;
    {
        RunWriter writer = RunWriter::create(path, test::make_header());
        for (int i = 0; i < 100; ++i) {
            counts.push_back(test::make_counts(sample_time(i)));
            writer.append_counts(counts.back());
        }
        writer.append_frame(make_frame(1.0, 1));
    }
    CHECK_FALSE(fs::exists(path));
    REQUIRE(fs::exists(path + ".partial"));
    const RunReader reader(path);
    check_counts_equal(reader.counts(), counts);
    check_frames_equal(reader.frame(0), make_frame(1.0, 1));
}

TEST_CASE("a finished file is replaced only when the new run finishes", "[runfile]") {
    const test::ScratchFolder folder;
    const std::string path = folder.file("run.h5");
    {
        RunWriter first = RunWriter::create(path, test::make_header());
        first.append_counts(test::make_counts(1.0));
        first.finish();
    }
    RunWriter second = RunWriter::create(path, test::make_header());
    second.append_counts(test::make_counts(2.0));
    second.append_counts(test::make_counts(3.0));
    second.write_checkpoint(test::make_state(kParticles, 3.0, 1));
    CHECK(count_times(RunReader(path)) == std::vector<double>{1.0});
    second.finish();
    CHECK(count_times(RunReader(path)) == std::vector<double>{2.0, 3.0});
    CHECK_THROWS_AS(second.append_frame(make_frame(4.0, 4)), RunError);
}

TEST_CASE("resume drops the samples after the checkpoint and appends after it", "[runfile]") {
    const test::ScratchFolder folder;
    const std::string path = folder.file("run.h5");
    const double checkpoint_time = 50.0;
    {
        RunWriter writer = RunWriter::create(path, test::make_header());
        for (int t = 0; t < 100; ++t) {
            writer.append_counts(test::make_counts(t));
            writer.append_energy({double(t), 1.0, 2.0});
            if (t % 10 == 0) writer.append_frame(make_frame(t, t));
            if (t == checkpoint_time)
                writer.write_checkpoint(test::make_state(kParticles, checkpoint_time, 1));
        }
        // Dropped without finish: a killed run, with samples past its last checkpoint.
    }
    CHECK(RunReader(path).counts().size() == 100);

    RunWriter resumed = RunWriter::resume(path);
    CHECK(resumed.final_path() == path);
    CHECK(resumed.header().scene_text == test::make_header().scene_text);
    for (int t = 51; t <= 60; ++t) {
        resumed.append_counts({double(t), {0, 6}, {30, 0}});
        resumed.append_energy({double(t), 3.0, 4.0});
        if (t % 10 == 0) resumed.append_frame(make_frame(t, 1000 + t));
    }
    resumed.finish();

    const RunReader reader(path);
    const std::vector<Counts> counts = reader.counts();
    REQUIRE(counts.size() == 61);
    for (int t = 0; t <= 60; ++t) {
        INFO("t = " << t);
        CHECK(counts[t].time == t);
        // After the checkpoint only the resumed run's samples (marked: every large sphere
        // left, every small one right, which make_counts gives at no time up to 100).
        const bool marked = counts[t].left[kSmall] == 0 && counts[t].left[kLarge] == 6;
        CHECK(marked == (t > checkpoint_time));
    }
    const std::vector<Energy> energies = reader.energies();
    REQUIRE(energies.size() == 61);
    CHECK(energies[50].kinetic == 1.0);
    CHECK(energies[51].kinetic == 3.0);
    CHECK(reader.frame_times() == std::vector<double>{0, 10, 20, 30, 40, 50, 60});
    check_frames_equal(reader.frame(6), make_frame(60, 1060));
    CHECK_FALSE(fs::exists(path + ".partial"));
}

TEST_CASE("resuming a finished run keeps the finished file until the resumed one finishes, "
          "and a killed resume goes on from its own checkpoint",
          "[runfile]") {
    const test::ScratchFolder folder;
    const std::string path = folder.file("run.h5");
    {
        RunWriter writer = RunWriter::create(path, test::make_header());
        for (int t = 0; t <= 20; ++t)
            writer.append_counts(test::make_counts(t));
        writer.write_checkpoint(test::make_state(kParticles, 10.0, 1));
        writer.finish();
    }
    {
        RunWriter resumed = RunWriter::resume(path);
        resumed.append_counts(test::make_counts(11.0));
        resumed.write_checkpoint(test::make_state(kParticles, 11.0, 2));
        // Killed here: the finished file is intact.
    }
    CHECK(RunReader(path).counts().size() == 21);
    CHECK(RunReader(path).checkpoint().time == 10.0);
    CHECK(resume_source(path) == path + ".partial");
    RunWriter again = RunWriter::resume(path);
    again.append_counts(test::make_counts(11.5));
    again.finish();
    const std::vector<double> times = count_times(RunReader(path));
    CHECK(times.size() == 13); // 0 to 10, then 11 from the killed resume, and 11.5
    CHECK(times.back() == 11.5);
}

TEST_CASE("passages through the hole come back bit for bit, and resume drops the later ones",
          "[runfile]") {
    const test::ScratchFolder folder;
    const std::string path = folder.file("run.h5");
    std::vector<HoleCrossing> written;
    for (int i = 0; i < 20000; ++i) // more than one block of buffered rows
        written.push_back({sample_time(i), static_cast<std::uint8_t>(i % 3 == 0 ? kLarge : kSmall),
                           static_cast<std::uint8_t>(i % 2)});
    const double checkpoint_time = sample_time(15000);
    {
        RunWriter writer = RunWriter::create(path, test::make_header());
        for (const HoleCrossing& c : written) {
            writer.append_crossing(c);
            if (c.time == checkpoint_time)
                writer.write_checkpoint(test::make_state(kParticles, checkpoint_time, 1));
        }
        // Dropped without finish: the passages after the checkpoint are in the file too.
    }
    {
        const RunReader killed(path);
        REQUIRE(killed.has_crossings());
        const std::vector<HoleCrossing> read = killed.crossings();
        REQUIRE(read.size() == written.size());
        for (std::size_t i = 0; i < read.size(); ++i) {
            INFO("passage " << i);
            REQUIRE(std::memcmp(&read[i].time, &written[i].time, sizeof(double)) == 0);
            REQUIRE(read[i].species == written[i].species);
            REQUIRE(read[i].from == written[i].from);
        }
    }

    RunWriter resumed = RunWriter::resume(path);
    resumed.append_crossing({checkpoint_time + 1, kLarge, kRightSide});
    resumed.finish();
    const std::vector<HoleCrossing> after = RunReader(path).crossings();
    REQUIRE(after.size() == 15002);
    CHECK(after[15000].time == checkpoint_time);
    CHECK(after.back().time == checkpoint_time + 1);
    CHECK(after.back().from == kRightSide);
}
