// Small builders shared by the engine tests.
#pragma once

#include "granclock/drives.hpp"
#include "granclock/scene.hpp"
#include "granclock/simulator.hpp"

#include <vector>

namespace granclock::testing {

// The default container with given restitution; the floor fixed (v_b = 0) unless asked.
inline System plain_system(double e_particle, double e_wall, double vb = 0.0) {
    System s;
    s.restitution = {e_particle, e_wall, 0.0};
    s.drive = make_drive(DriveKind::ZeroAmplitude, {{DriveValue::Vb, vb}});
    return s;
}

// plain_system with a moving floor of kind `kind`, amplitude A and V_b (floor speed 2 V_b).
inline System driven_system(DriveKind kind, double e_wall, double amplitude, double vb) {
    System s = plain_system(1, e_wall);
    s.drive = make_drive(kind, {{DriveValue::Amplitude, amplitude}, {DriveValue::Vb, vb}});
    return s;
}

// One small sphere at `x` with velocity `v`; `seed` seeds the engine's random numbers
// (the drives that draw them).
inline Simulator one_ball(const System& system, std::array<double, 3> x, std::array<double, 3> v,
                          std::uint64_t seed = 1) {
    System s = system;
    s.species[kSmall].count = 1;
    s.species[kLarge].count = 0;
    return Simulator::from_particles(s, EngineOptions{}, {kSmall}, {x[0], x[1], x[2]},
                                     {v[0], v[1], v[2]}, seed);
}

// A free flight under gravity g that reaches centre `at` with velocity `v_at` after
// `flight`: the contact state integrated back to the start.
struct Throw {
    std::array<double, 3> x0, v0;
};
inline Throw thrown_to(std::array<double, 3> at, std::array<double, 3> v_at, double flight,
                       double g = 1.0) {
    const std::array<double, 3> v0{v_at[0], v_at[1], v_at[2] + g * flight};
    return {{at[0] - v_at[0] * flight, at[1] - v_at[1] * flight,
             at[2] - v_at[2] * flight - 0.5 * g * flight * flight},
            v0};
}

// Advances until the next event of one of the given kinds has been processed; returns
// false if none came before `t_max`.
inline bool run_until_event(Simulator& sim, std::initializer_list<EventType> kinds, double t_max) {
    auto seen = [&] {
        std::uint64_t n = 0;
        for (EventType k : kinds)
            n += sim.stats().of(k);
        return n;
    };
    const std::uint64_t before = seen();
    while (sim.time() < t_max) {
        sim.advance_events(1);
        if (seen() > before) return true;
    }
    return false;
}

} // namespace granclock::testing
