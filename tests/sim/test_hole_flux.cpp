// The hole flux measured from passages: the engine's passages against its own counts,
// mean outflows worked out by hand, and the fit of one constant against passages drawn
// from a known rate law (exact stochastic simulation).
#include "test_support.hpp"

#include "granclock/hole_flux.hpp"
#include "granclock/scene.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>

using namespace granclock;

namespace {

// Passages drawn from a rate law: both compartments lose spheres of each species at
// F_i(N_1, N_2) (Gillespie's direct method), from `start` for `duration`.
std::vector<HoleCrossing> draw_passages(const OutflowModel& rate, const Counts& start,
                                        double duration, unsigned seed) {
    std::mt19937_64 rng(seed);
    std::array<std::array<int, 2>, 2> n{
        {{start.left[0], start.left[1]}, {start.right[0], start.right[1]}}};
    std::vector<HoleCrossing> passages;
    for (double t = start.time;;) {
        std::array<double, 4> rates{}; // (side, species)
        double total = 0;
        for (int k = 0; k < 4; ++k)
            total += rates[k] = rate(k % 2, n[k / 2][0], n[k / 2][1]);
        t += std::exponential_distribution<double>(total)(rng);
        if (t > start.time + duration) return passages;
        double pick = std::uniform_real_distribution<double>(0, total)(rng);
        int k = 0;
        while (k < 3 && pick >= rates[k])
            pick -= rates[k++];
        const int side = k / 2, species = k % 2;
        passages.push_back(
            {t, static_cast<std::uint8_t>(species), static_cast<std::uint8_t>(side)});
        --n[side][species];
        ++n[1 - side][species];
    }
}

// A rate law that does not grow with the population, as the simulator's small spheres
// show: the populations then wander over their whole range, a stiff test of the fit.
double flat_rate(int species, double n_small, double n_large) {
    const double own = species == kSmall ? n_small : n_large;
    return own > 0 ? (species == kSmall ? 0.5 : 0.05) : 0.0;
}

const Counts kStart{0.0, {150, 12}, {50, 8}};

} // namespace

TEST_CASE("the engine reports every passage through the hole, as the counts change",
          "[hole-flux]") {
    SceneReader reader(default_scene_text(), "<embedded>", {"drive.vb=0.5", "initial.seed=3"});
    const Scene scene = read_scene(reader);
    Simulator sim(scene.system, scene.engine, scene.initial);
    std::vector<HoleCrossing> passages;
    sim.set_hole_crossing_observer(
        [](const HoleCrossing& c, void* user) {
            static_cast<std::vector<HoleCrossing>*>(user)->push_back(c);
        },
        &passages);
    const Counts start = sim.counts();
    std::array<int, 2> net_left{}; // passages into the left compartment less those out of it
    std::size_t seen = 0;
    for (double t = 1; t <= 1000; t += 1) {
        sim.advance_to(t);
        for (; seen < passages.size(); ++seen) {
            const HoleCrossing& c = passages[seen];
            REQUIRE(c.time <= t);
            REQUIRE((seen == 0 || c.time >= passages[seen - 1].time));
            net_left[c.species] += c.from == kLeftSide ? -1 : 1;
        }
        const Counts now = sim.counts();
        REQUIRE(now.left[kSmall] - start.left[kSmall] == net_left[kSmall]);
        REQUIRE(now.left[kLarge] - start.left[kLarge] == net_left[kLarge]);
    }
    CHECK(passages.size() > 100);
}

