// Costs of writing a run file: buffered count samples, frames and checkpoints of the
// default scene (N = 400). Prints "name: value" lines.
#include "granclock/atomic_file.hpp"
#include "granclock/runfile.hpp"
#include "granclock/scene_keys.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>
#include <sstream>
#include <unistd.h>

using namespace granclock;
using Clock = std::chrono::steady_clock;

namespace {

double seconds_since(Clock::time_point start) {
    return std::chrono::duration<double>(Clock::now() - start).count();
}

RunHeader default_header() {
    SceneReader reader(default_scene_text(), "<embedded>");
    RunHeader header;
    header.scene_source = "<embedded>";
    header.scene = read_scene(reader);
    header.scene_text = resolved_scene_text(reader, header.scene);
    for (int s : {kSmall, kLarge})
        header.species.insert(header.species.end(), header.scene.system.species[s].count,
                              static_cast<std::uint8_t>(s));
    return header;
}

// Positions of a gas settled near the floor, so that compression sees realistic data.
FrameData random_frame(double time, std::mt19937_64& rng, std::size_t particles) {
    std::uniform_real_distribution<float> across(0.0f, 100.0f), up(0.0f, 1.0f);
    FrameData frame{time, 0.0, {}};
    for (std::size_t i = 0; i < particles; ++i) {
        frame.positions.push_back(across(rng));
        frame.positions.push_back(across(rng) * 0.5f);
        frame.positions.push_back(-20.0f * std::log(1.0f - up(rng)));
    }
    return frame;
}

EngineState random_state(double time, std::mt19937_64& rng, const RunHeader& header) {
    std::normal_distribution<double> normal;
    EngineState state;
    state.time = time;
    state.species = header.species;
    for (std::size_t i = 0; i < header.species.size(); ++i) {
        for (int k = 0; k < 3; ++k) {
            state.position.push_back(50.0 + 10.0 * normal(rng));
            state.velocity.push_back(normal(rng));
        }
        state.since_last_collision.push_back(std::abs(normal(rng)));
    }
    std::ostringstream text;
    text << rng;
    state.rng_state = text.str();
    return state;
}

} // namespace

int main() {
    const std::filesystem::path folder = std::filesystem::temp_directory_path() /
                                         ("granclock-runfile-bench-" + std::to_string(getpid()));
    const std::string path = (folder / "bench.h5").string();
    const RunHeader header = default_header();
    const std::size_t particles = header.species.size();
    std::mt19937_64 rng(1);

    RunWriter writer = RunWriter::create(path, header);
    constexpr int kSamples = 2'000'000;
    auto start = Clock::now();
    for (int i = 0; i < kSamples; ++i)
        writer.append_counts({1.0 * i, {i % 380, i % 20}, {380 - i % 380, 20 - i % 20}});
    std::printf("append_counts_ns_per_sample: %.1f\n", 1e9 * seconds_since(start) / kSamples);

    constexpr int kFrames = 500;
    std::vector<FrameData> frames;
    for (int i = 0; i < kFrames; ++i)
        frames.push_back(random_frame(i, rng, particles));
    writer.write_checkpoint(random_state(0, rng, header));
    const auto size_before_frames = std::filesystem::file_size(partial_path(path));
    start = Clock::now();
    for (const FrameData& frame : frames)
        writer.append_frame(frame);
    std::printf("append_frame_us_per_frame_n400: %.1f\n", 1e6 * seconds_since(start) / kFrames);
    writer.write_checkpoint(random_state(0, rng, header)); // flushes, so the size is true
    const auto size_after_frames = std::filesystem::file_size(partial_path(path));
    std::printf("frame_bytes_on_disk_n400: %.0f\n",
                double(size_after_frames - size_before_frames) / kFrames);
    std::printf("frame_bytes_raw_n400: %zu\n", particles * 3 * sizeof(float));

    constexpr int kCheckpoints = 200;
    std::vector<EngineState> states;
    for (int i = 0; i < kCheckpoints; ++i)
        states.push_back(random_state(i, rng, header));
    start = Clock::now();
    for (const EngineState& state : states)
        writer.write_checkpoint(state);
    std::printf("write_checkpoint_us_n400: %.1f\n", 1e6 * seconds_since(start) / kCheckpoints);

    start = Clock::now();
    writer.finish();
    std::printf("finish_ms: %.2f\n", 1e3 * seconds_since(start));
    std::printf("file_megabytes: %.2f\n", std::filesystem::file_size(path) / 1e6);

    start = Clock::now();
    const std::size_t read = RunReader(path).counts().size();
    std::printf("read_counts_ns_per_sample: %.1f\n", 1e9 * seconds_since(start) / read);
    std::filesystem::remove_all(folder);
    return read == kSamples ? 0 : 1;
}
