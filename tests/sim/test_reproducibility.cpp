// Same seed, same run; a run continued from a checkpoint equals the uninterrupted one.
#include "test_support.hpp"

#include <catch2/catch.hpp>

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
    const EngineState saved = straight.checkpoint();
    const std::vector<float> expected = positions_at(straight, 250);

    Simulator resumed(scene.system, scene.engine, saved);
    CHECK(resumed.time() == 73.25);
    CHECK(positions_at(resumed, 250) == expected);
    CHECK(resumed.stats().total() == straight.stats().total());
}
