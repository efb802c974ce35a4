// Contact predictions between one sphere in free flight and the fixed parts of the
// container: side walls, ceiling, the divider's face and the hole's edges and corners.
// Times are measured from the moment the motion is given (tau = 0).
#pragma once

#include "granclock/engine_types.hpp"
#include "granclock/system.hpp"
#include "polynomial.hpp"

#include <array>
#include <cstdint>

namespace granclock::detail {

using Vec3 = std::array<double, 3>;

// A sphere's centre p + v tau - (g/2) tau^2 z-hat.
struct Motion {
    Vec3 p;
    Vec3 v;
    double g;
};

// The fixed parts of the container. The divider's parts follow the face in the order
// of ContainerGeometry's divider numbering: edges along y at z_min, z_max; edges along z
// at y_min, y_max; corners (y_min|y_max) x (z_min|z_max), y varying fastest.
enum class WallPart : std::uint8_t {
    XLow,
    XHigh,
    YLow,
    YHigh, // the outer side walls x = 0, x = L, y = 0, y = depth
    Ceiling,
    Floor,
    DividerFace,
    EdgeZMin,
    EdgeZMax,
    EdgeYMin,
    EdgeYMax,
    CornerYMinZMin,
    CornerYMaxZMin,
    CornerYMinZMax,
    CornerYMaxZMax,
};

// The event type each part's contacts count as.
inline constexpr EventType event_type_of(WallPart part) {
    if (part <= WallPart::YHigh) return EventType::SideWall;
    if (part == WallPart::Ceiling) return EventType::Ceiling;
    if (part == WallPart::Floor) return EventType::Floor;
    if (part == WallPart::DividerFace) return EventType::DividerFace;
    return part <= WallPart::EdgeYMax ? EventType::HoleEdge : EventType::HoleCorner;
}

struct WallContact {
    double tau = kNever;
    WallPart part = WallPart::XLow;
};

// Which side walls a cell is next to (the near_mask of side_walls), one bit a wall.
inline constexpr std::uint8_t kNearXLow = 1, kNearXHigh = 2, kNearYLow = 4, kNearYHigh = 8;
inline constexpr std::uint8_t kNearSideWalls = kNearXLow | kNearXHigh | kNearYLow | kNearYHigh;

class ContainerGeometry {
  public:
    explicit ContainerGeometry(const Container& container) : c_(container) {}

    // Flat walls of the outer box: the four sides (time of first approach to contact).
    WallContact side_walls(const Motion& m, double radius, std::uint8_t near_mask) const;
    double ceiling(const Motion& m, double radius) const;
    // The divider: its solid face and, when the sphere is near the hole's rim, the edges
    // and corners; contacts later than `horizon` are not looked for.
    WallContact divider(const Motion& m, double radius, double horizon, bool near_rim) const;

    // Unit normal of a fixed part (the floor's too) at contact, pointing from the part to
    // the centre.
    Vec3 normal(WallPart part, const Vec3& centre) const;

  private:
    double edge_contact(const Motion& m, double radius, double horizon, int edge, int& which) const;
    double corner_contact(const Motion& m, double radius, double from, double horizon,
                          int corner) const;
    Vec3 corner_point(int corner) const;

    Container c_;
};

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
