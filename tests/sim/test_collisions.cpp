// Every collision conserves what it must and applies the restitution law exactly.
#include "invariant_checks.hpp"
#include "test_support.hpp"

#include <catch2/catch.hpp>

using namespace granclock;

TEST_CASE("collisions conserve momentum and apply the restitution law", "[collisions]") {
    SceneReader reader(default_scene_text(), "<embedded>", {"collisions.contact_duration=0.01"});
    Scene scene = read_scene(reader);
    Simulator sim(scene.system, scene.engine, scene.initial);
    testing::LawChecker checker{&scene.system, &sim};
    sim.set_collision_observer(testing::check_law, &checker);
    sim.advance_events(300'000);
    INFO("pairs " << checker.pairs << ", walls " << checker.walls << ", floor " << checker.floors);
    CHECK(checker.pairs > 1000);
    CHECK(checker.walls > 1000);
    CHECK(checker.floors > 1000);
    testing::check_laws_held(checker);
}

TEST_CASE("the TC model makes a collision elastic right after another", "[collisions]") {
    // Two spheres meet head on while one of them has just left the floor.
    System system = testing::plain_system(0.5, 0.5);
    system.restitution.contact_duration = 10.0; // every collision within 10 of the last is elastic
    system.species[kSmall].count = 2;
    system.species[kLarge].count = 0;
    Simulator sim = Simulator::from_particles(
        system, {}, {kSmall, kSmall}, {20, 25, 1.5, 24, 25, 1.5}, {1, 0, -0.5, -1, 0, -0.5});
    std::vector<double> restitutions;
    sim.set_collision_observer(
        [](const Simulator::CollisionRecord& c, void* user) {
            static_cast<std::vector<double>*>(user)->push_back(c.restitution);
        },
        &restitutions);
    sim.advance_to(5.0);
    REQUIRE(restitutions.size() >= 3);
    CHECK(restitutions[0] == 0.5); // the first floor hits: no earlier collision
    CHECK(restitutions[1] == 0.5);
    CHECK(restitutions[2] == 1.0); // the pair collision comes less than t_c after them
}
