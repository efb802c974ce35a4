// Whole runs into run files through granclock_run: the trajectory does not depend on
// what is written, and a run stopped on request continues bit for bit.
#include "granclock/run.hpp"
#include "granclock/scene.hpp"
#include "granclock/scene_keys.hpp"

#include "scratch_folder.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>

using namespace granclock;

namespace {

RunHeader header_for(const std::vector<std::string>& sets) {
    std::vector<std::string> all{"small.count=60", "large.count=6", "output.duration=230",
                                 "engine.rebase_interval=20"};
    all.insert(all.end(), sets.begin(), sets.end());
    SceneReader reader(default_scene_text(), "<embedded>", all);
    RunHeader header;
    header.scene = read_scene(reader);
    reader.finish();
    header.scene_text = resolved_scene_text(reader, header.scene);
    header.scene_source = reader.source();
    header.program_version = "test";
    return header;
}

RunOutcome run_to_end(Run& run) {
    return run.execute([] { return false; }, {});
}

// Two run files of the same run, bit for bit: the counts, the last frame, the last state.
void require_same_run(const std::string& a_path, const std::string& b_path) {
    const RunReader a(a_path), b(b_path);
    REQUIRE(a.counts().size() == b.counts().size());
    for (std::size_t k = 0; k < a.counts().size(); ++k) {
        REQUIRE(a.counts()[k].time == b.counts()[k].time);
        REQUIRE(a.counts()[k].left == b.counts()[k].left);
    }
    REQUIRE(a.frame_count() == b.frame_count());
    if (a.frame_count() > 0)
        CHECK(a.frame(a.frame_count() - 1).positions == b.frame(b.frame_count() - 1).positions);
    CHECK(a.checkpoint().position == b.checkpoint().position);
    CHECK(a.checkpoint().velocity == b.checkpoint().velocity);
    CHECK(a.checkpoint().stats.total() == b.checkpoint().stats.total());
}

} // namespace

TEST_CASE("a run's final state does not depend on its output intervals", "[run]") {
    const test::ScratchFolder scratch("run");
    Run plain = Run::create(header_for({}), scratch.file("plain.h5"));
    const RunOutcome a = run_to_end(plain);
    REQUIRE(a.kind == RunOutcome::Kind::Finished);
    // The end, 230, is not on the grid of 20: the final checkpoint is at 240.
    CHECK(a.checkpoint_time == 240);
    const EngineState reference = RunReader(scratch.file("plain.h5")).checkpoint();
    for (const auto& sets : std::vector<std::vector<std::string>>{
             {"output.count_interval=0.7", "output.frame_interval=3.3"},
             {"output.energy_interval=0.05", "output.checkpoint_interval=13"},
             {"output.count_interval=0", "output.checkpoint_interval=1"}}) {
        INFO(sets.front() << " " << sets.back());
        Run other = Run::create(header_for(sets), scratch.file("other.h5"));
        REQUIRE(run_to_end(other).kind == RunOutcome::Kind::Finished);
        const EngineState state = RunReader(scratch.file("other.h5")).checkpoint();
        CHECK(state.time == reference.time);
        CHECK(state.position == reference.position);
        CHECK(state.velocity == reference.velocity);
        CHECK(state.stats.total() == reference.stats.total());
    }
}

TEST_CASE("a run stopped on request resumes to the uninterrupted run, bit for bit", "[run]") {
    const test::ScratchFolder scratch("run");
    const std::vector<std::string> outputs{"output.frame_interval=5",
                                           "output.checkpoint_interval=1000"};
    Run whole = Run::create(header_for(outputs), scratch.file("whole.h5"));
    REQUIRE(run_to_end(whole).kind == RunOutcome::Kind::Finished);

    {
        // Gone before the resume: a run holds its file (OutputLock) as long as it lives.
        Run stopped = Run::create(header_for(outputs), scratch.file("stopped.h5"));
        const RunOutcome first = stopped.execute([&] { return stopped.simulator().time() > 45; },
                                                 {}); // asked between boundaries
        REQUIRE(first.kind == RunOutcome::Kind::Stopped);
        CHECK(first.time == 60); // the next boundary of the grid of 20
        CHECK(first.checkpoint_time == 60);
        CHECK_FALSE(std::filesystem::exists(scratch.file("stopped.h5")));
        CHECK_THROWS_WITH(Run::resume(scratch.file("stopped.h5")),
                          Catch::Contains("another granclock process is writing it"));
    }

    Run resumed = Run::resume(scratch.file("stopped.h5"));
    CHECK(resumed.resumed());
    REQUIRE(run_to_end(resumed).kind == RunOutcome::Kind::Finished);
    require_same_run(scratch.file("whole.h5"), scratch.file("stopped.h5"));
}

