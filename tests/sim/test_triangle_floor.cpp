// The triangle floor (the symmetric saw-tooth) against an independent integration of the
// ball's flight over the floor's own formula, impact by impact, and its limit of
// vanishing amplitude against a small but finite stroke.
#include "invariant_checks.hpp"
#include "test_support.hpp"

#include <boost/numeric/odeint.hpp>
#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <random>
#include <vector>

using namespace granclock;
using testing::one_ball;

namespace {

constexpr double kRadius = 1.0;

System triangle_system(double e_wall, double amplitude, double vb) {
    System s = testing::driven_system(DriveKind::Triangle, e_wall, amplitude, vb);
    s.container.height = 1000; // room for an elastic ball the floor heats
    return s;
}

// The floor of stroke A moving at +-u: up from 0 over [0, A/u), down over [A/u, 2A/u).
struct Triangle {
    double amplitude, speed;
    double rise() const { return amplitude / speed; }
    double into(double t) const { return std::fmod(t, 2 * rise()); }
    bool rising(double t) const { return into(t) < rise(); }
    double height(double t) const {
        return rising(t) ? speed * into(t) : amplitude - speed * (into(t) - rise());
    }
    double velocity(double t) const { return rising(t) ? speed : -speed; }
};

struct Impact {
    double time;
    double speed_after; // v_z just after the hit
    bool on_falling_floor;
};

std::vector<Impact> engine_impacts(Simulator& sim, double until) {
    std::vector<Impact> impacts;
    sim.set_collision_observer(
        [](const Simulator::CollisionRecord& c, void* user) {
            if (c.type == EventType::Floor)
                static_cast<std::vector<Impact>*>(user)->push_back({c.time, c.va_after[2], false});
        },
        &impacts);
    sim.advance_to(until);
    return impacts;
}

// The ball in the lab frame, z'' = -g, with fixed small Runge-Kutta-Fehlberg 7(8) steps;
// a contact where z - r - z_f(t) changes sign, located by bisection of the step, and the
// moving-floor rule applied with the floor's velocity there. Nothing of the engine is
// used.
std::vector<Impact> reference_impacts(double e, const Triangle& floor, double z0, double v0,
                                      int count) {
    using State = std::array<double, 2>; // z, z'
    const auto flight = [](const State& s, State& ds, double) {
        ds[0] = s[1];
        ds[1] = -1.0;
    };
    boost::numeric::odeint::runge_kutta_fehlberg78<State> stepper;
    const auto step = [&](State s, double t, double dt) {
        stepper.do_step(flight, s, t, dt);
        return s;
    };
    const auto gap = [&](const State& s, double t) { return s[0] - kRadius - floor.height(t); };
    const double dt = 1e-3;
    State s{z0, v0};
    double t = 0;
    std::vector<Impact> impacts;
    while (static_cast<int>(impacts.size()) < count) {
        const State next = step(s, t, dt);
        if (gap(next, t + dt) > 0) {
            s = next;
            t += dt;
            continue;
        }
        double lo = 0, hi = dt; // open at t + lo, closed at t + hi
        for (int k = 0; k < 60; ++k) {
            const double mid = 0.5 * (lo + hi);
            (gap(step(s, t, mid), t + mid) > 0 ? lo : hi) = mid;
        }
        State hit = step(s, t, hi);
        t += hi;
        const double u = floor.velocity(t);
        hit[1] = (1 + e) * u - e * hit[1];
        impacts.push_back({t, hit[1], u < 0});
        s = hit;
    }
    return impacts;
}

void require_same_impacts(double e, const Triangle& floor, double drop, double v0) {
    const int count = 30;
    const auto expected = reference_impacts(e, floor, kRadius + drop, v0, count);
    Simulator sim = one_ball(triangle_system(e, floor.amplitude, 0.5 * floor.speed),
                             {10, 25, kRadius + drop}, {0, 0, v0});
    const auto got = engine_impacts(sim, expected.back().time + 1e-3);
    REQUIRE(got.size() >= static_cast<std::size_t>(count));
    int falling = 0;
    for (int k = 0; k < count; ++k) {
        INFO("impact " << k << (expected[k].on_falling_floor ? ", falling floor" : ""));
        CHECK(got[k].time == Approx(expected[k].time).margin(1e-8));
        CHECK(got[k].speed_after == Approx(expected[k].speed_after).margin(1e-8));
        falling += expected[k].on_falling_floor;
    }
    // Both pieces are met: the test covers spheres that catch up with the falling floor.
    CHECK(falling > 0);
    CHECK(falling < count);
}

} // namespace

