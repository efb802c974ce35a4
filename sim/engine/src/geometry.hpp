// Contact predictions between one sphere in free flight and the fixed parts of the
// container: side walls, ceiling, the divider's face and the hole's edges and corners.
// Times are measured from the moment the motion is given (tau = 0).
#pragma once

#include "granclock/simulator.hpp"
#include "polynomial.hpp"

#include <array>

namespace granclock::detail {

using Vec3 = std::array<double, 3>;

// A sphere's centre p + v tau - (g/2) tau^2 z-hat.
struct Motion {
    Vec3 p;
    Vec3 v;
    double g;
};

struct WallContact {
    double tau = kNever;
    EventType type = EventType::SideWall;
    int which = 0; // side wall 0..3 (x=0, x=L, y=0, y=depth); divider part, see below
};

// Divider parts: 0 the face; 1, 2 the bottom and top edges (along y); 3, 4 the edges at
// y_min and y_max (along z); 5..8 the corners (y_min|y_max) x (z_min|z_max).
inline constexpr int kDividerFace = 0;

class ContainerGeometry {
  public:
    explicit ContainerGeometry(const Container& container) : c_(container) {}

    // Flat walls of the outer box: the four sides (time of first approach to contact).
    WallContact side_walls(const Motion& m, double radius, int near_mask) const;
    double ceiling(const Motion& m, double radius) const;
    // The divider: its solid face and, when the sphere is near the hole's rim, the edges
    // and corners; contacts later than `horizon` are not looked for.
    WallContact divider(const Motion& m, double radius, double horizon, bool near_rim) const;

    // Unit normal of the wall part at contact, pointing from the wall to the centre.
    Vec3 side_wall_normal(int which) const;
    Vec3 divider_normal(int which, const Vec3& centre) const;

  private:
    double edge_contact(const Motion& m, double radius, double horizon, int edge, int& which) const;
    double corner_contact(const Motion& m, double radius, double from, double horizon,
                          int corner) const;
    Vec3 corner_point(int corner) const;

    Container c_;
};

// Bits of ContainerGeometry's `near_mask` for side_walls.
inline constexpr int kNearXLow = 1, kNearXHigh = 2, kNearYLow = 4, kNearYHigh = 8;

// The free-flight state at tau.
inline Vec3 position_at(const Motion& m, double tau) {
    return {m.p[0] + m.v[0] * tau, m.p[1] + m.v[1] * tau,
            m.p[2] + (m.v[2] - 0.5 * m.g * tau) * tau};
}

// First tau >= 0 at which z(tau) = level while moving down, for z above level (or just
// below it and falling): the later root of level = z + v tau - g tau^2 / 2.
double time_to_fall_to(double z, double vz, double g, double level);
// First tau >= 0 at which z(tau) = level while moving up; kNever if it never gets there.
double time_to_rise_to(double z, double vz, double g, double level);
// Time for x + v tau to reach `level`, which the caller picks on the side v points to;
// 0 if x is already (by round-off) past it.
inline double time_to_reach(double x, double v, double level) {
    const double tau = (level - x) / v;
    return tau > 0 ? tau : 0.0;
}

} // namespace granclock::detail
