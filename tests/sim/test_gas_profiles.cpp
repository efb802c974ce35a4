// The flux model's assumption checks (granclock/gas_profiles.hpp) on a gas drawn to obey
// them: barometric heights and Maxwellian velocities at chosen temperatures, so that every
// check must give back what was drawn.
#include "granclock/gas_profiles.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <random>

using namespace granclock;

namespace {

constexpr double kBinHeight = 5;
constexpr std::size_t kBins = 30; // the default box, 150 high

// One compartment-species of a sample: `n` centres of a barometric column at temperature
// t (heights exponential with rate m g / t, redrawn above the ceiling), Maxwellian
// velocities.
void draw(ProfileSample& sample, std::size_t side, std::size_t species, int n, double mass,
          double t, std::mt19937_64& rng) {
    std::exponential_distribution<double> height(mass / t);
    std::normal_distribution<double> velocity(0, std::sqrt(t / mass));
    for (int k = 0; k < n; ++k) {
        double z = height(rng);
        while (z >= kBinHeight * kBins)
            z = height(rng);
        const auto bin = static_cast<std::size_t>(z / kBinHeight);
        sample.bins[profile_index(side, species, bin, kBins)].add_velocity(
            {velocity(rng), velocity(rng), velocity(rng)});
    }
}

struct Gas {
    std::array<int, 2> count{100, 10};
    std::array<double, 2> temperature{20, 160}; // the same m g / T for both (m = 1, 8)
};

std::vector<ProfileSample> samples_of(const std::function<Gas(std::mt19937_64&)>& gas, int n) {
    std::mt19937_64 rng(7);
    std::vector<ProfileSample> samples;
    for (int k = 0; k < n; ++k) {
        ProfileSample s;
        s.time = k;
        s.bins.resize(4 * kBins);
        for (std::size_t side = 0; side < 2; ++side) {
            const Gas g = gas(rng);
            for (std::size_t i = 0; i < 2; ++i)
                draw(s, side, i, g.count[i], System{}.species[i].mass, g.temperature[i], rng);
        }
        samples.push_back(std::move(s));
    }
    return samples;
}

GasPools pools_of(const std::vector<ProfileSample>& samples) {
    return pool_profiles(samples, kBins, kBinHeight, 0, static_cast<double>(samples.size()), 10,
                         {20, 2});
}

double the_law(double n_small, double n_large) {
    return 4000 / (n_small + 8 * n_large);
}

} // namespace

TEST_CASE("a Maxwellian barometric gas passes the model's assumptions", "[gas]") {
    const auto samples = samples_of([](std::mt19937_64&) { return Gas{}; }, 2000);
    const GasPools pools = pools_of(samples);
    const System system;
    const GasCheck check = check_gas(pools, system, the_law, 20);
    for (std::size_t side = 0; side < 2; ++side) {
        INFO("side " << side);
        // T_small / T_large = 20 / 160 in both windows.
        CHECK(check.equipartition_whole[side].value == Approx(0.125).epsilon(0.03));
        CHECK(check.equipartition_whole[side].error > 0);
        for (std::size_t i = 0; i < 2; ++i) {
            INFO("species " << i);
            const SpeciesGas& gas = check.gas_whole[side][i];
            CHECK(gas.population.value == Approx(i == kSmall ? 100 : 10));
            CHECK(gas.mean_temperature.value == Approx(i == kSmall ? 20 : 160).epsilon(0.02));
            // Within four of its batch errors (0.07 for the 20 000 large spheres' speeds).
            for (const Estimate& kurtosis : gas.kurtosis) {
                CHECK(kurtosis.error > 0);
                CHECK(std::abs(kurtosis.value - 3) < 4 * kurtosis.error);
            }
            CHECK(gas.anisotropy.value == Approx(1).epsilon(0.03));
            const Barometric& b = check.barometric[side][i];
            CHECK(b.bed_top == 0); // 110 spheres in a 2500-wide floor are nowhere dense
            CHECK(b.fitted_temperature.value == Approx(i == kSmall ? 20 : 160).epsilon(0.05));
            // In [35, 65]: exp(-35/20) - exp(-65/20) = 0.135 of the column.
            CHECK(b.barometric_hole_share.value == Approx(0.1350).epsilon(0.03));
            CHECK(b.hole_share.value == Approx(0.1350).epsilon(0.05));
        }
    }
}

TEST_CASE("a temperature law is fitted back from the compartments' states", "[gas]") {
    // T_i = c_i T_law^p_i, populations drawn anew for each compartment-sample.
    const auto gas = [](std::mt19937_64& rng) {
        std::uniform_int_distribution<int> small(40, 160), large(2, 18);
        Gas g{{small(rng), large(rng)}, {}};
        const double t = the_law(g.count[0], g.count[1]);
        g.temperature = {2.0 * std::pow(t, 0.5), 5.0 * std::pow(t, 0.8)};
        return g;
    };
    const GasCheck check = check_gas(pools_of(samples_of(gas, 3000)), System{}, the_law, 20);
    REQUIRE(check.fits[kSmall].bins > 10);
    CHECK(check.fits[kSmall].scale == Approx(2.0).epsilon(0.1));
    CHECK(check.fits[kSmall].exponent == Approx(0.5).epsilon(0.03));
    CHECK(check.fits[kLarge].scale == Approx(5.0).epsilon(0.15));
    CHECK(check.fits[kLarge].exponent == Approx(0.8).epsilon(0.05));
    for (const StateTemperature& s : check.states)
        CHECK(s.model == Approx(the_law(s.mean_population[0], s.mean_population[1])));
}

TEST_CASE("the outflow steps agree where the gas obeys the model", "[gas]") {
    const GasPools pools = pools_of(samples_of([](std::mt19937_64&) { return Gas{}; }, 4000));
    const System system;
    const OutflowModel temperature =
        measured_outflow(pools, system, OutflowStep::MeasuredTemperature);
    const OutflowModel share = measured_outflow(pools, system, OutflowStep::MeasuredHoleShare);
    const OutflowModel effusion = measured_outflow(pools, system, OutflowStep::Effusion);
    for (int i : {kSmall, kLarge}) {
        INFO("species " << i);
        // The state bin of (100, 10): the model's formula at the measured T ...
        const double measured_t = temperature(i, 100, 10);
        CHECK(measured_t ==
              Approx(gf_outflow(system, i, i == kSmall ? 100 : 10, i == kSmall ? 20 : 160))
                  .epsilon(0.03));
        // ... equals the one with the measured share in the band (the heights are
        // barometric), and effusion with the Maxwellian's mean |v_x| is 2 / pi of it: the
        // model's K carries pi / 2 more than an ideal gas lets through.
        CHECK(share(i, 100, 10) == Approx(measured_t).epsilon(0.05));
        CHECK(effusion(i, 100, 10) / share(i, 100, 10) ==
              Approx(2 / std::numbers::pi).epsilon(0.02));
        // A state the profiles never saw has no measured outflow.
        CHECK(temperature(i, 20, 0) == 0);
    }
}

TEST_CASE("profiles outside the window are refused", "[gas]") {
    const auto samples = samples_of([](std::mt19937_64&) { return Gas{}; }, 10);
    CHECK_THROWS_WITH(pool_profiles(samples, kBins, kBinHeight, 100, 200, 10, {20, 2}),
                      Catch::Contains("no profile sample"));
}
