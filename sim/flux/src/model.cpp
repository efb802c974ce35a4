// The flux function, the right-hand side, its Jacobian and the fixed points.
#include "granclock/drives.hpp"
#include "granclock/errors.hpp"
#include "granclock/flux.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace granclock::flux {
namespace {

double dissipation_factor(double e) {
    return 1.0 - e * e;
}

void require_positive(double value, const std::string& what, const std::string& hint) {
    if (!(value > 0) || !std::isfinite(value))
        throw InputError(what + " = " + std::to_string(value) + ": must be > 0" + hint);
}

} // namespace

double drive_D(double gravity, double hole_bottom, double restitution, double floor_speed) {
    const double q = dissipation_factor(restitution);
    return 16.0 * std::numbers::pi * gravity * hole_bottom * q * q / (floor_speed * floor_speed);
}

Parameters parameters_of(const System& system, std::optional<double> D, std::optional<double> vb) {
    Parameters p;
    const Container& c = system.container;
    p.omega = c.floor_area();
    p.hole_width = c.hole_width;
    p.hole_height = c.hole_height;
    p.hole_bottom = c.hole_z_min();
    p.restitution = system.restitution.particle;
    p.gravity = system.gravity;
    p.species = system.species;
    if (!(p.restitution < 1.0))
        throw InputError("collisions.particle_restitution = " + std::to_string(p.restitution) +
                         ": the flux model needs e < 1 (e = 1 makes D zero and K infinite)");
    for (int i : {kSmall, kLarge})
        if (p.species[i].count <= 0)
            throw InputError(std::string(i == kSmall ? "small" : "large") +
                             ".count = " + std::to_string(p.species[i].count) +
                             ": the flux model needs spheres of both species (count >= 1)");
    require_positive(p.hole_bottom, "container hole bottom h",
                     " (the hole must not touch the floor)");
    if (D) {
        require_positive(*D, "--D", " (D = 16 pi g h (1-e^2)^2 / v_b^2)");
        p.D = *D;
        const double q = dissipation_factor(p.restitution);
        p.floor_speed =
            std::sqrt(16.0 * std::numbers::pi * p.gravity * p.hole_bottom * q * q / p.D);
    } else {
        const std::optional<double> speed = vb ? vb : system.drive.speed_scale();
        if (!speed)
            throw InputError("drive.kind = " + std::string(drive_info(system.drive.kind()).name) +
                             ": the flux model needs the floor's speed V_b (D = 16 pi g h "
                             "(1-e^2)^2 / v_b^2), which this drive has not; give --vb or --D");
        const double Vb = *speed;
        require_positive(Vb, vb ? "--vb" : "drive.vb", " (the model needs a shaken floor)");
        p.floor_speed = 2.0 * Vb;
        p.D = drive_D(p.gravity, p.hole_bottom, p.restitution, p.floor_speed);
    }
    return p;
}

std::string to_string(Stability s) {
    return std::string(std::ranges::find(kStabilityNames, s, &StabilityName::first)->second);
}

bool is_stable(Stability s) {
    return s == Stability::StableNode || s == Stability::StableFocus;
}

bool FixedPoint::symmetric() const {
    return std::abs(n[0] - 0.5) < 1e-9 && std::abs(n[1] - 0.5) < 1e-9;
}

FluxModel::FluxModel(const Parameters& p) : p_(p) {
    K_ = p.hole_width * p.floor_speed /
         (8.0 * std::numbers::sqrt2 * p.omega * dissipation_factor(p.restitution));
    for (int k = 0; k < 2; ++k)
        for (int l = 0; l < 2; ++l) {
            const Species& a = p.species[k];
            const Species& b = p.species[l];
            const double r = a.radius + b.radius;
            pair_factor_[k][l] = r * r * std::sqrt(a.mass * b.mass / (a.mass + b.mass));
        }
}

