// The paper's flux model (its modified "GF" model, docs/physics.md "The flux model"): two ODEs
// for the fractions of small and large spheres in the left compartment.
//
// State: fractions n = (n_{1l}, n_{2l}) in [0, 1]^2; n_{i,r} = 1 - n_{i,l}, so the totals
// are conserved by construction. Time is in the simulator's unit sqrt(r1/g).
#pragma once

#include "granclock/system.hpp"

#include <array>
#include <complex>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

// Each enum below has one table of its names, read both ways (to text and from text):
// scene keys, command-line values, JSON reports and files all use it.
namespace granclock::flux {

using State = std::array<double, 2>;                 // (n_{1l}, n_{2l})
using Matrix = std::array<std::array<double, 2>, 2>; // row i: d(dn_il/dt)/dn_jl

// The temperature each species' outflow sees: T_i = scale_i * T^exponent_i, T the
// paper's law v_b^2 mu / [16 pi (1 - e^2)^2]. Scale 1 and exponent 1 are the paper's model;
// `granclock assumptions` fits others to a run's temperatures (docs/flux-assumptions.md).
struct TemperatureLaw {
    std::array<double, 2> scale{1.0, 1.0};
    std::array<double, 2> exponent{1.0, 1.0};
    bool is_papers() const {
        return scale == std::array{1.0, 1.0} && exponent == std::array{1.0, 1.0};
    }
};

// What the model needs from a System, with D fixed
// (docs/physics.md: D = 16 pi g h (1-e^2)^2 / v_b^2).
struct Parameters {
    double omega = 2500;      // floor area of one compartment
    double hole_width = 30;   // W
    double hole_height = 30;  // H
    double hole_bottom = 35;  // h
    double restitution = 0.9; // e (particle-particle)
    double gravity = 1;
    std::array<Species, 2> species{Species{1, 1, 380}, Species{2, 8, 20}};
    double D = 0;           // control parameter
    double floor_speed = 0; // v_b in simulation units, consistent with D
    TemperatureLaw temperature_law;
};

// D of a drive: 16 pi g h (1-e^2)^2 / v_b^2.
double drive_D(double gravity, double hole_bottom, double restitution, double floor_speed);

// Parameters of `system`; D follows from its drive unless `D` is given (then v_b follows
// from D), or `vb` (the paper's V_b) replaces the drive's. Throws InputError for e >= 1,
// an empty species, a non-positive D or v_b.
Parameters parameters_of(const System& system, std::optional<double> D = {},
                         std::optional<double> vb = {});

enum class Stability { StableNode, StableFocus, UnstableNode, UnstableFocus, Saddle, Center };
using StabilityName = std::pair<Stability, std::string_view>;
inline constexpr std::array<StabilityName, 6> kStabilityNames{{
    {Stability::StableNode, "stable node"},
    {Stability::StableFocus, "stable focus"},
    {Stability::UnstableNode, "unstable node"},
    {Stability::UnstableFocus, "unstable focus"},
    {Stability::Saddle, "saddle"},
    {Stability::Center, "center"},
}};
std::string to_string(Stability s);
bool is_stable(Stability s);

struct FixedPoint {
    State n;
    std::array<std::complex<double>, 2> eigenvalues;
    Stability stability;
    bool symmetric() const; // the point O = (1/2, 1/2)
};

class FluxModel {
  public:
    explicit FluxModel(const Parameters& p);

    const Parameters& parameters() const { return p_; }
    double K() const { return K_; }
    double eta() const { return p_.hole_height / p_.hole_bottom; }

    // mu(N1, N2) of one compartment (populations, not fractions); +inf when it is empty.
    double mu(double N1, double N2) const;
    // The paper's granular temperature of a compartment, k_B T = v_b^2 mu / [16 pi (1-e^2)^2]
    // (= g h mu / D); +inf when it is empty. The temperature law scales it per species.
    double temperature(double N1, double N2) const;
    // F_i(N1, N2): spheres of species i leaving a compartment per unit time. 0 if empty.
    double outflow(int species, double N1, double N2) const;

    State rates(const State& n) const; // (dn_{1l}/dt, dn_{2l}/dt)
    Matrix jacobian(const State& n) const;

    // Every fixed point in [0, 1]^2, sorted by n_{1l}; always contains O.
    std::vector<FixedPoint> fixed_points() const;
    FixedPoint classify(const State& n) const;

