// Statistical physics: the barometric profile over a thermal floor, and the TC model
// against inelastic collapse.
#include "test_support.hpp"

#include "granclock/errors.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace granclock;

TEST_CASE("a dilute elastic gas over a thermal floor has the barometric profile", "[statistics]") {
    const double temperature = 2.0;
    SceneReader reader(default_scene_text(), "<embedded>",
                       {"drive.kind=thermal", "drive.temperature=2.0", "small.count=20",
                        "large.count=0", "collisions.particle_restitution=1.0",
                        "collisions.wall_restitution=1.0", "container.height=400.0",
                        "initial.seed=3"});
    const Scene scene = read_scene(reader);
    Simulator sim(scene.system, scene.engine, scene.initial);
    sim.advance_to(200); // forget the first state
    // Heights of the centres above contact, sampled in time; exponential with mean T/(m g).
    const double scale = temperature / (scene.system.species[kSmall].mass * scene.system.gravity);
    constexpr int kBins = 6;
    std::array<double, kBins> histogram{};
    double samples = 0, sum = 0;
    for (double t = 200.5; t < 20200; t += 0.5) {
        sim.advance_to(t);
        for (int i = 0; i < sim.particle_count(); ++i) {
            const double h = sim.position_of(i)[2] - 1.0;
            sum += h;
            ++samples;
            const int bin = static_cast<int>(h / scale);
            if (bin < kBins) histogram[bin] += 1;
        }
    }
    CHECK(sum / samples == Approx(scale).epsilon(0.03));
    // Bin k of width `scale` holds e^-k (1 - 1/e) of the samples.
    for (int k = 0; k < kBins; ++k) {
        const double expected = samples * std::exp(-k) * (1 - std::exp(-1.0));
        // Samples are correlated in time: allow 5 sigma of an effective sample a tenth as large.
        const double sigma = std::sqrt(expected * 10);
        INFO("bin " << k << ": " << histogram[k] << " vs " << expected);
        CHECK(std::abs(histogram[k] - expected) < 5 * sigma);
    }
}

TEST_CASE("on a static inelastic floor the TC model keeps time advancing", "[statistics]") {
    System system = testing::plain_system(0.9, 0.9);
    SECTION("with t_c the balls keep bouncing") {
        system.restitution.contact_duration = 1e-3;
        Simulator sim = testing::one_ball(system, {10, 25, 5}, {0, 0, 0});
        REQUIRE_NOTHROW(sim.advance_to(1000));
        CHECK(sim.time() == 1000);
        CHECK(sim.position_of(0)[2] >= 1.0 - 1e-9);
    }
    SECTION("without it the collapse is caught, not hung on") {
        system.restitution.contact_duration = 0;
        Simulator sim = testing::one_ball(system, {10, 25, 5}, {0, 0, 0});
        CHECK_THROWS_AS(sim.advance_to(1000), RunError);
    }
}
