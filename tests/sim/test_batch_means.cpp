// Batch means on series whose variance of the mean is known: white noise and AR(1).
#include "granclock/batch_means.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <vector>

using namespace granclock;

namespace {

// x_k = phi x_{k-1} + unit Gaussian noise, from its stationary distribution.
std::vector<double> ar1(double phi, std::size_t n, std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> noise(0, 1);
    std::vector<double> x(n);
    double v = noise(rng) / std::sqrt(1 - phi * phi);
    for (double& xi : x) {
        v = phi * v + noise(rng);
        xi = v;
    }
    return x;
}

// The analytic standard error of the mean of n samples of AR(1): sigma^2 = 1 / (1 - phi^2),
// tau = (1 + phi) / (2 (1 - phi)), Var(mean) = 2 tau sigma^2 / n for n >> tau.
double ar1_tau(double phi) {
    return (1 + phi) / (2 * (1 - phi));
}
double ar1_error(double phi, std::size_t n) {
    return std::sqrt(2 * ar1_tau(phi) / (1 - phi * phi) / static_cast<double>(n));
}

} // namespace

TEST_CASE("white noise: tau 1/2 and the error sigma / sqrt(n)", "[batch_means]") {
    const auto x = ar1(0.0, 100'000, 1);
    CHECK(integrated_autocorrelation_time(x) == Approx(0.5).margin(0.05));
    const MeanEstimate m = estimate_mean(x);
    CHECK(m.error == Approx(1 / std::sqrt(1e5)).epsilon(0.15));
    CHECK(std::abs(m.mean) < 4 * m.error);
}

TEST_CASE("AR(1): tau and the error of the mean within 15% of the analytic ones", "[batch_means]") {
    for (const double phi : {0.5, 0.9, 0.98}) {
        const std::size_t n = 400'000;
        const auto x = ar1(phi, n, 2);
        const MeanEstimate m = estimate_mean(x);
        INFO("phi " << phi << ": tau " << m.autocorrelation_time << ", batches of "
                    << m.batch_length);
        CHECK(m.autocorrelation_time == Approx(ar1_tau(phi)).epsilon(0.15));
        CHECK(m.batch_length >= static_cast<std::size_t>(10 * ar1_tau(phi) * 0.85));
        CHECK(m.error == Approx(ar1_error(phi, n)).epsilon(0.15));
    }
}

TEST_CASE("AR(1): the true mean lies within 2 estimated errors in about 95% of runs",
          "[batch_means]") {
    const double phi = 0.9;
    int inside = 0, runs = 300;
    for (int r = 0; r < runs; ++r) {
        const MeanEstimate m = estimate_mean(ar1(phi, 20'000, 100 + r));
        inside += std::abs(m.mean) < 2 * m.error;
    }
    // 95% of 300 is 285, with a binomial spread of 4: a short batch would give far fewer.
    CHECK(inside >= 270);
    CHECK(inside <= 296);
}

TEST_CASE("batches too short for the correlation underestimate the error", "[batch_means]") {
    // The reason the batch length is chosen: batches of 1 sample give the white-noise
    // error, sqrt(2 tau) = 4.4 times too small at phi = 0.9.
    const auto x = ar1(0.9, 100'000, 3);
    const double short_batches = batch_means(x, 1).error;
    CHECK(estimate_mean(x).error / short_batches ==
          Approx(std::sqrt(2 * ar1_tau(0.9))).epsilon(0.2));
}

TEST_CASE("the batch length is at least the one asked for, and too few batches give no error",
          "[batch_means]") {
    const auto x = ar1(0.5, 1000, 4);
    const MeanEstimate m = estimate_mean(x, 300);
    CHECK(m.batch_length == 300);
    CHECK(m.batches == 3);
    const MeanEstimate one = estimate_mean(x, 600);
    CHECK(one.batches == 1);
    CHECK(one.error == 0);
    CHECK(one.mean == Approx(m.mean));
}
