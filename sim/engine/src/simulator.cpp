#include "granclock/simulator.hpp"

#include "calendar.hpp"
#include "cell_grid.hpp"
#include "floor_drive.hpp"
#include "geometry.hpp"
#include "placement.hpp"
#include "state_check.hpp"

#include "granclock/errors.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace granclock {

using detail::kNever;
using detail::Vec3;
using detail::WallPart;

namespace {

struct Particle {
    Vec3 x;                              // centre at local time t
    Vec3 v;                              // velocity at local time t
    double t = 0;                        // local time of x, v
    double last_collision = 0;           // local time of the last collision (TC model)
    std::uint32_t version = 0;           // bumped whenever the velocity changes
    int cell = -1, next = -1, prev = -1; // the cell it is listed in, and its neighbours there
    std::uint8_t species = 0;
};

// When a sphere's centre leaves its cell along one axis (from now, or in local time),
// and whether upward.
struct AxisExit {
    double at = kNever;
    bool up = false;
};

// The face of its cell a sphere leaves through: 2 * axis + (1 if upward).
using CellFace = std::uint8_t;
constexpr int axis_of(CellFace face) {
    return face / 2;
}
constexpr bool upward(CellFace face) {
    return face % 2 == 1;
}
constexpr CellFace face_of(int axis, bool up) {
    return static_cast<CellFace>(2 * axis + (up ? 1 : 0));
}

// A particle's next event. Pair predictions are stale once the partner's version moved
// on; `part` names the fixed part of a wall contact, `face` the face of a cell crossing.
struct Prediction {
    EventType type = EventType::CellCrossing;
    WallPart part = WallPart::XLow;
    CellFace face = 0;
    int partner = -1;
    std::uint32_t partner_version = 0;
};

// What a sphere has planned, kept together because each of its events reads it all.
// The exits along each axis are kept because a crossing changes one coordinate of the
// cell and not the flight, so only the crossed axis needs a new one; the earliest wall
// or pair contact ("other") is kept for the update after a crossing.
struct Plan {
    Prediction next;
    Prediction other;
    double next_time = kNever;
    double other_time = kNever;
    std::array<double, 3> exit_at{kNever, kNever, kNever}; // local times
    std::array<int, 3> cell{};                             // the cell's coordinates
    std::uint8_t exit_up = 0;        // bit per axis: the exit is through the upper face
    std::uint8_t searched_parts = 0; // the cell flags whose parts this flight has been
                                     // searched against to completion
};

// Cell flags: which fixed parts a sphere in the cell can reach before leaving it. The
// four side walls take the low bits (detail::kNearSideWalls).
enum CellFlag : std::uint8_t {
    kNearFloor = 16,
    kNearCeiling = 32,
    kNearDivider = 64,
    kNearRim = 128, // the hole's edges and corners
};

Prediction wall_prediction(WallPart part) {
    return {detail::event_type_of(part), part, 0, -1, 0};
}
Prediction crossing_prediction(CellFace face) {
    return {EventType::CellCrossing, WallPart::XLow, face, -1, 0};
}

// The earliest of the contacts offered to it, with its time from now.
struct Candidate {
    double tau = kNever;
    Prediction what;
    void offer(double t, const Prediction& p) {
        if (t < tau) tau = t, what = p;
    }
};

double dot(const Vec3& a, const Vec3& b) {
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

} // namespace

struct Simulator::Impl {
    System system;
    EngineOptions options;
    detail::ContainerGeometry geometry;
    std::vector<Particle> particles;
    std::vector<Plan> plans;
    detail::Calendar calendar;
    std::mt19937_64 rng;
    EventStats stats;
    mutable std::uint64_t rim_searches = 0; // diagnostics: the predictions are const
    std::unique_ptr<detail::FloorDrive> floor;

    double origin = 0;        // absolute time of local time 0, a boundary of the rebase grid
    double now = 0;           // local time
    bool at_boundary = false; // rebased, and no event processed since

    // Cells: the spheres in each and what they can reach.
    detail::CellGrid grid;
    std::vector<int> cell_head; // the first sphere of each cell, or -1
    std::vector<std::uint8_t> cell_flags;

    CollisionObserver observer = nullptr;
    void* observer_user = nullptr;
    HoleCrossingObserver crossing_observer = nullptr;
    void* crossing_user = nullptr;

    AbandonCheck abandon_check = nullptr;
    void* abandon_user = nullptr;

