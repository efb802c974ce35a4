// The state classifier on series whose state is known by construction.
#include "granclock/populations.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <functional>
#include <numbers>
#include <random>

using namespace granclock;

namespace {

// Counts of 380 small and 20 large spheres whose left fractions follow f(t), each sample
// drawn binomially so that the noise is that of a real run.
std::vector<Counts> series(std::function<std::array<double, 2>(double)> fraction,
                           double duration = 60000) {
    std::mt19937_64 rng(4);
    const std::array<int, 2> total{380, 20};
    std::vector<Counts> out;
    for (double t = 0; t <= duration; t += 5) {
        Counts c;
        c.time = t;
        const auto f = fraction(t);
        for (int s = 0; s < 2; ++s) {
            std::binomial_distribution<int> draw(total[s], f[s]);
            c.left[s] = draw(rng);
            c.right[s] = total[s] - c.left[s];
        }
        out.push_back(c);
    }
    return out;
}

double wave(double t, double period, double phase) {
    return 0.5 + 0.4 * std::sin(2 * std::numbers::pi * t / period + phase);
}

// A square wave between `low` and `high`, `high_share` of each period at `high`: large
// spheres that now and then change sides together.
double square(double t, double period, double high_share, double low, double high) {
    return std::fmod(t, period) < high_share * period ? high : low;
}

} // namespace

TEST_CASE("oscillating populations are OSC with their period, once 15 are seen", "[populations]") {
    // 48 000 analysed time units hold 19 periods of 2500.
    const auto s = summarize_populations(series([](double t) {
        return std::array{wave(t, 2500, 0), wave(t, 2500, -1.5)};
    }));
    CHECK(s.state == "OSC");
    CHECK(s.period == Approx(2500).epsilon(0.03));
    CHECK(s.oscillations >= 18);
    CHECK(s.period_error < 0.03 * s.period);
    CHECK(s.species[kSmall].min < 0.15);
    CHECK(s.species[kSmall].max > 0.85);
}

TEST_CASE("too few oscillations are undetermined, with how many were seen", "[populations]") {
    // 48 000 analysed time units hold 6.4 periods of 7500: too few to call it.
    const auto s = summarize_populations(series([](double t) {
        return std::array{wave(t, 7500, 0), wave(t, 7500, -1.5)};
    }));
    CHECK(s.state == "undetermined");
    CHECK((s.oscillations == 5 || s.oscillations == 6));
    CHECK(s.reason.find("OSC-like") != std::string::npos);
    CHECK(s.looks_like == "OSC");
    CHECK(s.period == Approx(7500).epsilon(0.05));
    // A movie's caption says as much.
    CHECK(state_label(s) == "OSC-like (" + std::to_string(s.oscillations) + " of 15 periods)");
    // The same series with a lower bar is OSC.
    CHECK(summarize_populations(series([](double t) {
                                    return std::array{wave(t, 7500, 0), wave(t, 7500, -1.5)};
                                }),
                                {0.2, 5})
              .state == "OSC");
}

TEST_CASE("steady states: HOM, ASC and s-HOM", "[populations]") {
    CHECK(summarize_populations(series([](double) {
              return std::array{0.5, 0.5};
          })).state == "HOM");
    CHECK(summarize_populations(series([](double) {
              return std::array{0.93, 0.9};
          })).state == "ASC");
    CHECK(summarize_populations(series([](double) {
              return std::array{0.5, 0.9};
          })).state == "s-HOM");
}

TEST_CASE("ASC is both species on one side, opposite sides are segregated", "[populations]") {
    // Clustered together, on either side.
    CHECK(summarize_populations(series([](double) {
              return std::array{0.1, 0.15};
          })).state == "ASC");
    // As asymmetric, but small left and large right (and the mirror image): the
    // segregation of a start from a corner, not the paper's clustering.
    const auto apart = summarize_populations(series([](double) { return std::array{0.76, 0.2}; }));
    CHECK(apart.state == "segregated");
    CHECK(summarize_populations(series([](double) {
              return std::array{0.15, 0.85};
          })).state == "segregated");
    CHECK(apart.species[kSmall].asymmetry() > 0.2);
    CHECK(apart.species[kLarge].asymmetry() > 0.2);
}

