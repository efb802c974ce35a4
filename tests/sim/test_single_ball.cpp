// One ball against the analytic results: bounce series, hole edges and corners.
#include "test_support.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace granclock;
using testing::one_ball;
using testing::plain_system;
using testing::run_until_event;

TEST_CASE("bounces on a fixed floor follow the analytic series", "[single-ball]") {
    const double e = 0.9, r = 1.0, drop = 20.0;
    Simulator sim = one_ball(plain_system(e, e), {10, 25, r + drop}, {0, 0, 0});
    std::vector<double> hits;
    sim.set_collision_observer(
        [](const Simulator::CollisionRecord& c, void* user) {
            static_cast<std::vector<double>*>(user)->push_back(c.time);
        },
        &hits);
    sim.advance_to(100.0);
    // First fall takes sqrt(2 h / g); after the k-th hit the speed is e^k sqrt(2 g h) and
    // the flight lasts 2 v / g.
    double t = std::sqrt(2 * drop), v = std::sqrt(2 * drop);
    REQUIRE(hits.size() >= 10);
    for (std::size_t k = 0; k < 10; ++k) {
        CHECK(hits[k] == Approx(t).epsilon(1e-12));
        v *= e;
        t += 2 * v;
    }
}

TEST_CASE("a ball thrown at the hole's bottom edge hits it at the analytic time and point",
          "[single-ball]") {
    const Container box;
    const double r = 1.0, contact_time = 3.0, angle = 0.6; // normal tilted up by `angle`
    // Contact state: centre at distance r from the edge line (x = 50, z = 35), moving in.
    const std::array<double, 3> at{box.divider_x() - r * std::cos(angle), 25.0,
                                   box.hole_z_min() + r * std::sin(angle)};
    const std::array<double, 3> v_at{2.0, 0.3, -1.0};
    const testing::Throw start = testing::thrown_to(at, v_at, contact_time);
    Simulator sim = one_ball(plain_system(1, 1), start.x0, start.v0);
    REQUIRE(run_until_event(
        sim, {EventType::HoleEdge, EventType::DividerFace, EventType::Floor, EventType::SideWall},
        10));
    CHECK(sim.stats().of(EventType::HoleEdge) == 1);
    CHECK(sim.time() == Approx(contact_time).epsilon(1e-12));
    const auto x = sim.position_of(0);
    CHECK(x[0] == Approx(at[0]).epsilon(1e-11));
    CHECK(x[1] == Approx(at[1]).epsilon(1e-11));
    CHECK(x[2] == Approx(at[2]).epsilon(1e-11));
    // Elastic reflection off the edge: the normal component reverses.
    const auto v = sim.velocity_of(0);
    const double nx = -std::cos(angle), nz = std::sin(angle);
    CHECK(v[0] * nx + v[2] * nz == Approx(-(v_at[0] * nx + v_at[2] * nz)).epsilon(1e-11));
    CHECK(v[1] == Approx(v_at[1]));
}

TEST_CASE("a ball aimed at a vertical edge hits it at the analytic time", "[single-ball]") {
    const Container box;
    // In the plane of the divider, moving towards the edge at y = y_min: contact when the
    // centre is r away from it.
    const double r = 1.0;
    Simulator sim = one_ball(plain_system(1, 1), {box.divider_x(), 20, 50}, {0, -2.0, 5.0});
    REQUIRE(run_until_event(sim, {EventType::HoleEdge, EventType::DividerFace}, 10));
    CHECK(sim.time() == Approx((20 - box.hole_y_min() - r) / 2.0).epsilon(1e-12));
    CHECK(sim.velocity_of(0)[1] == Approx(2.0));
}

