// The flux through the hole, measured from a run's passages (RunReader::crossings):
// how fast each species leaves each compartment, and that rate binned by the
// compartment's populations (N_1, N_2), beside what a model of the rate expects there.
// Populations are followed exactly from the first count sample through every passage.
#pragma once

#include "granclock/engine_types.hpp"

#include <array>
#include <cstdint>
#include <functional>
#include <vector>

namespace granclock {

// What leaves one compartment of one species over a window of time.
struct Outflow {
    std::uint64_t crossings = 0;
    double rate = 0;            // passages per unit time
    double rate_error = 0;      // its standard error (set_rate_errors); 0: not estimated
    double mean_population = 0; // time-averaged N_{i sigma}
    double per_sphere() const { return mean_population > 0 ? rate / mean_population : 0; }
};

struct HoleFlux {
    double from = 0, to = 0;
    std::array<std::array<Outflow, 2>, 2> outflow{}; // [species][kLeftSide or kRightSide]
    double batch_time = 0;                           // of the rates' errors; 0: none estimated
};

// The mean outflows over [from, to]. `start` holds the populations at start.time, before
// every passage in `crossings` (time order); InputError if the passages empty a
// compartment that holds none.
HoleFlux measure_hole_flux(const Counts& start, const std::vector<HoleCrossing>& crossings,
                           double from, double to);

// The rates' standard errors by batch means (granclock/batch_means.hpp): the passages
// of each species out of each side counted in batches of `batch_time` over [from, to].
// Passages come in bursts as the populations swing, so the batches should be as long as
// the populations' own (at least a period); none with fewer than 2 batches.
void set_rate_errors(HoleFlux& flux, const std::vector<HoleCrossing>& crossings, double batch_time);

// A model of the rate F_i(N_1, N_2) at which species i leaves a compartment.
using OutflowModel = std::function<double(int species, double n_small, double n_large)>;

// The time compartments spent with populations in one bin, the passages out of them then,
// and the passages a model expects there (its rate integrated over that time). Both
// compartments are pooled: the model's F_i is one function of the compartment's state.
struct FluxBin {
    std::array<int, 2> low{};                 // lower edges of N_1 and N_2
    double exposure = 0;                      // compartment-time in the bin
    std::array<std::uint64_t, 2> crossings{}; // per species
    std::array<double, 2> expected{};         // per species, from the model
    double measured_rate(int species) const { return crossings[species] / exposure; }
    double model_rate(int species) const { return expected[species] / exposure; }
};

// Bins of `widths` (N_1, N_2) over [from, to], in order of N_1 then N_2; empty bins left
// out.
std::vector<FluxBin> bin_outflow(const Counts& start, const std::vector<HoleCrossing>& crossings,
                                 double from, double to, std::array<int, 2> widths,
                                 const OutflowModel& model);

// The one constant c with measured = c * model: the Poisson maximum-likelihood
// c = sum(passages) / sum(expected), for all bins and for each species alone, and the
// deviance of the common c per degree of freedom (about 1 when one constant explains
// the bins, far above 1 when none does). Bins with less than `min_exposure` are left out.
struct FluxScale {
    double common = 0;
    std::array<double, 2> species{};
    double deviance_per_dof = 0;
    int bins = 0; // (bin, species) pairs used
};
FluxScale fit_flux_scale(const std::vector<FluxBin>& bins, double min_exposure);

} // namespace granclock
