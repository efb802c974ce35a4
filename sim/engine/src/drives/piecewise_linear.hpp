// A periodic floor made of linear pieces, each moving at a constant speed: the saw-tooth
// (one rising piece, then a drop) and the triangle (a rising piece and a falling one).
// On each piece the gap between a falling sphere and the floor is a quadratic in time,
// so the contact is exact there; the pieces are searched one by one while the sphere is
// low enough to be met.
#pragma once

#include "../floor_drive.hpp"

#include <vector>

namespace granclock::detail {

// One piece of the period: from `offset` into it, for `duration`, the floor starts at
// height `base` and moves at `speed`.
struct FloorPiece {
    double offset;
    double duration;
    double base;
    double speed;
};

class PiecewiseLinearFloor : public FloorDrive {
  public:
    // `pieces` fill the period in order, the first at offset 0; `stroke` is the highest
    // the floor gets.
    PiecewiseLinearFloor(std::vector<FloorPiece> pieces, double period, double stroke)
        : pieces_(std::move(pieces)), period_(period), stroke_(stroke) {}

    double stroke() const override { return stroke_; }
    void set_origin(double origin) override;
    double height_at(double now) const override;
    // A moving floor is searched to the cell's exit, a piece at a time (FloorDrive).
    double met_by(const Motion&, double) const override { return kNever; }
    double contact(const Motion& m, double r, double now, double horizon) const override;
    double collide(Vec3& v, double e, const FloorHit& hit, std::mt19937_64&) const override {
        return moving_floor_bounce(v, e, speed_at(hit.now));
    }

  private:
    // The floor's speed at local time `now`. Within round-off of a turn between two
    // pieces, the faster upwards of the two: the bounce then leaves the sphere rising
    // faster than either floor, so that the next search, whichever piece it puts the
    // turn in, finds the gap opening (with the slower speed, a sphere met by the rising
    // floor just before the top would be met again at once, without end).
    double speed_at(double now) const;
    // The piece that `into` (time into the period) lies on: the last to start by then.
    std::size_t piece_index(double into) const;

    std::vector<FloorPiece> pieces_;
    double period_, stroke_;
    double phase_ = 0; // the phase at local time 0, in [0, period)
};

} // namespace granclock::detail
