// Stiff and extreme cases of the simulator: restitution at both ends of its range,
// gentle shaking, a large sphere filling the hole, a dense bed, grazing contacts, very
// long runs and very large absolute times, and saw-tooth strokes at both ends of their
// range. Each checks the collision laws or conservation against physics, containment
// (worst_violation), and that time advances or the run stops with the right message.
#include "invariant_checks.hpp"
#include "test_support.hpp"

#include "granclock/drives.hpp"
#include "granclock/errors.hpp"
#include "granclock/scene.hpp"

#include <catch2/catch.hpp>

#include <cfloat>
#include <cmath>
#include <limits>
#include <random>
#include <sstream>

using namespace granclock;
using Catch::Matchers::Contains;
using testing::one_ball;
using testing::plain_system;
using testing::run_until_event;
using Vec = std::array<double, 3>;

namespace {

// Containment violations of a sphere against round-off: positions are kept to ~1e-13.
constexpr double kContainment = 1e-9;

// An absolute tolerance alone (Approx's margin keeps its default relative one as well).
Approx within(double target, double margin) {
    return Approx(target).epsilon(0).margin(margin);
}

Scene default_scene_with(std::vector<std::string> sets) {
    SceneReader reader(default_scene_text(), "<embedded>", std::move(sets));
    return read_scene(reader);
}

// Advances to t_end in steps, returning the worst containment violation seen at the
// stops.
double worst_violation_until(Simulator& sim, double t_end, double step) {
    double worst = testing::worst_violation(sim);
    while (sim.time() < t_end) {
        sim.advance_to(std::min(sim.time() + step, t_end));
        worst = std::max(worst, testing::worst_violation(sim));
    }
    return worst;
}

double distance(const Vec& a, const Vec& b) {
    return std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
}

// Where a ball bouncing elastically on a fixed floor is: dropped from rest `drop` above
// contact, at time t its centre is height(t) above contact.
struct ElasticBounce {
    double drop;
    double fall() const { return std::sqrt(2 * drop); }
    double flight() const { return 2 * fall(); }
    double height(double t) const {
        if (t < fall()) return drop - 0.5 * t * t;
        const double s = std::fmod(t - fall(), flight()); // since the last bounce
        return fall() * s - 0.5 * s * s;
    }
    double hits_by(double t) const {
        return t < fall() ? 0 : std::floor((t - fall()) / flight()) + 1;
    }
};

// Uniform motion between two walls: the position at t of x0 + v t reflected at lo, hi.
double bounced_between(double x0, double v, double lo, double hi, double t) {
    const double span = hi - lo;
    const double s = std::fmod(x0 - lo + v * t, 2 * span);
    const double folded = s < 0 ? s + 2 * span : s;
    return lo + (folded <= span ? folded : 2 * span - folded);
}

} // namespace

TEST_CASE("restitution 0.1 and 0.99 on the driven floor keep the laws and containment",
          "[extreme]") {
    for (const char* e : {"0.1", "0.99"}) {
        Scene scene = default_scene_with({std::string("collisions.particle_restitution=") + e,
                                          std::string("collisions.wall_restitution=") + e});
        Simulator sim(scene.system, scene.engine, scene.initial);
        testing::LawChecker laws{&scene.system, &sim};
        sim.set_collision_observer(testing::check_law, &laws);
        const double worst = worst_violation_until(sim, 300, 5);
        INFO("e = " << e << ": events " << sim.stats().total() << ", inelastic " << laws.inelastic);
        CHECK(sim.time() == 300);
        CHECK(laws.pairs > 1000);
        CHECK(laws.inelastic > 1000); // the coefficient itself, not only TC's elastic ones
        testing::check_laws_held(laws);
        CHECK(worst < kContainment);
    }
}

