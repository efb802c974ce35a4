#include "placement.hpp"

#include "sphere_grid.hpp"

#include "granclock/errors.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

namespace granclock::detail {

double standard_normal(std::mt19937_64& rng) {
    const double u1 = 1.0 - uniform01(rng); // in (0, 1]
    const double u2 = uniform01(rng);
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

namespace {

// Top of the placement region: room for the spheres at a packing fraction of about 0.2.
double automatic_fill_height(const System& system, const InitialState& initial) {
    double volume = 0;
    for (int s = 0; s < 2; ++s) {
        const double share = std::max(initial.left_fraction[s], 1 - initial.left_fraction[s]);
        const double r = system.species[s].radius;
        volume += share * system.species[s].count * 4.0 / 3.0 * std::numbers::pi * r * r * r;
    }
    const double height = volume / 0.2 / system.container.floor_area() + 2 * system.max_radius();
    return std::min(system.container.height, std::max(height, 4 * system.max_radius()));
}

} // namespace

ParticleSet place_initial(const System& system, const InitialState& initial, std::mt19937_64& rng) {
    const Container& box = system.container;
    const double top =
        initial.fill_height > 0 ? initial.fill_height : automatic_fill_height(system, initial);
    ParticleSet set;
    SphereGrid grid(2 * system.max_radius(), system, set.species, set.position);
    // Placed spheres keep a hair of room between them: a first state never starts in contact.
    constexpr double kApart = -1e-9;
    // Large spheres first: they are the hard ones to fit.
    for (int s : {kLarge, kSmall}) {
        const Species& species = system.species[s];
        const double r = species.radius;
        const int on_left = static_cast<int>(std::lround(initial.left_fraction[s] * species.count));
        for (int k = 0; k < species.count; ++k) {
            const bool left = k < on_left;
            const double x_min = left ? r : box.divider_x() + r;
            const double x_max = left ? box.divider_x() - r : box.length() - r;
            if (x_max <= x_min || box.depth <= 2 * r || top <= 2 * r)
                throw InputError("initial state: spheres of radius " + std::to_string(r) +
                                 " do not fit in a compartment below z = " + std::to_string(top));
            double p[3];
            int attempt = 0;
            do {
                if (++attempt > 20000)
                    throw InputError("initial state: cannot place " +
                                     std::to_string(species.count) + " spheres of radius " +
                                     std::to_string(r) +
                                     " without overlap below z = " + std::to_string(top) +
                                     "; lower the counts or raise initial.fill_height");
                p[0] = x_min + (x_max - x_min) * uniform01(rng);
                p[1] = r + (box.depth - 2 * r) * uniform01(rng);
                p[2] = r + (top - 2 * r) * uniform01(rng);
            } while (grid.overlapping(p, r, kApart) >= 0);
            const int index = static_cast<int>(set.species.size());
            set.species.push_back(static_cast<std::uint8_t>(s));
            set.position.insert(set.position.end(), p, p + 3);
            grid.insert(index);
            const double spread = std::sqrt(initial.temperature / species.mass);
            for (int d = 0; d < 3; ++d)
                set.velocity.push_back(spread * standard_normal(rng));
        }
    }
    return set;
}

} // namespace granclock::detail
