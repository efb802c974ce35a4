#include "state_check.hpp"

#include "sphere_grid.hpp"

#include "granclock/errors.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace granclock::detail {
namespace {

// What round-off may leave of a contact: distances are compared with this slack relative
// to the box size (walls) or to the contact distance (pairs).
constexpr double kRoundOff = 1e-9;

[[noreturn]] void refuse(std::size_t sphere, const double* x, const std::string& what) {
    char where[128];
    std::snprintf(where, sizeof where, "sphere %zu at (%.6g, %.6g, %.6g): ", sphere, x[0], x[1],
                  x[2]);
    throw InputError(std::string(where) + what);
}

void check_counts(const System& system, const EngineState& state) {
    const std::size_t n = state.species.size();
    if (state.position.size() != 3 * n || state.velocity.size() != 3 * n ||
        state.since_last_collision.size() != n)
        throw InputError("the state's arrays do not match its " + std::to_string(n) + " spheres");
    for (int s : {kSmall, kLarge}) {
        const auto count = std::count(state.species.begin(), state.species.end(), s);
        if (count != system.species[s].count)
            throw InputError("the state holds " + std::to_string(count) + " " +
                             (s == kSmall ? "small" : "large") + " spheres, the run " +
                             std::to_string(system.species[s].count));
    }
}

bool finite(const double* v) {
    return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
}

// Distance from (y, z) to the solid part of the divider, where the sphere's centre lies
// dx from its plane: the sphere must not reach it.
bool clear_of_divider(const Container& box, const double* x, double radius, double slack) {
    const double dx = std::abs(x[0] - box.divider_x());
    if (dx >= radius - slack) return true;
    const double in_plane = std::sqrt(radius * radius - dx * dx);
    const double to_rim = std::min({x[1] - box.hole_y_min(), box.hole_y_max() - x[1],
                                    x[2] - box.hole_z_min(), box.hole_z_max() - x[2]});
    return to_rim >= in_plane - slack;
}

std::string placement_fault(const System& system, const double* x, double radius,
                            double floor_height) {
    const Container& box = system.container;
    const double slack = kRoundOff * std::max({box.length(), box.depth, box.height});
    if (x[0] < radius - slack || x[0] > box.length() - radius + slack || x[1] < radius - slack ||
        x[1] > box.depth - radius + slack || x[2] < floor_height + radius - slack ||
        x[2] > box.height - radius + slack)
        return "lies outside the box";
    if (!clear_of_divider(box, x, radius, slack)) return "crosses the divider outside the hole";
    return {};
}

} // namespace

void check_state(const System& system, const EngineState& state, double floor_height) {
    check_counts(system, state);
    SphereGrid grid(2 * system.max_radius(), system, state.species, state.position);
    for (std::size_t i = 0; i < state.species.size(); ++i) {
        const double* x = &state.position[3 * i];
        const double radius = system.species[state.species[i]].radius;
        if (!finite(x) || !finite(&state.velocity[3 * i]) ||
            std::isnan(state.since_last_collision[i]))
            refuse(i, x, "a position, velocity or collision time is not a finite number");
        if (state.since_last_collision[i] < 0)
            refuse(i, x, "its time since its last collision is negative");
        if (const std::string fault = placement_fault(system, x, radius, floor_height);
            !fault.empty())
            refuse(i, x, fault);
        if (const int other = grid.overlapping(x, radius, 2 * kRoundOff); other >= 0)
            refuse(i, x, "overlaps sphere " + std::to_string(other));
        grid.insert(static_cast<int>(i));
    }
}

} // namespace granclock::detail
