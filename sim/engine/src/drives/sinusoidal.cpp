// A sinusoidal floor, as real shakers move: z_f(t) = A (1 - cos omega t), from 0 up to
// 2A, with peak speed A omega = v_b and peak acceleration A omega^2 = Gamma g.
//
// The contact of a falling parabola with this floor is a transcendental equation. Its
// gap G(s) = z + v s - g s^2 / 2 - r - z_f(now + s) has G'' = -g - A omega^2 cos(phase),
// whose zeros are known in closed form; between them G' is monotone, so its zero (if
// any) is bracketed, and between those G is monotone, so its first sign change is
// bracketed too. No contact is missed and none is invented.
//
// A sphere resting on the floor, or chattering on it, would make an endless run of ever
// tinier bounces. The sticking rule here (docs/physics.md): while the floor pushes (its
// acceleration above -g), a bounce that would come back sooner than a hop is replaced by
// a hop, the parabola that leaves the floor now and lands on it exactly a hop later or
// exactly where a sphere riding the floor would leave it, whichever comes first. Since
// the gap is concave while the floor pushes, the hop never dips below the floor; it rises
// at most (g + A omega^2) t_hop^2 / 8 above it.
#include "../floor_drive.hpp"

#include <boost/math/tools/toms748_solve.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace granclock::detail {
namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;
// Hops per floor period for a resting sphere: 64 events a period, each hop at most
// (1 + Gamma) g (T/64)^2 / 8 high.
constexpr double kHopsPerPeriod = 64;

// The bracketed root of a function of one sign change in [a, b] (f(a) > 0 >= f(b) or the
// reverse): the end of the final bracket on the side of b, so never before the root.
template <class F>
double bracketed_root(F f, double a, double b, double fa, double fb) {
    boost::uintmax_t iterations = 200;
    const auto bracket = boost::math::tools::toms748_solve(
        f, a, b, fa, fb, boost::math::tools::eps_tolerance<double>(), iterations);
    return f(bracket.first) * fa > 0 ? bracket.second : bracket.first;
}

class SinusoidalFloor final : public FloorDrive {
  public:
    explicit SinusoidalFloor(const System& s)
        : amplitude_(s.drive.amplitude()), omega_(s.drive.floor_speed() / s.drive.amplitude()),
          period_(kTwoPi / omega_), g_(s.gravity),
          lift_phase_(lift_phase(s.drive.floor_speed() * omega_ / s.gravity)),
          hop_(period_ / kHopsPerPeriod) {}

    double stroke() const override { return 2 * amplitude_; }
    // fmod is exact, so a run resumed at this origin has the same phase.
    void set_origin(double origin) override { phase_ = std::fmod(origin, period_); }
    double height_at(double now) const override {
        return amplitude_ * (1 - std::cos(phase_at(now)));
    }

    double met_by(const Motion&, double) const override { return kNever; }
    double contact(const Motion& m, double r, double now, double horizon) const override {
        const Gap gap{*this, m, r, now};
        // Only where the parabola is within the stroke can it touch; once at z = r (the
        // floor's lowest) it has touched.
        const double from =
            m.p[2] - r > stroke() ? time_to_fall_to(m.p[2], m.v[2], m.g, stroke() + r) : 0.0;
        const double to = std::min(horizon, time_to_fall_to(m.p[2], m.v[2], m.g, r));
        if (!(to >= from)) return kNever;
        if (gap.closing_at(from)) return from;
        // Pieces between the zeros of G'' (the phases +-lift_phase_), G' monotone on each.
        double a = from;
        while (a < to) {
            const double b = std::min(to, next_curvature_change(now, a));
            const double tau = first_contact_in_piece(gap, a, b);
            if (tau != kNever) return tau;
            a = b;
        }
        return kNever;
    }

    double collide(Vec3& v, double e, const FloorHit& hit, std::mt19937_64&) const override {
        const double phase = wrapped(phase_at(hit.now));
        const double floor_speed = amplitude_ * omega_ * std::sin(phase);
        const double approach = floor_speed - v[2];
        const double until_lift = time_to_lift(phase);
        const double push = std::max(0.0, g_ + amplitude_ * omega_ * omega_ * std::cos(phase));
        const bool resting = until_lift > 0 && 2 * e * approach <= push * hop_;
        if (!resting) return moving_floor_bounce(v, e, floor_speed);
        if (until_lift > kLiftMargin * period_)
            v[2] = hop_speed(hit, hop_duration(until_lift));
        else // lift-off within round-off: leave with the floor, a hair faster
            v[2] = floor_speed + kLiftKick * amplitude_ * omega_;
        return e;
    }

