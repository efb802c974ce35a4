// Conservation and containment over long runs of the full geometry.
#include "invariant_checks.hpp"
#include "test_support.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace granclock;

TEST_CASE("elastic gas in the closed box conserves energy over a million events", "[invariants]") {
    SceneReader reader(default_scene_text(), "<embedded>",
                       {"collisions.particle_restitution=1.0", "collisions.wall_restitution=1.0",
                        "drive.vb=0.0", "initial.temperature=20.0"});
    const Scene scene = read_scene(reader);
    Simulator sim(scene.system, scene.engine, scene.initial);
    const double e0 = sim.energy().total();
    double worst = 0;
    for (int block = 0; block < 22; ++block) {
        sim.advance_events(50'000);
        worst = std::max(worst, std::abs(sim.energy().total() - e0) / e0);
    }
    INFO("events " << sim.stats().total() << ", divider/edge hits "
                   << sim.stats().of(EventType::DividerFace) + sim.stats().of(EventType::HoleEdge));
    CHECK(sim.stats().total() >= 1'000'000);
    CHECK(sim.stats().of(EventType::Pair) > 10'000);
    CHECK(sim.stats().of(EventType::HoleEdge) > 0);
    CHECK(worst < 1e-9);
}

TEST_CASE("no overlap, no escape, no crossing outside the hole over a long driven run",
          "[invariants]") {
    // The sinusoid's mean kick is weaker: at the same V_b it would hardly reach the hole.
    for (const auto& [drive, vb] :
         {std::pair{"zero-amplitude", "0.5"}, std::pair{"saw-tooth", "0.5"},
          std::pair{"sinusoidal", "1.0"}, std::pair{"triangle", "0.7"}}) {
        SceneReader reader(default_scene_text(), "<embedded>",
                           {std::string("drive.kind=") + drive, "drive.amplitude=0.5",
                            std::string("drive.vb=") + vb, "initial.seed=7"});
        const Scene scene = read_scene(reader);
        Simulator sim(scene.system, scene.engine, scene.initial);
        double worst = 0;
        for (double t = 0.5; t <= 400; t += 0.5) {
            sim.advance_to(t);
            worst = std::max(worst, testing::worst_violation(sim));
        }
        INFO(drive << ": events " << sim.stats().total());
        CHECK(sim.stats().of(EventType::HoleEdge) > 0);
        CHECK(worst < 1e-9);
    }
}

TEST_CASE("the engine's own invariants hold every 500 events on every floor and state",
          "[invariants]") {
    // The default gas, the clustered state, a thermal floor with many large spheres, and
    // the moving floors: between them every kind of event, cells thin and tall.
    const std::vector<std::vector<std::string>> cases = {
        {},
        {"drive.vb=0.40"},
        {"drive.kind=thermal", "drive.temperature=25", "small.count=300", "large.count=100"},
        {"drive.kind=saw-tooth", "drive.amplitude=0.5", "drive.vb=0.5"},
        {"drive.kind=sinusoidal", "drive.amplitude=0.5", "drive.vb=1.0"},
        {"drive.kind=triangle", "drive.amplitude=1.0", "drive.vb=0.7"},
        {"drive.kind=triangle", "drive.amplitude=0", "drive.vb=0.7"},
    };
    for (const auto& sets : cases) {
        SceneReader reader(default_scene_text(), "<embedded>", sets);
        const Scene scene = read_scene(reader);
        Simulator sim(scene.system, scene.engine, scene.initial);
        INFO((sets.empty() ? std::string("default") : sets.front())
             << ", " << sets.size() << " settings");
        for (int block = 0; block < 200; ++block) {
            sim.advance_events(500);
            REQUIRE_NOTHROW(sim.check_invariants());
        }
        sim.advance_to(sim.boundary_at_or_after(sim.time())); // across a rebase
        REQUIRE_NOTHROW(sim.check_invariants());
    }
}

TEST_CASE("the invariant check finds two spheres that overlap", "[invariants]") {
    System s = testing::plain_system(0.9, 0.9);
    s.species[kSmall].count = 2;
    s.species[kLarge].count = 0;
    auto sim = Simulator::from_particles(s, EngineOptions{}, {kSmall, kSmall},
                                         {20, 20, 20, 21.5, 20, 20}, {0, 0, 0, 0, 0, 0});
    CHECK_THROWS_WITH(sim.check_invariants(), Catch::Contains("overlaps sphere 0"));
}

TEST_CASE("the hole's rim is searched only by spheres whose cells reach it", "[invariants]") {
    // The hole moved to the top of a box twice as high, above every flight of a gas
    // shaken more gently (at the default V_b = 0.72 the fastest spheres reach z = 275 to
    // 299 within 500 time units; at 0.5 they stay below 160): no cell the spheres visit
    // reaches its rim, so no contact with it is ever sought.
    for (const bool far : {false, true}) {
        std::vector<std::string> sets;
        if (far)
            sets = {"drive.vb=0.5", "container.height=300", "container.hole_center_z=290",
                    "container.hole_height=10"};
        SceneReader reader(default_scene_text(), "<embedded>", sets);
        const Scene scene = read_scene(reader);
        Simulator sim(scene.system, scene.engine, scene.initial);
        sim.advance_to(500);
        INFO((far ? "hole out of reach" : "the default hole") << ": " << sim.rim_searches());
        if (far)
            CHECK(sim.rim_searches() == 0);
        else
            CHECK(sim.rim_searches() > 1000);
        CHECK(sim.stats().of(EventType::DividerFace) > 0);
    }
}
