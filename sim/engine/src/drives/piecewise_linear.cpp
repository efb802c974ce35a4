#include "piecewise_linear.hpp"

#include <algorithm>
#include <cmath>

namespace granclock::detail {

// fmod is exact, so a run resumed at this origin has the same phase.
void PiecewiseLinearFloor::set_origin(double origin) {
    phase_ = std::fmod(origin, period_);
}

std::size_t PiecewiseLinearFloor::piece_index(double into) const {
    std::size_t k = 0;
    while (k + 1 < pieces_.size() && into >= pieces_[k + 1].offset)
        ++k;
    return k;
}

double PiecewiseLinearFloor::speed_at(double now) const {
    const double into = std::fmod(now + phase_, period_);
    // Far below the shortest piece, far above the round-off of a phase (times stay below
    // the rebase interval, so `into` is good to about 1e-14 of a period).
    const double turn = 1e-9 * period_;
    const std::size_t n = pieces_.size(), k = piece_index(into);
    const FloorPiece& on = pieces_[k];
    double speed = on.speed;
    if (into - on.offset < turn) speed = std::max(speed, pieces_[(k + n - 1) % n].speed);
    if (on.offset + on.duration - into < turn) speed = std::max(speed, pieces_[(k + 1) % n].speed);
    return speed;
}

double PiecewiseLinearFloor::height_at(double now) const {
    const double into = std::fmod(now + phase_, period_);
    const FloorPiece& on = pieces_[piece_index(into)];
    return on.base + on.speed * (into - on.offset);
}

// Periods are counted, not recomputed from `from`, so round-off cannot repeat one (but
// once, when the flight above the stroke is skipped); the search starts when the sphere
// gets down to where the floor can reach it, and skips its flight above the stroke (a
// sphere kicked off a short stroke would otherwise have every period of it searched).
double PiecewiseLinearFloor::contact(const Motion& m, double r, double now, double horizon) const {
    const double reach = stroke_ + r; // the highest centre the floor can meet
    const bool above = m.p[2] > reach;
    double from = above ? time_to_fall_to(m.p[2], m.v[2], m.g, reach) : 0.0;
    double leaves = above ? kNever : time_to_rise_to(m.p[2], m.v[2], m.g, reach);
    for (double k = std::floor((now + from + phase_) / period_); from <= horizon; ++k) {
        const double cycle = k * period_ - phase_ - now; // period start, from now
        for (const FloorPiece& piece : pieces_) {
            const double start = cycle + piece.offset;
            const double end = std::min(start + piece.duration, horizon);
            const Polynomial gap{
                {m.p[2] - r - piece.base + piece.speed * start, m.v[2] - piece.speed, -0.5 * m.g},
                2};
            const double tau = first_contact(gap, std::max(from, start), end);
            if (tau != kNever) return tau;
        }
        from = cycle + period_;
        if (from > leaves) { // out of reach until it falls back
            from = std::max(from, time_to_fall_to(m.p[2], m.v[2], m.g, reach));
            k = std::floor((now + from + phase_) / period_) - 1;
            leaves = kNever;
        }
    }
    return kNever;
}

} // namespace granclock::detail
