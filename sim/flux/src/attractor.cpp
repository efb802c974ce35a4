// What a trajectory settles into (HOM, ASC, OSC), scans over D or V_b, and the
// bifurcations of the symmetric state O.
#include "granclock/errors.hpp"
#include "granclock/flux.hpp"

#include <boost/math/tools/roots.hpp>

#include <algorithm>
#include <cmath>

namespace granclock::flux {

std::string to_string(Regime s) {
    return std::string(std::ranges::find(kRegimeNames, s, &RegimeName::first)->second);
}

std::string to_string(ScanVariable v) {
    return std::string(std::ranges::find(kScanVariableNames, v, &ScanVariableName::first)->second);
}

std::optional<ScanVariable> scan_variable_from_string(const std::string& text) {
    const auto found = std::ranges::find(kScanVariableNames, text, &ScanVariableName::second);
    if (found == kScanVariableNames.end()) return std::nullopt;
    return found->first;
}

namespace {

constexpr double kSettled = 1e-7;     // spread of n below which a trajectory is at rest
constexpr double kSteadyCycle = 2e-3; // |amplitude ratio - 1| of a steady limit cycle
constexpr double kSymmetric = 1e-4;   // distance from O of a "symmetric" end state

Regime regime_of_rest(const State& n) {
    return std::abs(n[0] - 0.5) < kSymmetric && std::abs(n[1] - 0.5) < kSymmetric ? Regime::HOM
                                                                                  : Regime::ASC;
}

// Times at which n_{1l} crosses `level` upwards (linear interpolation), from sample `from`.
std::vector<double> upward_crossings(const Trajectory& t, std::size_t from, double level) {
    std::vector<double> times;
    for (std::size_t k = from + 1; k < t.n.size(); ++k) {
        const double a = t.n[k - 1][0] - level;
        const double b = t.n[k][0] - level;
        if (a < 0 && b >= 0)
            times.push_back(t.time[k - 1] + (t.time[k] - t.time[k - 1]) * a / (a - b));
    }
    return times;
}

// max - min of n_{1l} between two times.
double swing(const Trajectory& t, double from, double to) {
    double lo = INFINITY, hi = -INFINITY;
    for (std::size_t k = 0; k < t.n.size(); ++k)
        if (t.time[k] >= from && t.time[k] <= to) {
            lo = std::min(lo, t.n[k][0]);
            hi = std::max(hi, t.n[k][0]);
        }
    return hi - lo;
}

// Whether n_{1l} went round its end value: several crossings, each after a visible
// excursion (round-off jitter at rest does not count).
bool oscillated_on_the_way(const Trajectory& t) {
    constexpr double visible = 1e-5;
    const double end = t.n.back()[0];
    int crossings = 0;
    double excursion = 0;
    for (std::size_t k = 1; k < t.n.size(); ++k) {
        excursion = std::max(excursion, std::abs(t.n[k][0] - end));
        if ((t.n[k - 1][0] - end) * (t.n[k][0] - end) < 0 && excursion > visible) {
            ++crossings;
            excursion = 0;
        }
    }
    return crossings >= 3;
}

void fill_range(const Trajectory& t, double from, Attractor& a) {
    a.min.fill(INFINITY);
    a.max.fill(-INFINITY);
    for (std::size_t k = 0; k < t.n.size(); ++k) {
        if (t.time[k] < from) continue;
        const std::array<double, 4> v{t.n[k][0], 1 - t.n[k][0], t.n[k][1], 1 - t.n[k][1]};
        for (int c = 0; c < 4; ++c) {
            a.min[c] = std::min(a.min[c], v[c]);
            a.max[c] = std::max(a.max[c], v[c]);
        }
    }
}

} // namespace

Attractor classify_attractor(const FluxModel&, const Trajectory& t) {
    if (t.n.size() < 8) throw RunError("the flux model's trajectory is too short to classify");
    Attractor a;
    a.end = t.n.back();
    a.time_integrated = t.time.back() - t.time.front();
    const std::size_t tail = t.n.size() / 2; // the first half is transient
    double lo0 = INFINITY, hi0 = -INFINITY, lo1 = INFINITY, hi1 = -INFINITY, mean = 0;
    for (std::size_t k = tail; k < t.n.size(); ++k) {
        lo0 = std::min(lo0, t.n[k][0]);
        hi0 = std::max(hi0, t.n[k][0]);
        lo1 = std::min(lo1, t.n[k][1]);
        hi1 = std::max(hi1, t.n[k][1]);
        mean += t.n[k][0];
    }
    mean /= static_cast<double>(t.n.size() - tail);
    const double tail_start = t.time[tail];
    fill_range(t, tail_start, a);
    a.damped = oscillated_on_the_way(t);
    if (hi0 - lo0 < kSettled && hi1 - lo1 < kSettled) {
        a.state = regime_of_rest(a.end);
        return a;
    }
    const std::vector<double> up = upward_crossings(t, tail, mean);
    a.converged = false;
    if (up.size() < 4) { // not at rest, no cycles: a slow approach, undecided
        a.state = regime_of_rest(a.end);
        return a;
    }
    const std::size_t m = up.size();
    const double last = swing(t, up[m - 2], up[m - 1]);
    const double previous = swing(t, up[m - 3], up[m - 2]);
    a.amplitude_ratio = previous > 0 ? last / previous : 0;
    a.period = up[m - 1] - up[m - 2];
    fill_range(t, up[m - 3], a);
    if (std::abs(a.amplitude_ratio - 1) < kSteadyCycle) {
        a.state = Regime::OSC;
        a.converged = true;
        a.damped = false;
    } else {
        // Still decaying (towards the centre of the swing) or growing (towards a cycle).
        a.state = a.amplitude_ratio < 1 ? regime_of_rest({mean, 0.5 * (lo1 + hi1)}) : Regime::OSC;
        a.damped = a.amplitude_ratio < 1;
    }
    return a;
}

AttractorRun find_attractor(const FluxModel& model, State start, const AttractorOptions& o) {
    AttractorRun run;
    const FixedPoint here = model.classify(start);
    const State r = model.rates(start);
    const double exchange = std::abs(here.eigenvalues[0]) + std::abs(here.eigenvalues[1]);
    if (!is_stable(here.stability) && std::hypot(r[0], r[1]) <= 1e-12 * exchange) {
        start[0] = std::clamp(start[0] + o.kick, 0.0, 1.0);
        run.kicked = true;
    }
    run.start = start;
    IntegrationOptions io = o.integration;
    State from = start;
    double elapsed = 0;
    while (true) {
        Trajectory piece = integrate(model, from, io);
        for (double& time : piece.time)
            time += elapsed;
        run.attractor = classify_attractor(model, piece);
        elapsed = piece.time.back();
        from = piece.n.back();
        const bool first = run.trajectory.time.empty();
        run.trajectory.method = piece.method;
        run.trajectory.steps += piece.steps;
        run.trajectory.time.insert(run.trajectory.time.end(), piece.time.begin() + (first ? 0 : 1),
                                   piece.time.end());
        run.trajectory.n.insert(run.trajectory.n.end(), piece.n.begin() + (first ? 0 : 1),
                                piece.n.end());
        if (run.attractor.converged || elapsed + 2 * io.duration > o.max_duration) break;
        io.duration *= 2; // a slow approach or a slowly settling cycle: look further
    }
    // The classification of the last piece speaks of the whole run's end.
    if (run.attractor.damped == false) run.attractor.damped = oscillated_on_the_way(run.trajectory);
    if (run.attractor.state == Regime::OSC) run.attractor.damped = false;
    run.attractor.time_integrated = elapsed;
    return run;
}

namespace {

Parameters with_law(Parameters p, const TemperatureLaw& law) {
    p.temperature_law = law;
    return p;
}

// Trace (hopf) or determinant of the Jacobian at O, made scale-free by K.
double symmetric_invariant(const System& system, double D, bool hopf, const TemperatureLaw& law) {
    const FluxModel model(with_law(parameters_of(system, D), law));
    const Matrix J = model.jacobian({0.5, 0.5});
    const double k = model.K();
    return hopf ? (J[0][0] + J[1][1]) / k : (J[0][0] * J[1][1] - J[0][1] * J[1][0]) / (k * k);
}

double determinant_at_O(const System& system, double D, const TemperatureLaw& law) {
    return symmetric_invariant(system, D, false, law);
}

std::vector<StateRange> ranges_of(const std::vector<ScanPoint>& points) {
    std::vector<StateRange> ranges;
    for (const ScanPoint& p : points) {
        if (!ranges.empty() && ranges.back().state == p.attractor.state)
            ranges.back().to = p.value;
        else
            ranges.push_back({p.attractor.state, p.value, p.value});
    }
    return ranges;
}

} // namespace

std::optional<double> locate_symmetric_bifurcation(const System& system, bool hopf, double D0,
                                                   double D1, double rel_tol,
                                                   const TemperatureLaw& law) {
    auto f = [&](double D) { return symmetric_invariant(system, D, hopf, law); };
    const double f0 = f(D0), f1 = f(D1);
    if (f0 == 0) return D0;
    if (f1 == 0) return D1;
    if ((f0 < 0) == (f1 < 0)) return std::nullopt;
    auto close_enough = [rel_tol](double a, double b) {
        return std::abs(b - a) <= rel_tol * std::min(std::abs(a), std::abs(b));
    };
    const auto [a, b] =
        boost::math::tools::bisect(f, std::min(D0, D1), std::max(D0, D1), close_enough);
    const double D = 0.5 * (a + b);
    // A Hopf point needs complex eigenvalues there: det > 0 as the trace crosses zero.
    if (hopf && determinant_at_O(system, D, law) <= 0) return std::nullopt;
    return D;
}

Scan scan(const System& system, ScanVariable variable, double from, double to, double step,
          State start, const AttractorOptions& o, const TemperatureLaw& law) {
    if (!(step > 0) || !(to >= from)) throw InputError("--scan: needs FROM <= TO and STEP > 0");
    const long count = static_cast<long>(std::floor((to - from) / step + 1e-9)) + 1;
    if (count > 100000) throw InputError("--scan: more than 100000 values; use a larger STEP");
    Scan s;
    s.variable = variable;
    for (long k = 0; k < count; ++k) {
        ScanPoint p;
        p.value = from + static_cast<double>(k) * step;
        const Parameters par =
            with_law(variable == ScanVariable::D ? parameters_of(system, p.value)
                                                 : parameters_of(system, {}, p.value),
                     law);
        p.D = par.D;
        const FluxModel model(par);
        p.fixed_points = model.fixed_points();
        p.attractor = find_attractor(model, start, o).attractor;
        s.points.push_back(std::move(p));
    }
    s.ranges = ranges_of(s.points);
    for (std::size_t k = 1; k < s.points.size(); ++k) {
        const double D0 = s.points[k - 1].D, D1 = s.points[k].D;
        if (!s.hopf_D)
            s.hopf_D = locate_symmetric_bifurcation(system, true, D0, D1, s.tolerance, law);
        if (!s.pitchfork_D)
            s.pitchfork_D = locate_symmetric_bifurcation(system, false, D0, D1, s.tolerance, law);
    }
    return s;
}

} // namespace granclock::flux
