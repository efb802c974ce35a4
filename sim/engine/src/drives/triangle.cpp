// The symmetric saw-tooth, a triangle wave: the floor rises at v_b from z = 0 to the
// amplitude A, then falls back at v_b, with period 2A / v_b. A = 0 is its limit of
// vanishing amplitude: the floor stays at z = 0 and each hit meets it rising or falling
// with the odds a falling sphere has of meeting either piece.
#include "../placement.hpp"
#include "piecewise_linear.hpp"

namespace granclock::detail {
namespace {

class TriangleFloor final : public PiecewiseLinearFloor {
  public:
    explicit TriangleFloor(const System& s)
        : PiecewiseLinearFloor(pieces(s.drive), 2 * rise_time(s.drive), s.drive.amplitude()) {}

  private:
    static double rise_time(const Drive& d) { return d.amplitude() / d.floor_speed(); }
    static std::vector<FloorPiece> pieces(const Drive& d) {
        const double rise = rise_time(d), v = d.floor_speed();
        return {{0.0, rise, 0.0, v}, {rise, rise, d.amplitude(), -v}};
    }
};

// A -> 0 at fixed v_b. The period vanishes, so a sphere falling at speed w arrives at a
// phase spread evenly over it and meets the floor on a piece with odds in proportion to
// how fast it closes on it: w + v_b rising, w - v_b falling (never, for w <= v_b). A hit
// on the falling floor that leaves the sphere slower than v_b is followed at once by one
// from the rising floor: at once, so within t_c and elastic under the TC model.
class TriangleLimitFloor final : public FloorDrive {
  public:
    explicit TriangleLimitFloor(const System& s)
        : speed_(s.drive.floor_speed()),
          follow_up_restitution_(s.restitution.contact_duration > 0 ? 1.0 : s.restitution.wall) {}

    double collide(Vec3& v, double e, const FloorHit&, std::mt19937_64& rng) const override {
        const double w = -v[2];
        const bool falling = w > speed_ && uniform01(rng) * 2 * w < w - speed_;
        if (!falling) return moving_floor_bounce(v, e, speed_);
        moving_floor_bounce(v, e, -speed_);
        if (v[2] < speed_) moving_floor_bounce(v, follow_up_restitution_, speed_);
        return e;
    }

  private:
    double speed_;
    double follow_up_restitution_;
};

} // namespace

std::unique_ptr<FloorDrive> make_triangle_floor(const System& s) {
    if (s.drive.amplitude() == 0) return std::make_unique<TriangleLimitFloor>(s);
    return std::make_unique<TriangleFloor>(s);
}

} // namespace granclock::detail