namespace {

// Everything about one compartment that the flux and its gradient need, written in the
// composition x_k = N_k / n so that nothing overflows as the compartment empties
// (mu grows like 1/n^2 there while F_i vanishes like n^2).
struct Compartment {
    double n = 0;              // N1 + N2
    std::array<double, 2> x{}; // composition
    double mean_mass = 0;      // sum x_k m_k     (M / n)
    double mean_pair = 0;      // sum x_k x_l c_kl (S / n^2)
    double inverse_mu = 0;     // u = 1 / mu
};

Compartment compartment(const Parameters& p, const Matrix& c, double N1, double N2) {
    Compartment s;
    s.n = N1 + N2;
    if (s.n <= 0) return s;
    s.x = {N1 / s.n, N2 / s.n};
    for (int k = 0; k < 2; ++k) {
        s.mean_mass += s.x[k] * p.species[k].mass;
        for (int l = 0; l < 2; ++l)
            s.mean_pair += s.x[k] * s.x[l] * c[k][l];
    }
    const double ratio = s.n * s.mean_pair / s.mean_mass; // S / M
    s.inverse_mu = ratio * ratio / (8.0 * p.omega * p.omega);
    return s;
}

// ln(mu_i / mu): species i sees mu_i = T_i / alpha in place of mu, T_i its temperature law
// and alpha = g h / D the paper's T / mu. Exactly 0 for the paper's law, also where mu
// overflows as a compartment empties.
double law_log_ratio(const Parameters& p, const Compartment& s, int i) {
    const TemperatureLaw& law = p.temperature_law;
    const double scale = std::log(law.scale[i]);
    if (law.exponent[i] == 1.0) return scale;
    const double alpha = p.gravity * p.hole_bottom / p.D;
    return scale + (law.exponent[i] - 1.0) * (std::log(alpha) - std::log(s.inverse_mu));
}

// F_i / N_i = K sqrt(mu_i / m_i) exp(-D m_i / mu_i) (1 - exp(-eta D m_i / mu_i)), for n > 0.
double outflow_per_sphere(const Parameters& p, double K, const Compartment& s, int i) {
    const double m = p.species[i].mass;
    const double log_ratio = law_log_ratio(p, s, i);
    const double a = p.D * m * s.inverse_mu * std::exp(-log_ratio);
    const double eta = p.hole_height / p.hole_bottom;
    // sqrt(mu / m) = sqrt(8) Omega M / (S sqrt m), kept finite as n -> 0.
    const double sqrt_mu_over_m =
        std::sqrt(8.0) * p.omega * s.mean_mass / (s.n * s.mean_pair * std::sqrt(m));
    return K * sqrt_mu_over_m * std::exp(0.5 * log_ratio) * std::exp(-a) * -std::expm1(-eta * a);
}

} // namespace

double FluxModel::mu(double N1, double N2) const {
    const Compartment s = compartment(p_, pair_factor_, N1, N2);
    return s.inverse_mu > 0 ? 1.0 / s.inverse_mu : INFINITY;
}

double FluxModel::temperature(double N1, double N2) const {
    return p_.gravity * p_.hole_bottom / p_.D * mu(N1, N2);
}

double FluxModel::outflow(int i, double N1, double N2) const {
    const Compartment s = compartment(p_, pair_factor_, N1, N2);
    if (s.n <= 0) return 0.0; // mu is 0/0 in an empty compartment: nothing flows out
    return s.n * s.x[i] * outflow_per_sphere(p_, K_, s, i);
}

std::array<double, 2> FluxModel::outflow_gradient(int i, double N1, double N2) const {
    const Compartment s = compartment(p_, pair_factor_, N1, N2);
    if (s.n <= 0) return {0.0, 0.0}; // F_i ~ n^2 near the empty compartment
    const double f = outflow_per_sphere(p_, K_, s, i);
    const double a = p_.D * p_.species[i].mass * s.inverse_mu * std::exp(-law_log_ratio(p_, s, i));
    const double b = a * eta();
    // d ln F_i / d ln u, u = 1/mu: (-1/2 - a + b / (exp(b) - 1)) d ln u_i / d ln u, where
    // u_i = 1/mu_i goes as u^exponent_i.
    const double b_term = b > 1e-300 ? b / std::expm1(b) : 1.0;
    const double dlnF_dlnu = (-0.5 - a + b_term) * p_.temperature_law.exponent[i];
    std::array<double, 2> g{};
    for (int j = 0; j < 2; ++j) {
        double pair_j = 0; // (dS/dN_j) / S * n
        for (int l = 0; l < 2; ++l)
            pair_j += 2.0 * s.x[l] * pair_factor_[j][l];
        pair_j /= s.mean_pair;
        const double dlnu_dN = 2.0 * (pair_j - p_.species[j].mass / s.mean_mass) / s.n;
        g[j] = (i == j ? f : 0.0) + s.x[i] * s.n * f * dlnF_dlnu * dlnu_dN;
    }
    return g;
}

namespace {

// Populations of both compartments from fractions, clamped to the physical square (an
// integrator may step a round-off outside it).
struct Populations {
    std::array<double, 2> left, right;
};

Populations populations(const Parameters& p, const State& n) {
    Populations q{};
    for (int i = 0; i < 2; ++i) {
        const double Ni = p.species[i].count;
        q.left[i] = std::clamp(n[i], 0.0, 1.0) * Ni;
        q.right[i] = Ni - q.left[i];
    }
    return q;
}

} // namespace

