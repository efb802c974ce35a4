// Engine speed: collisions (sphere-sphere plus sphere-wall) and events (all, cell
// crossings included) per second after a warm-up, the share of each event type, the
// cost per event against N (box widened to keep the density) and against the cell size,
// a thermal floor (the case other event-driven codes can run too), simulated time per
// second under the zero-amplitude, sinusoidal and triangle floors, and a census of how
// many other spheres lie around a sphere when it crosses a cell.
//   build/bench/engine/engine_bench [--quick] [--part
//   default|clustered|thermal|scaling|scaling-clustered|cells|floors|census] [--set KEY=VALUE]...
// --set changes a scene key in every scene measured (engine.cell_size=5, say), before
// the part's own changes.
// Seconds are this thread's CPU time, so that other work on the machine does not enter
// the figures (on an idle machine they equal wall time: the engine is one thread).
#include "granclock/scene.hpp"
#include "granclock/simulator.hpp"

#include "bench_timing.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <exception>
#include <string>
#include <vector>

using namespace granclock;

namespace {

using granclock::bench::median;

struct Rates {
    double collisions_per_second;
    double events_per_second;
    double ns_per_event;
};

double cpu_seconds() {
    timespec now{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
    return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

// Medians over `repeats` runs of `events` events each.
Rates measure(Simulator& sim, std::uint64_t events, int repeats) {
    std::vector<double> collisions, all, cost;
    for (int r = 0; r < repeats; ++r) {
        const EventStats before = sim.stats();
        const double start = cpu_seconds();
        sim.advance_events(events);
        const double seconds = cpu_seconds() - start;
        const EventStats& after = sim.stats();
        const double n_events = static_cast<double>(after.total() - before.total());
        collisions.push_back(static_cast<double>(after.collisions() - before.collisions()) /
                             seconds);
        all.push_back(n_events / seconds);
        cost.push_back(1e9 * seconds / n_events);
    }
    return {median(collisions), median(all), median(cost)};
}

// The --set keys, shared by every part (set once, in main, before any is measured).
std::vector<std::string> common_sets;

Scene scene_with(const std::vector<std::string>& sets) {
    std::vector<std::string> all = common_sets;
    all.insert(all.end(), sets.begin(), sets.end());
    SceneReader reader(default_scene_text(), "<embedded>", all);
    Scene scene = read_scene(reader);
    reader.finish(); // a mistyped --set key is refused, not ignored
    return scene;
}

// The default scene with N spheres in a floor widened by N / 400 (same spheres per area).
Scene scaled_scene(int n_total) {
    Scene scene = scene_with({});
    const double factor = static_cast<double>(n_total) / scene.system.particle_count();
    scene.system.container.compartment_width *= std::sqrt(factor);
    scene.system.container.depth *= std::sqrt(factor);
    scene.system.container.hole_center_y = 0.5 * scene.system.container.depth;
    for (auto& s : scene.system.species)
        s.count = static_cast<int>(std::lround(s.count * factor));
    return scene;
}

void report_scene(const char* label, const Scene& scene, double warmup, std::uint64_t events,
                  int repeats, bool shares) {
    Simulator sim(scene.system, scene.engine, scene.initial);
    sim.advance_to(warmup);
    const EventStats before = sim.stats();
    const Rates rates = measure(sim, events, repeats);
    std::printf("%scollisions_per_second: %.0f\n", label, rates.collisions_per_second);
    std::printf("%sevents_per_second: %.0f\n", label, rates.events_per_second);
    if (!shares) return;
    const EventStats& after = sim.stats();
    const double total = static_cast<double>(after.total() - before.total());
    for (int t = 0; t < kEventTypeCount; ++t) {
        const auto type = static_cast<EventType>(t);
        std::printf("%sshare_%s: %.4f\n", label, std::string(event_type_name(type)).c_str(),
                    static_cast<double>(after.of(type) - before.of(type)) / total);
    }
    std::printf("%sstale_per_event: %.4f\n", label,
                static_cast<double>(after.stale - before.stale) / total);
}

// One floor of the floors part: its scene keys, and the floor whose rate it is set beside.
struct FloorCase {
    const char* name;
    std::vector<std::string> sets;
    int compared_with; // index of the case it is measured against; -1: none
};

// Each floor at the centre of its window (README), and the triangle floors beside the
// zero-amplitude one at the same V_b: the sinusoid's contacts are searched between the
// gap's critical points and its resting spheres hop; the triangle's are searched a
// linear piece at a time. Simulated time per CPU second, interleaved: every case runs
// one stretch in turn, `repeats` times, and each gives the median of its stretches.
void report_floors(bool quick) {
    const double warmup = quick ? 200.0 : 2000.0, span = quick ? 200.0 : 2000.0;
    const int repeats = 5;
    const std::vector<FloorCase> cases = {
        {"zero_amplitude_vb0.50", {"drive.vb=0.50"}, -1},
        {"sinusoidal_A1_vb0.85",
         {"drive.kind=sinusoidal", "drive.amplitude=1", "drive.vb=0.85"},
         0},
        {"zero_amplitude_vb0.72", {"drive.vb=0.72"}, -1},
        {"triangle_A1_vb0.72", {"drive.kind=triangle", "drive.amplitude=1", "drive.vb=0.72"}, 2},
        {"triangle_A0.1_vb0.72",
         {"drive.kind=triangle", "drive.amplitude=0.1", "drive.vb=0.72"},
         2},
        {"triangle_A0_vb0.72", {"drive.kind=triangle", "drive.amplitude=0", "drive.vb=0.72"}, 2},
    };
    std::vector<Simulator> sims;
    for (const FloorCase& c : cases) {
        const Scene scene = scene_with(c.sets);
        sims.emplace_back(scene.system, scene.engine, scene.initial);
        sims.back().advance_to(warmup);
    }
    std::vector<std::vector<double>> rates(cases.size());
    for (int r = 0; r < repeats; ++r)
        for (std::size_t k = 0; k < cases.size(); ++k) {
            const double start = cpu_seconds();
            sims[k].advance_to(sims[k].time() + span);
            rates[k].push_back(span / (cpu_seconds() - start));
        }
    std::vector<double> medians;
    for (std::size_t k = 0; k < cases.size(); ++k) {
        medians.push_back(median(rates[k]));
        std::printf("time_per_second_%s: %.0f\n", cases[k].name, medians[k]);
    }
    for (std::size_t k = 0; k < cases.size(); ++k) {
        const int base = cases[k].compared_with;
        if (base >= 0)
            std::printf("time_per_second_ratio_%s_vs_%s: %.2f\n", cases[k].name, cases[base].name,
                        medians[k] / medians[static_cast<std::size_t>(base)]);
    }
}

// The per-N cost: the box widened to keep the density, each run warmed up for the same
// simulated time as the default scene's figure, so that every N is measured in its
// steady state and not just after the random placement.
// `label` and `vb` pick the state: the default gas, or the clustered one.
void report_scaling(std::uint64_t events, double warmup, const std::string& label, double vb) {
    double base_cost = 0;
    for (int n : {400, 4000, 40000}) {
        Scene scaled = scaled_scene(n);
        scaled.system.drive.set(DriveValue::Vb, vb);
        Simulator big(scaled.system, scaled.engine, scaled.initial);
        big.advance_to(warmup);
        const Rates rates = measure(big, events, 3);
        const double cost = rates.ns_per_event;
        if (n == 400) base_cost = cost;
        std::printf("%sns_per_event_N%d: %.1f\n", label.c_str(), n, cost);
        std::printf("%scollisions_per_event_N%d: %.4f\n", label.c_str(), n,
                    rates.collisions_per_second / rates.events_per_second);
        std::printf("%scost_ratio_N%d_vs_N400: %.2f\n", label.c_str(), n, cost / base_cost);
    }
}

// The cell size: the automatic one contact distance (4) against larger cells, which
// help the dilute gas and hurt the clustered state (measured; see the closing figures).
void report_cell_sizes(std::uint64_t events, double warmup) {
    for (double size : {4.0, 5.0, 6.0, 8.0, 12.0}) {
        const Scene sized = scene_with({"engine.cell_size=" + std::to_string(size)});
        Simulator sim(sized.system, sized.engine, sized.initial);
        sim.advance_to(warmup);
        std::printf("collisions_per_second_cell%.0f: %.0f\n", size,
                    measure(sim, events, 3).collisions_per_second);
    }
}

// Where the cell crossings happen. Each sphere crosses cells at the rate of its speed
// along each axis over the cell width, summed over the axes; that rate is shared out by
// how many other spheres lie in the cube around its centre, of 1.5 and of 2.5 cell
// widths each way (on average, the 3 x 3 x 3 and the 5 x 5 x 5 blocks of cells around
// its cell). A structure that spends no event on a sphere alone in empty space can save
// at most the share of crossings made with nobody around.
constexpr double kCensusHalfWidths[] = {1.5, 2.5};
using CensusShares = std::array<std::array<double, 4>, 2>; // [cube][bin]

// Adds each sphere's crossing rate to the bin of its neighbours in each cube.
void add_census_sample(const Simulator& sim, double width, CensusShares& shares) {
    const auto bin_of = [](int others) {
        return others == 0 ? 0 : others <= 2 ? 1 : others <= 8 ? 2 : 3;
    };
    std::vector<std::array<double, 3>> x;
    for (int i = 0; i < sim.particle_count(); ++i)
        x.push_back(sim.position_of(i));
    for (std::size_t i = 0; i < x.size(); ++i) {
        std::array<int, 2> others{};
        for (std::size_t j = 0; j < x.size(); ++j) {
            const double apart = std::max({std::abs(x[i][0] - x[j][0]), std::abs(x[i][1] - x[j][1]),
                                           std::abs(x[i][2] - x[j][2])});
            for (int c = 0; c < 2; ++c)
                others[c] += j != i && apart < kCensusHalfWidths[c] * width;
        }
        const auto v = sim.velocity_of(static_cast<int>(i));
        const double rate = (std::abs(v[0]) + std::abs(v[1]) + std::abs(v[2])) / width;
        for (int c = 0; c < 2; ++c)
            shares[c][bin_of(others[c])] += rate;
    }
}

void report_census(const char* label, const Scene& scene, double warmup, double span) {
    constexpr const char* kBins[] = {"alone", "1to2", "3to8", "over8"};
    const double width =
        scene.engine.cell_size > 0 ? scene.engine.cell_size : 2 * scene.system.max_radius();
    Simulator sim(scene.system, scene.engine, scene.initial);
    sim.advance_to(warmup);
    CensusShares shares{};
    for (double t = warmup + 1; t <= warmup + span; t += 1) {
        sim.advance_to(t);
        add_census_sample(sim, width, shares);
    }
    for (int c = 0; c < 2; ++c) {
        const double total = shares[c][0] + shares[c][1] + shares[c][2] + shares[c][3];
        for (int b = 0; b < 4; ++b)
            std::printf("census_%scube%.1f_%s: %.3f\n", label, 2 * kCensusHalfWidths[c], kBins[b],
                        shares[c][b] / total);
    }
}

// The states measured, each with the part of the benchmark it belongs to: the default
// gas; the same spheres clustered (ASC at V_b = 0.40), a dense, collisional state; and
// 300 small and 100 large spheres on a thermal floor at T = 25 and at T = 4, e = 0.9, in
// the paper's box.
struct MeasuredState {
    const char* part;
    std::string label;
    Scene scene;
    double warmup;
};

std::vector<MeasuredState> measured_states(bool quick, double warmup) {
    std::vector<MeasuredState> states{
        {"default", "", scene_with({}), warmup},
        {"clustered", "clustered_", scene_with({"drive.vb=0.40"}), quick ? 500.0 : 4000.0}};
    for (const std::string temperature : {"25", "4"})
        states.push_back({"thermal",
                          temperature == "25" ? "thermal_" : "thermal_T" + temperature + "_",
                          scene_with({"drive.kind=thermal", "drive.temperature=" + temperature,
                                      "small.count=300", "large.count=100"}),
                          warmup});
    return states;
}

constexpr const char* kParts[] = {"default",           "clustered", "thermal", "scaling",
                                  "scaling-clustered", "cells",     "floors",  "census"};

bool known_part(const char* name) {
    return std::any_of(std::begin(kParts), std::end(kParts),
                       [name](const char* part) { return std::strcmp(part, name) == 0; });
}

void print_usage(std::FILE* to) {
    std::fprintf(to, "usage: engine_bench [--quick] [--part NAME] [--set KEY=VALUE]...\n"
                     "parts:");
    for (const char* part : kParts)
        std::fprintf(to, " %s", part);
    std::fprintf(to, "\n");
}

bool wanted(const char* only, const char* part) {
    return only == nullptr || std::strcmp(only, part) == 0;
}

void run_parts(bool quick, const char* only) {
    const std::uint64_t events = quick ? 200'000 : 2'000'000;
    const int repeats = quick ? 3 : 5;
    const double warmup = quick ? 50.0 : 300.0;

    const std::vector<MeasuredState> states = measured_states(quick, warmup);
    for (const MeasuredState& state : states) {
        if (!wanted(only, state.part)) continue;
        const bool is_default = state.label.empty();
        if (is_default)
            std::printf("scene: %s (N = %d, V_b = %.2f)\n", state.scene.name.c_str(),
                        state.scene.system.particle_count(), state.scene.system.drive.vb());
        report_scene(state.label.c_str(), state.scene, state.warmup, events, repeats, is_default);
    }
    if (wanted(only, "scaling"))
        report_scaling(events, warmup, "", states.front().scene.system.drive.vb());
    if (wanted(only, "scaling-clustered"))
        report_scaling(events, quick ? 500.0 : 2000.0, "clustered_", 0.40);
    if (wanted(only, "cells")) report_cell_sizes(events / 2, warmup);
    if (wanted(only, "floors")) report_floors(quick);
    if (wanted(only, "census"))
        for (const MeasuredState& state : states)
            report_census(state.label.c_str(), state.scene, state.warmup, quick ? 100.0 : 500.0);
}

} // namespace

int main(int argc, char** argv) {
    bool quick = false;
    const char* only = nullptr;
    for (int a = 1; a < argc; ++a) {
        if (std::strcmp(argv[a], "--help") == 0 || std::strcmp(argv[a], "-h") == 0) {
            print_usage(stdout);
            return 0;
        }
        if (std::strcmp(argv[a], "--quick") == 0)
            quick = true;
        else if (std::strcmp(argv[a], "--part") == 0 && a + 1 < argc && known_part(argv[a + 1]))
            only = argv[++a];
        else if (std::strcmp(argv[a], "--set") == 0 && a + 1 < argc)
            common_sets.emplace_back(argv[++a]);
        else {
            std::fprintf(stderr, "engine_bench: error: unknown or incomplete argument '%s'\n",
                         argv[a]);
            print_usage(stderr);
            return 2;
        }
    }
    try {
        run_parts(quick, only);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "engine_bench: %s\n", e.what());
        return 2;
    }
    return 0;
}
