// A saw-tooth floor: it rises at v_b from z = 0 to the amplitude A, then drops back at
// once, with period A / v_b.
#include "../floor_drive.hpp"

#include <algorithm>
#include <cmath>

namespace granclock::detail {
namespace {

class SawToothFloor final : public FloorDrive {
  public:
    explicit SawToothFloor(const System& s)
        : stroke_(s.drive.amplitude), speed_(s.drive.floor_speed()), period_(s.drive.period()) {}

    double stroke() const override { return stroke_; }
    // fmod is exact, so a run resumed at this origin has the same phase.
    void set_origin(double origin) override { phase_ = std::fmod(origin, period_); }
    double height_at(double now) const override {
        return speed_ * std::fmod(now + phase_, period_);
    }

    // Within each period the floor rises at v_b, so the gap is a quadratic there; periods
    // are searched one by one while the sphere is low enough to be met: from when it gets
    // there, and not while it flies above the stroke on the way (a sphere kicked off a
    // short stroke would otherwise have every period of its flight searched).
    double met_by(const Motion&, double) const override { return kNever; }
    double contact(const Motion& m, double r, double now, double horizon) const override {
        const double reach = stroke_ + r; // the highest centre the floor can meet
        const bool above = m.p[2] > reach;
        double from = above ? time_to_fall_to(m.p[2], m.v[2], m.g, reach) : 0.0;
        double leaves = above ? kNever : time_to_rise_to(m.p[2], m.v[2], m.g, reach);
        // Periods are counted, not recomputed from `from`, so round-off cannot repeat one
        // (but once, when the flight above the stroke is skipped).
        for (double k = std::floor((now + from + phase_) / period_); from <= horizon; ++k) {
            const double start = k * period_ - phase_ - now; // period start, from now
            const double end = std::min(start + period_, horizon);
            const Polynomial gap{{m.p[2] - r + speed_ * start, m.v[2] - speed_, -0.5 * m.g}, 2};
            const double tau = first_contact(gap, std::max(from, start), end);
            if (tau != kNever) return tau;
            from = start + period_;
            if (from > leaves) { // out of reach until it falls back
                from = std::max(from, time_to_fall_to(m.p[2], m.v[2], m.g, reach));
                k = std::floor((now + from + phase_) / period_) - 1;
                leaves = kNever;
            }
        }
        return kNever;
    }

    double collide(Vec3& v, double e, const FloorHit&, std::mt19937_64&) const override {
        return moving_floor_bounce(v, e, speed_);
    }

  private:
    double stroke_, speed_, period_;
    double phase_ = 0; // the phase at local time 0, in [0, period)
};

constexpr DriveParameter kParameters[] = {
    // V_b, the floor's rising speed in units of sqrt(4 g r1)
    {"drive.vb", &Drive::vb, 0.72, false},
    // A, the stroke; the period is A / v_b
    {"drive.amplitude", &Drive::amplitude, 0.1, false},
};

std::pair<std::string, std::string> check_stroke(const System& s) {
    return check_stroke_below_ceiling(s, s.drive.amplitude, "drive.amplitude");
}

} // namespace

const DriveInfo kSawToothDrive{
    DriveKind::SawTooth, "saw-tooth", kParameters, check_stroke, make_floor<SawToothFloor>, nullptr,
};

} // namespace granclock::detail
