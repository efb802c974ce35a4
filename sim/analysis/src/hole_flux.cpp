#include "granclock/hole_flux.hpp"

#include "granclock/batch_means.hpp"
#include "granclock/errors.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

namespace granclock {
namespace {

using Populations = std::array<std::array<int, 2>, 2>; // [side][species]

// Follows both compartments' populations from `start` through the passages: calls
// stretch(t0, t1, populations) for every stretch of constant populations within
// [from, to], and passage(crossing, populations before it) for the passages within it.
template <class Stretch, class Passage>
void follow_populations(const Counts& start, const std::vector<HoleCrossing>& crossings,
                        double from, double to, Stretch stretch, Passage passage) {
    Populations n{{{start.left[0], start.left[1]}, {start.right[0], start.right[1]}}};
    double t = start.time;
    const auto stay_until = [&](double until) {
        const double a = std::max(t, from), b = std::min(until, to);
        if (b > a) stretch(a, b, n);
        t = until;
    };
    for (const HoleCrossing& c : crossings) {
        if (c.time < t)
            throw InputError("hole passages out of time order or before the first count "
                             "sample (t = " +
                             std::to_string(c.time) + ")");
        if (c.time > to) break;
        stay_until(c.time);
        if (c.time >= from) passage(c, n);
        int& leaving = n[c.from][c.species];
        if (leaving == 0)
            throw InputError("a hole passage at t = " + std::to_string(c.time) +
                             " leaves an empty compartment: passages and counts disagree");
        --leaving;
        ++n[1 - c.from][c.species];
    }
    stay_until(to);
}

} // namespace

HoleFlux measure_hole_flux(const Counts& start, const std::vector<HoleCrossing>& crossings,
                           double from, double to) {
    HoleFlux flux;
    flux.from = from;
    flux.to = to;
    follow_populations(
        start, crossings, from, to,
        [&](double a, double b, const Populations& n) {
            for (int side = 0; side < 2; ++side)
                for (int species = 0; species < 2; ++species)
                    flux.outflow[species][side].mean_population += n[side][species] * (b - a);
        },
        [&](const HoleCrossing& c, const Populations&) {
            ++flux.outflow[c.species][c.from].crossings;
        });
    const double span = to - from;
    for (auto& species : flux.outflow)
        for (Outflow& out : species) {
            out.rate = out.crossings / span;
            out.mean_population /= span;
        }
    return flux;
}

void set_rate_errors(HoleFlux& flux, const std::vector<HoleCrossing>& crossings,
                     double batch_time) {
    if (!(batch_time > 0)) return;
    const auto batches = static_cast<std::size_t>((flux.to - flux.from) / batch_time);
    if (batches < 2) return;
    std::array<std::array<std::vector<double>, 2>, 2> rates; // per batch, [species][side]
    for (auto& sides : rates)
        for (auto& r : sides)
            r.assign(batches, 0.0);
    for (const HoleCrossing& c : crossings) {
        if (c.time < flux.from) continue;
        const auto k = static_cast<std::size_t>((c.time - flux.from) / batch_time);
        if (k < batches) rates[c.species][c.from][k] += 1 / batch_time;
    }
    flux.batch_time = batch_time;
    for (int species = 0; species < 2; ++species)
        for (int side = 0; side < 2; ++side)
            flux.outflow[species][side].rate_error = batch_means(rates[species][side], 1).error;
}

std::vector<FluxBin> bin_outflow(const Counts& start, const std::vector<HoleCrossing>& crossings,
                                 double from, double to, std::array<int, 2> widths,
                                 const OutflowModel& model) {
    std::map<std::array<int, 2>, FluxBin> bins; // ordered by N_1, then N_2
    const auto bin_of = [&](const std::array<int, 2>& n) -> FluxBin& {
        const std::array<int, 2> low{n[0] / widths[0] * widths[0], n[1] / widths[1] * widths[1]};
        FluxBin& bin = bins[low];
        bin.low = low;
        return bin;
    };
    follow_populations(
        start, crossings, from, to,
        [&](double a, double b, const Populations& n) {
            for (const auto& compartment : n) {
                FluxBin& bin = bin_of(compartment);
                bin.exposure += b - a;
                for (int species = 0; species < 2; ++species)
                    bin.expected[species] +=
                        model(species, compartment[0], compartment[1]) * (b - a);
            }
        },
        [&](const HoleCrossing& c, const Populations& n) {
            ++bin_of(n[c.from]).crossings[c.species];
        });
    std::vector<FluxBin> out;
    for (const auto& [low, bin] : bins)
        if (bin.exposure > 0) out.push_back(bin);
    return out;
}

FluxScale fit_flux_scale(const std::vector<FluxBin>& bins, double min_exposure) {
    FluxScale fit;
    double passages = 0, expected = 0;
    std::array<double, 2> species_passages{}, species_expected{};
    for (const FluxBin& bin : bins) {
        if (bin.exposure < min_exposure) continue;
        for (int i = 0; i < 2; ++i) {
            if (bin.expected[i] <= 0) continue;
            passages += bin.crossings[i];
            expected += bin.expected[i];
            species_passages[i] += bin.crossings[i];
            species_expected[i] += bin.expected[i];
            ++fit.bins;
        }
    }
    if (expected <= 0) return fit;
    fit.common = passages / expected;
    for (int i = 0; i < 2; ++i)
        fit.species[i] = species_expected[i] > 0 ? species_passages[i] / species_expected[i] : 0;
    // Poisson deviance 2 sum [n ln(n / mu) - (n - mu)] of mu = c * expected.
    double deviance = 0;
    for (const FluxBin& bin : bins) {
        if (bin.exposure < min_exposure) continue;
        for (int i = 0; i < 2; ++i) {
            if (bin.expected[i] <= 0) continue;
            const double n = static_cast<double>(bin.crossings[i]);
            const double mu = fit.common * bin.expected[i];
            deviance += 2 * ((n > 0 ? n * std::log(n / mu) : 0) - (n - mu));
        }
    }
    fit.deviance_per_dof = fit.bins > 1 ? deviance / (fit.bins - 1) : 0;
    return fit;
}

} // namespace granclock
