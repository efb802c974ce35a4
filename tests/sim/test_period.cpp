// Periods of count series, against series of known period.
#include "granclock/errors.hpp"
#include "granclock/period.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <random>

using namespace granclock;

namespace {

struct Series {
    std::vector<double> t, x;
};

// n_1l(t)-like: 0.5 + 0.3 sin(2 pi t / T) + noise, sampled every dt.
Series oscillation(double period, double duration, double dt, double noise) {
    Series s;
    std::mt19937_64 rng(7);
    std::normal_distribution<double> gauss(0.0, noise);
    for (double t = 0.0; t <= duration; t += dt) {
        s.t.push_back(t);
        s.x.push_back(0.5 + 0.3 * std::sin(2.0 * std::numbers::pi * t / period) + gauss(rng));
    }
    return s;
}

} // namespace

TEST_CASE("the dominant period of a noisy oscillation") {
    for (double period : {137.0, 420.0}) {
        const Series s = oscillation(period, 3000.0, 1.0, 0.05);
        CHECK(dominant_period(s.t, s.x) == Approx(period).epsilon(0.02));
    }
}

TEST_CASE("snapshot times span one period from an upward crossing") {
    const double period = 200.0;
    const Series s = oscillation(period, 2000.0, 1.0, 0.0);
    const auto times = one_period_times(s.t, s.x, 5);
    REQUIRE(times.size() == 5);
    CHECK(std::fmod(times[0] + 1.0, period) <= 2.0); // sin crosses upwards at multiples of T
    CHECK(times[4] - times[0] == Approx(0.8 * period).epsilon(0.02));
    CHECK(times[0] + period <= s.t.back());
}

TEST_CASE("a series without oscillation has no period") {
    Series s;
    std::mt19937_64 rng(3);
    std::normal_distribution<double> gauss(0.5, 0.02);
    for (int i = 0; i < 1000; ++i) {
        s.t.push_back(i);
        s.x.push_back(gauss(rng));
    }
    CHECK_THROWS_AS(dominant_period(s.t, s.x), InputError);
    const std::vector<double> flat(100, 0.5), t(flat.size(), 0.0);
    CHECK_THROWS_AS(dominant_period(t, flat), InputError);
}
