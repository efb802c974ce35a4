// The sinusoidal floor against an independent integration of the ball's motion in the
// floor's frame (Boost.Odeint), and its rule for resting spheres: on the floor while it
// pushes, off it where it decelerates faster than g.
#include "test_support.hpp"

#include <boost/numeric/odeint.hpp>
#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <numbers>
#include <vector>

using namespace granclock;
using testing::one_ball;
using testing::plain_system;

namespace {

constexpr double kRadius = 1.0;

System sinusoidal_system(double e_wall, double amplitude, double omega) {
    // v_b = 2 V_b = A omega
    return testing::driven_system(DriveKind::Sinusoidal, e_wall, amplitude,
                                  0.5 * amplitude * omega);
}

struct Impact {
    double time;
    double speed_after; // v_z just after the hit
};

// The engine's floor hits of one ball.
std::vector<Impact> engine_impacts(Simulator& sim, double until) {
    std::vector<Impact> impacts;
    sim.set_collision_observer(
        [](const Simulator::CollisionRecord& c, void* user) {
            if (c.type == EventType::Floor)
                static_cast<std::vector<Impact>*>(user)->push_back({c.time, c.va_after[2]});
        },
        &impacts);
    sim.advance_to(until);
    return impacts;
}

// The same ball integrated as an ODE in the floor's frame, y = z - r - z_f(t):
// y'' = -g - A omega^2 cos(omega t), with fixed small Runge-Kutta-Fehlberg 7(8) steps, a
// contact where y changes sign, located by bisection of the step. At each contact the
// relative speed is reversed and scaled by e. Nothing of the engine is used.
std::vector<Impact> reference_impacts(double e, double amplitude, double omega, double drop,
                                      int count) {
    using State = std::array<double, 2>; // y, y'
    const auto floor_frame = [=](const State& s, State& ds, double t) {
        ds[0] = s[1];
        ds[1] = -1.0 - amplitude * omega * omega * std::cos(omega * t);
    };
    boost::numeric::odeint::runge_kutta_fehlberg78<State> stepper;
    const auto step = [&](State s, double t, double dt) {
        stepper.do_step(floor_frame, s, t, dt);
        return s;
    };
    const double dt = 1e-3;
    State s{drop, 0.0};
    double t = 0;
    std::vector<Impact> impacts;
    while (static_cast<int>(impacts.size()) < count) {
        const State next = step(s, t, dt);
        if (next[0] > 0) {
            s = next;
            t += dt;
            continue;
        }
        double lo = 0, hi = dt; // y(t + lo) > 0 >= y(t + hi)
        for (int k = 0; k < 60; ++k) {
            const double mid = 0.5 * (lo + hi);
            (step(s, t, mid)[0] > 0 ? lo : hi) = mid;
        }
        State hit = step(s, t, hi);
        t += hi;
        hit[0] = 0;
        hit[1] = -e * hit[1];
        impacts.push_back({t, hit[1] + amplitude * omega * std::sin(omega * t)});
        s = hit;
    }
    return impacts;
}

void require_same_impacts(double e, double amplitude, double omega, double drop) {
    const int count = 25;
    const auto expected = reference_impacts(e, amplitude, omega, drop, count);
    Simulator sim =
        one_ball(sinusoidal_system(e, amplitude, omega), {10, 25, kRadius + drop}, {0, 0, 0});
    const auto got = engine_impacts(sim, expected.back().time + 1e-3);
    REQUIRE(got.size() >= static_cast<std::size_t>(count));
    for (int k = 0; k < count; ++k) {
        INFO("impact " << k);
        CHECK(got[k].time == Approx(expected[k].time).margin(1e-8));
        CHECK(got[k].speed_after == Approx(expected[k].speed_after).margin(1e-8));
    }
}

// The most a resting sphere rises above the floor: a hop of a 64th of a period under the
// floor's push g + A omega^2 (docs/physics.md).
double hop_height(double amplitude, double omega) {
    const double hop = 2 * std::numbers::pi / omega / 64;
    return (1 + amplitude * omega * omega) * hop * hop / 8;
}

// The ball's height above the floor, sampled every dt until `until`.
std::vector<double> gaps_of_resting_ball(double amplitude, double omega, double until, double dt) {
    Simulator sim =
        one_ball(sinusoidal_system(0.8, amplitude, omega), {10, 25, kRadius}, {0, 0, 0});
    std::vector<double> gaps;
    for (double t = dt; t <= until; t += dt) {
        sim.advance_to(t);
        gaps.push_back(sim.position_of(0)[2] - kRadius - sim.floor_height());
    }
    return gaps;
}

} // namespace

