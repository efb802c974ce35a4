#include "test_support.hpp"

#include "granclock/scene_keys.hpp"

#include <cstdio>
#include <cstring>
#include <limits>
#include <memory>
#include <random>
#include <sstream>
#include <unistd.h>

namespace granclock::test {

const char* const kAllKeysScene = R"(name = "test-all-keys"
gravity = 1.5

[container]
compartment_width = 40.0
depth = 30.0
height = 120.0
hole_width = 20.0
hole_height = 25.0
hole_center_y = 14.0
hole_center_z = 45.0

[small]
radius = 1.0
mass = 1.25
count = 30

[large]
radius = 2.5
mass = 15.0
count = 6

[collisions]
particle_restitution = 0.85
wall_restitution = 0.8
contact_duration = 2e-4

[drive]
kind = "saw-tooth"
vb = 0.6
amplitude = 0.3

[initial]
small_left_fraction = 0.7
large_left_fraction = 0.2
temperature = 1.5
fill_height = 60.0
seed = 12345

[output]
duration = 300.0
count_interval = 0.5
frame_interval = 2.0
energy_interval = 1.0
checkpoint_interval = 50.0
profile_interval = 10.0
profile_bin_height = 7.5
file = "out/test.h5"

[engine]
cell_size = 6.0
rebase_interval = 25.0
)";

RunHeader make_header(const std::string& scene_text) {
    SceneReader reader(scene_text, "test-scene.toml");
    RunHeader header;
    header.program_version = "0.1.0-test";
    header.scene_source = "test-scene.toml";
    header.scene = read_scene(reader);
    header.scene_text = resolved_scene_text(reader, header.scene);
    // Large spheres spread among the small ones, so that a mixed-up order would show.
    const auto& species = header.scene.system.species;
    const int large = species[kLarge].count, total = species[kSmall].count + large;
    for (int i = 0; i < total; ++i)
        header.species.push_back(i * large / total != (i + 1) * large / total ? kLarge : kSmall);
    return header;
}

EngineState make_state(std::size_t particles, double time, unsigned seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> uniform(-1e3, 1e3);
    EngineState state;
    state.time = time;
    for (std::size_t i = 0; i < particles; ++i) {
        state.species.push_back(static_cast<std::uint8_t>(rng() % 2));
        for (int k = 0; k < 3; ++k) {
            state.position.push_back(uniform(rng));
            state.velocity.push_back(uniform(rng) * 1e-300); // subnormal-ish tiny values too
        }
        state.since_last_collision.push_back(i % 3 == 0 ? std::numeric_limits<double>::infinity()
                                                        : uniform(rng));
    }
    std::ostringstream text;
    text << rng;
    state.rng_state = text.str();
    for (int type = 0; type < kEventTypeCount; ++type)
        state.stats.count[type] = (std::uint64_t{1} << (40 + type)) + rng() % 1000;
    state.stats.stale = rng();
    return state;
}

Counts make_counts(double time) {
    // The test scene's 30 small and 6 large spheres, split anew at each time.
    const int i = static_cast<int>(time * 4);
    return Counts{time, {i % 31, i % 7}, {30 - i % 31, 6 - i % 7}};
}

namespace {

// Points file descriptor 2 at another file while alive.
class StderrRedirect {
  public:
    explicit StderrRedirect(int target) : saved_(::dup(2)) {
        std::fflush(stderr);
        ::dup2(target, 2);
    }
    ~StderrRedirect() {
        std::fflush(stderr);
        ::dup2(saved_, 2);
        ::close(saved_);
    }
    StderrRedirect(const StderrRedirect&) = delete;
    StderrRedirect& operator=(const StderrRedirect&) = delete;

  private:
    int saved_;
};

} // namespace

std::string captured_stderr(const std::function<void()>& action) {
    const std::unique_ptr<std::FILE, int (*)(std::FILE*)> sink(std::tmpfile(), std::fclose);
    {
        StderrRedirect redirect(::fileno(sink.get()));
        action();
    }
    std::rewind(sink.get());
    std::string text;
    for (int c; (c = std::fgetc(sink.get())) != EOF;)
        text.push_back(static_cast<char>(c));
    return text;
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

} // namespace granclock::test
