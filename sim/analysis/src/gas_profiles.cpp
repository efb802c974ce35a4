#include "granclock/gas_profiles.hpp"

#include "granclock/errors.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <string>

namespace granclock {
namespace {

// A pooled bin needs this many centres before its log density enters a fit.
constexpr double kFitCount = 100;

ProfilePool empty_pool(std::size_t bin_count) {
    ProfilePool pool;
    pool.bins.resize(2 * bin_count);
    return pool;
}

ProfilePool& operator+=(ProfilePool& a, const ProfilePool& b) {
    for (std::size_t k = 0; k < a.bins.size(); ++k)
        a.bins[k] += b.bins[k];
    a.samples += b.samples;
    for (int i = 0; i < 2; ++i)
        a.population_sum[i] += b.population_sum[i];
    return a;
}

ProfilePool total(const std::vector<ProfilePool>& batches, std::size_t bin_count) {
    ProfilePool sum = empty_pool(bin_count);
    for (const ProfilePool& batch : batches)
        if (batch.samples > 0) sum += batch;
    return sum;
}

// A quantity of a pool: its value over every batch pooled, and the spread of its values
// over the batches alone.
template <class Quantity>
Estimate estimate(const std::vector<ProfilePool>& batches, std::size_t bin_count, Quantity q) {
    Estimate e;
    e.value = q(total(batches, bin_count));
    std::vector<double> values;
    for (const ProfilePool& batch : batches)
        if (batch.samples > 0)
            if (const double v = q(batch); std::isfinite(v)) values.push_back(v);
    if (values.size() < 2) return e;
    double mean = 0, square = 0;
    for (const double v : values)
        mean += v / static_cast<double>(values.size());
    for (const double v : values)
        square += (v - mean) * (v - mean);
    e.error = std::sqrt(square / static_cast<double>(values.size() - 1) /
                        static_cast<double>(values.size()));
    return e;
}

struct Layout {
    std::size_t bin_count;
    double bin_height;
    double centre(std::size_t bin) const { return (static_cast<double>(bin) + 0.5) * bin_height; }
    bool inside(std::size_t bin, const HeightWindow& w) const {
        return centre(bin) >= w.from && centre(bin) <= w.to;
    }
};

MomentSums window_sums(const ProfilePool& pool, const Layout& layout, std::size_t species,
                       const HeightWindow& window) {
    MomentSums sums;
    for (std::size_t b = 0; b < layout.bin_count; ++b)
        if (layout.inside(b, window)) sums += pool.bins[species * layout.bin_count + b];
    return sums;
}

void add_compartment(ProfilePool& pool, const ProfileSample& sample, std::size_t side,
                     std::size_t bin_count, const std::array<int, 2>& populations) {
    for (std::size_t species = 0; species < 2; ++species)
        for (std::size_t b = 0; b < bin_count; ++b)
            pool.bins[species * bin_count + b] +=
                sample.bins[profile_index(side, species, b, bin_count)];
    pool.samples += 1;
    for (int i = 0; i < 2; ++i)
        pool.population_sum[i] += populations[i];
}

std::array<int, 2> compartment_populations(const ProfileSample& sample, std::size_t side,
                                           std::size_t bin_count) {
    std::array<int, 2> n{};
    for (std::size_t species = 0; species < 2; ++species)
        for (std::size_t b = 0; b < bin_count; ++b)
            n[species] +=
                static_cast<int>(sample.bins[profile_index(side, species, b, bin_count)].count());
    return n;
}

std::array<int, 2> state_bin(const std::array<int, 2>& n, const std::array<int, 2>& widths) {
    return {n[0] / widths[0] * widths[0], n[1] / widths[1] * widths[1]};
}

SpeciesGas species_gas(const std::vector<ProfilePool>& batches, const Layout& layout,
                       std::size_t species, double mass, const HeightWindow& window) {
    const auto q = [&](auto f) {
        return estimate(batches, layout.bin_count, [&](const ProfilePool& pool) {
            return f(window_sums(pool, layout, species, window), pool);
        });
    };
    SpeciesGas gas;
    gas.population =
        q([](const MomentSums& m, const ProfilePool& p) { return m.count() / p.samples; });
    for (std::size_t axis = 0; axis < 3; ++axis) {
        gas.temperature[axis] =
            q([&](const MomentSums& m, const ProfilePool&) { return m.temperature(axis, mass); });
        gas.kurtosis[axis] =
            q([&](const MomentSums& m, const ProfilePool&) { return m.kurtosis(axis); });
    }
    gas.mean_temperature =
        q([&](const MomentSums& m, const ProfilePool&) { return m.temperature(mass); });
    gas.anisotropy = q([&](const MomentSums& m, const ProfilePool&) {
        return m.temperature(2, mass) / m.temperature(0, mass);
    });
    return gas;
}

Estimate temperature_ratio(const std::vector<ProfilePool>& batches, const Layout& layout,
                           const System& system, const HeightWindow& window) {
    return estimate(batches, layout.bin_count, [&](const ProfilePool& pool) {
        return window_sums(pool, layout, kSmall, window).temperature(system.species[kSmall].mass) /
               window_sums(pool, layout, kLarge, window).temperature(system.species[kLarge].mass);
    });
}

// The bottom of the first bin, from the floor up, where the solid fraction of both
// species together falls to kDenseBed.
double bed_top(const ProfilePool& pool, const Layout& layout, const System& system) {
    const double layer = system.container.floor_area() * layout.bin_height;
    for (std::size_t b = 0; b < layout.bin_count; ++b) {
        double solid = 0;
        for (std::size_t i = 0; i < 2; ++i) {
            const double r = system.species[i].radius;
            solid += pool.bins[i * layout.bin_count + b].count() / pool.samples * 4.0 / 3.0 *
                     std::numbers::pi * r * r * r / layer;
        }
        if (solid <= kDenseBed) return static_cast<double>(b) * layout.bin_height;
    }
    return static_cast<double>(layout.bin_count) * layout.bin_height;
}

// Heights from the densest bin above the bed's top (below it the floor's own layer
// thins the gas) up to the last bin, going up, with kFitCount centres.
HeightWindow fit_window(const ProfilePool& pool, const Layout& layout, std::size_t species,
                        double bed_top) {
    const auto count = [&](std::size_t b) {
        return pool.bins[species * layout.bin_count + b].count();
    };
    std::size_t densest = layout.bin_count;
    for (std::size_t b = 0; b < layout.bin_count; ++b)
        if (layout.centre(b) >= bed_top &&
            (densest == layout.bin_count || count(b) > count(densest)))
            densest = b;
    const double from = static_cast<double>(densest) * layout.bin_height;
    HeightWindow w{from, from};
    for (std::size_t b = densest; b < layout.bin_count; ++b) {
        if (count(b) < kFitCount) break;
        w.to = static_cast<double>(b + 1) * layout.bin_height;
    }
    return w;
}

// -m g / slope of ln n(z), by least squares weighted by the centres in each bin (the
// variance of ln n is 1/n); NaN with fewer than 3 bins.
double barometric_temperature(const ProfilePool& pool, const Layout& layout, std::size_t species,
                              const HeightWindow& window, double mass, double gravity) {
    Eigen::Matrix2d normal = Eigen::Matrix2d::Zero();
    Eigen::Vector2d right = Eigen::Vector2d::Zero();
    int used = 0;
    for (std::size_t b = 0; b < layout.bin_count; ++b) {
        const double n = pool.bins[species * layout.bin_count + b].count();
        if (!layout.inside(b, window) || n <= 0) continue;
        const Eigen::Vector2d row(1.0, layout.centre(b));
        normal += n * row * row.transpose();
        right += n * std::log(n) * row;
        ++used;
    }
    if (used < 3) return std::numeric_limits<double>::quiet_NaN();
    const double slope = normal.ldlt().solve(right)[1];
    return slope < 0 ? -mass * gravity / slope : std::numeric_limits<double>::infinity();
}

// exp(-m g h / T) (1 - exp(-m g H / T)): the share of a barometric column of temperature T
// above an open floor that lies in the hole's band.
double barometric_share(const System& system, double mass, double temperature) {
    const Container& c = system.container;
    const double a = mass * system.gravity / temperature;
    return std::exp(-a * c.hole_z_min()) * -std::expm1(-a * c.hole_height);
}

// The GF model's outflow per sphere in the hole's band: W sqrt(pi T / 8 m) / Omega.
double gf_rate_per_band_sphere(const System& system, double mass, double temperature) {
    const Container& c = system.container;
    return c.hole_width * std::sqrt(std::numbers::pi * temperature / (8 * mass)) / c.floor_area();
}

Barometric barometric(const std::vector<ProfilePool>& batches, const Layout& layout,
                      const System& system, std::size_t species, const HeightWindow& whole,
                      const HeightWindow& hole) {
    const double mass = system.species[species].mass;
    const ProfilePool all = total(batches, layout.bin_count);
    Barometric b;
    b.bed_top = bed_top(all, layout, system);
    b.fitted = fit_window(all, layout, species, b.bed_top);
    b.fitted_temperature = estimate(batches, layout.bin_count, [&](const ProfilePool& pool) {
        return barometric_temperature(pool, layout, species, b.fitted, mass, system.gravity);
    });
    b.kinetic_temperature = estimate(batches, layout.bin_count, [&](const ProfilePool& pool) {
        return window_sums(pool, layout, species, b.fitted).temperature(mass);
    });
    b.hole_share = estimate(batches, layout.bin_count, [&](const ProfilePool& pool) {
        return window_sums(pool, layout, species, hole).count() /
               window_sums(pool, layout, species, whole).count();
    });
    b.barometric_hole_share = estimate(batches, layout.bin_count, [&](const ProfilePool& pool) {
        return barometric_share(system, mass,
                                window_sums(pool, layout, species, whole).temperature(mass));
    });
    return b;
}

StateTemperature state_temperature(const std::array<int, 2>& low,
                                   const std::vector<ProfilePool>& batches, const Layout& layout,
                                   const System& system, const HeightWindow& whole,
                                   const HeightWindow& hole, const TemperatureModel& law) {
    const ProfilePool all = total(batches, layout.bin_count);
    StateTemperature s;
    s.low = low;
    s.samples = all.samples;
    for (int i = 0; i < 2; ++i)
        s.mean_population[i] = all.population_sum[i] / all.samples;
    s.model = law(s.mean_population[0], s.mean_population[1]);
    s.mixture = estimate(batches, layout.bin_count, [&](const ProfilePool& pool) {
        double energy = 0, count = 0;
        for (std::size_t i = 0; i < 2; ++i) {
            const MomentSums m = window_sums(pool, layout, i, whole);
            if (m.count() == 0) continue;
            energy += m.count() * m.temperature(system.species[i].mass);
            count += m.count();
        }
        return energy / count;
    });
    for (std::size_t i = 0; i < 2; ++i) {
        const double mass = system.species[i].mass;
        for (auto [window, out] : {std::pair{&whole, &s.whole[i]}, std::pair{&hole, &s.hole[i]}})
            *out = estimate(batches, layout.bin_count, [&](const ProfilePool& pool) {
                return window_sums(pool, layout, i, *window).temperature(mass);
            });
    }
    return s;
}

// ln T = ln scale + exponent ln T_law over the states, weighted by the centres seen.
TemperatureFit fit_temperature(const std::vector<StateTemperature>& states, const GasPools& pools,
                               std::size_t species, const Layout& layout,
                               const HeightWindow& whole) {
    Eigen::Matrix2d normal = Eigen::Matrix2d::Zero();
    Eigen::Vector2d right = Eigen::Vector2d::Zero();
    TemperatureFit fit;
    for (const StateTemperature& s : states) {
        const double n =
            window_sums(total(pools.by_state.at(s.low), layout.bin_count), layout, species, whole)
                .count();
        const double t = s.whole[species].value;
        if (n < kFitCount || !(t > 0) || !(s.model > 0)) continue;
        const Eigen::Vector2d row(1.0, std::log(s.model));
        normal += n * row * row.transpose();
        right += n * std::log(t) * row;
        ++fit.bins;
    }
    if (fit.bins < 2) return fit;
    const Eigen::Vector2d solution = normal.ldlt().solve(right);
    fit.scale = std::exp(solution[0]);
    fit.exponent = solution[1];
    return fit;
}

} // namespace

GasPools pool_profiles(std::span<const ProfileSample> samples, std::size_t bin_count,
                       double bin_height, double from, double to, std::size_t batches,
                       std::array<int, 2> state_widths) {
    GasPools pools;
    pools.bin_count = bin_count;
    pools.bin_height = bin_height;
    pools.from = from;
    pools.to = to;
    pools.state_widths = state_widths;
    pools.batch_time = (to - from) / static_cast<double>(batches);
    for (auto& side : pools.by_side)
        side.assign(batches, empty_pool(bin_count));
    for (const ProfileSample& sample : samples) {
        if (sample.time < from || sample.time > to) continue;
        ++pools.samples;
        const auto batch = std::min(
            batches - 1, static_cast<std::size_t>((sample.time - from) / pools.batch_time));
        for (std::size_t side = 0; side < 2; ++side) {
            const std::array<int, 2> n = compartment_populations(sample, side, bin_count);
            add_compartment(pools.by_side[side][batch], sample, side, bin_count, n);
            std::vector<ProfilePool>& state = pools.by_state[state_bin(n, state_widths)];
            if (state.empty()) state.assign(batches, empty_pool(bin_count));
            add_compartment(state[batch], sample, side, bin_count, n);
        }
    }
    if (pools.samples == 0)
        throw InputError("no profile sample lies in t = [" + std::to_string(from) + ", " +
                         std::to_string(to) + "]");
    return pools;
}

GasCheck check_gas(const GasPools& pools, const System& system,
                   const TemperatureModel& temperature_law, double min_samples) {
    const Layout layout{pools.bin_count, pools.bin_height};
    const Container& c = system.container;
    GasCheck check;
    check.whole = {0, c.height};
    check.hole = {c.hole_z_min(), c.hole_z_max()};
    for (std::size_t side = 0; side < 2; ++side) {
        const std::vector<ProfilePool>& batches = pools.by_side[side];
        for (std::size_t i = 0; i < 2; ++i) {
            const double mass = system.species[i].mass;
            check.gas_whole[side][i] = species_gas(batches, layout, i, mass, check.whole);
            check.gas_hole[side][i] = species_gas(batches, layout, i, mass, check.hole);
            check.barometric[side][i] =
                barometric(batches, layout, system, i, check.whole, check.hole);
        }
        check.equipartition_whole[side] = temperature_ratio(batches, layout, system, check.whole);
        check.equipartition_hole[side] = temperature_ratio(batches, layout, system, check.hole);
    }
    for (const auto& [low, batches] : pools.by_state)
        if (total(batches, layout.bin_count).samples >= min_samples)
            check.states.push_back(state_temperature(low, batches, layout, system, check.whole,
                                                     check.hole, temperature_law));
    for (std::size_t i = 0; i < 2; ++i)
        check.fits[i] = fit_temperature(check.states, pools, i, layout, check.whole);
    return check;
}

HeightProfile height_profile(const GasPools& pools, const System& system, std::size_t side,
                             std::size_t species) {
    const Layout layout{pools.bin_count, pools.bin_height};
    const ProfilePool all = total(pools.by_side[side], layout.bin_count);
    const double mass = system.species[species].mass;
    constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
    HeightProfile profile;
    for (std::size_t b = 0; b < layout.bin_count; ++b) {
        const MomentSums& m = all.bins[species * layout.bin_count + b];
        profile.height.push_back(layout.centre(b));
        profile.density.push_back(m.count() / all.samples / layout.bin_height);
        std::array<double, 3> t{kNaN, kNaN, kNaN};
        if (m.count() >= 2)
            for (std::size_t axis = 0; axis < 3; ++axis)
                t[axis] = m.temperature(axis, mass);
        profile.temperature.push_back(t);
    }
    return profile;
}

double gf_outflow(const System& system, int species, double population, double temperature) {
    if (!(population > 0) || !(temperature > 0)) return 0;
    const double mass = system.species[species].mass;
    return gf_rate_per_band_sphere(system, mass, temperature) * population *
           barometric_share(system, mass, temperature);
}

OutflowModel measured_outflow(const GasPools& pools, const System& system, OutflowStep step) {
    // What each state bin measured, per species: T (whole), the band's share, T and mean
    // |v_x| there.
    struct Measured {
        std::array<double, 2> temperature{}, share{}, hole_temperature{}, hole_abs_vx{};
    };
    const Layout layout{pools.bin_count, pools.bin_height};
    const Container& c = system.container;
    const HeightWindow whole{0, c.height}, hole{c.hole_z_min(), c.hole_z_max()};
    auto table = std::make_shared<std::map<std::array<int, 2>, Measured>>();
    for (const auto& [low, batches] : pools.by_state) {
        const ProfilePool all = total(batches, layout.bin_count);
        Measured m;
        for (std::size_t i = 0; i < 2; ++i) {
            const double mass = system.species[i].mass;
            const MomentSums w = window_sums(all, layout, i, whole);
            const MomentSums h = window_sums(all, layout, i, hole);
            if (w.count() < 2 || h.count() < 2) continue;
            m.temperature[i] = w.temperature(mass);
            m.share[i] = h.count() / w.count();
            m.hole_temperature[i] = h.temperature(mass);
            m.hole_abs_vx[i] = h.mean_abs_vx();
        }
        (*table)[low] = m;
    }
    const std::array<int, 2> widths = pools.state_widths;
    return [table, widths, step, system](int i, double n_small, double n_large) {
        const std::array<int, 2> n{static_cast<int>(n_small), static_cast<int>(n_large)};
        const auto found = table->find(state_bin(n, widths));
        if (found == table->end()) return 0.0;
        const Measured& m = found->second;
        const double population = i == kSmall ? n_small : n_large;
        const Container& box = system.container;
        const double mass = system.species[i].mass;
        switch (step) {
        case OutflowStep::MeasuredTemperature:
            return gf_outflow(system, i, population, m.temperature[i]);
        case OutflowStep::MeasuredHoleShare:
            return gf_rate_per_band_sphere(system, mass, m.hole_temperature[i]) * population *
                   m.share[i];
        case OutflowStep::Effusion:
            return population * m.share[i] * box.hole_width * m.hole_abs_vx[i] /
                   (2 * box.floor_area());
        }
        return 0.0;
    };
}

} // namespace granclock