TEST_CASE("a finished run continued to a longer duration is the longer run, bit for bit", "[run]") {
    const test::ScratchFolder scratch("run");
    const std::vector<std::string> outputs{"output.frame_interval=5",
                                           "output.checkpoint_interval=1000"};
    const auto with_duration = [&](const char* duration) {
        std::vector<std::string> sets = outputs;
        sets.push_back(duration);
        return header_for(sets);
    };
    Run whole = Run::create(with_duration("output.duration=470"), scratch.file("whole.h5"));
    REQUIRE(run_to_end(whole).kind == RunOutcome::Kind::Finished);
    const std::string path = scratch.file("continued.h5");
    {
        Run shorter = Run::create(with_duration("output.duration=240"), path);
        REQUIRE(run_to_end(shorter).kind == RunOutcome::Kind::Finished);
    }
    CHECK_THROWS_WITH(extend_run_file(path, 240), Catch::Contains("must be longer"));
    {
        // The end of 230 is between two boundaries of the grid of 20: samples from 230 to
        // the last state, at 240, were never taken, and a continuation would have a gap.
        Run off_grid = Run::create(with_duration("output.duration=230"), scratch.file("off.h5"));
        REQUIRE(run_to_end(off_grid).kind == RunOutcome::Kind::Finished);
        CHECK_THROWS_WITH(extend_run_file(scratch.file("off.h5"), 470),
                          Catch::Contains("engine.rebase_interval"));
        CHECK_FALSE(std::filesystem::exists(scratch.file("off.h5.partial")));
    }

    extend_run_file(path, 470);
    // Until the continuation finishes, the finished file is the 240-unit run.
    CHECK(RunReader(path).header().scene.outputs.duration == 240);
    {
        Run stopped = Run::resume(path);
        const RunOutcome first =
            stopped.execute([&] { return stopped.simulator().time() > 300; }, {});
        REQUIRE(first.kind == RunOutcome::Kind::Stopped);
    }
    CHECK(RunReader(path).header().scene.outputs.duration == 240);
    // The killed continuation goes on from its own checkpoint, not from the old end.
    CHECK(resume_source(path) == path + ".partial");
    Run continued = Run::resume(path);
    CHECK(continued.simulator().time() == 320);
    REQUIRE(run_to_end(continued).kind == RunOutcome::Kind::Finished);

    const RunReader continued_file(path);
    CHECK(continued_file.header().scene.outputs.duration == 470);
    CHECK(continued_file.header().scene_text.find("duration = 470") != std::string::npos);
    require_same_run(scratch.file("whole.h5"), path);
}

TEST_CASE("a stop that cannot wait for the next boundary keeps the last checkpoint, which "
          "resumes exactly",
          "[run]") {
    const test::ScratchFolder scratch("run");
    // Boundaries 1000 apart: a stop asked at 1100 would wait 900 time units for one.
    const std::vector<std::string> sets{"output.duration=2000", "engine.rebase_interval=1000",
                                        "output.checkpoint_interval=1000"};
    Run whole = Run::create(header_for(sets), scratch.file("whole.h5"));
    REQUIRE(run_to_end(whole).kind == RunOutcome::Kind::Finished);
    {
        Run stopped = Run::create(header_for(sets), scratch.file("stopped.h5"));
        stopped.set_stop_grace(0);
        const RunOutcome first =
            stopped.execute([&] { return stopped.simulator().time() > 1100; }, {});
        REQUIRE(first.kind == RunOutcome::Kind::Stopped);
        CHECK(first.between_checkpoints);
        CHECK(first.time < 2000);
        CHECK(first.checkpoint_time == 1000);
    }
    CHECK(RunReader(scratch.file("stopped.h5")).checkpoint().time == 1000);
    Run resumed = Run::resume(scratch.file("stopped.h5"));
    REQUIRE(run_to_end(resumed).kind == RunOutcome::Kind::Finished);
    require_same_run(scratch.file("whole.h5"), scratch.file("stopped.h5"));
}

TEST_CASE("a run file without a checkpoint cannot be resumed", "[run]") {
    const test::ScratchFolder scratch("run");
    CHECK_THROWS_AS(Run::resume(scratch.file("missing.h5")), InputError);
}

