// Every collision conserves what it must and applies the restitution law exactly.
#include "test_support.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace granclock;

namespace {

struct LawChecker {
    const System* system;
    const Simulator* sim;
    int pairs = 0, walls = 0, floors = 0;
    double worst_momentum = 0, worst_normal = 0, worst_tangent = 0;
};

double dot(const std::array<double, 3>& a, const std::array<double, 3>& b) {
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

void check_law(const Simulator::CollisionRecord& c, void* user) {
    auto& k = *static_cast<LawChecker*>(user);
    const auto& species = k.system->species;
    const double ma = species[k.sim->species_of(c.a)].mass;
    if (c.type == EventType::Pair) {
        ++k.pairs;
        const double mb = species[k.sim->species_of(c.b)].mass;
        std::array<double, 3> rel_before, rel_after;
        for (int d = 0; d < 3; ++d) {
            const double p_before = ma * c.va_before[d] + mb * c.vb_before[d];
            const double p_after = ma * c.va_after[d] + mb * c.vb_after[d];
            k.worst_momentum =
                std::max(k.worst_momentum, std::abs(p_after - p_before) / (1 + std::abs(p_before)));
            rel_before[d] = c.va_before[d] - c.vb_before[d];
            rel_after[d] = c.va_after[d] - c.vb_after[d];
        }
        const double vn = dot(rel_before, c.normal), vn_after = dot(rel_after, c.normal);
        k.worst_normal = std::max(k.worst_normal, std::abs(vn_after + c.restitution * vn));
        for (int d = 0; d < 3; ++d)
            k.worst_tangent =
                std::max(k.worst_tangent, std::abs((rel_after[d] - vn_after * c.normal[d]) -
                                                   (rel_before[d] - vn * c.normal[d])));
        return;
    }
    const double vn = dot(c.va_before, c.normal), vn_after = dot(c.va_after, c.normal);
    if (c.type == EventType::Floor) {
        ++k.floors;
        const double vb = k.system->drive.floor_speed();
        k.worst_normal = std::max(
            k.worst_normal, std::abs(vn_after - ((1 + c.restitution) * vb - c.restitution * vn)));
    } else {
        ++k.walls;
        k.worst_normal = std::max(k.worst_normal, std::abs(vn_after + c.restitution * vn));
    }
    for (int d = 0; d < 3; ++d)
        k.worst_tangent =
            std::max(k.worst_tangent, std::abs((c.va_after[d] - vn_after * c.normal[d]) -
                                               (c.va_before[d] - vn * c.normal[d])));
}

} // namespace

TEST_CASE("collisions conserve momentum and apply the restitution law", "[collisions]") {
    SceneReader reader(default_scene_text(), "<embedded>", {"collisions.contact_duration=0.01"});
    Scene scene = read_scene(reader);
    Simulator sim(scene.system, scene.engine, scene.initial);
    LawChecker checker{&scene.system, &sim};
    sim.set_collision_observer(check_law, &checker);
    sim.advance_events(300'000);
    INFO("pairs " << checker.pairs << ", walls " << checker.walls << ", floor " << checker.floors);
    CHECK(checker.pairs > 1000);
    CHECK(checker.walls > 1000);
    CHECK(checker.floors > 1000);
    CHECK(checker.worst_momentum < 1e-12);
    CHECK(checker.worst_normal < 1e-11);
    CHECK(checker.worst_tangent < 1e-11);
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
