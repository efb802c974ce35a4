#include "leave_out.hpp"
#include "bench_timing.hpp"

#include "granclock/capture.hpp"
#include "granclock/run.hpp"
#include "granclock/scene.hpp"
#include "granclock/scene_keys.hpp"
#include "granclock/scene_reader.hpp"
#include "granclock/simulator.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>

namespace granclock::accuracy {
namespace {

using granclock::bench::median;

// "1.234 (1.200..1.300)": the median and the range of the repeats.
std::string summary(const std::vector<double>& v) {
    const auto [low, high] = std::minmax_element(v.begin(), v.end());
    char text[96];
    std::snprintf(text, sizeof text, "%.3f (%.3f..%.3f)", median(v), *low, *high);
    return text;
}

// Threads of this process that Mesa's llvmpipe starts with its first GL context (one
// per core, named "llvmpipe-K"); none while no context was ever made.
int gl_threads() {
    int count = 0;
    for (const auto& task : std::filesystem::directory_iterator("/proc/self/task")) {
        std::ifstream comm(task.path() / "comm");
        std::string name;
        std::getline(comm, name);
        count += name.rfind("llvmpipe", 0) == 0;
    }
    return count;
}

struct PreparedRun {
    Run run;
    std::size_t picture_samplers = 0;
};

// As `granclock run SCENE --no-movie --no-stills --set ...` prepares it.
PreparedRun prepare(const std::string& scene_path, std::vector<std::string> sets,
                    const std::string& run_file, bool pictures) {
    sets.push_back("output.file=\"" + run_file + "\"");
    SceneReader reader = SceneReader::from_file(scene_path, sets);
    RunHeader header;
    header.scene = read_scene(reader);
    auto media =
        picture_samplers(reader, header.scene, PictureRequest{"", "", true, !pictures, {}});
    reader.finish();
    header.program_version = "accuracy bench";
    header.scene_source = reader.source();
    header.scene_text = resolved_scene_text(reader, header.scene);
    PreparedRun prepared{Run::create(std::move(header), run_file), media.size()};
    for (auto& sampler : media)
        prepared.run.add_sampler(std::move(sampler));
    return prepared;
}

double execute(Run& run) {
    const auto start = std::chrono::steady_clock::now();
    run.execute([] { return false; }, [](const Simulator&, const RunLog&) {});
    return bench::seconds_since(start);
}

double bare_engine(const std::string& scene_path, double duration) {
    SceneReader reader = SceneReader::from_file(scene_path, {});
    const Scene scene = read_scene(reader);
    Simulator sim(scene.system, scene.engine, scene.initial);
    const auto start = std::chrono::steady_clock::now();
    sim.advance_to(duration);
    return bench::seconds_since(start);
}

std::string line(const char* format, double a, double b = 0, double c = 0) {
    char text[256];
    std::snprintf(text, sizeof text, format, a, b, c);
    return text;
}

} // namespace

std::string counts_only_cost(const std::string& scene_path, double duration, int repeats,
                             const std::string& run_file) {
    const std::vector<std::string> sets{"output.duration=" + std::to_string(duration),
                                        "output.frame_interval=0"};
    std::vector<double> bare, counts_only;
    std::size_t samplers = 0;
    int threads_after_run = 0;
    for (int r = 0; r < repeats; ++r) { // interleaved, so that the load of the machine is shared
        bare.push_back(bare_engine(scene_path, duration));
        PreparedRun prepared = prepare(scene_path, sets, run_file, false);
        samplers = prepared.picture_samplers;
        counts_only.push_back(execute(prepared.run));
        threads_after_run = std::max(threads_after_run, gl_threads());
    }
    const RunReader file(run_file);
    std::string out =
        "| | wall s, median (range) of " + std::to_string(repeats) + " |\n|---|---|\n";
    out += "| bare engine (Simulator::advance_to) | " + summary(bare) + " |\n";
    out += "| counts-only run (run file, counts, passages, checkpoint) | " + summary(counts_only) +
           " |\n";
    out += line("| ratio counts-only / bare | %.3f |\n\n", median(counts_only) / median(bare));
    out += line("- picture samplers made: %.0f; llvmpipe (GL) threads after the runs: %.0f",
                static_cast<double>(samplers), threads_after_run);
    // The control: one still makes a context, and the same count sees its threads.
    PreparedRun still = prepare(
        scene_path,
        {"output.duration=10", "output.frame_interval=0", "stills.times=[5.0]",
         "stills.folder=\"" + std::filesystem::path(run_file).parent_path().string() + "\""},
        run_file + ".still.h5", true);
    execute(still.run);
    out += line("; with one still (control): %.0f\n", gl_threads());
    out += line("- frames stored by the counts-only run: %.0f; count samples: %.0f\n",
                static_cast<double>(file.frame_count()), static_cast<double>(file.counts().size()));
    return out;
}

std::string far_hole_events(const std::string& scene_path, double duration) {
    std::string out =
        "| hole | divider_face | hole_edge | hole_corner | rim searches | passages |\n"
        "|---|---|---|---|---|---|\n";
    for (const bool far : {false, true}) {
        std::vector<std::string> sets;
        // The box twice as high, the hole at its top: above the highest flights of the gas.
        if (far)
            sets = {"container.height=300", "container.hole_center_z=290",
                    "container.hole_height=10"};
        SceneReader reader = SceneReader::from_file(scene_path, sets);
        const Scene scene = read_scene(reader);
        Simulator sim(scene.system, scene.engine, scene.initial);
        std::uint64_t passages = 0;
        sim.set_hole_crossing_observer(
            [](const HoleCrossing&, void* n) { ++*static_cast<std::uint64_t*>(n); }, &passages);
        sim.advance_to(duration);
        const EventStats& s = sim.stats();
        out += std::string("| ") + (far ? "z 285..295 in a box 300 high" : "the scene's") +
               line(" | %.0f | %.0f | %.0f", static_cast<double>(s.of(EventType::DividerFace)),
                    static_cast<double>(s.of(EventType::HoleEdge)),
                    static_cast<double>(s.of(EventType::HoleCorner))) +
               line(" | %.0f", static_cast<double>(sim.rim_searches())) +
               line(" | %.0f |\n", static_cast<double>(passages));
    }
    return out;
}

} // namespace granclock::accuracy