    // Polls (the abandon check) every kPollWindow events, the collapse guard every
    // kPollsPerCollapseCheck polls: one countdown on the hot path for both.
    static constexpr std::uint64_t kPollWindow = 1u << 16;
    static constexpr int kPollsPerCollapseCheck = 64;
    static constexpr std::uint64_t kCollapseWindow = kPollWindow * kPollsPerCollapseCheck;
    std::uint64_t events_until_check = kPollWindow;
    int polls_until_collapse_check = kPollsPerCollapseCheck;
    double time_at_check = 0;

    Impl(const System& s, const EngineOptions& o)
        : system(s), options(o), geometry(s.container), floor(detail::make_floor_drive(s)),
          grid(make_grid()) {
        setup_cells();
    }

    double radius(int i) const { return system.species[particles[i].species].radius; }
    double mass(int i) const { return system.species[particles[i].species].mass; }
    double g() const { return system.gravity; }

    void load(const std::vector<std::uint8_t>& species, const std::vector<double>& x,
              const std::vector<double>& v) {
        const std::size_t n = species.size();
        particles.assign(n, Particle{});
        for (std::size_t i = 0; i < n; ++i) {
            Particle& p = particles[i];
            p.species = species[i];
            p.x = {x[3 * i], x[3 * i + 1], x[3 * i + 2]};
            p.v = {v[3 * i], v[3 * i + 1], v[3 * i + 2]};
            p.last_collision = -kNever;
        }
    }

    // ---- cells -------------------------------------------------------------------------

    // Columns and bed layers one contact distance wide (or engine.cell_size); the bed
    // reaches two of them above the floor's highest point.
    detail::CellGrid make_grid() const {
        const double size = options.cell_size > 0 ? options.cell_size : 2 * system.max_radius();
        return {system.container, size, floor->stroke() + kBedLayers * size};
    }
    static constexpr double kBedLayers = 2;

    void setup_cells() {
        cell_head.assign(grid.padded_size(), -1);
        cell_flags.assign(grid.padded_size(), 0);
        for (int iz = 0; iz < grid.count(2); ++iz)
            for (int iy = 0; iy < grid.count(1); ++iy)
                for (int ix = 0; ix < grid.count(0); ++ix)
                    cell_flags[grid.index({ix, iy, iz})] = flags_of_cell(ix, iy, iz);
    }

    std::uint8_t flags_of_cell(int ix, int iy, int iz) const {
        const Container& c = system.container;
        const double reach = system.max_radius();
        const double x0 = grid.low(0, ix), x1 = grid.high(0, ix);
        const double y0 = grid.low(1, iy), y1 = grid.high(1, iy);
        const double z0 = grid.low(2, iz), z1 = grid.high(2, iz);
        std::uint8_t f = 0;
        if (ix == 0) f |= detail::kNearXLow;
        if (ix == grid.count(0) - 1) f |= detail::kNearXHigh;
        if (iy == 0) f |= detail::kNearYLow;
        if (iy == grid.count(1) - 1) f |= detail::kNearYHigh;
        if (z0 - reach <= floor->stroke()) f |= kNearFloor;
        if (z1 + reach >= c.height) f |= kNearCeiling;
        if (x0 - reach <= c.divider_x() && x1 + reach >= c.divider_x()) {
            f |= kNearDivider;
            // The rim is reachable unless the cell, grown by a radius, lies wholly inside
            // the hole or wholly away from it.
            const bool touches_hole = y1 + reach >= c.hole_y_min() &&
                                      y0 - reach <= c.hole_y_max() &&
                                      z1 + reach >= c.hole_z_min() && z0 - reach <= c.hole_z_max();
            const bool inside_hole = y0 - reach > c.hole_y_min() && y1 + reach < c.hole_y_max() &&
                                     z0 - reach > c.hole_z_min() && z1 + reach < c.hole_z_max();
            if (touches_hole && !inside_hole) f |= kNearRim;
        }
        return f;
    }

    void cell_insert(int i, int cell) {
        Particle& p = particles[i];
        p.cell = cell;
        p.prev = -1;
        p.next = cell_head[cell];
        if (p.next >= 0) particles[p.next].prev = i;
        cell_head[cell] = i;
    }

    void cell_remove(int i) {
        Particle& p = particles[i];
        if (p.prev >= 0)
            particles[p.prev].next = p.next;
        else
            cell_head[p.cell] = p.next;
        if (p.next >= 0) particles[p.next].prev = p.prev;
    }

    // ---- free flight -------------------------------------------------------------------

    detail::Motion motion_at(int i, double t) const {
        const Particle& p = particles[i];
        const double dt = t - p.t;
        return {
            {p.x[0] + p.v[0] * dt, p.x[1] + p.v[1] * dt, p.x[2] + (p.v[2] - 0.5 * g() * dt) * dt},
            {p.v[0], p.v[1], p.v[2] - g() * dt},
            g()};
    }

