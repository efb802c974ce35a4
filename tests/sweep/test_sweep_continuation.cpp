// Which runs a sweep continues to decide its undetermined grid points: only the
// undetermined runs of undetermined grid points, each to twice its length, never past
// the cap; and why the grid points left undetermined are so.
#include "granclock/sweep_continuation.hpp"

#include <catch2/catch.hpp>

using namespace granclock;

namespace {

// Two grid points (drive.vb = 0.4 and 0.5), two replicas each: points 0, 1 and 2, 3.
Sweep two_by_two() {
    Sweep sweep;
    for (int k = 0; k < 4; ++k) {
        const double vb = k < 2 ? 0.4 : 0.5;
        sweep.points.push_back({k,
                                k / 2,
                                "point" + std::to_string(k),
                                {},
                                {{"drive.vb", vb}, {"initial.seed", double(k % 2)}}});
    }
    sweep.axes = {
        {"drive.vb", {{{}, {{"drive.vb", 0.4}}, "vb0.4"}, {{}, {{"drive.vb", 0.5}}, "vb0.5"}}}};
    sweep.replicas = {
        {"initial.seed", {{{}, {{"initial.seed", 0}}, ""}, {{}, {{"initial.seed", 1}}, ""}}}};
    sweep.cells = 2;
    return sweep;
}

PointResult result(int index, const std::string& state, double length) {
    PointResult r;
    r.index = index;
    r.name = "point" + std::to_string(index);
    r.ok = state != "failed";
    r.summary.state = r.ok ? state : "undetermined";
    r.simulated_time = length;
    r.message =
        state == "undetermined" ? "OSC-like, but 9 full oscillations seen and 15 needed" : "";
    return r;
}

} // namespace

TEST_CASE("only the undetermined runs of undetermined grid points go on, doubled", "[sweep]") {
    const Sweep sweep = two_by_two();
    // Grid point 0 is a tie of an undetermined run and a HOM one, so undetermined: only
    // its undetermined run goes on. Grid point 1 is OSC 2: decided, left alone.
    const std::vector<PointResult> results = {result(0, "undetermined", 150000),
                                              result(1, "HOM", 150000), result(2, "OSC", 150000),
                                              result(3, "OSC", 300000)};
    const auto steps = plan_continuations(sweep, results, 1.5e6);
    REQUIRE(steps.size() == 1);
    CHECK(steps[0].point == 0);
    CHECK(steps[0].duration == 300000);
}

TEST_CASE("a continuation stops at the cap, and failed runs are not continued", "[sweep]") {
    const Sweep sweep = two_by_two();
    std::vector<PointResult> results = {
        result(0, "undetermined", 1.2e6), result(1, "undetermined", 1.5e6),
        result(2, "failed", 150000), result(3, "undetermined", 150000)};
    const auto steps = plan_continuations(sweep, results, 1.5e6);
    REQUIRE(steps.size() == 2);
    CHECK(steps[0].point == 0);
    CHECK(steps[0].duration == 1.5e6); // twice would be 2.4 M: the cap
    CHECK(steps[1].point == 3);
    CHECK(steps[1].duration == 300000);
    results[0].simulated_time = 1.5e6;
    results[3].simulated_time = 1.5e6;
    CHECK(plan_continuations(sweep, results, 1.5e6).empty());
}

TEST_CASE("the report names each undetermined grid point, its votes and its runs' reasons",
          "[sweep]") {
    const Sweep sweep = two_by_two();
    const std::vector<PointResult> results = {result(0, "undetermined", 1.5e6),
                                              result(1, "undetermined", 1.5e6),
                                              result(2, "OSC", 150000), result(3, "OSC", 150000)};
    const auto lines = undetermined_report(sweep, results);
    REQUIRE(lines.size() == 1);
    CHECK_THAT(lines[0], Catch::StartsWith("drive.vb = 0.4: undetermined 2"));
    CHECK_THAT(lines[0], Catch::Contains("point1 after 1500000: undetermined (OSC-like, but 9"));
}
