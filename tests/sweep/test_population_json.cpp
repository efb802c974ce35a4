// The one JSON schema of a population summary (granclock/population_json.hpp), which
// `granclock analyze --json` prints and a sweep's outcome files hold: a round trip keeps
// every field, missing keys keep their defaults, and an outcome file of the older layout
// still reads.
#include "granclock/population_json.hpp"
#include "granclock/sweep_results.hpp"

#include "scratch_folder.hpp"

#include <catch2/catch.hpp>

#include <fstream>

using namespace granclock;
using nlohmann::json;

namespace {

PopulationSummary known_summary() {
    PopulationSummary s;
    s.state = "OSC";
    s.reason = "15 full oscillations";
    s.looks_like = "d-OSC";
    s.period = 9200.5;
    s.period_error = 120.25;
    s.oscillations = 17;
    s.from = 1000;
    s.to = 50000;
    s.orbit = {0.875, "large left"};
    for (int i = 0; i < 2; ++i)
        s.species[i] = {0.25 + i, 0.01, 1514, 10 + i, 40.5, 0.1, 0.9, 0.2, 0.8, 31 + i};
    return s;
}

void check_same(const PopulationSummary& a, const PopulationSummary& b) {
    CHECK(a.state == b.state);
    CHECK(a.reason == b.reason);
    CHECK(a.looks_like == b.looks_like);
    CHECK(a.period == b.period);
    CHECK(a.period_error == b.period_error);
    CHECK(a.oscillations == b.oscillations);
    CHECK(a.from == b.from);
    CHECK(a.to == b.to);
    CHECK(a.orbit.branch == b.orbit.branch);
    CHECK(a.orbit.branch_share == b.orbit.branch_share);
    for (int i = 0; i < 2; ++i) {
        const SpeciesSummary &x = a.species[i], &y = b.species[i];
        CHECK(x.mean == y.mean);
        CHECK(x.mean_error == y.mean_error);
        CHECK(x.batch_time == y.batch_time);
        CHECK(x.batches == y.batches);
        CHECK(x.correlation_time == y.correlation_time);
        CHECK(x.min == y.min);
        CHECK(x.max == y.max);
        CHECK(x.low == y.low);
        CHECK(x.high == y.high);
        CHECK(x.crossings == y.crossings);
    }
}

} // namespace

TEST_CASE("a population summary goes to JSON and back whole, under analyze's keys", "[sweep]") {
    const PopulationSummary summary = known_summary();
    const json j = summary;
    CHECK(j.at("orbit").at("branch") == "large left");
    CHECK(j.at("small").at("mean_left") == 0.25);
    CHECK(j.at("large").at("low_left") == 0.2);
    check_same(json::parse(j.dump()).get<PopulationSummary>(), summary);
}

TEST_CASE("a summary's missing keys keep their defaults", "[sweep]") {
    const auto read =
        json{{"state", "HOM"}, {"small", {{"mean_left", 0.4}}}}.get<PopulationSummary>();
    CHECK(read.state == "HOM");
    CHECK(read.species[kSmall].mean == 0.4);
    CHECK(read.species[kSmall].max == SpeciesSummary{}.max);
    CHECK(read.species[kLarge].mean == SpeciesSummary{}.mean);
    CHECK(read.looks_like.empty());
    CHECK(read.orbit.branch.empty());
}

TEST_CASE("a point's outcome file holds its summary as analyze prints it", "[sweep]") {
    const test::ScratchFolder scratch("sweep-outcome-json");
    PointResult result;
    result.index = 3;
    result.name = "vb0.5";
    result.ok = true;
    result.summary = known_summary();
    result.simulated_time = 50000;
    result.events = 123456789;
    const std::string path = scratch.file("vb0.5.json");
    write_point_result(path, result);
    json stored;
    std::ifstream(path) >> stored;
    json expected = result.summary;
    for (const auto& [key, value] : expected.items())
        CHECK(stored.at(key) == value);
    const auto read = read_point_result(path);
    REQUIRE(read);
    CHECK(read->name == "vb0.5");
    CHECK(read->events == 123456789);
    check_same(read->summary, result.summary);
}

TEST_CASE("an outcome file of the older layout still reads", "[sweep]") {
    const test::ScratchFolder scratch("sweep-outcome-old");
    const std::string path = scratch.file("old.json");
    std::ofstream(path) << R"({"index": 0, "name": "vb0.4", "ok": true, "exit_status": 0,
        "message": "", "state": "ASC", "reason": "", "period": 0, "period_error": 0,
        "oscillations": 0, "from": 40, "to": 200, "branch": "large right", "branch_share": 0.9,
        "small": {"mean": 0.7, "min": 0.5, "max": 0.9, "low": 0.6, "high": 0.8, "crossings": 2},
        "large": {"mean": 0.2, "min": 0.1, "max": 0.3, "low": 0.15, "high": 0.25, "crossings": 0},
        "simulated_time": 200, "wall_seconds": 1.5, "events": 1000})";
    const auto read = read_point_result(path);
    REQUIRE(read);
    CHECK(read->summary.state == "ASC");
    CHECK(read->summary.looks_like.empty()); // written before it was kept
    CHECK(read->summary.orbit.branch == "large right");
    CHECK(read->summary.orbit.branch_share == 0.9);
    CHECK(read->summary.species[kSmall].mean == 0.7);
    CHECK(read->summary.species[kSmall].high == 0.8);
    CHECK(read->summary.species[kLarge].min == 0.1);
    CHECK(read->summary.species[kLarge].crossings == 0);
}
