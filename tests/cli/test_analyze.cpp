// granclock analyze's errors: every mean it reports carries its batch-means error and the
// batches it used, recomputed here from the run file's own counts.
#include "cli_support.hpp"

#include "granclock/runfile.hpp"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <cmath>

using namespace granclock;
using namespace granclock::test;
using Catch::Matchers::Contains;
using nlohmann::json;

namespace {

// The CI scene, long enough for several batches (its own 200 time units hold one
// correlation time of the populations), started from even compartments.
const std::string& long_run() {
    static const std::string path = [] {
        const std::string out = in_scratch("ci-10000.h5");
        const Result r = run_granclock(
            "run '" + ci_scene() +
            "' --set output.duration=10000 --set output.frame_interval=0 --set "
            "initial.small_left_fraction=0.5 --set initial.large_left_fraction=0.5 --out '" +
            out + "'");
        INFO(r.err);
        REQUIRE(r.exit_code == 0);
        return out;
    }();
    return path;
}

// n_{i,l} of the samples within [from, to].
std::vector<double> left_fractions(int species, double from, double to) {
    std::vector<double> n;
    for (const Counts& c : RunReader(long_run()).counts())
        if (c.time >= from && c.time <= to)
            n.push_back(static_cast<double>(c.left[species]) /
                        (c.left[species] + c.right[species]));
    return n;
}

// The standard error of the mean from whole batches of `length` samples.
double batch_error(const std::vector<double>& x, std::size_t length) {
    const std::size_t batches = x.size() / length;
    std::vector<double> means(batches, 0.0);
    double grand = 0;
    for (std::size_t b = 0; b < batches; ++b) {
        for (std::size_t k = 0; k < length; ++k)
            means[b] += x[b * length + k] / static_cast<double>(length);
        grand += means[b] / static_cast<double>(batches);
    }
    double sum = 0;
    for (const double m : means)
        sum += (m - grand) * (m - grand);
    return std::sqrt(sum / static_cast<double>((batches - 1) * batches));
}

} // namespace

TEST_CASE("granclock analyze gives each mean population with its batch-means error", "[cli]") {
    const Result r = run_granclock("analyze --json '" + long_run() + "'");
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    const json report = json::parse(r.out);
    const double from = report.at("from"), to = report.at("to");
    for (const auto& [name, species] : {std::pair{"small", kSmall}, std::pair{"large", kLarge}}) {
        INFO(name);
        const json& s = report.at(name);
        const auto n = left_fractions(species, from, to);
        const int batches = s.at("batches");
        const double spacing = (to - from) / static_cast<double>(n.size() - 1);
        const auto length =
            static_cast<std::size_t>(std::lround(s.at("batch_time").get<double>() / spacing));
        REQUIRE(batches >= 5);
        CHECK(static_cast<std::size_t>(batches) == n.size() / length);
        // Batches outlast the correlations: 10 correlation times at least.
        CHECK(s.at("batch_time").get<double>() >=
              10 * s.at("correlation_time").get<double>() - spacing);
        CHECK(s.at("mean_left_error").get<double>() == Approx(batch_error(n, length)));
    }
    CHECK(report.contains("period_error"));
    const Result text = run_granclock("analyze '" + long_run() + "'");
    CHECK_THAT(text.out, Contains("n_1l mean") && Contains(" +- ") && Contains("(errors from ") &&
                             Contains(" batches of ") && Contains(" time units"));
}