TEST_CASE("an elastic gas on a fixed floor conserves energy at every collision and overall",
          "[extreme]") {
    // Both species, hot, fixed floor: only round-off can change the energy. A collision
    // rounds each velocity component a few times, so each collision's kinetic energy is
    // kept to a few ulps (16 eps), and the total drifts as a random walk of such steps.
    Scene scene =
        default_scene_with({"collisions.particle_restitution=1", "collisions.wall_restitution=1",
                            "drive.vb=0", "initial.temperature=50"});
    Simulator sim(scene.system, scene.engine, scene.initial);
    struct EnergyCheck {
        const Simulator* sim;
        double worst = 0;
    } check{&sim};
    sim.set_collision_observer(
        [](const Simulator::CollisionRecord& c, void* user) {
            auto& k = *static_cast<EnergyCheck*>(user);
            const auto& sp = k.sim->system().species;
            const double ma = sp[k.sim->species_of(c.a)].mass;
            const double mb = c.b >= 0 ? sp[k.sim->species_of(c.b)].mass : 0.0;
            const double before = ma * testing::dot(c.va_before, c.va_before) +
                                  mb * testing::dot(c.vb_before, c.vb_before);
            const double after = ma * testing::dot(c.va_after, c.va_after) +
                                 mb * testing::dot(c.vb_after, c.vb_after);
            k.worst = std::max(k.worst, std::abs(after - before) / before);
        },
        &check);
    const double e0 = sim.energy().total();
    double worst = 0;
    for (int block = 0; block < 4; ++block) {
        sim.advance_events(50'000);
        worst = std::max(worst, testing::worst_violation(sim));
    }
    const double events = static_cast<double>(sim.stats().total());
    const double drift = std::abs(sim.energy().total() - e0) / e0;
    INFO("events " << events << ", worst per collision " << check.worst << ", drift " << drift);
    CHECK(sim.stats().of(EventType::HoleEdge) > 0);
    CHECK(worst < kContainment);
    CHECK(check.worst < 16 * DBL_EPSILON);
    // Round-off of random sign: a random walk of ~eps steps, with room to spare.
    CHECK(drift < 10 * std::sqrt(events) * DBL_EPSILON);
}

TEST_CASE("gentle shaking (V_b = 0.01) settles the gas onto the floor", "[extreme]") {
    // The gas loses its first energy and comes down to the floor. Its spheres cover 30 %
    // of the floor, so it settles as one layer; a lone sphere on that floor hops at the
    // fixed point of v' = (1 + e) v_b - e v, v* = v_b (1 + e) / (1 - e), to h* = v*^2 / 2g.
    // Collisions between neighbours spread the hops, but none may ride on another.
    SECTION("with the TC model time advances") {
        Scene scene = default_scene_with({"drive.vb=0.01"});
        Simulator sim(scene.system, scene.engine, scene.initial);
        const double worst = worst_violation_until(sim, 100, 5);
        CHECK(sim.time() == 100);
        CHECK(worst < kContainment);
        double highest = 0;
        for (int i = 0; i < sim.particle_count(); ++i)
            highest = std::max(highest, sim.position_of(i)[2] -
                                            sim.system().species[sim.species_of(i)].radius);
        const System& s = sim.system();
        const double e = s.restitution.wall;
        const double v_star = s.drive.floor_speed() * (1 + e) / (1 - e);
        const double h_star = v_star * v_star / (2 * s.gravity);
        INFO("highest centre above contact " << highest << ", h* " << h_star);
        CHECK(highest < 10 * h_star);
        CHECK(10 * h_star < s.species[kSmall].radius); // so no sphere rests on another
    }
    SECTION("without it time advances or the run stops with the collapse message") {
        Scene scene = default_scene_with({"drive.vb=0.01", "collisions.contact_duration=0"});
        Simulator sim(scene.system, scene.engine, scene.initial);
        try {
            const double worst = worst_violation_until(sim, 100, 5);
            CHECK(sim.time() == 100);
            CHECK(worst < kContainment);
        } catch (const RunError& stop) {
            CHECK_THAT(stop.what(),
                       Contains("inelastic collapse") && Contains("collisions.contact_duration"));
            CHECK(testing::worst_violation(sim) < kContainment);
        }
    }
}

namespace {

// The r2/r1 = 10 container: a hole 0.2 wider than a large sphere of radius 10, and
// tall (z from 20 to 80), so that a large sphere can sit in it.
System wide_sphere_system() {
    System s = plain_system(1, 1);
    s.species[kSmall] = {1.0, 1.0, 0};
    s.species[kLarge] = {10.0, 1000.0, 1};
    s.container.hole_width = 20.2;
    s.container.hole_height = 60;
    s.container.hole_center_z = 50;
    return s;
}

} // namespace

TEST_CASE("a large sphere as wide as the hole rattles between its edges as analysed", "[extreme]") {
    // In the divider's plane (v_x = 0) the sphere's cut disc is the full sphere: it
    // bounces on the bottom edge as on a floor, and between the two vertical edges, 0.1
    // away on each side, as between two walls; x stays on the plane.
    const System system = wide_sphere_system();
    const Container& box = system.container;
    const double r = 10, drop = 5, vy = 0.05;
    const Vec x0{box.divider_x(), box.hole_center_y, box.hole_z_min() + r + drop};
    Simulator sim =
        Simulator::from_particles(system, {}, {kLarge}, {x0[0], x0[1], x0[2]}, {0, vy, 0});
    const ElasticBounce bounce{drop};
    for (const double t : {7.25, 31.5, 100.0, 263.75}) {
        sim.advance_to(t);
        const Vec x = sim.position_of(0);
        INFO("t = " << t);
        CHECK(x[0] == box.divider_x());
        CHECK(x[1] ==
              within(bounced_between(x0[1], vy, box.hole_y_min() + r, box.hole_y_max() - r, t),
                     1e-9));
        CHECK(x[2] - box.hole_z_min() - r == within(bounce.height(t), 1e-9));
        CHECK(testing::worst_violation(sim) < kContainment);
    }
    // Every contact was with the rim: the bottom edge's bounces and the side edges'.
    const double side_hits = std::floor((263.75 * vy - 0.1) / 0.2) + 1;
    CHECK(sim.stats().of(EventType::HoleEdge) == bounce.hits_by(263.75) + side_hits);
    CHECK(sim.stats().collisions() == sim.stats().of(EventType::HoleEdge));
}

TEST_CASE("a large sphere sliding out of the hole among small ones keeps energy and containment",
          "[extreme]") {
    // The same sphere drifting slowly out of the plane: its rim contacts turn ever more
    // towards x, and it leaves the hole for the floor, among 60 small spheres (r2/r1 = 10,
    // m2/m1 = 1000).
    System system = wide_sphere_system();
    system.species[kSmall].count = 60;
    const Container& box = system.container;
    std::vector<std::uint8_t> species{kLarge};
    std::vector<double> x{box.divider_x(), box.hole_center_y, box.hole_z_min() + 15};
    std::vector<double> v{0.02, 0.05, 0};
    std::mt19937_64 rng(3);
    std::normal_distribution<double> thermal(0.0, 1.0);
    for (int k = 0; k < 60; ++k) { // a lattice in front of the hole, on both sides
        species.push_back(kSmall);
        const double side = k % 2 ? 1 : -1;
        x.insert(x.end(), {box.divider_x() + side * (13 + 3 * (k / 2 % 5)), 10 + 3.0 * (k / 10),
                           5 + 6.0 * (k / 2 % 5)});
        v.insert(v.end(), {thermal(rng), thermal(rng), thermal(rng)});
    }
    Simulator sim = Simulator::from_particles(system, {}, species, x, v);
    const double e0 = sim.energy().total();
    const double worst = worst_violation_until(sim, 300, 0.5);
    INFO("large sphere at x = " << sim.position_of(0)[0] << ", rim contacts "
                                << sim.stats().of(EventType::HoleEdge) << ", pairs "
                                << sim.stats().of(EventType::Pair));
    CHECK(sim.time() == 300);
    CHECK(sim.stats().of(EventType::HoleEdge) > 20);
    CHECK(sim.stats().of(EventType::Pair) > 20);
    CHECK(std::abs(sim.position_of(0)[0] - box.divider_x()) > system.species[kLarge].radius);
    CHECK(worst < kContainment);
    CHECK(std::abs(sim.energy().total() - e0) / e0 < 1e-12);
}

namespace {

// Small spheres on a face-centred cubic lattice stretched to a packing fraction of
// 0.64 (random close packing), each moved at random by up to `jitter` along each axis
// (less than the gap the stretch leaves), filling both compartments up to `layers`
// planes of spheres.
std::vector<double> dense_bed(const Container& box, double r, int layers, double jitter,
                              std::mt19937_64& rng) {
    const double fcc = 0.7404804896930610; // pi / (3 sqrt 2), spheres in contact
    const double half = std::sqrt(2.0) * r * std::cbrt(fcc / 0.64); // half a cubic cell
    std::uniform_real_distribution<double> shift(-jitter, jitter);
    std::vector<double> x;
    for (const double x_min : {r, box.divider_x() + r}) {
        const int nx = static_cast<int>((box.divider_x() - 2 * (r + jitter)) / half) + 1;
        const int ny = static_cast<int>((box.depth - 2 * (r + jitter)) / half) + 1;
        for (int k = 0; k < layers; ++k)
            for (int j = 0; j < ny; ++j)
                for (int i = 0; i < nx; ++i)
                    if ((i + j + k) % 2 == 0) // the FCC sites among the half-cell grid
                        x.insert(x.end(), {x_min + jitter + i * half + shift(rng),
                                           r + jitter + j * half + shift(rng),
                                           r + jitter + k * half + shift(rng)});
    }
    return x;
}

} // namespace

TEST_CASE("a dense bed of thousands of spheres near random close packing keeps the laws",
          "[extreme]") {
    // Four planes of small spheres at a packing fraction of 0.64 on the driven floor;
    // neighbours 0.1 apart collide within a fraction of a time unit. Ten events a sphere.
    Scene scene = default_scene_with({});
    System& system = scene.system;
    std::mt19937_64 rng(5);
    // The stretch leaves gaps of 2 r ((0.74 / 0.64)^(1/3) - 1) ~ 0.0996 between
    // neighbours; two jitters of sqrt(3) * 0.02 each stay below it.
    const std::vector<double> x = dense_bed(system.container, 1.0, 4, 0.02, rng);
    const int n = static_cast<int>(x.size() / 3);
    system.species[kSmall].count = n;
    system.species[kLarge].count = 0;
    std::normal_distribution<double> thermal(0.0, 0.5);
    std::vector<double> v(x.size());
    for (double& c : v)
        c = thermal(rng);
    Simulator sim =
        Simulator::from_particles(system, scene.engine, std::vector<std::uint8_t>(n, kSmall), x, v);
    REQUIRE(n > 4000);
    REQUIRE(testing::worst_violation(sim) <= 0);
    testing::LawChecker laws{&system, &sim};
    sim.set_collision_observer(testing::check_law, &laws);
    double worst = 0;
    for (int block = 0; block < 4; ++block) {
        sim.advance_events(10ull * n / 4);
        worst = std::max(worst, testing::worst_violation(sim));
    }
    INFO(n << " spheres, time " << sim.time() << ", pairs " << laws.pairs << ", floor "
           << laws.floors);
    CHECK(sim.time() > 0);
    CHECK(laws.pairs > 2 * n);
    CHECK(laws.inelastic > n);
    testing::check_laws_held(laws);
    CHECK(worst < kContainment);
}

TEST_CASE("a sphere rolling along the divider's face crosses the hole's rim untouched",
          "[extreme]") {
    // Tangent to the face (x = w - r, v_x = 0), the sphere's contact point rises into
    // the hole across its bottom edge, and leaves it exactly through the corner
    // (y_max, z_min) at t = 10: every touch of the rim is tangent. It then bounces off
    // the side wall and the floor, elastically. A tangent touch is a double root of the
    // gap, whose time round-off fixes only to ~sqrt(eps): the engine may record it, with
    // an approach speed, and so a kick, of that order and no more.
    const Container box;
    const double r = 1;
    const Vec x0{box.divider_x() - r, 30, 20}, v0{0, 1, 6.5};
    REQUIRE(x0[1] + v0[1] * 10 == box.hole_y_max());
    REQUIRE(x0[2] + v0[2] * 10 - 50 == box.hole_z_min());
    Simulator sim = one_ball(plain_system(1, 1), x0, v0);
    // z: thrown up from 20 - r above contact at 6.5, bouncing elastically from then on.
    const double h0 = x0[2] - r, apex = h0 + 0.5 * v0[2] * v0[2];
    const ElasticBounce after_apex{apex};
    // The touches come while the sphere rises (t <= 10), never faster than it starts.
    const double kick = 10 * std::sqrt(DBL_EPSILON) * std::hypot(v0[1], v0[2]);
    for (double t = 0.5; t <= 60; t += 0.5) {
        sim.advance_to(t);
        const Vec x = sim.position_of(0);
        INFO("t = " << t);
        const Vec v = sim.velocity_of(0);
        CHECK(std::abs(v[0]) < kick);
        CHECK(x[0] == within(box.divider_x() - r, kick * t));
        CHECK(x[1] == within(bounced_between(x0[1], v0[1], r, box.depth - r, t), 1e-9));
        const double height =
            t < v0[2] ? h0 + v0[2] * t - 0.5 * t * t : after_apex.height(t - v0[2]);
        CHECK(x[2] - r == within(height, 1e-9));
        CHECK(testing::worst_violation(sim) < kContainment);
    }
}

TEST_CASE("a sphere grazing a vertical hole edge hits it or misses it as the geometry says",
          "[extreme]") {
    // Passing the plane at y = y_min + b, moving along x: the distance to the edge line
    // is sqrt(dx^2 + b^2), so a sphere with b < r touches it at dx = -sqrt(r^2 - b^2),
    // at a glancing angle, and one with b > r passes untouched.
    const Container box;
    const double r = 1, vx = 2, x_start = box.divider_x() - 10;
    for (const double delta : {1e-6, 1e-9, -1e-9, -1e-6}) {
        const double b = r * (1 - delta);
        const Vec x0{x_start, box.hole_y_min() + b, 50}, v0{vx, 0, 2};
        Simulator sim = one_ball(plain_system(1, 1), x0, v0);
        struct First {
            bool seen = false;
            Simulator::CollisionRecord record{};
        } first;
        sim.set_collision_observer(
            [](const Simulator::CollisionRecord& c, void* user) {
                auto& f = *static_cast<First*>(user);
                if (!f.seen) f = {true, c};
            },
            &first);
        sim.advance_to(9.5); // before the far side wall
        INFO("b = r (1 - " << delta << ")");
        CHECK(testing::worst_violation(sim) < kContainment);
        if (delta < 0) {
            CHECK_FALSE(first.seen);
            CHECK(sim.position_of(0)[0] == within(x_start + vx * 9.5, 1e-12));
            continue;
        }
        REQUIRE(first.seen);
        const auto& c = first.record;
        const double dx = std::sqrt(r * r - b * b);
        CHECK(c.type == EventType::HoleEdge);
        // The gap's round-off (~eps times its terms, ~100) over its slope at the root
        // (2 v_x dx, 1.8e-4 at delta = 1e-9) bounds the time's error.
        const double dt = 100 * DBL_EPSILON / (2 * vx * dx);
        CHECK(c.time == within((10 - dx) / vx, 10 * dt));
        // Elastic, normal (-dx, b, 0) / r from the edge: v' = v - 2 (v.n) n; the kick
        // along y, 2 v_x dx b / r^2, carries the time's error through dx.
        const Vec n{-dx / r, b / r, 0};
        const double vn = vx * n[0];
        CHECK(c.va_after[0] == Approx(vx - 2 * vn * n[0]).epsilon(1e-12));
        CHECK(c.va_after[1] == within(-2 * vn * n[1], 10 * 2 * vx * vx * dt));
    }
}

TEST_CASE("a sphere grazing the hole's bottom edge at its apex hits it at the quartic's root",
          "[extreme]") {
    // The apex of its parabola right above the edge (x = w, z = z_min + b), moving at
    // v_x: with s the time from the apex, the squared distance to the edge line is
    // v_x^2 s^2 + (b - s^2 / 2)^2, whose minimum (v_x^2 > b) is b^2 at s = 0. For b < r
    // the contact comes at s^2 = 2 (sqrt((v_x^2 - b)^2 + r^2 - b^2) - (v_x^2 - b)), before
    // the apex; for b > r the sphere passes untouched.
    const Container box;
    const double r = 1, vx = 2, t_apex = 5;
    for (const double delta : {1e-6, 1e-9, -1e-9}) {
        const double b = r * (1 - delta);
        const testing::Throw start =
            testing::thrown_to({box.divider_x(), 25, box.hole_z_min() + b}, {vx, 0, 0}, t_apex);
        Simulator sim = one_ball(plain_system(1, 1), start.x0, start.v0);
        INFO("b = r (1 - " << delta << ")");
        const bool hit = run_until_event(
            sim,
            {EventType::HoleEdge, EventType::DividerFace, EventType::HoleCorner, EventType::Floor},
            t_apex + 3);
        CHECK(testing::worst_violation(sim) < kContainment);
        if (delta < 0) {
            CHECK_FALSE(hit);
            continue;
        }
        REQUIRE(hit);
        CHECK(sim.stats().of(EventType::HoleEdge) == 1);
        const double a = vx * vx - b;
        const double s = std::sqrt(2 * (std::sqrt(a * a + r * r - b * b) - a));
        // The gap's round-off (~eps times its terms, ~100) over its slope at the root
        // (2 (v_x^2 - b) s, 1.5e-4 at delta = 1e-9) bounds the time's error.
        const double dt = 100 * DBL_EPSILON / (2 * a * s);
        CHECK(sim.time() == within(t_apex - s, 10 * dt));
        // Elastic off the edge, normal (-v_x s, 0, b - s^2 / 2) / r, velocity (v_x, 0, s):
        // v_z' ~ (1 + 2 (v_x^2 - b)) s carries the time's error.
        const Vec n{-vx * s / r, 0, (b - 0.5 * s * s) / r};
        const double vn = vx * n[0] + s * n[2];
        const Vec v = sim.velocity_of(0);
        CHECK(v[0] == Approx(vx - 2 * vn * n[0]).epsilon(1e-9));
        CHECK(v[2] == within(s - 2 * vn * n[2], 10 * (1 + 2 * a) * dt));
    }
}

TEST_CASE("a sphere meeting a hole corner at a glancing angle rebounds as off the face",
          "[extreme]") {
    // Nearly parallel to the divider (v_x = 1e-3 against 1 along y and z), the sphere
    // reaches the plane with its centre's projection on a corner: the face, the edges and
    // the corner give the same contact, normal along x.
    const Container box;
    const double r = 1, flight = 3, vx = 1e-3;
    for (int corner = 0; corner < 4; ++corner) {
        const double sy = (corner & 1) ? 1 : -1, sz = (corner & 2) ? 1 : -1;
        const Vec at{box.divider_x() - r, (corner & 1) ? box.hole_y_max() : box.hole_y_min(),
                     (corner & 2) ? box.hole_z_max() : box.hole_z_min()};
        for (const double inward : {1.0, -1.0}) { // projection coming from the hole or the face
            const Vec v_at{vx, -inward * sy, -inward * sz};
            const testing::Throw start = testing::thrown_to(at, v_at, flight);
            Simulator sim = one_ball(plain_system(1, 1), start.x0, start.v0);
            INFO("corner " << corner << ", from " << (inward > 0 ? "the hole" : "the face"));
            REQUIRE(run_until_event(sim,
                                    {EventType::HoleEdge, EventType::DividerFace,
                                     EventType::HoleCorner, EventType::Floor},
                                    2 * flight));
            CHECK(sim.stats().of(EventType::Floor) == 0);
            CHECK(testing::worst_violation(sim) < kContainment);
            CHECK(sim.time() == Approx(flight).epsilon(1e-9));
            const Vec v = sim.velocity_of(0);
            CHECK(v[0] == Approx(-vx).epsilon(1e-6));
            CHECK(v[1] == within(v_at[1], 1e-9));
            CHECK(v[2] == within(v_at[2], 1e-9));
        }
    }
}

TEST_CASE("two spheres on near-tangent paths collide at the analytic time or miss", "[extreme]") {
    // Head on along x, offset by b in y (both fall alike, so the relative motion is a
    // line): they touch iff b < sigma = 2 r, when their centres are sqrt(sigma^2 - b^2)
    // apart along x, with the restitution law along that normal.
    const double r = 1, sigma = 2 * r, e = 0.9, gap0 = 10, v = 1;
    for (const double delta : {1e-6, 1e-9, -1e-9, -1e-6}) {
        const double b = sigma * (1 - delta);
        System system = plain_system(e, 1);
        system.species[kSmall].count = 2;
        system.species[kLarge].count = 0;
        Simulator sim = Simulator::from_particles(
            system, {}, {kSmall, kSmall}, {30, 25, 20, 30 + gap0, 25 + b, 20}, {v, 0, 0, -v, 0, 0});
        INFO("b = sigma (1 - " << delta << ")");
        const double along = std::sqrt(std::max(0.0, sigma * sigma - b * b));
        const double t_contact = (gap0 - along) / (2 * v);
        const bool hit = run_until_event(sim, {EventType::Pair}, t_contact + 1);
        CHECK(testing::worst_violation(sim) < kContainment);
        if (delta < 0) {
            CHECK_FALSE(hit);
            CHECK(sim.velocity_of(0)[0] == v);
            CHECK(sim.velocity_of(1)[0] == -v);
            continue;
        }
        REQUIRE(hit);
        CHECK(sim.time() == Approx(t_contact).epsilon(1e-12));
        // n from sphere 1 to sphere 0; v_n = -2 v n_x; equal masses share the impulse.
        const Vec n{-along / sigma, -b / sigma, 0};
        const double vn = 2 * v * n[0];
        const double kick = 0.5 * (1 + e) * vn;
        const Vec v0 = sim.velocity_of(0), v1 = sim.velocity_of(1);
        CHECK(v0[0] == Approx(v - kick * n[0]).epsilon(1e-9));
        CHECK(v0[1] == Approx(-kick * n[1]).epsilon(1e-5));
        CHECK(v1[0] == Approx(-v + kick * n[0]).epsilon(1e-9));
        CHECK(v1[1] == Approx(kick * n[1]).epsilon(1e-5));
        CHECK(distance(sim.position_of(0), sim.position_of(1)) == Approx(sigma).epsilon(1e-12));
    }
}

namespace {

// A few balls dropped from rest in a tall box, each alone in its column, with their
// drops above contact. Cells as tall as the box and a box twice as long as a cell on
// each side keep the balls in one cell away from the divider: floor hits and rebases
// are the only events.
struct Columns {
    System system;
    EngineOptions options;
    std::vector<std::uint8_t> species;
    std::vector<double> position, velocity;
};

Columns dropped_balls(const std::vector<double>& drops) {
    Columns c;
    c.system = plain_system(1, 1);
    Container& box = c.system.container;
    box.height = 2 + *std::max_element(drops.begin(), drops.end()) + 10;
    c.options.cell_size = box.height;
    box.compartment_width = 2 * c.options.cell_size;
    box.depth = 10;
    box.hole_width = box.hole_height = 4;
    box.hole_center_y = 5;
    box.hole_center_z = box.height - 3;
    c.system.species[kSmall].count = static_cast<int>(drops.size());
    c.system.species[kLarge].count = 0;
    for (std::size_t k = 0; k < drops.size(); ++k) {
        c.species.push_back(kSmall);
        c.position.insert(c.position.end(),
                          {3.0 + 3.0 * (k % 2), 3.0 + 3.0 * (k / 2 % 2), 1.0 + drops[k]});
        c.velocity.insert(c.velocity.end(), {0.0, 0.0, 0.0});
    }
    return c;
}

} // namespace

TEST_CASE("balls bouncing for 1e8 time units keep their analytic height and phase", "[extreme]") {
    // Elastic on a fixed floor: a ball dropped from h bounces back to h, every flight
    // lasting 2 sqrt(2 h / g). Two million rebases on the way (engine.rebase_interval =
    // 50). Each hit and each rebase is computed in local time, so the energy only takes
    // a random walk of round-off steps (a few ulps of h each): the apex stays at h to
    // 1e-12, and the flights' period to 1e-13, which bounds the phase error at t.
    const std::vector<double> drops{2000, 5000, 8000};
    const Columns c = dropped_balls(drops);
    Simulator sim =
        Simulator::from_particles(c.system, c.options, c.species, c.position, c.velocity);
    const double t_end = 1e8;
    sim.advance_to(t_end);
    CHECK(sim.time() == t_end);
    double hits = 0;
    for (std::size_t k = 0; k < drops.size(); ++k) {
        const ElasticBounce bounce{drops[k]};
        const Vec x = sim.position_of(static_cast<int>(k)),
                  v = sim.velocity_of(static_cast<int>(k));
        const double height = x[2] - 1.0 + 0.5 * v[2] * v[2]; // the apex of the flight
        INFO("drop " << drops[k] << ": apex " << height << ", centre " << x[2]);
        CHECK(height == Approx(drops[k]).epsilon(1e-12));
        const double phase_error = 1e-13 * t_end * std::sqrt(2 * drops[k]);
        CHECK(x[2] - 1.0 == within(bounce.height(t_end), phase_error));
        hits += bounce.hits_by(t_end);
    }
    CHECK(static_cast<double>(sim.stats().of(EventType::Floor)) == hits);
}

TEST_CASE("a saw-tooth of amplitude 1e-6 drives a ball to the zero-amplitude fixed point",
          "[extreme]") {
    // The floor rises at v_b through a stroke of 1e-6 (a period of 7e-7) and every hit
    // obeys v' = (1 + e) v_b - e v, so the bounce converges, by a factor e a hit, to
    // v* = v_b (1 + e) / (1 - e), the zero-amplitude limit; the hit heights differ from
    // it by at most A.
    const double e = 0.5, amplitude = 1e-6;
    System system = plain_system(1, e);
    system.drive = make_drive(DriveKind::SawTooth,
                              {{DriveValue::Vb, 0.72}, {DriveValue::Amplitude, amplitude}});
    Simulator sim = one_ball(system, {10, 25, 5}, {0, 0, 0});
    const double v_star = system.drive.floor_speed() * (1 + e) / (1 - e);
    for (int hit = 0; hit < 60; ++hit) {
        REQUIRE(run_until_event(sim, {EventType::Floor}, 1e3));
        INFO("hit " << hit << " at t = " << sim.time());
        CHECK(sim.floor_height() >= 0);
        CHECK(sim.floor_height() <= amplitude);
        CHECK(sim.position_of(0)[2] - 1.0 == within(sim.floor_height(), 1e-12));
    }
    // After 60 hits the start is forgotten (0.5^60); what is left is the stroke's part.
    CHECK(sim.velocity_of(0)[2] == within(v_star, 10 * amplitude));
}

TEST_CASE("a saw-tooth of amplitude 1e-6 keeps the laws and containment for a gas", "[extreme]") {
    Scene scene = default_scene_with({"drive.kind=saw-tooth", "drive.amplitude=1e-6"});
    Simulator sim(scene.system, scene.engine, scene.initial);
    testing::LawChecker laws{&scene.system, &sim};
    sim.set_collision_observer(testing::check_law, &laws);
    const double worst = worst_violation_until(sim, 100, 2);
    INFO("events " << sim.stats().total() << ", floor " << laws.floors);
    CHECK(sim.time() == 100);
    CHECK(laws.floors > 1000);
    CHECK(laws.worst_normal < 1e-11);
    CHECK(laws.worst_tangent < 1e-11);
    CHECK(worst < kContainment);
}

TEST_CASE("a saw-tooth stroke near the box height is refused or run to its top", "[extreme]") {
    // The floor at the top of its stroke must leave a large sphere room below the
    // ceiling: height - 2 r2 = 146 in the default box.
    CHECK_THROWS_WITH(default_scene_with({"drive.kind=saw-tooth", "drive.amplitude=146"}),
                      Contains("drive.amplitude") && Contains("leaves no room below the ceiling") &&
                          Contains("must be below 146"));
    // Just below: the floor lifts the gas to within 0.1 of the ceiling for a large
    // sphere and drops away from under it, once a period (145.9 / 1.44 ~ 101). On a floor
    // moving at a steady speed the spheres come to rest on it as on a fixed one, held
    // off inelastic collapse by the TC model at ~1 / t_c events a sphere and time unit:
    // a small gas and t_c = 1e-2 keep that short.
    Scene scene =
        default_scene_with({"drive.kind=saw-tooth", "drive.amplitude=145.9", "small.count=40",
                            "large.count=4", "collisions.contact_duration=1e-2"});
    Simulator sim(scene.system, scene.engine, scene.initial);
    testing::LawChecker laws{&scene.system, &sim};
    sim.set_collision_observer(testing::check_law, &laws);
    const double period = scene.system.drive.period();
    const double worst = worst_violation_until(sim, 1.5 * period, period / 100);
    INFO("events " << sim.stats().total() << ", ceiling " << sim.stats().of(EventType::Ceiling));
    CHECK(sim.time() == 1.5 * period);
    CHECK(sim.stats().of(EventType::Ceiling) > 0); // carried up to the ceiling
    CHECK(laws.worst_normal < 1e-11);
    CHECK(laws.worst_tangent < 1e-11);
    CHECK(worst < kContainment);
}

namespace {

// A saved state of three balls at time `t0`; the first dropped from rest 20 above
// contact, the second to pass the divider against the hole's bottom edge.
EngineState three_balls_at(double t0) {
    EngineState state;
    state.time = t0;
    state.species = {kSmall, kSmall, kSmall};
    state.position = {10, 10, 21, 20, 30, 34.5, 70, 40, 8};
    state.velocity = {0, 0, 0, 0.5, 0, 0, -0.25, 0.125, 3};
    state.since_last_collision.assign(3, std::numeric_limits<double>::infinity());
    std::ostringstream rng;
    rng << std::mt19937_64(1);
    state.rng_state = rng.str();
    return state;
}

} // namespace

TEST_CASE("a run resumed at t = 1e9 flies as precisely as one at t = 0", "[extreme]") {
    // At t = 1e9 a double resolves only 1.2e-7; times are kept from the origin of the
    // rebase grid, so the flights from a state saved at 1e9 are those from the same state
    // at 0, to round-off. The stops are binary fractions, exact at both origins. The
    // saw-tooth's period (0.5) divides 1e9, so its phase is the same at both.
    System fixed = plain_system(1, 1);
    System saw_tooth = plain_system(1, 0.8);
    saw_tooth.drive =
        make_drive(DriveKind::SawTooth, {{DriveValue::Vb, 0.5}, {DriveValue::Amplitude, 0.5}});
    for (System system : {fixed, saw_tooth}) {
        system.species[kSmall].count = 3;
        system.species[kLarge].count = 0;
        const double t0 = 1e9;
        Simulator late(system, {}, three_balls_at(t0));
        Simulator early(system, {}, three_balls_at(0));
        INFO(drive_info(system.drive.kind()).name);
        for (const double t : {0.25, 13.5, 137.75, 1000.125}) {
            late.advance_to(t0 + t);
            early.advance_to(t);
            INFO("t = " << t);
            REQUIRE(late.time() - t0 == t);
            CHECK(late.stats().total() == early.stats().total());
            for (int i = 0; i < 3; ++i)
                for (int d = 0; d < 3; ++d) {
                    CHECK(late.position_of(i)[d] == within(early.position_of(i)[d], 1e-12));
                    CHECK(late.velocity_of(i)[d] == within(early.velocity_of(i)[d], 1e-12));
                }
            CHECK(late.floor_height() == within(early.floor_height(), 1e-12));
            if (system.drive.kind() == DriveKind::ZeroAmplitude)
                CHECK(late.position_of(0)[2] - 1 == within(ElasticBounce{20}.height(t), 1e-9));
        }
        CHECK(late.stats().of(EventType::HoleEdge) + late.stats().of(EventType::DividerFace) > 0);
        CHECK(late.stats().of(EventType::Floor) > 50);
    }
}