TEST_CASE("balls aimed at the hole's corners touch them at the analytic time and point",
          "[single-ball]") {
    // With a convex hole in a wall of no thickness, a sphere touches a corner only when
    // its centre's projection falls on the corner at the moment it reaches the wall's
    // plane; the face, both edges and the corner then give the same contact (normal
    // along x), and round-off decides which one the engine records. One aim would test
    // whichever won its tie, so many aims are thrown at all four corners from both
    // sides: every contact must come at the analytic time with the analytic rebound,
    // and some must be recorded as corners, so that the corner's own prediction and
    // normal are exercised.
    const Container box;
    const double r = 1.0;
    struct First {
        bool seen = false;
        Simulator::CollisionRecord record{};
    };
    const auto frac = [](double v) { return v - std::floor(v); };
    int corners = 0, aims = 0;
    for (int corner = 0; corner < 4; ++corner)
        for (const double side : {1.0, -1.0}) // +1: from the left compartment
            for (int k = 0; k < 128; ++k, ++aims) {
                // Quasi-random speeds and flight times (the same on every platform).
                const double flight = 2.0 + 2.0 * frac(k * 0.41421356237);
                const std::array<double, 3> v_at{side * (1.0 + 3.0 * frac(k * 0.6180339887)),
                                                 1.6 * (frac(k * 0.7548776662) - 0.5),
                                                 1.6 * (frac(k * 0.5698402910) - 0.5)};
                const std::array<double, 3> at{box.divider_x() - side * r,
                                               (corner & 1) ? box.hole_y_max() : box.hole_y_min(),
                                               (corner & 2) ? box.hole_z_max() : box.hole_z_min()};
                const testing::Throw start = testing::thrown_to(at, v_at, flight);
                Simulator sim = one_ball(plain_system(1, 1), start.x0, start.v0);
                First first;
                sim.set_collision_observer(
                    [](const Simulator::CollisionRecord& c, void* user) {
                        auto& f = *static_cast<First*>(user);
                        if (!f.seen) f = {true, c};
                    },
                    &first);
                INFO("corner " << corner << ", side " << side << ", aim " << k);
                REQUIRE(run_until_event(sim,
                                        {EventType::HoleEdge, EventType::DividerFace,
                                         EventType::HoleCorner, EventType::Floor,
                                         EventType::SideWall, EventType::Ceiling},
                                        2 * flight));
                REQUIRE(first.seen);
                const auto& c = first.record;
                const bool divider = c.type == EventType::DividerFace ||
                                     c.type == EventType::HoleEdge ||
                                     c.type == EventType::HoleCorner;
                CHECK(divider);
                CHECK(c.time == Approx(flight).epsilon(1e-11));
                CHECK(c.normal[0] == Approx(-side).margin(1e-6));
                // Elastic, normal along x: v_x reverses, the rest is kept.
                CHECK(c.va_after[0] == Approx(-v_at[0]).epsilon(1e-9));
                CHECK(c.va_after[1] == Approx(v_at[1]).margin(1e-9));
                CHECK(c.va_after[2] == Approx(v_at[2]).margin(1e-9));
                const auto x = sim.position_of(0);
                CHECK(x[0] == Approx(at[0]).epsilon(1e-11));
                CHECK(x[1] == Approx(at[1]).epsilon(1e-11));
                CHECK(x[2] == Approx(at[2]).epsilon(1e-11));
                if (c.type == EventType::HoleCorner) {
                    CHECK(sim.stats().of(EventType::HoleCorner) == 1);
                    ++corners;
                }
            }
    INFO(corners << " of " << aims << " contacts recorded as corners");
    CHECK(corners > 0);
}

TEST_CASE("a ball thrown through the middle of the hole passes untouched", "[single-ball]") {
    const Container box;
    // Apex at the hole's centre when crossing the divider.
    const double t_cross = 5.0, vx = 4.0;
    const std::array<double, 3> x0{box.divider_x() - vx * t_cross, box.hole_center_y,
                                   box.hole_center_z - 0.5 * t_cross * t_cross};
    Simulator sim = one_ball(plain_system(1, 1), x0, {vx, 0, t_cross});
    sim.advance_to(2 * t_cross - 0.5); // before it reaches the far wall
    CHECK(sim.stats().of(EventType::DividerFace) == 0);
    CHECK(sim.stats().of(EventType::HoleEdge) == 0);
    CHECK(sim.stats().of(EventType::HoleCorner) == 0);
    CHECK(sim.position_of(0)[0] > box.divider_x() + 1.0);
    CHECK(sim.counts().right[kSmall] == 1);
}

TEST_CASE("a saw-tooth floor kicks at v_b and never lets a ball below it", "[single-ball]") {
    System system = plain_system(1, 0.8);
    system.drive =
        make_drive(DriveKind::SawTooth, {{DriveValue::Vb, 0.5}, {DriveValue::Amplitude, 0.2}});
    Simulator sim = one_ball(system, {10, 25, 5}, {0, 0, 0});
    double worst = 1e9;
    for (double t = 0.01; t < 200; t += 0.01) {
        sim.advance_to(t);
        worst = std::min(worst, sim.position_of(0)[2] - 1.0 - sim.floor_height());
    }
    CHECK(worst > -1e-9);
    CHECK(sim.stats().of(EventType::Floor) > 10); // steady flights last about 18
}

TEST_CASE("ten million time units of elastic bouncing keep the period and the height",
          "[single-ball]") {
    // Dropped from 20 above contact: every flight lasts 2 sqrt(2 h / g) exactly. Times are
    // re-expressed from a moving origin, so t = 10^7 is resolved as finely as t = 1.
    const double drop = 20.0;
    Simulator sim = one_ball(plain_system(1, 1), {10, 25, 1.0 + drop}, {0, 0, 0});
    const double fall = std::sqrt(2 * drop), flight = 2 * fall;
    const double t_end = 1e7;
    sim.advance_to(t_end);
    // Where the analytic motion is at t_end: the phase within the current flight.
    const double phase = std::fmod(t_end - fall, flight); // time since the last bounce
    const double height = fall * phase - 0.5 * phase * phase;
    CHECK(sim.position_of(0)[2] - 1.0 == Approx(height).margin(1e-6));
    CHECK(static_cast<double>(sim.stats().of(EventType::Floor)) ==
          std::floor((t_end - fall) / flight) + 1);
}
