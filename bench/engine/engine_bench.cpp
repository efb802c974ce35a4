// Engine speed on the default scene: collisions and events per second after a warm-up,
// the share of each event type, and how the cost per event grows with N.
//   build/bench/engine/engine_bench [--quick]
#include "granclock/scene.hpp"
#include "granclock/simulator.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <vector>

using namespace granclock;

namespace {

struct Sample {
    double collisions_per_second;
    double events_per_second;
    double ns_per_event;
};

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

// Runs `events` events `repeats` times after a warm-up of simulated time.
std::vector<Sample> measure(Simulator& sim, std::uint64_t events, int repeats) {
    std::vector<Sample> samples;
    for (int r = 0; r < repeats; ++r) {
        const EventStats before = sim.stats();
        const auto start = std::chrono::steady_clock::now();
        sim.advance_events(events);
        const double seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        const EventStats& after = sim.stats();
        const double collisions = static_cast<double>(after.collisions() - before.collisions());
        const double all = static_cast<double>(after.total() - before.total());
        samples.push_back({collisions / seconds, all / seconds, 1e9 * seconds / all});
    }
    return samples;
}

Scene scaled_scene(int n_total) {
    SceneReader reader(default_scene_text(), "<embedded>");
    Scene scene = read_scene(reader);
    const double factor = static_cast<double>(n_total) / scene.system.particle_count();
    // Keep the number of spheres per floor area: widen the box in x and y.
    scene.system.container.compartment_width *= std::sqrt(factor);
    scene.system.container.depth *= std::sqrt(factor);
    scene.system.container.hole_center_y = 0.5 * scene.system.container.depth;
    for (auto& s : scene.system.species)
        s.count = static_cast<int>(std::lround(s.count * factor));
    return scene;
}

} // namespace

int main(int argc, char** argv) {
    const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
    const std::uint64_t events = quick ? 200'000 : 2'000'000;
    const int repeats = quick ? 3 : 5;

    SceneReader reader(default_scene_text(), "<embedded>");
    const Scene scene = read_scene(reader);
    Simulator sim(scene.system, scene.engine, scene.initial);
    sim.advance_to(quick ? 50.0 : 300.0); // warm-up: let the gas reach its driven state
    const EventStats before = sim.stats();
    const auto samples = measure(sim, events, repeats);
    std::vector<double> collisions, all;
    for (const auto& s : samples)
        collisions.push_back(s.collisions_per_second), all.push_back(s.events_per_second);
    std::printf("scene: %s (N = %d)\n", scene.name.c_str(), sim.particle_count());
    std::printf("collisions_per_second: %.0f\n", median(collisions));
    std::printf("events_per_second: %.0f\n", median(all));
    const EventStats& after = sim.stats();
    const double total = static_cast<double>(after.total() - before.total());
    for (int t = 0; t < kEventTypeCount; ++t) {
        const auto type = static_cast<EventType>(t);
        std::printf("share_%s: %.4f\n", std::string(event_type_name(type)).c_str(),
                    static_cast<double>(after.of(type) - before.of(type)) / total);
    }
    std::printf("stale_per_event: %.4f\n", static_cast<double>(after.stale - before.stale) / total);

    double base_cost = 0;
    for (int n : {400, 4000, 40000}) {
        const Scene scaled = scaled_scene(n);
        Simulator big(scaled.system, scaled.engine, scaled.initial);
        big.advance_events(events / 2); // warm-up
        std::vector<double> costs;
        for (const auto& s : measure(big, events, 3))
            costs.push_back(s.ns_per_event);
        const double cost = median(costs);
        if (n == 400) base_cost = cost;
        std::printf("ns_per_event_N%d: %.1f\n", n, cost);
        std::printf("cost_ratio_N%d_vs_N400: %.2f\n", n, cost / base_cost);
    }
    return 0;
}
