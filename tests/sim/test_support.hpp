// Small builders shared by the engine tests.
#pragma once

#include "granclock/scene.hpp"
#include "granclock/simulator.hpp"

#include <vector>

namespace granclock::testing {

// The default container with given restitution; the floor fixed (v_b = 0) unless asked.
inline System plain_system(double e_particle, double e_wall, double vb = 0.0) {
    System s;
    s.restitution = {e_particle, e_wall, 0.0};
    s.drive.kind = DriveKind::ZeroAmplitude;
    s.drive.vb = vb;
    return s;
}

// One small sphere at `x` with velocity `v`.
inline Simulator one_ball(const System& system, std::array<double, 3> x, std::array<double, 3> v) {
    System s = system;
    s.species[kSmall].count = 1;
    s.species[kLarge].count = 0;
    return Simulator::from_particles(s, EngineOptions{}, {kSmall}, {x[0], x[1], x[2]},
                                     {v[0], v[1], v[2]});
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
