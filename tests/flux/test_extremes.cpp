// Stiff and extreme parameters: no crash, no nonsense, populations in [0, N_i], totals
// conserved, and the reported state is the one a long tight integration reaches.
#include "granclock/flux.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

using namespace granclock;
using namespace granclock::flux;

namespace {

struct Case {
    const char* name;
    int N1, N2;
    double r2, e, D;
};

System system_of(const Case& c) {
    System s;
    s.species[kSmall].count = c.N1;
    s.species[kLarge] = {c.r2, c.r2 * c.r2 * c.r2, c.N2};
    s.restitution.particle = c.e;
    return s;
}

// Worst excursion out of [0, N_i] and worst loss of the total, over all samples.
void check_trajectory(const Trajectory& t, const System& s) {
    double outside = 0, total_error = 0;
    for (const State& n : t.n)
        for (int i = 0; i < 2; ++i) {
            REQUIRE(std::isfinite(n[i]));
            const double Ni = s.species[i].count;
            const double left = n[i] * Ni, right = (1 - n[i]) * Ni;
            outside = std::max({outside, -left / Ni, -right / Ni});
            total_error = std::max(total_error, std::abs(left + right - Ni) / Ni);
        }
    CHECK(outside <= 1e-9);
    CHECK(total_error <= 1e-15);
}

} // namespace

TEST_CASE("extreme parameters stay physical and the state matches a tight reference", "[flux]") {
    const Case cases[] = {
        {"strong shaking D = 1", 380, 20, 2, 0.9, 1},
        {"weak shaking D = 1e4", 380, 20, 2, 0.9, 1e4},
        {"Psi = 1/99", 4, 396, 2, 0.9, 144},
        {"Psi = 999", 999, 1, 2, 0.9, 144},
        {"Psi = 999 weak", 999, 1, 2, 0.9, 3000},
        {"r2 = r1", 380, 20, 1, 0.9, 144},
        {"r2 = 10 r1", 380, 20, 10, 0.9, 144},
        {"e = 0.1", 380, 20, 2, 0.1, 144},
        {"e = 0.99", 380, 20, 2, 0.99, 144},
        {"e = 0.99, D = 1", 380, 20, 2, 0.99, 1},
    };
    for (const Case& c : cases) {
        INFO(c.name);
        const System s = system_of(c);
        const FluxModel model(parameters_of(s, c.D));
        for (const FixedPoint& fp : model.fixed_points()) {
            CHECK(fp.n[0] >= 0);
            CHECK(fp.n[1] <= 1);
        }
        for (Method m : {Method::Explicit, Method::Stiff}) {
            AttractorOptions o;
            o.integration.method = m;
            o.integration.duration = 4000;
            const AttractorRun run = find_attractor(model, {0.7, 0.3}, o);
            check_trajectory(run.trajectory, s);
            // Reference: 10x longer, tolerances 1000x tighter, the other method.
            IntegrationOptions tight;
            tight.method = m == Method::Explicit ? Method::Stiff : Method::Explicit;
            tight.rtol = 1e-11;
            tight.atol = 1e-13;
            tight.duration = 10 * run.attractor.time_integrated;
            const Trajectory ref = integrate(model, {0.7, 0.3}, tight);
            const Attractor ref_state = classify_attractor(model, ref);
            CHECK(run.attractor.state == ref_state.state);
            if (run.attractor.state != Regime::OSC) {
                CHECK(run.attractor.end[0] == Approx(ref.n.back()[0]).margin(1e-4));
                CHECK(run.attractor.end[1] == Approx(ref.n.back()[1]).margin(1e-4));
            }
        }
    }
}

TEST_CASE("compartments emptied of one species or of both", "[flux]") {
    const FluxModel model(parameters_of(System{}, 144.0));
    for (State start :
         {State{0, 0}, State{1, 1}, State{1, 0}, State{0, 1}, State{0, 0.5}, State{0.5, 1}}) {
        INFO("start " << start[0] << ", " << start[1]);
        const State r = model.rates(start);
        REQUIRE(std::isfinite(r[0]));
        REQUIRE(std::isfinite(r[1]));
        IntegrationOptions o;
        o.duration = 2000;
        for (Method m : {Method::Explicit, Method::Stiff}) {
            o.method = m;
            check_trajectory(integrate(model, start, o), System{});
        }
    }
    // Everything on the left: the spheres can only move right.
    const State r = model.rates({1, 1});
    CHECK(r[0] < 0);
    CHECK(r[1] < 0);
}

TEST_CASE("explicit and stiff methods agree on a trajectory", "[flux]") {
    const FluxModel model(parameters_of(System{}, 144.0));
    IntegrationOptions o;
    o.duration = 3000;
    o.rtol = 1e-10;
    o.atol = 1e-12;
    o.method = Method::Explicit;
    const Trajectory a = integrate(model, {0.6, 0.5}, o);
    o.method = Method::Stiff;
    const Trajectory b = integrate(model, {0.6, 0.5}, o);
    REQUIRE(a.n.size() == b.n.size());
    for (std::size_t k = 0; k < a.n.size(); k += 100) {
        CHECK(a.n[k][0] == Approx(b.n[k][0]).margin(1e-7));
        CHECK(a.n[k][1] == Approx(b.n[k][1]).margin(1e-7));
    }
}
