// The flux function against the paper's formulas (docs/physics.md), the Jacobian
// against finite differences, the fixed points against the model's symmetries, and the
// input checks.
#include "granclock/drives.hpp"
#include "granclock/errors.hpp"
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

// mu and F_i as docs/physics.md writes them, spelt out as an independent reference.
double reference_mu(const Parameters& p, double N1, double N2) {
    const double N[] = {N1, N2};
    double S = 0, M = 0;
    for (int k = 0; k < 2; ++k) {
        M += N[k] * p.species[k].mass;
        for (int l = 0; l < 2; ++l) {
            const double mk = p.species[k].mass, ml = p.species[l].mass;
            const double r = p.species[k].radius + p.species[l].radius;
            S += N[k] * N[l] * r * r * std::sqrt(mk * ml / (mk + ml));
        }
    }
    return 8 * p.omega * p.omega * M * M / (S * S);
}

double reference_outflow(const Parameters& p, int i, double N1, double N2) {
    const double e = p.restitution, m = p.species[i].mass, mu = reference_mu(p, N1, N2);
    const double K = p.hole_width * p.floor_speed / (8 * std::sqrt(2.0) * p.omega * (1 - e * e));
    const double eta = p.hole_height / p.hole_bottom;
    return K * (i == 0 ? N1 : N2) * std::sqrt(mu / m) * std::exp(-p.D * m / mu) *
           (1 - std::exp(-eta * p.D * m / mu));
}

// The Jacobian at n against central differences of the rates.
void check_jacobian(const FluxModel& model, const State& n) {
    const Matrix J = model.jacobian(n);
    for (int j = 0; j < 2; ++j) {
        const double h = 1e-6;
        State a = n, b = n;
        a[j] += h;
        b[j] -= h;
        const State ra = model.rates(a), rb = model.rates(b);
        for (int i = 0; i < 2; ++i) {
            const double fd = (ra[i] - rb[i]) / (2 * h);
            CHECK(J[i][j] == Approx(fd).epsilon(1e-5).margin(1e-9 * std::abs(J[0][0])));
        }
    }
}

} // namespace

TEST_CASE("mu of one species is m Omega^2 / (N^2 r^4)", "[flux]") {
    const FluxModel model = paper_model(144);
    CHECK(model.mu(100, 0) == Approx(1.0 * 2500 * 2500 / (100.0 * 100)).epsilon(1e-12));
    CHECK(model.mu(0, 30) == Approx(8.0 * 2500 * 2500 / (900.0 * 16)).epsilon(1e-12));
}

TEST_CASE("mu and F_i of a mixture follow the paper's formulas", "[flux]") {
    const FluxModel model = paper_model(144);
    const Parameters& p = model.parameters();
    for (auto [N1, N2] : {std::pair{190.0, 10.0}, {10.0, 19.0}, {379.0, 0.5}}) {
        CHECK(model.mu(N1, N2) == Approx(reference_mu(p, N1, N2)).epsilon(1e-12));
        for (int i : {0, 1})
            CHECK(model.outflow(i, N1, N2) ==
                  Approx(reference_outflow(p, i, N1, N2)).epsilon(1e-10));
    }
}

TEST_CASE("an empty compartment has no outflow, and the flux vanishes continuously", "[flux]") {
    const FluxModel model = paper_model(144);
    CHECK(model.outflow(0, 0, 0) == 0);
    CHECK(model.outflow(1, 0, 0) == 0);
    CHECK(model.outflow(1, 200, 0) == 0); // no large spheres there
    // F ~ n^2 as the compartment empties (mu ~ 1/n^2, 1 - exp(-x) ~ x).
    const double f1 = model.outflow(0, 1e-3, 0), f2 = model.outflow(0, 2e-3, 0);
    CHECK(f2 / f1 == Approx(4).epsilon(1e-4));
    CHECK(std::isfinite(model.outflow(0, 1e-300, 1e-300)));
}

TEST_CASE("the Jacobian matches central differences of the rates", "[flux]") {
    for (double D : {10.0, 144.0, 1000.0}) {
        const FluxModel model = paper_model(D);
        for (State n : {State{0.5, 0.5}, State{0.3, 0.8}, State{0.9, 0.05}, State{0.02, 0.6}})
            check_jacobian(model, n);
    }
}

TEST_CASE("a temperature law scale c is the paper's model shaken sqrt(c) times faster", "[flux]") {
    // T = c v_b^2 mu / [16 pi (1-e^2)^2] is the paper's T at the floor speed v_b sqrt(c):
    // D becomes D / c and K grows by sqrt(c), and mu does not change.
    const double c = 2.5;
    Parameters scaled = parameters_of(System{}, 144.0);
    scaled.temperature_law.scale = {c, c};
    const FluxModel with_law(scaled);
    const FluxModel faster(parameters_of(System{}, 144.0 / c));
    REQUIRE(faster.parameters().floor_speed ==
            Approx(scaled.floor_speed * std::sqrt(c)).epsilon(1e-12));
    for (auto [N1, N2] : {std::pair{190.0, 10.0}, {10.0, 19.0}, {379.0, 0.5}})
        for (int i : {0, 1})
            CHECK(with_law.outflow(i, N1, N2) == Approx(faster.outflow(i, N1, N2)).epsilon(1e-12));
    const Matrix a = with_law.jacobian({0.3, 0.8}), b = faster.jacobian({0.3, 0.8});
    for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 2; ++j)
            CHECK(a[i][j] == Approx(b[i][j]).epsilon(1e-10));
}

