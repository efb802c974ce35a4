// The hole flux through the program: analyze's mean outflows, granclock flux's bins and
// fit, its plot, and what it says of a file that keeps no passages.
#include "cli_support.hpp"

#include "granclock/runfile.hpp"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <fstream>

using namespace granclock;
using namespace granclock::test;
using Catch::Matchers::Contains;
using nlohmann::json;

namespace {

// The run's passages within [from, to], per species and compartment left.
std::array<std::array<std::uint64_t, 2>, 2> passages_between(double from, double to) {
    std::array<std::array<std::uint64_t, 2>, 2> n{};
    for (const HoleCrossing& c : RunReader(ci_run()).crossings())
        if (c.time >= from && c.time <= to) ++n[c.species][c.from];
    return n;
}

json run_json(const std::string& args) {
    const Result r = run_granclock(args);
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    return json::parse(r.out);
}

} // namespace

TEST_CASE("granclock analyze reports the mean outflow of each species from each side", "[cli]") {
    const json report = run_json("analyze --json '" + ci_run() + "'");
    const json& flux = report.at("hole_flux");
    const double from = flux.at("from"), to = flux.at("to");
    const auto n = passages_between(from, to);
    REQUIRE(n[kSmall][kLeftSide] + n[kSmall][kRightSide] > 0);
    for (const auto& [name, species] : {std::pair{"small", kSmall}, std::pair{"large", kLarge}})
        for (const auto& [side_name, side] :
             {std::pair{"from_left", kLeftSide}, std::pair{"from_right", kRightSide}}) {
            INFO(name << " " << side_name);
            const json& out = flux.at(name).at(side_name);
            CHECK(out.at("crossings").get<std::uint64_t>() == n[species][side]);
            CHECK(out.at("rate").get<double>() == Approx(n[species][side] / (to - from)));
        }
    const Result text = run_granclock("analyze '" + ci_run() + "'");
    CHECK_THAT(text.out, Contains("flux of small spheres out of left"));
}

TEST_CASE("granclock flux bins every passage by the populations it left and fits c", "[cli]") {
    const json report = run_json("flux --json --min-time 0 '" + ci_run() + "'");
    const double from = report.at("mean").at("from"), to = report.at("mean").at("to");
    const auto n = passages_between(from, to);
    std::array<std::uint64_t, 2> binned{};
    double time = 0;
    for (const json& bin : report.at("bins")) {
        binned[kSmall] += bin.at("crossings")[kSmall].get<std::uint64_t>();
        binned[kLarge] += bin.at("crossings")[kLarge].get<std::uint64_t>();
        time += bin.at("time").get<double>();
    }
    CHECK(binned[kSmall] == n[kSmall][kLeftSide] + n[kSmall][kRightSide]);
    CHECK(binned[kLarge] == n[kLarge][kLeftSide] + n[kLarge][kRightSide]);
    CHECK(time == Approx(2 * (to - from))); // both compartments, the whole window
    CHECK(report.at("D").get<double>() > 0);
    CHECK(report.at("scale").at("common").get<double>() > 0);

    const std::string plot = in_scratch("flux.png");
    const Result drawn = run_granclock("flux --plot '" + plot + "' '" + ci_run() + "'");
    REQUIRE(drawn.exit_code == 0);
    CHECK_THAT(drawn.out, Contains("measured = c x model"));
    CHECK(read_file(plot).starts_with("\x89PNG"));
}

TEST_CASE("granclock flux refuses a run file that keeps no passages", "[cli]") {
    const std::string old =
        std::string(GRANCLOCK_SOURCE_DIR) + "/tests/runfile/data/v1-ci-small.h5";
    const Result r = run_granclock("flux '" + old + "'");
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Contains("v1-ci-small.h5") && Contains("format 1.0"));
}

TEST_CASE("granclock assumptions measures the gas of a run with profiles", "[cli]") {
    const std::string run = in_scratch("profiles.h5");
    REQUIRE(run_granclock("run '" + ci_scene() +
                          "' --set output.duration=2000 --set output.profile_interval=2 --out '" +
                          run + "' --quiet")
                .exit_code == 0);
    const json report = run_json("assumptions --json --min-time 0 '" + run + "'");
    CHECK(report.at("from").get<double>() == Approx(400));
    CHECK(report.at("samples").get<int>() == 801); // t = 400, 402, ..., 2000
    // Each sample's two compartments hold every sphere.
    const json& sides = report.at("compartments");
    REQUIRE(sides.size() == 2);
    for (const auto& [name, count] : {std::pair{"small", 90.0}, std::pair{"large", 10.0}}) {
        double total = 0;
        for (const json& side : sides)
            total +=
                side.at("species").at(name).at("whole").at("population").at("value").get<double>();
        CHECK(total == Approx(count).epsilon(1e-12));
    }
    // The outflows, from the paper's model to the measured effusion, each with its fit.
    const json& outflow = report.at("outflow");
    REQUIRE(outflow.size() == 5);
    CHECK(outflow.front().at("model") == "the paper's model");
    for (const json& row : outflow) {
        INFO(row.dump());
        CHECK(row.at("bins").get<int>() > 0);
        CHECK(row.at("scale").get<double>() > 0);
    }
    // The text names every assumption, and the law as keys `granclock model` takes.
    const Result text = run_granclock("assumptions '" + run + "'");
    REQUIRE(text.exit_code == 0);
    for (const char* heading : {"1. Equipartition", "2. Barometric heights",
                                "3. Maxwellian and isotropic", "4. Temperature law", "5. Outflow"})
        CHECK_THAT(text.out, Contains(heading));
    CHECK_THAT(text.out, Contains("--set model.small_temperature_scale="));
}

TEST_CASE("granclock assumptions says which key turns profiles on", "[cli]") {
    const Result r = run_granclock("assumptions '" + ci_run() + "'");
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Contains(ci_run()) && Contains("output.profile_interval"));
    CHECK(r.out.empty());

    // `granclock assumptions` on a CI run with profiles every 5 and these keys set.
    const auto assumptions_of = [](const std::string& name, const std::string& sets) {
        const std::string run = in_scratch(name);
        REQUIRE(run_granclock("run '" + ci_scene() + "' " + sets +
                              " --set output.profile_interval=5 --out '" + run + "' --quiet")
                    .exit_code == 0);
        return run_granclock("assumptions '" + run + "'");
    };
    const Result too_short = assumptions_of("short-profiles.h5", "--set output.duration=20");
    CHECK(too_short.exit_code == 2);
    CHECK_THAT(too_short.err, Contains("5 profile samples") && Contains("need 20"));

    const Result uncounted = assumptions_of("no-counts.h5", "--set output.count_interval=0");
    CHECK(uncounted.exit_code == 2);
    CHECK_THAT(uncounted.err, Contains("output.count_interval"));
}