    void bring_to(int i, double t) {
        const detail::Motion m = motion_at(i, t);
        Particle& p = particles[i];
        p.x = m.p;
        p.v = m.v;
        p.t = t;
    }

    // ---- predictions -------------------------------------------------------------------

    // Leaving cell coordinate c along `axis`: the time from now and the direction. Along
    // z the rise to the upper face comes first when the flight gets there at all.
    AxisExit axis_exit(const detail::Motion& m, int axis, int c) const {
        const double low = grid.low(axis, c), high = grid.high(axis, c);
        const bool has_up = c + 1 < grid.count(axis);
        const bool has_down = c > 0;
        if (axis < 2) {
            if (m.v[axis] > 0 && has_up)
                return {detail::time_to_reach(m.p[axis], m.v[axis], high), true};
            if (m.v[axis] < 0 && has_down)
                return {detail::time_to_reach(m.p[axis], m.v[axis], low), false};
            return {};
        }
        if (has_up) {
            const double rise = detail::time_to_rise_to(m.p[2], m.v[2], m.g, high);
            if (rise != kNever) return {rise, true};
        }
        if (has_down) return {detail::time_to_fall_to(m.p[2], m.v[2], m.g, low), false};
        return {};
    }

    void set_exit(int i, const detail::Motion& m, int axis) {
        Plan& plan = plans[i];
        const AxisExit exit = axis_exit(m, axis, plan.cell[axis]);
        plan.exit_at[axis] = now + exit.at;
        const auto bit = static_cast<std::uint8_t>(1u << axis);
        plan.exit_up = exit.up ? plan.exit_up | bit : plan.exit_up & ~bit;
    }

    // A new flight: the exits along every axis.
    void set_exits(int i, const detail::Motion& m) {
        for (int axis = 0; axis < 3; ++axis)
            set_exit(i, m, axis);
    }

    // The earliest of the three exits; on a tie the lower axis, as x, y, z were offered.
    Candidate cell_crossing(int i) const {
        const Plan& plan = plans[i];
        // As selections, not branches: which axis comes first is anybody's guess.
        const auto& at = plan.exit_at;
        const int first_of_xy = at[1] < at[0] ? 1 : 0;
        const int first = at[2] < at[first_of_xy] ? 2 : first_of_xy;
        if (at[first] == kNever) return {};
        const bool up = (plan.exit_up >> first) & 1u;
        return {at[first] - now, crossing_prediction(face_of(first, up))};
    }

    static double pair_contact(const detail::Motion& a, const detail::Motion& b, double sigma) {
        const Vec3 dr{a.p[0] - b.p[0], a.p[1] - b.p[1], a.p[2] - b.p[2]};
        const Vec3 dv{a.v[0] - b.v[0], a.v[1] - b.v[1], a.v[2] - b.v[2]};
        const double approach = dot(dr, dv);
        if (approach >= 0) return kNever;
        const double gap = dot(dr, dr) - sigma * sigma;
        if (gap <= 0) return 0.0; // overlapping by round-off and closing: collide now
        const double speed2 = dot(dv, dv);
        const double disc = approach * approach - speed2 * gap;
        if (disc < 0) return kNever;
        return gap / (-approach + std::sqrt(disc));
    }

    // ---- the fixed parts: one row each (reach, prediction); the rule is collide_wall ----

    void predict_side_walls(const detail::Motion& m, double r, std::uint8_t flags, double,
                            Candidate& best) const {
        const auto wall = geometry.side_walls(m, r, flags & detail::kNearSideWalls);
        best.offer(wall.tau, wall_prediction(wall.part));
    }
    void predict_ceiling(const detail::Motion& m, double r, std::uint8_t, double,
                         Candidate& best) const {
        best.offer(geometry.ceiling(m, r), wall_prediction(WallPart::Ceiling));
    }
    void predict_floor(const detail::Motion& m, double r, std::uint8_t, double horizon,
                       Candidate& best) const {
        best.offer(floor->contact(m, r, now, std::min(horizon, best.tau)),
                   wall_prediction(WallPart::Floor));
    }
    void predict_divider(const detail::Motion& m, double r, std::uint8_t flags, double horizon,
                         Candidate& best) const {
        const bool near_rim = (flags & kNearRim) != 0;
        rim_searches += near_rim ? 1 : 0;
        const auto part = geometry.divider(m, r, std::min(horizon, best.tau), near_rim);
        best.offer(part.tau, wall_prediction(part.part));
    }