TEST_CASE("large spheres that never left their start are no evidence of a state", "[populations]") {
    // All large spheres right from the first sample to the last (a binomial draw at
    // fraction 0 never moves one), the small ones leaning left: the corner start kept.
    const auto frozen = summarize_populations(series([](double) { return std::array{0.76, 0.0}; }));
    CHECK(frozen.state == "undetermined");
    CHECK(frozen.reason.find("never left") != std::string::npos);
    CHECK(frozen.looks_like.empty());
    // The same small spheres with large ones that cross now and then: a state is called.
    CHECK(summarize_populations(series([](double) {
              return std::array{0.76, 0.03};
          })).state == "segregated");
}

TEST_CASE("small spheres oscillating over parked large ones are d-OSC", "[populations]") {
    const auto s = summarize_populations(series([](double t) {
        return std::array{wave(t, 2000, 0), 0.85};
    }));
    CHECK(s.state == "d-OSC");
    CHECK(s.period == Approx(2000).epsilon(0.03));
    CHECK(s.orbit.branch == "large left");
    CHECK(s.orbit.branch_share > 0.99);
    // Parked on the right: the orbit's other branch, the same state.
    const auto right = summarize_populations(series([](double t) {
        return std::array{wave(t, 2000, 0), 0.12};
    }));
    CHECK(right.state == "d-OSC");
    CHECK(right.orbit.branch == "large right");
}

TEST_CASE("large spheres that leave their branch a quarter of the time are not d-OSC",
          "[populations]") {
    // Mean n_2l = 0.75 * 0.9 + 0.25 * 0.45 = 0.79, as asymmetric as a parked d-OSC and
    // too small a swing for OSC, but the orbit visits both branches: a quarter of the
    // time most large spheres are on the right.
    const auto s = summarize_populations(series([](double t) {
        return std::array{wave(t, 2000, 0), square(t, 9000, 0.75, 0.45, 0.9)};
    }));
    CHECK(s.species[kLarge].asymmetry() > 0.2);
    CHECK(s.orbit.branch_share < 0.9); // about 0.8 in the analysed window
    CHECK(s.state == "undetermined");
}

TEST_CASE("a run in which no sphere reaches the hole is 'no exchange', not HOM", "[populations]") {
    std::vector<Counts> frozen;
    for (double t = 0; t <= 2000; t += 10) {
        Counts c;
        c.time = t;
        c.left = {190, 10};
        c.right = {190, 10};
        frozen.push_back(c);
    }
    const auto s = summarize_populations(frozen);
    CHECK(s.state == "no exchange");
    CHECK(s.period == 0);
    // One sphere through the hole once is an exchange: then the rules decide (HOM here;
    // a large one, since large spheres that never move are no evidence of a state).
    frozen[100].left[kLarge] = 9, frozen[100].right[kLarge] = 11;
    CHECK(summarize_populations(frozen).state == "HOM");
}

TEST_CASE("the means' errors match the spread of the means over independent oscillating runs",
          "[populations]") {
    // An oscillation whose phase diffuses (as a real clock's does), sampled binomially:
    // the spread of n_{1,l}'s mean over 24 runs against the errors batch means give each.
    const double period = 4000;
    std::vector<double> means, errors;
    for (int run = 0; run < 24; ++run) {
        std::mt19937_64 rng(50 + run);
        std::normal_distribution<double> kick(0, 0.05);
        double phase = 0, last = 0;
        const auto s = summarize_populations(series(
            [&](double t) {
                phase += 2 * std::numbers::pi * (t - last) / period + kick(rng);
                last = t;
                const double f = 0.5 + 0.4 * std::sin(phase);
                return std::array<double, 2>{f, 1 - f};
            },
            100000));
        REQUIRE(s.species[kSmall].batches >= 10);
        CHECK(s.species[kSmall].batch_time >= s.period);
        means.push_back(s.species[kSmall].mean);
        errors.push_back(s.species[kSmall].mean_error);
    }
    double mean = 0, spread = 0, rms_error = 0;
    for (std::size_t i = 0; i < means.size(); ++i) {
        mean += means[i] / 24;
        rms_error += errors[i] * errors[i] / 24;
    }
    for (const double m : means)
        spread += (m - mean) * (m - mean) / 23;
    INFO("spread " << std::sqrt(spread) << ", rms error " << std::sqrt(rms_error));
    // With 24 runs the spread itself is known to about 15%.
    CHECK(std::sqrt(spread / rms_error) == Approx(1).margin(0.4));
}