TEST_CASE("a ball on a sinusoidal floor hits it when an independent integration says",
          "[single-ball][sinusoidal]") {
    SECTION("elastic") {
        require_same_impacts(1.0, 0.05, 2.0, 3.0);
    }
    SECTION("inelastic") {
        require_same_impacts(0.9, 0.05, 2.0, 3.0);
    }
    SECTION("inelastic, the floor's acceleration above g") {
        require_same_impacts(0.7, 0.02, 8.0, 2.0);
    }
}

TEST_CASE("a ball at rest on a sinusoidal floor stays on it while A omega^2 < g",
          "[single-ball][sinusoidal]") {
    const double amplitude = 0.5, omega = 1.2; // A omega^2 = 0.72 g
    const auto gaps = gaps_of_resting_ball(amplitude, omega, 60, 0.01);
    for (double gap : gaps) {
        REQUIRE(gap > -1e-9);
        REQUIRE(gap <= hop_height(amplitude, omega) * (1 + 1e-9));
    }
}

TEST_CASE("a ball at rest on a sinusoidal floor lifts off where its deceleration passes g",
          "[single-ball][sinusoidal]") {
    const double amplitude = 0.5, omega = 1.6; // A omega^2 = 1.28 g
    // The floor decelerates faster than g from A omega^2 cos(omega t) = -g on.
    const double lift = std::acos(-1 / (amplitude * omega * omega)) / omega;
    const double dt = 1e-3;
    const auto gaps = gaps_of_resting_ball(amplitude, omega, lift + 0.5, dt);
    const double bound = hop_height(amplitude, omega);
    for (std::size_t k = 0; (k + 1) * dt < lift; ++k) {
        REQUIRE(gaps[k] > -1e-9);
        REQUIRE(gaps[k] <= bound * (1 + 1e-9));
    }
    // Off the floor, in free flight from the floor's height and speed at lift-off.
    const auto floor = [&](double t) { return amplitude * (1 - std::cos(omega * t)); };
    const double t = dt * static_cast<double>(gaps.size()), s = t - lift;
    const double flight = floor(lift) + amplitude * omega * std::sin(omega * lift) * s - s * s / 2;
    CHECK(gaps.back() == Approx(flight - floor(t)).epsilon(1e-3));
    CHECK(gaps.back() > 10 * bound);
}

TEST_CASE("no sphere is ever below a sinusoidal floor in a long driven run",
          "[invariants][sinusoidal]") {
    // Gentle (A omega^2 = 0.81 g: spheres resting) and vigorous shaking, 1000 time units.
    const auto [amplitude, vb] = GENERATE(std::pair{1.0, 0.45}, std::pair{0.1, 1.0});
    System system = plain_system(0.9, 0.9);
    system.restitution.contact_duration = 1e-4;
    system.drive = make_drive(DriveKind::Sinusoidal,
                              {{DriveValue::Amplitude, amplitude}, {DriveValue::Vb, vb}});
    system.species[kSmall].count = 180;
    system.species[kLarge].count = 20;
    InitialState initial;
    initial.seed = 7;
    Simulator sim(system, EngineOptions{}, initial);
    double worst = 1e9;
    for (double t = 0.01; t < 1000; t += 0.01) {
        sim.advance_to(t);
        const double floor = sim.floor_height();
        for (int i = 0; i < sim.particle_count(); ++i)
            worst = std::min(worst, sim.position_of(i)[2] -
                                        system.species[sim.species_of(i)].radius - floor);
    }
    INFO("A = " << amplitude << ", V_b = " << vb);
    CHECK(worst > -1e-9);
    CHECK(sim.stats().of(EventType::Floor) > 1000);
}