    // How far a part's search must look for it to be complete for the whole flight: the
    // time after which the flight cannot touch it. 0 for the parts solved in closed form,
    // which need no horizon; kNever when no such time exists.
    double solved_exactly(const detail::Motion&, double) const { return 0.0; }
    // The drive knows how far its floor must be searched (FloorDrive::met_by).
    double floor_met_by(const detail::Motion& m, double r) const { return floor->met_by(m, r); }
    // The divider and the hole's rim lie in the plane x = x_d: out of reach once the
    // centre is more than a radius past it.
    double divider_passed_by(const detail::Motion& m, double r) const {
        if (m.v[0] == 0) return kNever;
        const double beyond = system.container.divider_x() + (m.v[0] > 0 ? r : -r);
        return detail::time_to_reach(m.p[0], m.v[0], beyond);
    }

    struct FixedPartRow {
        std::uint8_t reach; // the cell flags from which a sphere can touch it
        double (Impl::*complete_by)(const detail::Motion&, double) const;
        void (Impl::*predict)(const detail::Motion&, double, std::uint8_t, double,
                              Candidate&) const;
    };
    // In this order, so that the searches bounded by the best contact so far (floor,
    // divider) come after the cheap flat walls.
    static constexpr FixedPartRow kFixedParts[] = {
        {detail::kNearSideWalls, &Impl::solved_exactly, &Impl::predict_side_walls},
        {kNearCeiling, &Impl::solved_exactly, &Impl::predict_ceiling},
        {kNearFloor, &Impl::floor_met_by, &Impl::predict_floor},
        {kNearDivider | kNearRim, &Impl::divider_passed_by, &Impl::predict_divider},
    };

    // The fixed parts named by `flags`, each searched as far as makes it complete for
    // the flight; those are added to `searched`, so that a later crossing of the same
    // flight skips them: the earliest contact found is kept with the pairs'. A part with
    // no such horizon is searched to the cell's exit, and again after each crossing.
    void offer_walls(const detail::Motion& m, double r, std::uint8_t flags, double cell_exit,
                     Candidate& best, std::uint8_t& searched) const {
        if (flags == 0) return; // most crossings: nothing new in reach
        for (const FixedPartRow& part : kFixedParts) {
            if (!(flags & part.reach)) continue;
            const double complete = (this->*part.complete_by)(m, r);
            if (complete != kNever) searched |= flags & part.reach;
            (this->*part.predict)(m, r, flags, complete != kNever ? complete : cell_exit, best);
        }
    }

    // Pairs with the spheres in the cells at the given index offsets from i's cell. The
    // occupied cells are gathered first, without a branch on whether each is empty:
    // in a dilute gas that branch went either way and was mispredicted more than any other.
    template <std::size_t kCells>
    void offer_pairs(int i, const detail::Motion& m, double r,
                     const std::array<int, kCells>& offsets, Candidate& best) const {
        const int cell = particles[i].cell;
        std::array<int, kCells> firsts;
        int occupied = 0;
        for (const int offset : offsets) {
            const int first = cell_head[cell + offset];
            firsts[occupied] = first;
            occupied += first >= 0 ? 1 : 0;
        }
        for (int k = 0; k < occupied; ++k)
            for (int j = firsts[k]; j >= 0; j = particles[j].next) {
                if (j == i) continue;
                best.offer(pair_contact(m, motion_at(j, now), r + radius(j)),
                           {EventType::Pair, WallPart::XLow, 0, j, particles[j].version});
            }
    }

    // The next event of i, from scratch: its cell crossing, and the earliest of every
    // wall and pair contact, which is also kept for the cheaper update after a crossing.
    void predict(int i) {
        const detail::Motion m = motion_at(i, now);
        const double r = radius(i);
        set_exits(i, m);
        const Candidate crossing = cell_crossing(i);
        Candidate other;
        plans[i].searched_parts = 0;
        offer_walls(m, r, cell_flags[particles[i].cell], crossing.tau, other,
                    plans[i].searched_parts);
        offer_pairs(i, m, r, grid.neighbourhood(), other);
        store(i, crossing, other);
    }