  private:
    // Within this share of a period before lift-off a resting sphere lifts off at once,
    // faster than the floor by kLiftKick v_b; a hop that short would land within
    // round-off of its start. The kick outruns the floor's remaining push, which is at
    // most v_b (2 pi kLiftMargin)^2 = 4e-9 v_b.
    static constexpr double kLiftMargin = 1e-5;
    static constexpr double kLiftKick = 1e-8;

    struct Gap {
        const SinusoidalFloor& floor;
        const Motion& m;
        double r, now;
        double value(double s) const {
            return m.p[2] + (m.v[2] - 0.5 * m.g * s) * s - r - floor.height_at(now + s);
        }
        double slope(double s) const {
            return m.v[2] - m.g * s -
                   floor.amplitude_ * floor.omega_ * std::sin(floor.phase_at(now + s));
        }
        double curvature(double s) const {
            const double w = floor.omega_;
            return -m.g - floor.amplitude_ * w * w * std::cos(floor.phase_at(now + s));
        }
        // Touching or overlapping, and closing: to first order, or to second at rest.
        bool closing_at(double s) const {
            if (value(s) > 0) return false;
            const double v = slope(s);
            return v < 0 || (v == 0 && curvature(s) < 0);
        }
    };

    // The phase in (pi/2, pi] past which the floor decelerates faster than g: cos = -1/Gamma.
    // With Gamma <= 1 the floor never does (the phase is beyond pi: never reached).
    static double lift_phase(double gamma) {
        return gamma > 1 ? std::acos(-1 / gamma) : 2 * std::numbers::pi;
    }

    double phase_at(double now) const { return omega_ * (now + phase_); }
    static double wrapped(double phase) {
        const double w = std::fmod(phase, kTwoPi);
        return w < 0 ? w + kTwoPi : w;
    }
    // The floor pushes (acceleration > -g) for phases outside [lift, 2 pi - lift].
    double time_to_lift(double phase) const {
        if (lift_phase_ >= kTwoPi) return kNever;
        if (phase < lift_phase_) return (lift_phase_ - phase) / omega_;
        if (phase <= kTwoPi - lift_phase_) return 0.0;
        return (kTwoPi + lift_phase_ - phase) / omega_;
    }
    // Within 1.5 hops of lift-off the hop goes straight to it, so that a riding sphere's
    // last hop is at least half a hop long (only a sphere come to rest just before
    // lift-off makes a shorter one).
    double hop_duration(double until_lift) const {
        return until_lift < 1.5 * hop_ ? until_lift : hop_;
    }
    // The vertical speed of the parabola from the sphere's centre now to the floor's
    // surface `duration` later.
    double hop_speed(const FloorHit& hit, double duration) const {
        const double landing = height_at(hit.now + duration) + hit.radius;
        return (landing - hit.z) / duration + 0.5 * g_ * duration;
    }

    // The next zero of G'' after local time `now + s`, as time from `now`.
    double next_curvature_change(double now, double s) const {
        if (lift_phase_ >= kTwoPi) return kNever;
        const double phase = phase_at(now + s);
        const double turn = phase - wrapped(phase); // start of this period in phase
        for (const double candidate : {lift_phase_, kTwoPi - lift_phase_, kTwoPi + lift_phase_}) {
            const double at = (turn + candidate) / omega_ - phase_ - now;
            if (at > s) return at;
        }
        return s + period_; // unreachable: the third candidate lies beyond
    }

    // On [a, b] G' is monotone: split at its zero, then walk the (at most two) monotone
    // pieces of G; the first one that goes from open to closed holds the contact.
    static double first_contact_in_piece(const Gap& gap, double a, double b) {
        double breaks[3] = {a, b, b};
        int n = 2;
        const double sa = gap.slope(a), sb = gap.slope(b);
        if ((sa > 0 && sb < 0) || (sa < 0 && sb > 0)) {
            breaks[1] = bracketed_root([&](double s) { return gap.slope(s); }, a, b, sa, sb);
            n = 3;
        }
        for (int k = 0; k + 1 < n; ++k) {
            const double p = breaks[k], q = breaks[k + 1];
            const double gp = gap.value(p), gq = gap.value(q);
            // Closed and closing (a sphere at rest on a rising floor): contact now.
            if (gp <= 0 && gap.slope(0.5 * (p + q)) < 0) return p;
            if (gp > 0 && gq <= 0)
                return gq == 0
                           ? q
                           : bracketed_root([&](double s) { return gap.value(s); }, p, q, gp, gq);
        }
        return kNever;
    }

    double amplitude_, omega_, period_, g_;
    double lift_phase_;
    double hop_;
    double phase_ = 0; // local time 0's time within the period, in [0, period)
};

} // namespace

std::unique_ptr<FloorDrive> make_sinusoidal_floor(const System& system) {
    return std::make_unique<SinusoidalFloor>(system);
}

} // namespace granclock::detail
