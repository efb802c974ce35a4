// What every run must keep, checked from outside the engine: the collision laws
// (momentum, the restitution law, tangential velocities) and containment (no overlap,
// inside the box, through the divider only within the hole).
#pragma once

#include <catch2/catch.hpp>

#include "granclock/simulator.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace granclock::testing {

// Largest violation (in r1) of: no overlap, inside the box, through the divider only
// within the hole.
inline double worst_violation(const Simulator& sim) {
    const System& s = sim.system();
    const Container& c = s.container;
    const int n = sim.particle_count();
    std::vector<std::array<double, 3>> x(n);
    std::vector<double> r(n);
    for (int i = 0; i < n; ++i)
        x[i] = sim.position_of(i), r[i] = s.species[sim.species_of(i)].radius;
    double worst = 0;
    for (int i = 0; i < n; ++i) {
        const double floor = sim.floor_height();
        worst =
            std::max({worst, r[i] - x[i][0], x[i][0] + r[i] - c.length(), r[i] - x[i][1],
                      x[i][1] + r[i] - c.depth, floor + r[i] - x[i][2], x[i][2] + r[i] - c.height});
        const double dx = std::abs(x[i][0] - c.divider_x());
        if (dx < r[i]) { // cut by the divider's plane: the cut disc must lie in the hole
            const double rho = std::sqrt(r[i] * r[i] - dx * dx);
            worst =
                std::max({worst, c.hole_y_min() - (x[i][1] - rho), x[i][1] + rho - c.hole_y_max(),
                          c.hole_z_min() - (x[i][2] - rho), x[i][2] + rho - c.hole_z_max()});
        }
        for (int j = i + 1; j < n; ++j) {
            const double d = std::hypot(x[i][0] - x[j][0], x[i][1] - x[j][1], x[i][2] - x[j][2]);
            worst = std::max(worst, r[i] + r[j] - d);
        }
    }
    return worst;
}

// The worst departures from the collision laws seen by check_law, and how many
// collisions of each kind it saw.
struct LawChecker {
    const System* system;
    const Simulator* sim;
    int pairs = 0, walls = 0, floors = 0;
    int inelastic = 0; // collisions with a coefficient below 1 (not made elastic by TC)
    double worst_momentum = 0, worst_normal = 0, worst_tangent = 0;
};

// Momentum kept, and the normal and tangential rules obeyed, to round-off.
inline void check_laws_held(const LawChecker& k) {
    CHECK(k.worst_momentum < 1e-12);
    CHECK(k.worst_normal < 1e-11);
    CHECK(k.worst_tangent < 1e-11);
}

inline double dot(const std::array<double, 3>& a, const std::array<double, 3>& b) {
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

// The floor's rule v' = (1 + e) u - e v at the floor's speed u: v_b (zero-amplitude and
// saw-tooth floors) or -v_b as well (the triangle floor, and its limit of vanishing
// amplitude, in which a hit on the falling floor may be followed at once by one on the
// rising floor). The smallest departure from the rules the floor allows.
inline double floor_rule_departure(const System& system, double e, double v, double v_after) {
    const double u = system.drive.floor_speed();
    const auto bounce = [](double coefficient, double floor_speed, double speed) {
        return speed < floor_speed ? (1 + coefficient) * floor_speed - coefficient * speed : speed;
    };
    double worst = std::abs(v_after - bounce(e, u, v));
    if (system.drive.kind() != DriveKind::Triangle) return worst;
    const double falling = bounce(e, -u, v);
    const double follow_up = system.restitution.contact_duration > 0 ? 1 : system.restitution.wall;
    for (const double candidate : {falling, bounce(follow_up, u, falling)})
        worst = std::min(worst, std::abs(v_after - candidate));
    return worst;
}

// A Simulator::CollisionObserver, with a LawChecker as its user data. The floor's rule
// is the moving floor's (every drive but the thermal and sinusoidal ones).
inline void check_law(const Simulator::CollisionRecord& c, void* user) {
    auto& k = *static_cast<LawChecker*>(user);
    const auto& species = k.system->species;
    const double ma = species[k.sim->species_of(c.a)].mass;
    if (c.restitution < 1) ++k.inelastic;
    if (c.type == EventType::Pair) {
        ++k.pairs;
        const double mb = species[k.sim->species_of(c.b)].mass;
        std::array<double, 3> rel_before, rel_after;
        for (int d = 0; d < 3; ++d) {
            const double p_before = ma * c.va_before[d] + mb * c.vb_before[d];
            const double p_after = ma * c.va_after[d] + mb * c.vb_after[d];
            k.worst_momentum =
                std::max(k.worst_momentum, std::abs(p_after - p_before) / (1 + std::abs(p_before)));
            rel_before[d] = c.va_before[d] - c.vb_before[d];
            rel_after[d] = c.va_after[d] - c.vb_after[d];
        }
        const double vn = dot(rel_before, c.normal), vn_after = dot(rel_after, c.normal);
        k.worst_normal = std::max(k.worst_normal, std::abs(vn_after + c.restitution * vn));
        for (int d = 0; d < 3; ++d)
            k.worst_tangent =
                std::max(k.worst_tangent, std::abs((rel_after[d] - vn_after * c.normal[d]) -
                                                   (rel_before[d] - vn * c.normal[d])));
        return;
    }
    const double vn = dot(c.va_before, c.normal), vn_after = dot(c.va_after, c.normal);
    if (c.type == EventType::Floor) {
        ++k.floors;
        k.worst_normal =
            std::max(k.worst_normal, floor_rule_departure(*k.system, c.restitution, vn, vn_after));
    } else {
        ++k.walls;
        k.worst_normal = std::max(k.worst_normal, std::abs(vn_after + c.restitution * vn));
    }
    for (int d = 0; d < 3; ++d)
        k.worst_tangent =
            std::max(k.worst_tangent, std::abs((c.va_after[d] - vn_after * c.normal[d]) -
                                               (c.va_before[d] - vn * c.normal[d])));
}

} // namespace granclock::testing