    // After i crossed into a new cell through `face` (its velocity unchanged), only the
    // cells that just came into reach hold new partners; the earliest contact with the
    // others is still the kept one. A kept pair whose partner has moved on since is not
    // looked for here (in a large run that look is a cache miss at every crossing): it
    // is found stale when it comes up, like any other, and i is predicted again then. No
    // contact is lost meanwhile: those with the others come no earlier than the kept one,
    // and the partner, predicted anew when it moved, holds its own contact with i.
    void predict_after_crossing(int i, CellFace face) {
        Plan& plan = plans[i];
        const Prediction& kept = plan.other;
        const detail::Motion m = motion_at(i, now);
        const double r = radius(i);
        set_exit(i, m, axis_of(face));
        const Candidate crossing = cell_crossing(i);
        Candidate other{plan.other_time - now, kept};
        offer_walls(m, r, cell_flags[particles[i].cell] & ~plan.searched_parts, crossing.tau, other,
                    plan.searched_parts);
        offer_pairs(i, m, r, grid.far_slab(face), other);
        store(i, crossing, other);
    }

    void store(int i, const Candidate& crossing, const Candidate& other) {
        Plan& plan = plans[i];
        plan.other = other.what;
        plan.other_time = now + other.tau;
        const Candidate& next = crossing.tau < other.tau ? crossing : other;
        plan.next = next.what;
        plan.next_time = now + next.tau;
    }

    void reschedule(int i) {
        predict(i);
        calendar.update(i, plans[i].next_time);
    }

    // ---- collisions --------------------------------------------------------------------

    // The TC model: a collision is elastic when either partner collided less than t_c ago.
    bool elastic_by_tc(int i) const {
        return now - particles[i].last_collision < system.restitution.contact_duration;
    }

    void notify(EventType type, int a, int b, double e, const Vec3& n, const Vec3& va,
                const Vec3& vb) {
        if (!observer) return;
        const Vec3 none{};
        observer({type, a, b, origin + now, e, n, va, particles[a].v, b >= 0 ? vb : none,
                  b >= 0 ? particles[b].v : none},
                 observer_user);
    }

    void collide_pair(int i, int j) {
        bring_to(i, now);
        bring_to(j, now);
        Particle& a = particles[i];
        Particle& b = particles[j];
        Vec3 n{a.x[0] - b.x[0], a.x[1] - b.x[1], a.x[2] - b.x[2]};
        const double dist = std::sqrt(dot(n, n));
        for (double& c : n)
            c /= dist;
        const double e = elastic_by_tc(i) || elastic_by_tc(j) ? 1.0 : system.restitution.particle;
        const Vec3 va = a.v, vb = b.v;
        const double vn = (va[0] - vb[0]) * n[0] + (va[1] - vb[1]) * n[1] + (va[2] - vb[2]) * n[2];
        const double ma = mass(i), mb = mass(j);
        const double impulse = (1 + e) * vn / (ma + mb); // per unit mass product
        for (int d = 0; d < 3; ++d) {
            a.v[d] -= impulse * mb * n[d];
            b.v[d] += impulse * ma * n[d];
        }
        a.last_collision = b.last_collision = now;
        ++a.version;
        ++b.version;
        notify(EventType::Pair, i, j, e, n, va, vb);
    }

    // The rule of every fixed part: the drive's at the floor, else the normal velocity
    // reflected with the wall restitution (normal towards the centre).
    void collide_wall(int i, WallPart part) {
        bring_to(i, now);
        Particle& a = particles[i];
        const Vec3 before = a.v;
        const Vec3 n = geometry.normal(part, a.x);
        double e = elastic_by_tc(i) ? 1.0 : system.restitution.wall;
        if (part == WallPart::Floor) {
            e = floor->collide(a.v, e, {now, a.x[2], radius(i), mass(i)}, rng);
        } else {
            const double vn = dot(a.v, n);
            if (vn < 0)
                for (int d = 0; d < 3; ++d)
                    a.v[d] -= (1 + e) * vn * n[d];
        }
        finish_wall_collision(i, detail::event_type_of(part), e, n, before);
    }

    void finish_wall_collision(int i, EventType type, double e, const Vec3& n, const Vec3& before) {
        Particle& a = particles[i];
        a.last_collision = now;
        ++a.version;
        notify(type, i, -1, e, n, before, {});
    }

    // ---- the event loop ----------------------------------------------------------------

    void process_next() {
        const int i = calendar.earliest();
        const Prediction event = plans[i].next;
        // Stale or not, whatever follows is computed at the event's time, never at the
        // time a caller last stopped at, so the trajectory is the same wherever it stops.
        now = plans[i].next_time;
        at_boundary = false;
        if (event.type == EventType::Pair &&
            particles[event.partner].version != event.partner_version) {
            ++stats.stale;
            reschedule(i);
            return;
        }
        ++stats.count[static_cast<int>(event.type)];
        switch (event.type) {
        case EventType::Pair:
            collide_pair(i, event.partner);
            reschedule(i);
            reschedule(event.partner);
            return;
        case EventType::CellCrossing:
            cross_cell(i, event.face);
            predict_after_crossing(i, event.face);
            calendar.update(i, plans[i].next_time);
            return;
        default:
            collide_wall(i, event.part);
            reschedule(i);
            return;
        }
    }

