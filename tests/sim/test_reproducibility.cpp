// Same seed, same run; a run continued from a checkpoint equals the uninterrupted one.
#include "test_support.hpp"

#include <catch2/catch.hpp>

#include <cstdint>
#include <cstring>

using namespace granclock;

namespace {

Scene small_scene(std::uint64_t seed) {
    SceneReader reader(default_scene_text(), "<embedded>",
                       {"initial.seed=" + std::to_string(seed), "engine.rebase_interval=20.0"});
    return read_scene(reader);
}

std::vector<float> positions_at(Simulator& sim, double t) {
    sim.advance_to(t);
    std::vector<float> xyz;
    sim.positions(xyz);
    return xyz;
}

} // namespace

TEST_CASE("the same seed gives the same run, another seed another", "[reproducibility]") {
    const Scene a = small_scene(11), b = small_scene(12);
    Simulator one(a.system, a.engine, a.initial), two(a.system, a.engine, a.initial),
        other(b.system, b.engine, b.initial);
    for (double t = 10; t <= 100; t += 10) {
        const Counts c1 = (one.advance_to(t), one.counts()), c2 = (two.advance_to(t), two.counts());
        CHECK(c1.left == c2.left);
    }
    CHECK(positions_at(one, 150) == positions_at(two, 150));
    CHECK(positions_at(other, 150) != positions_at(one, 150));
}

TEST_CASE("a run resumed from a checkpoint equals the uninterrupted run", "[reproducibility]") {
    const Scene scene = small_scene(5);
    Simulator straight(scene.system, scene.engine, scene.initial);
    straight.advance_to(73.25);
    CHECK_FALSE(straight.at_boundary());
    CHECK_THROWS_AS(straight.checkpoint(), std::logic_error);
    // The grid of engine.rebase_interval = 20: the next boundary is 80.
    const double boundary = straight.boundary_at_or_after(73.25);
    CHECK(boundary == 80.0);
    straight.advance_to(boundary);
    REQUIRE(straight.at_boundary());
    const EngineState saved = straight.checkpoint();
    const std::vector<float> expected = positions_at(straight, 250);

    Simulator resumed(scene.system, scene.engine, saved);
    CHECK(resumed.time() == 80.0);
    CHECK(positions_at(resumed, 250) == expected);
    CHECK(resumed.stats().total() == straight.stats().total());
}

namespace {

// Positions and velocities at t_end after stopping at every time in `stops` on the way.
std::vector<double> final_state(const Scene& scene, const std::vector<double>& stops,
                                double t_end) {
    Simulator sim(scene.system, scene.engine, scene.initial);
    for (const double t : stops) {
        sim.advance_to(t);
        (void)sim.counts(); // what a sampler reads must not disturb the run
        (void)sim.energy();
    }
    sim.advance_to(t_end);
    std::vector<double> state;
    for (int i = 0; i < sim.particle_count(); ++i)
        for (const auto& v : {sim.position_of(i), sim.velocity_of(i)})
            state.insert(state.end(), v.begin(), v.end());
    return state;
}

std::vector<double> every(double interval, double t_end) {
    std::vector<double> times;
    for (double t = interval; t < t_end; t += interval)
        times.push_back(t);
    return times;
}

} // namespace

TEST_CASE("where a run stops on the way does not change its trajectory", "[reproducibility]") {
    const Scene scene = small_scene(9);
    const double t_end = 300;
    const std::vector<double> straight = final_state(scene, {}, t_end);
    // Output schedules of every kind: dense, sparse, irrational, on and off the grid.
    for (const double interval : {0.37, 1.0, 7.0, 20.0, 33.3, 3.14159265}) {
        INFO("stops every " << interval);
        CHECK(final_state(scene, every(interval, t_end), t_end) == straight);
    }
}

TEST_CASE("a state saved at any boundary resumes bit for bit", "[reproducibility]") {
    const Scene scene = small_scene(3);
    Simulator straight(scene.system, scene.engine, scene.initial);
    std::vector<EngineState> saved;
    for (double t = 20; t <= 200; t += 20) {
        straight.advance_to(t);
        REQUIRE(straight.at_boundary());
        saved.push_back(straight.checkpoint());
    }
    straight.advance_to(260);
    std::vector<float> expected;
    straight.positions(expected);
    for (const EngineState& state : saved) {
        Simulator resumed(scene.system, scene.engine, state);
        CHECK(positions_at(resumed, 260) == expected);
    }
}

namespace {

// FNV-1a over the bits of every position and velocity, and the event counts.
std::uint64_t state_hash(const EngineState& state, const EventStats& stats) {
    std::uint64_t hash = 14695981039346656037ull;
    auto mix = [&](std::uint64_t word) {
        for (int byte = 0; byte < 8; ++byte) {
            hash ^= (word >> (8 * byte)) & 0xffu;
            hash *= 1099511628211ull;
        }
    };
    for (const std::vector<double>* values : {&state.position, &state.velocity})
        for (const double v : *values) {
            std::uint64_t bits;
            std::memcpy(&bits, &v, sizeof bits);
            mix(bits);
        }
    for (const std::uint64_t n : stats.count)
        mix(n);
    return hash;
}

} // namespace

TEST_CASE("the default scene's trajectory matches its stored hash", "[reproducibility]") {
    // A change of the engine's arithmetic or event order changes the trajectory at the
    // level of round-off, and so this hash. When the change is meant (and every physics
    // test still passes), store the new hash printed here, and say so in the commit.
    SceneReader reader(default_scene_text(), "<embedded>", {});
    const Scene scene = read_scene(reader);
    Simulator sim(scene.system, scene.engine, scene.initial);
    sim.advance_to(100); // a boundary of the rebase grid
    const std::uint64_t hash = state_hash(sim.checkpoint(), sim.stats());
    INFO("hash of the state at t = 100: 0x" << std::hex << hash);
    CHECK(hash == 0x616388e1d822b679ull);
}