  private:
    // d F_i / d N_j of one compartment, for j = 0, 1.
    std::array<double, 2> outflow_gradient(int species, double N1, double N2) const;
    Parameters p_;
    double K_;
    Matrix pair_factor_{}; // (r_k + r_l)^2 sqrt(m_k m_l / (m_k + m_l))
};

// ---- Integration ------------------------------------------------------------------

enum class Method { Auto, Explicit, Stiff }; // dopri5 / rosenbrock4 (Boost.Odeint)
using MethodName = std::pair<Method, std::string_view>;
inline constexpr std::array<MethodName, 3> kMethodNames{{
    {Method::Auto, "auto"},
    {Method::Explicit, "explicit"},
    {Method::Stiff, "stiff"},
}};
std::string to_string(Method m);
Method method_from_string(const std::string& text); // InputError for a name not in the table
std::vector<std::string> method_names();            // the allowed values of scene and flags

struct IntegrationOptions {
    double duration = 20000;
    double sample_interval = 1;
    double rtol = 1e-8;
    double atol = 1e-10;
    Method method = Method::Auto;
};

struct Trajectory {
    std::vector<double> time;
    std::vector<State> n;
    Method method = Method::Explicit; // the one actually used
    long steps = 0;                   // right-hand side evaluations
};

// The method Auto picks for a model: Stiff when the stiffness ratio of the Jacobian at
// `start` or at O exceeds a threshold (documented in docs/flux-model.md).
Method choose_method(const FluxModel& model, const State& start);

Trajectory integrate(const FluxModel& model, const State& start, const IntegrationOptions& o);

// ---- Attractors, scans, Hopf point --------------------------------------------------

enum class Regime { HOM, ASC, OSC };
using RegimeName = std::pair<Regime, std::string_view>;
inline constexpr std::array<RegimeName, 3> kRegimeNames{{
    {Regime::HOM, "HOM"},
    {Regime::ASC, "ASC"},
    {Regime::OSC, "OSC"},
}};
std::string to_string(Regime s);

// The four populations in the order of Attractor::min and max and of the files' columns.
inline constexpr std::array<std::string_view, 4> kPopulationNames{"n1l", "n1r", "n2l", "n2r"};

struct Attractor {
    Regime state = Regime::HOM;
    bool converged = true;       // false: undecided at max_duration, decided by the trend
    bool damped = false;         // it oscillated on its way to a fixed point
    State end{};                 // last state of the integration
    double period = 0;           // OSC only
    std::array<double, 4> min{}; // n1l, n1r, n2l, n2r over the last cycles (OSC)
    std::array<double, 4> max{};
    double amplitude_ratio = 0; // amplitude of the last cycle over the one before
    double time_integrated = 0;
};

struct AttractorOptions {
    IntegrationOptions integration;
    double max_duration = 400000; // integration is extended up to this while undecided
    double kick = 0.01;           // a start on an unstable fixed point is moved by this in n_{1l}
};

struct AttractorRun {
    State start; // after the kick, if any
    bool kicked = false;
    Trajectory trajectory; // the last (longest) integration
    Attractor attractor;
};

// Classifies the final part of a trajectory (no further integration).
Attractor classify_attractor(const FluxModel& model, const Trajectory& t);
// Integrates from `start`, extending while undecided, and classifies what it reaches.
AttractorRun find_attractor(const FluxModel& model, State start, const AttractorOptions& o);

enum class ScanVariable { D, Vb };
using ScanVariableName = std::pair<ScanVariable, std::string_view>;
inline constexpr std::array<ScanVariableName, 2> kScanVariableNames{{
    {ScanVariable::D, "D"},
    {ScanVariable::Vb, "vb"},
}};
std::string to_string(ScanVariable v);
std::optional<ScanVariable> scan_variable_from_string(const std::string& text);

struct ScanPoint {
    double value = 0; // D or V_b
    double D = 0;
    std::vector<FixedPoint> fixed_points;
    Attractor attractor;
};

struct StateRange {
    Regime state;
    double from, to; // of the scanned variable
};

struct Scan {
    ScanVariable variable = ScanVariable::D;
    std::vector<ScanPoint> points;
    std::vector<StateRange> ranges;
    std::optional<double> hopf_D;      // trace of the Jacobian at O crosses 0 with det > 0
    std::optional<double> pitchfork_D; // det at O crosses 0 (A, B are born)
    double tolerance = 1e-9;           // relative, on hopf_D and pitchfork_D
};

Scan scan(const System& system, ScanVariable variable, double from, double to, double step,
          State start, const AttractorOptions& o, const TemperatureLaw& law = {});

// D where the Jacobian at O satisfies `trace`(=true) or det (=false) = 0, between D0 and D1
// (a sign change is required), to relative tolerance `rel_tol`.
std::optional<double> locate_symmetric_bifurcation(const System& system, bool hopf, double D0,
                                                   double D1, double rel_tol,
                                                   const TemperatureLaw& law = {});

} // namespace granclock::flux