    void cross_cell(int i, CellFace face) {
        auto& ic = plans[i].cell;
        if (crossing_observer) notify_if_through_hole(i, face, ic[0]);
        ic[axis_of(face)] += 2 * static_cast<int>(upward(face)) - 1;
        cell_remove(i);
        cell_insert(i, grid.index(ic));
    }

    // The divider lies on the boundary between the two middle columns of cells, so a
    // crossing of that boundary is a passage through the hole. `column`: the column
    // left. One branch, nearly always not taken: the axis is anybody's guess.
    void notify_if_through_hole(int i, CellFace face, int column) {
        const bool rightwards = upward(face);
        const int last_left = grid.count(0) / 2 - 1;
        if (!((axis_of(face) == 0) & (column == last_left + (rightwards ? 0 : 1)))) return;
        crossing_observer({origin + now, particles[i].species, rightwards ? kLeftSide : kRightSide},
                          crossing_user);
    }

    void process_until(double t_local) {
        while (calendar.earliest_time() <= t_local) {
            process_next();
            guard_against_collapse();
        }
        now = t_local;
    }

    // Called once per processed event (stale ones included): a countdown, so that the hot
    // path does not add up the statistics every time.
    void guard_against_collapse() {
        if (--events_until_check == 0) poll();
    }

    void poll() {
        events_until_check = kPollWindow;
        if (abandon_check && abandon_check(abandon_user))
            throw RunAbandoned("the run was abandoned at t = " + std::to_string(origin + now) +
                               ", between two boundaries of the rebase grid");
        if (--polls_until_collapse_check == 0) check_time_advances();
    }

    void check_time_advances() {
        polls_until_collapse_check = kPollsPerCollapseCheck;
        const double elapsed = origin + now - time_at_check;
        if (elapsed < 1e-6) {
            std::ostringstream what;
            what << "simulated time stopped advancing at t = " << origin + now << " ("
                 << kCollapseWindow << " events within " << elapsed
                 << "): inelastic collapse; raise collisions.contact_duration (TC model)";
            throw RunError(what.str());
        }
        time_at_check = origin + now;
    }

    // At the next boundary of the grid: every sphere brought there, which becomes the
    // new time origin; cells and the calendar are rebuilt from the positions alone, so
    // that a run resumed from this state continues exactly as this one does.
    void rebase() {
        process_until(options.rebase_interval);
        for (std::size_t i = 0; i < particles.size(); ++i) {
            bring_to(static_cast<int>(i), now);
            particles[i].t = 0;
            particles[i].last_collision -= now;
        }
        set_origin(origin + now);
        now = 0;
        rebuild();
    }

    void set_origin(double t) {
        origin = t;
        floor->set_origin(t);
    }

    // The boundaries are reached by adding the interval, exactly as rebase() moves the
    // origin, so a scheduled boundary is one the simulator will stop at.
    double next_boundary() const { return origin + options.rebase_interval; }

    void rebuild() {
        std::fill(cell_head.begin(), cell_head.end(), -1);
        plans.assign(particles.size(), Plan{});
        for (std::size_t i = 0; i < particles.size(); ++i) {
            plans[i].cell = grid.coords_of(particles[i].x.data());
            cell_insert(static_cast<int>(i), grid.index(plans[i].cell));
        }
        for (std::size_t i = 0; i < particles.size(); ++i)
            predict(static_cast<int>(i));
        std::vector<double> times(particles.size());
        for (std::size_t i = 0; i < particles.size(); ++i)
            times[i] = plans[i].next_time;
        calendar.reset(times);
        events_until_check = kPollWindow;
        polls_until_collapse_check = kPollsPerCollapseCheck;
        time_at_check = origin;
        at_boundary = true;
    }

    // ---- invariants (tests) ----------------------------------------------------------

    std::string invariant_fault() {
        if (const std::string fault = calendar.fault(); !fault.empty()) return "calendar: " + fault;
        if (const std::string fault = cell_list_fault(); !fault.empty()) return fault;
        int earliest = 0;
        for (int i = 0; i < static_cast<int>(particles.size()); ++i) {
            if (const std::string fault = plan_fault(i); !fault.empty())
                return "sphere " + std::to_string(i) + " " + fault;
            const double t = plans[i].next_time, best = plans[earliest].next_time;
            if (t < best || (t == best && i < earliest)) earliest = i;
        }
        if (calendar.earliest() != earliest)
            return "the calendar's winner is not the earliest prediction";
        return state_fault();
    }

