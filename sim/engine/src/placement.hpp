// The first state of a run: spheres placed at random without overlap, Maxwellian velocities.
#pragma once

#include "granclock/system.hpp"

#include <cstdint>
#include <random>
#include <vector>

namespace granclock::detail {

struct ParticleSet {
    std::vector<std::uint8_t> species;
    std::vector<double> position; // 3N
    std::vector<double> velocity; // 3N
};

// Uniform in [0, 1) from 53 random bits: the same with every standard library, unlike
// std::uniform_real_distribution, so that a seed gives the same draws in every build
// (docs/engine.md, "Determinism", says which builds give the same run).
inline double uniform01(std::mt19937_64& rng) {
    return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}
// Standard normal by Box-Muller, without a cached second value (the state is the engine's).
double standard_normal(std::mt19937_64& rng);

// Throws InputError when the spheres do not fit.
ParticleSet place_initial(const System& system, const InitialState& initial, std::mt19937_64& rng);

} // namespace granclock::detail