TEST_CASE("a temperature law's exponent enters F_i as T_i = scale T^exponent", "[flux]") {
    Parameters p = parameters_of(System{}, 144.0);
    p.temperature_law = {{6.5, 6.5}, {0.2, 0.4}};
    const FluxModel model(p);
    const FluxModel paper(parameters_of(System{}, 144.0));
    for (auto [N1, N2] : {std::pair{190.0, 10.0}, {60.0, 19.0}}) {
        for (int i : {0, 1}) {
            // The paper's formula at mu_i = T_i / alpha, alpha = g h / D.
            const double alpha = p.gravity * p.hole_bottom / p.D;
            const double t = p.temperature_law.scale[i] *
                             std::pow(paper.temperature(N1, N2), p.temperature_law.exponent[i]);
            const double m = p.species[i].mass, mu = t / alpha;
            const double K = model.K(), eta = model.eta();
            const double expected = K * (i == 0 ? N1 : N2) * std::sqrt(mu / m) *
                                    std::exp(-p.D * m / mu) * (1 - std::exp(-eta * p.D * m / mu));
            CHECK(model.outflow(i, N1, N2) == Approx(expected).epsilon(1e-10));
        }
    }
    // Its Jacobian against central differences.
    for (State n : {State{0.5, 0.5}, State{0.3, 0.8}, State{0.9, 0.05}})
        check_jacobian(model, n);
}

TEST_CASE("fixed points: O always, zero residual, closed under n -> 1 - n", "[flux]") {
    for (double D : {50.0, 138.0, 144.0, 148.0, 192.0, 400.0}) {
        const FluxModel model = paper_model(D);
        const auto fps = model.fixed_points();
        const double scale = std::abs(model.jacobian({0.5, 0.5})[0][0]);
        int symmetric = 0;
        for (const FixedPoint& fp : fps) {
            symmetric += fp.symmetric();
            const State r = model.rates(fp.n);
            CHECK(std::hypot(r[0], r[1]) < 1e-9 * scale);
            bool mirrored = false;
            for (const FixedPoint& q : fps)
                mirrored |= std::abs(q.n[0] - (1 - fp.n[0])) < 1e-6 &&
                            std::abs(q.n[1] - (1 - fp.n[1])) < 1e-6;
            CHECK(mirrored);
        }
        CHECK(symmetric == 1);
        // Index theory: in the square (flow pointing inwards on its edges) the indices of
        // the fixed points add up to 1: nodes and foci count +1, saddles -1.
        int index = 0;
        for (const FixedPoint& fp : fps)
            index += fp.stability == Stability::Saddle ? -1 : 1;
        CHECK(index == 1);
    }
}

TEST_CASE("D follows from the drive, and v_b from an imposed D", "[flux]") {
    System s;
    s.drive = make_drive(DriveKind::ZeroAmplitude, {{DriveValue::Vb, 0.72}});
    const Parameters p = parameters_of(s);
    const double q = 1 - 0.9 * 0.9;
    CHECK(p.D == Approx(16 * std::numbers::pi * 35 * q * q / (1.44 * 1.44)).epsilon(1e-12));
    const Parameters d = parameters_of(s, 144.0);
    CHECK(drive_D(1, 35, 0.9, d.floor_speed) == Approx(144).epsilon(1e-12));
    const Parameters v = parameters_of(s, {}, 0.5);
    CHECK(v.floor_speed == Approx(1.0));
}

TEST_CASE("bad input gets a clear error", "[flux]") {
    System s;
    s.restitution.particle = 1.0;
    CHECK_THROWS_AS(parameters_of(s), InputError);
    s = System{};
    s.species[kLarge].count = 0;
    CHECK_THROWS_AS(parameters_of(s), InputError);
    s = System{};
    CHECK_THROWS_AS(parameters_of(s, -3.0), InputError);
    CHECK_THROWS_AS(parameters_of(s, 0.0), InputError);
    CHECK_THROWS_AS(parameters_of(s, {}, -1.0), InputError);
    CHECK_THROWS_WITH(parameters_of(s, -3.0), Catch::Contains("--D"));
    // A thermal floor has no V_b to take.
    s.drive = make_drive(DriveKind::Thermal);
    CHECK_THROWS_WITH(parameters_of(s), Catch::Contains("thermal") && Catch::Contains("--vb"));
    CHECK(parameters_of(s, {}, 0.5).floor_speed == 1.0);
    CHECK(parameters_of(s, 144.0).D == 144.0);
}