    // Each sphere once in the list of its cell, linked both ways.
    std::string cell_list_fault() const {
        std::size_t listed = 0;
        for (int cell = 0; cell < static_cast<int>(cell_head.size()); ++cell)
            for (int j = cell_head[cell], before = -1; j >= 0; before = j, j = particles[j].next) {
                ++listed;
                if (particles[j].cell != cell || particles[j].prev != before)
                    return "sphere " + std::to_string(j) + " is linked wrongly in the cell lists";
            }
        if (listed != particles.size()) return "the cell lists hold another number of spheres";
        return {};
    }

    std::string plan_fault(int i) const {
        const Plan& plan = plans[i];
        if (calendar.time_of(i) != plan.next_time) return "has another time in the calendar";
        if (plan.next_time < now) return "has its next event in the past";
        const double exit = *std::min_element(plan.exit_at.begin(), plan.exit_at.end());
        if (plan.next_time > exit + 1e-12 * (1 + std::abs(exit))) return "skips its cell exit";
        if (particles[i].cell != grid.index(plan.cell)) return "is listed in another cell";
        const Vec3 x = motion_at(i, now).p;
        const double slack = 1e-9 * system.container.height;
        for (int axis = 0; axis < 3; ++axis)
            if (x[axis] < grid.low(axis, plan.cell[axis]) - slack ||
                x[axis] > grid.high(axis, plan.cell[axis]) + slack)
                return "lies outside its cell";
        return {};
    }

    // The physical state at now, by the same check as a loaded one.
    std::string state_fault() const {
        EngineState state;
        for (int i = 0; i < static_cast<int>(particles.size()); ++i) {
            const detail::Motion m = motion_at(i, now);
            state.species.push_back(particles[i].species);
            state.position.insert(state.position.end(), m.p.begin(), m.p.end());
            state.velocity.insert(state.velocity.end(), m.v.begin(), m.v.end());
            state.since_last_collision.push_back(now - particles[i].last_collision);
        }
        try {
            detail::check_state(system, state, floor->height_at(now));
        } catch (const InputError& e) {
            return e.what();
        }
        return {};
    }

