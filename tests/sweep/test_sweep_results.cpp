// The replicas of a grid point combined: the majority state, how far they agreed, the
// mean period of the majority; a tie or failed replicas do not make up a majority.
#include "granclock/sweep_results.hpp"

#include <catch2/catch.hpp>

using namespace granclock;

namespace {

// One grid point (drive.vb = 0.5) with as many replicas as `states`.
Sweep sweep_of(std::size_t replicas) {
    Sweep sweep;
    sweep.axes = {{"drive.vb", {{{"drive.vb=0.5"}, {{"drive.vb", 0.5}}, "vb0.5"}}}};
    sweep.replicas = {{"initial.seed", {}}};
    for (std::size_t k = 0; k < replicas; ++k) {
        sweep.replicas[0].values.push_back({{}, {{"initial.seed", double(k)}}, ""});
        sweep.points.push_back(
            {int(k), 0, std::to_string(k), {}, {{"drive.vb", 0.5}, {"initial.seed", double(k)}}});
    }
    sweep.cells = 1;
    return sweep;
}

// Results with these states ("failed" for a failed point) and periods.
std::vector<PointResult> results_of(const std::vector<std::string>& states,
                                    const std::vector<double>& periods = {}) {
    std::vector<PointResult> out;
    for (std::size_t k = 0; k < states.size(); ++k) {
        PointResult r;
        r.index = int(k);
        r.ok = states[k] != "failed";
        r.summary.state = r.ok ? states[k] : "undetermined";
        r.summary.period = k < periods.size() ? periods[k] : 0;
        out.push_back(r);
    }
    return out;
}

CellResult combined(const std::vector<std::string>& states,
                    const std::vector<double>& periods = {}) {
    const auto cells = combine_replicas(sweep_of(states.size()), results_of(states, periods));
    REQUIRE(cells.size() == 1);
    return cells[0];
}

} // namespace

TEST_CASE("the majority state of the replicas, with its agreement and period", "[sweep]") {
    const CellResult c = combined({"OSC", "OSC", "HOM", "OSC"}, {9000, 9400, 0, 9200});
    CHECK(c.state == "OSC");
    CHECK(c.agreement == 0.75);
    CHECK(c.replicas == 4);
    CHECK(c.period == Approx(9200));
    CHECK(c.period_error == Approx(200 / std::sqrt(3.0)));
    CHECK(c.votes == "HOM 1, OSC 3");
    REQUIRE(c.parameters.size() == 1); // the grid's axes, not the replicas'
    CHECK(c.parameters[0].first == "drive.vb");
}

TEST_CASE("undetermined replicas that mostly look like one state say so", "[sweep]") {
    std::vector<PointResult> results = results_of({"undetermined", "undetermined", "HOM"});
    results[0].summary.looks_like = results[1].summary.looks_like = "d-OSC";
    const CellResult two_of_three = combine_replicas(sweep_of(3), results)[0];
    CHECK(two_of_three.state == "undetermined");
    CHECK(two_of_three.looks_like == "d-OSC");
    results[1].summary.looks_like = "";
    CHECK(combine_replicas(sweep_of(3), results)[0]
              .looks_like.empty()); // one of three is no majority
}

TEST_CASE("a tie or no vote is undetermined, and failed replicas do not vote", "[sweep]") {
    CHECK(combined({"OSC", "HOM", "OSC", "HOM"}).state == "undetermined");
    const CellResult failed = combined({"failed", "d-OSC", "failed", "failed"});
    CHECK(failed.state == "d-OSC");
    CHECK(failed.agreement == 0.25);
    CHECK(failed.failed == 3);
    CHECK(combined({"failed", "failed"}).state == "undetermined");
}
