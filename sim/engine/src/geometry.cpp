#include "geometry.hpp"

#include <algorithm>
#include <cmath>

namespace granclock::detail {

double time_to_fall_to(double z, double vz, double g, double level) {
    // level = z + vz tau - g tau^2 / 2; the root after the apex.
    const double drop = z - level;
    const double disc = std::max(0.0, vz * vz + 2.0 * g * drop);
    const double root = std::sqrt(disc);
    if (vz + root <= 0) return 0.0;
    // (vz + root) / g, written to avoid cancellation when vz < 0 and drop is tiny.
    if (vz >= 0) return (vz + root) / g;
    return drop > 0 ? 2.0 * drop / (root - vz) : 0.0;
}

double time_to_rise_to(double z, double vz, double g, double level) {
    if (vz <= 0) return kNever;
    const double climb = level - z;
    if (climb <= 0) return 0.0;
    const double disc = vz * vz - 2.0 * g * climb;
    if (disc < 0) return kNever;
    return 2.0 * climb / (vz + std::sqrt(disc)); // the earlier root, without cancellation
}

WallContact ContainerGeometry::side_walls(const Motion& m, double radius,
                                          std::uint8_t near_mask) const {
    WallContact best;
    auto consider = [&](double tau, WallPart part) {
        if (tau < best.tau) best = {tau, part};
    };
    if ((near_mask & kNearXLow) && m.v[0] < 0)
        consider(time_to_reach(m.p[0], m.v[0], radius), WallPart::XLow);
    if ((near_mask & kNearXHigh) && m.v[0] > 0)
        consider(time_to_reach(m.p[0], m.v[0], c_.length() - radius), WallPart::XHigh);
    if ((near_mask & kNearYLow) && m.v[1] < 0)
        consider(time_to_reach(m.p[1], m.v[1], radius), WallPart::YLow);
    if ((near_mask & kNearYHigh) && m.v[1] > 0)
        consider(time_to_reach(m.p[1], m.v[1], c_.depth - radius), WallPart::YHigh);
    return best;
}

double ContainerGeometry::ceiling(const Motion& m, double radius) const {
    return time_to_rise_to(m.p[2], m.v[2], m.g, c_.height - radius);
}

namespace {

bool inside_open_interval(double v, double lo, double hi) {
    return v > lo && v < hi;
}

// Divider part numbers (0 the face, 1..4 edges, 5..8 corners) as wall parts.
WallPart divider_part(int which) {
    return static_cast<WallPart>(static_cast<int>(WallPart::DividerFace) + which);
}

} // namespace

WallContact ContainerGeometry::divider(const Motion& m, double radius, double horizon,
                                       bool near_rim) const {
    WallContact best;
    best.part = WallPart::DividerFace;
    const double x_wall = c_.divider_x();
    const double offset = m.p[0] - x_wall;

    // The face: the sphere, wholly on one side, reaches the plane with its centre's
    // projection on the solid part (outside the open hole).
    if (std::abs(offset) >= radius * (1 - 1e-12) && m.v[0] != 0 && (m.v[0] > 0) == (offset < 0)) {
        const double level = offset < 0 ? x_wall - radius : x_wall + radius;
        const double tau = time_to_reach(m.p[0], m.v[0], level);
        if (tau <= horizon) {
            const Vec3 at = position_at(m, tau);
            const bool in_hole = inside_open_interval(at[1], c_.hole_y_min(), c_.hole_y_max()) &&
                                 inside_open_interval(at[2], c_.hole_z_min(), c_.hole_z_max());
            if (!in_hole) best = {tau, WallPart::DividerFace};
        }
    }
    if (!near_rim) return best;
    for (int edge = 1; edge <= 4; ++edge) {
        int which = edge;
        const double tau = edge_contact(m, radius, std::min(horizon, best.tau), edge, which);
        if (tau < best.tau) best = {tau, divider_part(which)};
    }
    return best;
}

Vec3 ContainerGeometry::corner_point(int corner) const {
    const int k = corner - 5;
    return {c_.divider_x(), (k & 1) ? c_.hole_y_max() : c_.hole_y_min(),
            (k & 2) ? c_.hole_z_max() : c_.hole_z_min()};
}

// Edges 1, 2 run along y at z = z_min, z_max; edges 3, 4 run along z at y = y_min, y_max.
// A contact with the infinite line whose foot lies beyond the segment is a contact with
// the corner at that end, which can only come later: it is searched from there on.
double ContainerGeometry::edge_contact(const Motion& m, double radius, double horizon, int edge,
                                       int& which) const {
    const bool along_y = edge <= 2;
    const double fixed = edge == 1   ? c_.hole_z_min()
                         : edge == 2 ? c_.hole_z_max()
                         : edge == 3 ? c_.hole_y_min()
                                     : c_.hole_y_max();
    Polynomial parts[2];
    parts[0] = {{m.p[0] - c_.divider_x(), m.v[0]}, 1};
    if (along_y)
        parts[1] = {{m.p[2] - fixed, m.v[2], -0.5 * m.g}, 2};
    else
        parts[1] = {{m.p[1] - fixed, m.v[1]}, 1};
    Polynomial gap = squared_norm(parts, 2);
    gap.c[0] -= radius * radius;

    const double tau = first_contact(gap, 0.0, horizon);
    if (tau == kNever) return kNever;
    const Vec3 at = position_at(m, tau);
    const double along = along_y ? at[1] : at[2];
    const double lo = along_y ? c_.hole_y_min() : c_.hole_z_min();
    const double hi = along_y ? c_.hole_y_max() : c_.hole_z_max();
    if (along >= lo && along <= hi) return tau;

    // Past an end of the segment: the corner there.
    const bool high_end = along > hi;
    const int corner = along_y ? 5 + (high_end ? 1 : 0) + (edge == 2 ? 2 : 0)
                               : 5 + (edge == 4 ? 1 : 0) + (high_end ? 2 : 0);
    const double tau_corner = corner_contact(m, radius, tau, horizon, corner);
    if (tau_corner != kNever) which = corner;
    return tau_corner;
}

double ContainerGeometry::corner_contact(const Motion& m, double radius, double from,
                                         double horizon, int corner) const {
    const Vec3 q = corner_point(corner);
    Polynomial parts[3] = {{{m.p[0] - q[0], m.v[0]}, 1},
                           {{m.p[1] - q[1], m.v[1]}, 1},
                           {{m.p[2] - q[2], m.v[2], -0.5 * m.g}, 2}};
    Polynomial gap = squared_norm(parts, 3);
    gap.c[0] -= radius * radius;
    return first_contact(gap, from, horizon);
}

Vec3 ContainerGeometry::normal(WallPart part, const Vec3& centre) const {
    switch (part) {
    case WallPart::XLow:
        return {1, 0, 0};
    case WallPart::XHigh:
        return {-1, 0, 0};
    case WallPart::YLow:
        return {0, 1, 0};
    case WallPart::YHigh:
        return {0, -1, 0};
    case WallPart::Ceiling:
        return {0, 0, -1};
    case WallPart::Floor:
        return {0, 0, 1};
    default:
        break;
    }
    const int which = static_cast<int>(part) - static_cast<int>(WallPart::DividerFace);
    Vec3 d{centre[0] - c_.divider_x(), 0, 0};
    if (part == WallPart::DividerFace) return {d[0] < 0 ? -1.0 : 1.0, 0, 0};
    if (which <= 2) {
        d[2] = centre[2] - (which == 1 ? c_.hole_z_min() : c_.hole_z_max());
    } else if (which <= 4) {
        d[1] = centre[1] - (which == 3 ? c_.hole_y_min() : c_.hole_y_max());
    } else {
        const Vec3 q = corner_point(which);
        d = {centre[0] - q[0], centre[1] - q[1], centre[2] - q[2]};
    }
    const double norm = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    return {d[0] / norm, d[1] / norm, d[2] / norm};
}

} // namespace granclock::detail