    void advance_to(double t_absolute) {
        while (t_absolute >= next_boundary())
            rebase();
        if (t_absolute - origin > now) process_until(t_absolute - origin);
    }
};

// ---- public interface ------------------------------------------------------------------

Simulator::Simulator(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

Simulator::Simulator(const System& system, const EngineOptions& options,
                     const InitialState& initial)
    : impl_(std::make_unique<Impl>(system, options)) {
    impl_->rng.seed(initial.seed);
    const detail::ParticleSet set = detail::place_initial(system, initial, impl_->rng);
    impl_->load(set.species, set.position, set.velocity);
    impl_->rebuild();
}

Simulator::Simulator(const System& system, const EngineOptions& options, const EngineState& state)
    : impl_(std::make_unique<Impl>(system, options)) {
    const std::size_t n = state.species.size();
    impl_->set_origin(state.time);
    detail::check_state(system, state, impl_->floor->height_at(impl_->now));
    impl_->load(state.species, state.position, state.velocity);
    for (std::size_t i = 0; i < n; ++i)
        impl_->particles[i].last_collision = -state.since_last_collision[i];
    std::istringstream rng_text(state.rng_state);
    rng_text >> impl_->rng;
    if (!rng_text) throw InputError("its random-number state is unreadable");
    impl_->stats = state.stats;
    impl_->rebuild();
}

Simulator Simulator::from_particles(const System& system, const EngineOptions& options,
                                    std::vector<std::uint8_t> species, std::vector<double> position,
                                    std::vector<double> velocity, std::uint64_t seed) {
    auto impl = std::make_unique<Impl>(system, options);
    impl->rng.seed(seed);
    impl->load(species, position, velocity);
    impl->rebuild();
    return Simulator(std::move(impl));
}

Simulator::Simulator(Simulator&&) noexcept = default;
Simulator& Simulator::operator=(Simulator&&) noexcept = default;
Simulator::~Simulator() = default;

void Simulator::advance_to(double t) {
    impl_->advance_to(t);
}

void Simulator::advance_events(std::uint64_t count) {
    for (std::uint64_t k = 0; k < count; ++k) {
        if (impl_->calendar.earliest_time() == kNever)
            throw RunError("advance_events: no event ahead (every sphere at rest)");
        while (impl_->calendar.earliest_time() > impl_->options.rebase_interval)
            impl_->rebase();
        impl_->process_next();
        impl_->guard_against_collapse();
    }
}

void Simulator::check_invariants() {
    if (const std::string fault = impl_->invariant_fault(); !fault.empty())
        throw std::logic_error("engine invariant broken at t = " + std::to_string(time()) + ": " +
                               fault);
}

bool Simulator::at_boundary() const {
    return impl_->at_boundary;
}

double Simulator::boundary_at_or_after(double t) const {
    if (impl_->at_boundary && t <= impl_->origin) return impl_->origin;
    double boundary = impl_->next_boundary();
    const double step = impl_->options.rebase_interval;
    // Boundary by boundary, as the rebases add them up, so that the answer is the very
    // time the run will stop at. A target past a million of them (a sample interval of
    // 1e300) is answered in one jump: no run gets there before it asks again from nearer.
    constexpr double kWalkedSteps = 1e6;
    if (t - boundary > kWalkedSteps * step)
        return boundary + std::ceil((t - boundary) / step) * step;
    while (boundary < t)
        boundary += step;
    return boundary;
}

double Simulator::time() const {
    return impl_->origin + impl_->now;
}
int Simulator::particle_count() const {
    return static_cast<int>(impl_->particles.size());
}
const System& Simulator::system() const {
    return impl_->system;
}
const EventStats& Simulator::stats() const {
    return impl_->stats;
}
std::uint64_t Simulator::rim_searches() const {
    return impl_->rim_searches;
}
double Simulator::floor_height() const {
    return impl_->floor->height_at(impl_->now);
}

Counts Simulator::counts() const {
    Counts c;
    c.time = time();
    const double divider = impl_->system.container.divider_x();
    for (int i = 0; i < particle_count(); ++i) {
        const auto m = impl_->motion_at(i, impl_->now);
        auto& side = m.p[0] < divider ? c.left : c.right;
        ++side[impl_->particles[i].species];
    }
    return c;
}

Energy Simulator::energy() const {
    Energy e;
    e.time = time();
    for (int i = 0; i < particle_count(); ++i) {
        const auto m = impl_->motion_at(i, impl_->now);
        const double mass = impl_->mass(i);
        e.kinetic += 0.5 * mass * dot(m.v, m.v);
        e.potential += mass * impl_->g() * m.p[2];
    }
    return e;
}

void Simulator::positions(std::vector<float>& xyz) const {
    xyz.resize(3 * impl_->particles.size());
    for (int i = 0; i < particle_count(); ++i) {
        const auto m = impl_->motion_at(i, impl_->now);
        for (int d = 0; d < 3; ++d)
            xyz[3 * i + d] = static_cast<float>(m.p[d]);
    }
}

std::array<double, 3> Simulator::position_of(int i) const {
    return impl_->motion_at(i, impl_->now).p;
}
std::array<double, 3> Simulator::velocity_of(int i) const {
    return impl_->motion_at(i, impl_->now).v;
}
std::vector<std::uint8_t> Simulator::species() const {
    std::vector<std::uint8_t> out;
    out.reserve(impl_->particles.size());
    for (const Particle& p : impl_->particles)
        out.push_back(p.species);
    return out;
}

std::uint8_t Simulator::species_of(int i) const {
    return impl_->particles[i].species;
}

EngineState Simulator::checkpoint() const {
    if (!impl_->at_boundary)
        throw std::logic_error("Simulator::checkpoint: not at a boundary of the rebase grid");
    EngineState s;
    s.time = impl_->origin;
    const std::size_t n = impl_->particles.size();
    s.species.resize(n);
    s.position.resize(3 * n);
    s.velocity.resize(3 * n);
    s.since_last_collision.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        const Particle& p = impl_->particles[i];
        s.species[i] = p.species;
        for (int d = 0; d < 3; ++d) {
            s.position[3 * i + d] = p.x[d];
            s.velocity[3 * i + d] = p.v[d];
        }
        s.since_last_collision[i] = -p.last_collision;
    }
    std::ostringstream rng_text;
    rng_text << impl_->rng;
    s.rng_state = rng_text.str();
    s.stats = impl_->stats;
    return s;
}

void Simulator::set_collision_observer(CollisionObserver observer, void* user) {
    impl_->observer = observer;
    impl_->observer_user = user;
}

void Simulator::set_hole_crossing_observer(HoleCrossingObserver observer, void* user) {
    impl_->crossing_observer = observer;
    impl_->crossing_user = user;
}

void Simulator::set_abandon_check(AbandonCheck check, void* user) {
    impl_->abandon_check = check;
    impl_->abandon_user = user;
}

} // namespace granclock