TEST_CASE("a damaged checkpoint is refused with the first bad sphere, not resumed", "[run]") {
    const test::ScratchFolder scratch("run");
    // A real checkpoint, then one damage at a time written over it as a new checkpoint.
    const std::string path = scratch.file("damaged.h5");
    {
        Run run = Run::create(header_for({"output.duration=40"}), path);
        REQUIRE(run_to_end(run).kind == RunOutcome::Kind::Finished);
    }
    const EngineState good = RunReader(path).checkpoint();
    const std::string pristine = scratch.file("pristine.h5");
    std::filesystem::copy_file(path, pristine);
    const Container box = RunReader(path).header().scene.system.container;
    struct Damage {
        const char* what;
        std::function<void(EngineState&)> apply;
        const char* named;
    };
    const std::vector<Damage> damages = {
        {"far outside", [](EngineState& s) { s.position[3 * 4] = -500; }, "sphere 4"},
        {"a NaN velocity", [](EngineState& s) { s.velocity[3 * 5 + 1] = std::nan(""); },
         "not a finite number"},
        {"an overlap",
         [](EngineState& s) { std::copy_n(&s.position[3 * 8], 3, &s.position[3 * 7]); },
         "overlaps"},
        {"across the divider, outside the hole",
         [&](EngineState& s) {
             s.position[3 * 2] = box.divider_x();
             s.position[3 * 2 + 2] = box.hole_z_max() + 10;
         },
         "crosses the divider"},
        {"a species changed",
         [](EngineState& s) { s.species[0] = static_cast<std::uint8_t>(1 - s.species[0]); },
         "spheres, the run"},
        {"a negative time since the last collision",
         [](EngineState& s) { s.since_last_collision[3] = -1; }, "sphere 3"},
        {"a time off the rebase grid", [](EngineState& s) { s.time = 37; }, "the time 37"},
        {"a time past the end", [](EngineState& s) { s.time = 1e9; }, "the time 1e+09"},
        {"a negative time", [](EngineState& s) { s.time = -100; }, "the time -100"},
        {"a NaN time", [](EngineState& s) { s.time = std::nan(""); }, "the time nan"},
    };
    for (const Damage& d : damages) {
        INFO(d.what);
        EngineState bad = good;
        d.apply(bad);
        std::filesystem::copy_file(pristine, path,
                                   std::filesystem::copy_options::overwrite_existing);
        {
            RunWriter writer = RunWriter::resume(path);
            writer.write_checkpoint(bad);
            writer.finish();
        }
        CHECK_THROWS_WITH(Run::resume(path), Catch::Contains(path) && Catch::Contains(d.named));
        CHECK_THROWS_AS(Run::resume(path), InputError);
    }
}

TEST_CASE("a run's height profiles hold its populations and its kinetic energy", "[run]") {
    const test::ScratchFolder scratch("run");
    const std::string path = scratch.file("profiles.h5");
    Run run = Run::create(header_for({"output.profile_interval=10", "output.energy_interval=10",
                                      "output.count_interval=10", "output.profile_bin_height=7"}),
                          path);
    REQUIRE(run_to_end(run).kind == RunOutcome::Kind::Finished);
    const RunReader reader(path);
    REQUIRE(reader.has_profiles());
    const auto profiles = reader.profiles();
    const auto counts = reader.counts();
    const auto energies = reader.energies();
    const Scene& scene = reader.header().scene;
    const std::size_t bins = profile_bin_count(scene);
    CHECK(bins == 22);              // 150 / 7, the last bin reaching past the ceiling
    REQUIRE(profiles.size() == 24); // t = 0, 10, ..., 230
    REQUIRE(counts.size() == profiles.size());
    REQUIRE(energies.size() == profiles.size());
    for (std::size_t k = 0; k < profiles.size(); ++k) {
        INFO("sample " << k);
        CHECK(profiles[k].time == counts[k].time);
        double kinetic = 0;
        for (std::size_t side = 0; side < 2; ++side)
            for (std::size_t species = 0; species < 2; ++species) {
                MomentSums sums;
                for (std::size_t b = 0; b < bins; ++b)
                    sums += profiles[k].bins[profile_index(side, species, b, bins)];
                const auto& n = side == kLeftSide ? counts[k].left : counts[k].right;
                CHECK(sums.count() == n[species]);
                const double m = scene.system.species[species].mass;
                kinetic +=
                    0.5 * m * (sums.sum[kMomentVx2] + sums.sum[kMomentVy2] + sums.sum[kMomentVz2]);
            }
        // The sums are stored as float32: 7 digits.
        CHECK(kinetic == Approx(energies[k].kinetic).epsilon(1e-6));
    }
}

TEST_CASE("a run without output.profile_interval keeps no profiles", "[run]") {
    const test::ScratchFolder scratch("run");
    const std::string path = scratch.file("plain.h5");
    Run run = Run::create(header_for({}), path);
    REQUIRE(run_to_end(run).kind == RunOutcome::Kind::Finished);
    const RunReader reader(path);
    CHECK_FALSE(reader.has_profiles());
    CHECK(reader.profiles().empty());
}

TEST_CASE("a resumed run's profiles are the uninterrupted run's", "[run]") {
    const test::ScratchFolder scratch("run");
    const std::vector<std::string> sets{"output.profile_interval=5",
                                        "output.checkpoint_interval=40"};
    const std::string whole_path = scratch.file("whole.h5");
    Run whole = Run::create(header_for(sets), whole_path);
    REQUIRE(run_to_end(whole).kind == RunOutcome::Kind::Finished);

    const std::string split_path = scratch.file("split.h5");
    {
        Run first = Run::create(header_for(sets), split_path);
        // A stop asked part-way goes on to the next rebase boundary (t = 120).
        const auto late = [&] { return first.simulator().time() > 105; };
        REQUIRE(first.execute(late, {}).kind == RunOutcome::Kind::Stopped);
    }
    Run rest = Run::resume(split_path);
    REQUIRE(run_to_end(rest).kind == RunOutcome::Kind::Finished);
    const auto a = RunReader(whole_path).profiles(), b = RunReader(split_path).profiles();
    REQUIRE(a.size() == b.size());
    for (std::size_t k = 0; k < a.size(); ++k) {
        REQUIRE(a[k].time == b[k].time);
        for (std::size_t j = 0; j < a[k].bins.size(); ++j)
            REQUIRE(a[k].bins[j].sum == b[k].bins[j].sum);
    }
}