State FluxModel::rates(const State& n) const {
    const Populations q = populations(p_, n);
    State r{};
    for (int i = 0; i < 2; ++i)
        r[i] = (outflow(i, q.right[0], q.right[1]) - outflow(i, q.left[0], q.left[1])) /
               p_.species[i].count;
    return r;
}

Matrix FluxModel::jacobian(const State& n) const {
    const Populations q = populations(p_, n);
    Matrix J{};
    for (int i = 0; i < 2; ++i) {
        const auto gl = outflow_gradient(i, q.left[0], q.left[1]);
        const auto gr = outflow_gradient(i, q.right[0], q.right[1]);
        for (int j = 0; j < 2; ++j)
            J[i][j] = -(gl[j] + gr[j]) * p_.species[j].count / p_.species[i].count;
    }
    return J;
}

FixedPoint FluxModel::classify(const State& n) const {
    const Matrix J = jacobian(n);
    const double trace = J[0][0] + J[1][1];
    const double det = J[0][0] * J[1][1] - J[0][1] * J[1][0];
    const std::complex<double> root = std::sqrt(std::complex<double>(0.25 * trace * trace - det));
    FixedPoint fp{n, {0.5 * trace + root, 0.5 * trace - root}, Stability::Center};
    const bool oscillating = root.imag() != 0;
    if (det < 0)
        fp.stability = Stability::Saddle;
    else if (trace < 0)
        fp.stability = oscillating ? Stability::StableFocus : Stability::StableNode;
    else if (trace > 0)
        fp.stability = oscillating ? Stability::UnstableFocus : Stability::UnstableNode;
    return fp;
}

namespace {

// Damped Newton from `start`, kept inside the square; nullopt if it does not converge
// to a point whose residual is negligible against the exchange rate `scale`.
std::optional<State> newton(const FluxModel& model, State n, double scale) {
    for (int iteration = 0; iteration < 60; ++iteration) {
        const State f = model.rates(n);
        const Matrix J = model.jacobian(n);
        Eigen::Matrix2d jacobian;
        jacobian << J[0][0], J[0][1], J[1][0], J[1][1];
        const Eigen::FullPivLU<Eigen::Matrix2d> lu(jacobian);
        if (!lu.isInvertible()) return std::nullopt;
        const Eigen::Vector2d step = lu.solve(Eigen::Vector2d(-f[0], -f[1]));
        const double length = step.norm();
        if (!std::isfinite(length)) return std::nullopt;
        const double limit = 0.1; // never jump across the square
        const double shrink = length > limit ? limit / length : 1.0;
        for (int i = 0; i < 2; ++i)
            n[i] = std::clamp(n[i] + shrink * step(i), 0.0, 1.0);
        if (length < 1e-14) break;
    }
    const State f = model.rates(n);
    if (std::hypot(f[0], f[1]) > 1e-10 * scale) return std::nullopt;
    return n;
}

void add_unique(std::vector<State>& points, const State& n) {
    for (const State& q : points)
        if (std::hypot(q[0] - n[0], q[1] - n[1]) < 1e-7) return;
    points.push_back(n);
}

} // namespace

std::vector<FixedPoint> FluxModel::fixed_points() const {
    // The exchange rate of a sphere at O sets the scale of a negligible residual.
    const Populations o = populations(p_, {0.5, 0.5});
    double scale = 0;
    for (int i = 0; i < 2; ++i)
        scale = std::max(scale, outflow(i, o.left[0], o.left[1]) / o.left[i]);
    std::vector<State> roots{{0.5, 0.5}};
    // Newton from a fine grid of starts finds every root whose basin holds a grid cell;
    // the l <-> r symmetry n -> 1 - n adds the mirror image of each.
    const int grid = 32;
    for (int a = 0; a < grid; ++a)
        for (int b = 0; b < grid; ++b) {
            const State start{(a + 0.5) / grid, (b + 0.5) / grid};
            if (auto root = newton(*this, start, scale)) {
                add_unique(roots, *root);
                add_unique(roots, {1.0 - (*root)[0], 1.0 - (*root)[1]});
            }
        }
    std::sort(roots.begin(), roots.end());
    std::vector<FixedPoint> points;
    for (const State& n : roots)
        points.push_back(classify(n));
    return points;
}

} // namespace granclock::flux
