// What the paper reports for its flux model at Psi = 19, N = 400 (Figs. 2 and 3).
#include "granclock/flux.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

using namespace granclock;
using namespace granclock::flux;

namespace {

FluxModel paper_model(double D) {
    return FluxModel(parameters_of(System{}, D));
}

struct Census {
    int stable_asymmetric = 0;
    bool symmetric_stable = false;
    std::size_t count = 0;
};

Census census(const FluxModel& model) {
    Census c;
    const auto fps = model.fixed_points();
    c.count = fps.size();
    for (const FixedPoint& fp : fps) {
        if (fp.symmetric())
            c.symmetric_stable = is_stable(fp.stability);
        else
            c.stable_asymmetric += is_stable(fp.stability);
    }
    return c;
}

// Near the symmetric state, off it: the start of the paper's Fig. 2(b) curves.
const State kStart{0.6, 0.5};

} // namespace

TEST_CASE("D = 192 and 148: ASC, two stable asymmetric fixed points, O unstable", "[flux]") {
    for (double D : {192.0, 148.0}) {
        INFO("D = " << D);
        const FluxModel model = paper_model(D);
        const Census c = census(model);
        CHECK(c.stable_asymmetric == 2);
        CHECK_FALSE(c.symmetric_stable);
        const Attractor a = find_attractor(model, kStart, {}).attractor;
        CHECK(a.state == Regime::ASC);
        CHECK(a.converged);
        // Both species cluster in the same compartment.
        CHECK((a.end[0] - 0.5) * (a.end[1] - 0.5) > 0);
    }
}

TEST_CASE("D = 144 and 142: a stable limit cycle around the unstable O", "[flux]") {
    for (double D : {144.0, 142.0}) {
        INFO("D = " << D);
        const FluxModel model = paper_model(D);
        const Census c = census(model);
        CHECK(c.count == 1);
        CHECK_FALSE(c.symmetric_stable);
        // Reached from inside (next to O) and from outside the cycle alike.
        const Attractor inner = find_attractor(model, {0.5, 0.5}, {}).attractor;
        const Attractor outer = find_attractor(model, {0.95, 0.05}, {}).attractor;
        REQUIRE(inner.state == Regime::OSC);
        REQUIRE(outer.state == Regime::OSC);
        CHECK(inner.period == Approx(outer.period).epsilon(1e-3));
        CHECK(inner.max[0] == Approx(outer.max[0]).epsilon(1e-3));
        // The species swap compartments: each goes well past 1/2 both ways.
        CHECK(inner.max[0] > 0.55);
        CHECK(inner.min[2] < 0.45);
    }
}

TEST_CASE("D = 138: a damped oscillation into the symmetric state", "[flux]") {
    const FluxModel model = paper_model(138);
    CHECK(census(model).symmetric_stable);
    const Attractor a = find_attractor(model, kStart, {}).attractor;
    CHECK(a.state == Regime::HOM);
    CHECK(a.damped);
}

TEST_CASE("D = 137, 134 and 100: the symmetric state is stable and reached", "[flux]") {
    for (double D : {137.0, 134.0, 100.0}) {
        INFO("D = " << D);
        const FluxModel model = paper_model(D);
        const Census c = census(model);
        CHECK(c.symmetric_stable);
        CHECK(c.count == 1);
        CHECK(find_attractor(model, kStart, {}).attractor.state == Regime::HOM);
        CHECK(find_attractor(model, {0.05, 0.95}, {}).attractor.state == Regime::HOM);
    }
}

TEST_CASE("the Hopf point of O lies between D = 138 and 142", "[flux]") {
    const auto hopf = locate_symmetric_bifurcation(System{}, true, 100, 192, 1e-10);
    REQUIRE(hopf);
    CHECK(*hopf > 138);
    CHECK(*hopf < 142);
    const FixedPoint o = paper_model(*hopf).classify({0.5, 0.5});
    const double omega = std::abs(o.eigenvalues[0].imag());
    CHECK(std::abs(o.eigenvalues[0].real()) < 1e-6 * omega);
    // Just past a supercritical Hopf point the cycle is small and turns at the
    // eigenfrequency of O; its amplitude grows like sqrt(D - D_H).
    auto cycle = [](double D) {
        AttractorOptions opt;
        opt.kick = 1e-3;
        opt.integration.duration = 200000;
        opt.max_duration = 1.6e6;
        return find_attractor(paper_model(D), {0.5, 0.5}, opt).attractor;
    };
    const Attractor a = cycle(*hopf * 1.0005), b = cycle(*hopf * 1.002);
    REQUIRE(a.state == Regime::OSC);
    REQUIRE(b.state == Regime::OSC);
    const double omega_a =
        std::abs(paper_model(*hopf * 1.0005).classify({0.5, 0.5}).eigenvalues[0].imag());
    CHECK(a.period == Approx(2 * std::numbers::pi / omega_a).epsilon(0.02));
    const double amplitude_ratio = (b.max[0] - b.min[0]) / (a.max[0] - a.min[0]);
    CHECK(amplitude_ratio == Approx(2.0).epsilon(0.1));
}

TEST_CASE("a scan over D finds the three regimes in the paper's order", "[flux]") {
    const Scan s = scan(System{}, ScanVariable::D, 130, 200, 2, kStart, {});
    REQUIRE(s.hopf_D);
    REQUIRE(s.pitchfork_D);
    CHECK(*s.hopf_D < *s.pitchfork_D);
    REQUIRE(s.ranges.size() == 3);
    CHECK(s.ranges[0].state == Regime::HOM);
    CHECK(s.ranges[1].state == Regime::OSC);
    CHECK(s.ranges[2].state == Regime::ASC);
    CHECK(s.ranges[0].to < *s.hopf_D);
    CHECK(s.ranges[1].from > *s.hopf_D);
}
