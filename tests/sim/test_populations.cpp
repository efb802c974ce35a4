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
std::vector<Counts> series(std::function<std::array<double, 2>(double)> fraction) {
    std::mt19937_64 rng(4);
    const std::array<int, 2> total{380, 20};
    std::vector<Counts> out;
    for (double t = 0; t <= 60000; t += 5) {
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

} // namespace

TEST_CASE("oscillating populations are OSC with their period", "[populations]") {
    const auto s = summarize_populations(series([](double t) {
        return std::array{wave(t, 7500, 0), wave(t, 7500, -1.5)};
    }));
    CHECK(s.state == "OSC");
    CHECK(s.period == Approx(7500).epsilon(0.03));
}

TEST_CASE("steady states: HOM, ASC and s-HOM", "[populations]") {
    CHECK(summarize_populations(series([](double) {
              return std::array{0.5, 0.5};
          })).state == "HOM");
    CHECK(summarize_populations(series([](double) {
              return std::array{0.93, 1.0};
          })).state == "ASC");
    CHECK(summarize_populations(series([](double) {
              return std::array{0.5, 0.9};
          })).state == "s-HOM");
}

TEST_CASE("small spheres oscillating over parked large ones are d-OSC", "[populations]") {
    const auto s = summarize_populations(series([](double t) {
        return std::array{wave(t, 4000, 0), 0.85};
    }));
    CHECK(s.state == "d-OSC");
    CHECK(s.period == Approx(4000).epsilon(0.03));
}