TEST_CASE("a ball on a triangle floor hits it when an independent integration says",
          "[single-ball][triangle]") {
    SECTION("elastic") {
        require_same_impacts(1.0, {0.5, 1.0}, 3.0, 0.0);
    }
    SECTION("inelastic") {
        require_same_impacts(0.9, {1.0, 1.0}, 3.0, 0.0);
    }
    SECTION("inelastic, a short stroke crossed in many periods of a flight") {
        require_same_impacts(0.8, {0.05, 1.44}, 2.0, 0.0);
    }
    SECTION("left behind at the top") {
        // Rising with the floor, 0.95 above it: had the floor kept rising it would have met
        // the ball at t = sqrt(1.9) = 1.38, but it turns at t = 1 and falls away; the ball
        // lands on the next rise, at t = sqrt(5.9) = 2.43.
        const Triangle floor{1.0, 1.0};
        const auto first = reference_impacts(0.9, floor, kRadius + 0.95, 1.0, 1);
        CHECK(first.front().time == Approx(std::sqrt(5.9)).epsilon(1e-9));
        require_same_impacts(0.9, floor, 0.95, 1.0);
    }
}

TEST_CASE("the triangle floor's limit of vanishing amplitude is that of a short stroke",
          "[single-ball][triangle]") {
    // Balls dropped from random heights onto a floor moving at +-v_b = 1: the mean and
    // spread of v_z once each has left the floor, for A = 0 (the rule for the limit) and
    // for A = 1e-3 (a period of 2e-3, met at every phase). A sphere slower than v_b can
    // only meet the rising floor; a faster one meets the falling floor too, sometimes
    // twice in a row.
    const auto leaving_speeds = [](double amplitude) {
        std::mt19937_64 rng(11);
        std::uniform_real_distribution<double> drop(0.3, 8.0);
        std::vector<double> speeds;
        for (int k = 0; k < 3000; ++k) {
            const double h = drop(rng);
            Simulator sim = one_ball(triangle_system(0.9, amplitude, 0.5), {10, 25, kRadius + h},
                                     {0, 0, 0}, 100 + k); // the limit's draw, a ball each
            // Well after the last hit of this landing: the fall takes sqrt(2h), and the ball
            // then rises for at least v_b = 1 time unit.
            sim.advance_to(std::sqrt(2 * h) + 0.05);
            speeds.push_back(sim.velocity_of(0)[2] + (sim.time() - std::sqrt(2 * h)));
        }
        return speeds;
    };
    const auto limit = leaving_speeds(0), finite = leaving_speeds(1e-3);
    const auto mean = [](const std::vector<double>& x) {
        double sum = 0;
        for (double v : x)
            sum += v;
        return sum / static_cast<double>(x.size());
    };
    // The speed right after leaving, recovered by undoing the 0.05 of flight after the
    // fall. The outcomes spread over about 2, so the means of 3000 differ by about 0.05
    // from noise alone; a floor met rising at every hit (the zero-amplitude rule) would
    // leave the balls faster by about 1.2.
    CHECK(mean(limit) == Approx(mean(finite)).margin(0.2));
    const auto faster_than = [](const std::vector<double>& x, double v) {
        return std::count_if(x.begin(), x.end(), [&](double s) { return s > v; });
    };
    // The kick of a rising hit (at least (1 + e) v_b + e w > 1.9 + 0.9 w) against the
    // falling one's: the share of strong kicks agrees too.
    const auto strong_limit = static_cast<double>(faster_than(limit, 4.0));
    const auto strong_finite = static_cast<double>(faster_than(finite, 4.0));
    CHECK(strong_limit == Approx(strong_finite).margin(4 * std::sqrt(strong_finite) + 10));
}

TEST_CASE("a gas on a triangle floor keeps the collision laws and stays above the floor",
          "[invariants][triangle]") {
    // A long stroke (the bed rides the rising floor and is left behind at the top), a
    // short one, and the limit.
    const auto amplitude = GENERATE(as<std::string>{}, "1.0", "0.1", "0");
    SceneReader reader(
        default_scene_text(), "<embedded>",
        {"drive.kind=triangle", "drive.amplitude=" + amplitude, "drive.vb=0.7", "initial.seed=3"});
    const Scene scene = read_scene(reader);
    Simulator sim(scene.system, scene.engine, scene.initial);
    testing::LawChecker laws{&scene.system, &sim};
    sim.set_collision_observer(testing::check_law, &laws);
    double worst = 0;
    for (double t = 0.05; t <= 200; t += 0.05) {
        sim.advance_to(t);
        worst = std::max(worst, testing::worst_violation(sim));
    }
    INFO("A = " << amplitude << ": events " << sim.stats().total() << ", floor " << laws.floors);
    CHECK(laws.floors > 5000);
    CHECK(laws.inelastic > 0);
    testing::check_laws_held(laws);
    CHECK(worst < 1e-9);
}

TEST_CASE("a sphere met by the rising triangle floor just before the top is not met again",
          "[triangle]") {
    // This run once stalled at t = 6340: a hit found within round-off of the top turn
    // took the falling floor's speed, left the sphere still closing on the rising piece,
    // and was found again at the same instant without end. Such a hit now takes the
    // faster of the two floors' speeds.
    SceneReader reader =
        SceneReader::from_file(GRANCLOCK_SOURCE_DIR "/scenes/window-psi19.toml",
                               {"drive.kind=triangle", "drive.amplitude=1", "drive.vb=0.76"});
    const Scene scene = read_scene(reader);
    Simulator sim(scene.system, scene.engine, scene.initial);
    REQUIRE_NOTHROW(sim.advance_to(6400));
    CHECK(sim.time() == 6400);
}
