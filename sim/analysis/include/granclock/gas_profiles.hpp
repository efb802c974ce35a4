// The flux model's assumptions about the gas, checked against a run's height profiles
// (granclock/profile.hpp; docs/flux-assumptions.md): equipartition between the species,
// barometric heights, Maxwellian and isotropic velocities, and the temperature law
// k_B T = v_b^2 mu / [16 pi (1 - e^2)^2]. And the outflow through the hole with each
// assumption in turn replaced by what the run measured, so that the passages say which
// one the model's gap comes from.
#pragma once

#include "granclock/hole_flux.hpp"
#include "granclock/profile.hpp"
#include "granclock/system.hpp"

#include <array>
#include <cstddef>
#include <functional>
#include <limits>
#include <map>
#include <span>
#include <vector>

namespace granclock {

// A value and its standard error by batch means (the spread of the value computed over
// each batch of time alone); error 0 when fewer than 2 batches hold it.
struct Estimate {
    double value = std::numeric_limits<double>::quiet_NaN();
    double error = 0;
};

// Profile sums pooled over compartment-samples, laid out as ProfileSample::bins for one
// compartment: [species * bin_count + bin].
struct ProfilePool {
    std::vector<MomentSums> bins;
    double samples = 0;                     // compartment-samples pooled
    std::array<double, 2> population_sum{}; // of N_1, N_2 over them
};

// A run's profile samples over [from, to], pooled for each batch of time: per compartment,
// and per compartment state (the bin of (N_1, N_2) both compartments pass through, as
// bin_outflow bins them).
struct GasPools {
    std::size_t bin_count = 0;
    double bin_height = 0;
    double from = 0, to = 0;
    std::size_t samples = 0;                         // profile samples in [from, to]
    double batch_time = 0;                           // each batch's length
    std::array<std::vector<ProfilePool>, 2> by_side; // [side][batch]
    std::array<int, 2> state_widths{};               // bin widths in N_1, N_2
    std::map<std::array<int, 2>, std::vector<ProfilePool>> by_state; // low edges -> [batch]
};

// Pools `samples` (time order) within [from, to] into `batches` batches of equal time.
// InputError when no sample lies in [from, to].
GasPools pool_profiles(std::span<const ProfileSample> samples, std::size_t bin_count,
                       double bin_height, double from, double to, std::size_t batches,
                       std::array<int, 2> state_widths);

// The heights the checks look at: the whole compartment and the hole's band.
struct HeightWindow {
    double from = 0, to = 0;
};

// One species in one compartment, over one height window.
struct SpeciesGas {
    Estimate population;                 // mean number of centres in the window
    std::array<Estimate, 3> temperature; // m <dv_alpha^2>, alpha = x, y, z
    Estimate mean_temperature;           // over the three axes
    std::array<Estimate, 3> kurtosis;    // <v^4> / <v^2>^2; 3 for a Maxwellian
    Estimate anisotropy;                 // T_z / T_x
};

// The density profile against the barometric law exp(-m g z / T).
struct Barometric {
    HeightWindow fitted;            // the heights fitted: above the dense bed, enough centres
    Estimate fitted_temperature;    // -m g / slope of ln n(z)
    Estimate kinetic_temperature;   // m <dv^2> over the same heights
    Estimate hole_share;            // measured share of the species in the hole's band
    Estimate barometric_hole_share; // exp(-m g h/T)(1 - exp(-m g H/T)), T kinetic (whole)
    double bed_top = 0;             // top of the dense bed (solid fraction > kDenseBed)
};
inline constexpr double kDenseBed = 0.1; // solid fraction where the gas is no longer dilute

// The compartment's temperatures in one bin of its state (N_1, N_2), both compartments
// pooled: what the temperature law predicts beside what the run measured.
struct StateTemperature {
    std::array<int, 2> low{}; // lower edges of N_1, N_2
    double samples = 0;       // compartment-samples in the bin
    std::array<double, 2> mean_population{};
    Estimate mixture;              // sum_i N_i T_i / N over the whole compartment
    std::array<Estimate, 2> whole; // per species, whole compartment
    std::array<Estimate, 2> hole;  // per species, hole's band
    double model = 0;              // the law's T at the mean populations
};

// T_i = scale * T_law^exponent, fitted to the species' temperature over the whole
// compartment (the isothermal column the model assumes) in each state bin: least squares
// in logs, weighted by the centres seen there.
struct TemperatureFit {
    double scale = 1, exponent = 1;
    int bins = 0;
};

struct GasCheck {
    HeightWindow whole, hole;
    std::array<std::array<SpeciesGas, 2>, 2> gas_whole{}, gas_hole{};    // [side][species]
    std::array<Estimate, 2> equipartition_whole{}, equipartition_hole{}; // T_1 / T_2 per side
    std::array<std::array<Barometric, 2>, 2> barometric{};               // [side][species]
    std::vector<StateTemperature> states;
    std::array<TemperatureFit, 2> fits{}; // per species
};

// The temperature law's T for a compartment of N_1, N_2 spheres (the flux model's).
using TemperatureModel = std::function<double(double n_small, double n_large)>;

// Every check over the pooled profiles. States with fewer than `min_samples`
// compartment-samples are left out of the table and the fits.
GasCheck check_gas(const GasPools& pools, const System& system,
                   const TemperatureModel& temperature_law, double min_samples);

// The density and temperatures of one species in one compartment by height bin, pooled
// over the whole run (for plots and reports).
struct HeightProfile {
    std::vector<double> height;                     // bin centres
    std::vector<double> density;                    // centres per sample and unit height
    std::vector<std::array<double, 3>> temperature; // T_x, T_y, T_z (NaN: empty bin)
};
HeightProfile height_profile(const GasPools& pools, const System& system, std::size_t side,
                             std::size_t species);

// The outflow F_i(N_1, N_2) with the model's assumptions replaced, one after another, by
// what the run measured in that state bin (docs/flux-assumptions.md): a bin the profiles
// never saw gives 0, and bin_outflow leaves its expectation out.
enum class OutflowStep {
    MeasuredTemperature, // the model's formula with each species' measured T (whole)
    MeasuredHoleShare,   // ... and the measured share in the hole's band for the barometric one
    Effusion,            // the band's density times its measured mean |v_x| / 2
};
// The GF model's F_i with the species' temperature T in place of its own:
// W sqrt(pi T / 8 m) / Omega N_i exp(-m g h / T) (1 - exp(-m g H / T)).
double gf_outflow(const System& system, int species, double population, double temperature);
OutflowModel measured_outflow(const GasPools& pools, const System& system, OutflowStep step);

} // namespace granclock