TEST_CASE("mean outflows: passages per unit time and time-averaged populations", "[hole-flux]") {
    // Left holds 3 small until t = 2, when one leaves; a large one arrives at t = 6.
    const Counts start{0.0, {3, 0}, {1, 2}};
    const std::vector<HoleCrossing> passages{{2.0, kSmall, kLeftSide}, {6.0, kLarge, kRightSide}};
    const HoleFlux flux = measure_hole_flux(start, passages, 1.0, 9.0);
    const Outflow& small_left = flux.outflow[kSmall][kLeftSide];
    CHECK(small_left.crossings == 1);
    CHECK(small_left.rate == Approx(1.0 / 8));
    CHECK(small_left.mean_population == Approx((3 * 1 + 2 * 7) / 8.0));
    CHECK(flux.outflow[kSmall][kRightSide].mean_population == Approx((1 * 1 + 2 * 7) / 8.0));
    CHECK(flux.outflow[kLarge][kRightSide].rate == Approx(1.0 / 8));
    CHECK(flux.outflow[kLarge][kLeftSide].mean_population == Approx(3.0 / 8));
    CHECK(flux.outflow[kLarge][kLeftSide].crossings == 0);
    // Before the window, not counted.
    CHECK(measure_hole_flux(start, passages, 3.0, 9.0).outflow[kSmall][kLeftSide].crossings == 0);
}

TEST_CASE("passages out of an empty compartment are refused", "[hole-flux]") {
    const Counts start{0.0, {0, 1}, {4, 1}};
    CHECK_THROWS_AS(measure_hole_flux(start, {{1.0, kSmall, kLeftSide}}, 0, 2), InputError);
}

TEST_CASE("the fit finds the constant between measured and modelled rates, if there is one",
          "[hole-flux]") {
    const double c = 0.37;
    const auto passages = draw_passages(
        [&](int i, double n1, double n2) { return c * flat_rate(i, n1, n2); }, kStart, 4e5, 11);
    const auto bins = bin_outflow(kStart, passages, 0, 4e5, {20, 2}, flat_rate);
    double exposure = 0;
    for (const FluxBin& b : bins)
        exposure += b.exposure;
    CHECK(exposure == Approx(2 * 4e5)); // two compartments all the time
    const FluxScale fit = fit_flux_scale(bins, 100);
    REQUIRE(fit.bins > 20);
    CHECK(fit.common == Approx(c).epsilon(0.03));
    CHECK(fit.species[kSmall] == Approx(c).epsilon(0.03));
    CHECK(fit.species[kLarge] == Approx(c).epsilon(0.06));
    CHECK(fit.deviance_per_dof < 1.6);

    // Against a model of another shape (growing with N_i), no one constant fits.
    const auto other_shape = [](int i, double n1, double n2) {
        return 0.005 * (i == kSmall ? n1 : n2);
    };
    const FluxScale mismatch =
        fit_flux_scale(bin_outflow(kStart, passages, 0, 4e5, {20, 2}, other_shape), 100);
    CHECK(mismatch.deviance_per_dof > 5);
}

TEST_CASE("the rates' batch-means errors are the Poisson ones for independent passages",
          "[hole-flux]") {
    // Small spheres leave the left at 2 per unit time, the right at 0.5, as Poisson
    // processes: the error of a rate measured over T is sqrt(rate / T).
    const double duration = 20000;
    std::mt19937_64 rng(7);
    std::vector<HoleCrossing> passages;
    for (const auto& [side, rate] : {std::pair{kLeftSide, 2.0}, std::pair{kRightSide, 0.5}}) {
        std::exponential_distribution<double> wait(rate);
        for (double t = wait(rng); t < duration; t += wait(rng))
            passages.push_back({t, static_cast<std::uint8_t>(kSmall), side});
    }
    std::sort(passages.begin(), passages.end(),
              [](const HoleCrossing& a, const HoleCrossing& b) { return a.time < b.time; });
    HoleFlux flux;
    flux.to = duration;
    set_rate_errors(flux, passages, 200); // 100 batches: the error known to about 7%
    CHECK(flux.batch_time == 200);
    CHECK(flux.outflow[kSmall][kLeftSide].rate_error ==
          Approx(std::sqrt(2.0 / duration)).epsilon(0.25));
    CHECK(flux.outflow[kSmall][kRightSide].rate_error ==
          Approx(std::sqrt(0.5 / duration)).epsilon(0.25));
    CHECK(flux.outflow[kLarge][kLeftSide].rate_error == 0); // no large passages

    HoleFlux short_window;
    short_window.to = 300;
    set_rate_errors(short_window, passages, 200); // one batch: no error
    CHECK(short_window.batch_time == 0);
    CHECK(short_window.outflow[kSmall][kLeftSide].rate_error == 0);
}
