// The data of the paper's Fig. 3: vector field, nullclines and trajectories in the
// n_{1r}-n_{2r} plane.
#include "granclock/flux_io.hpp"

#include <boost/math/tools/roots.hpp>

namespace granclock::flux {
namespace {

std::vector<double> linspace(int count) {
    std::vector<double> v(static_cast<std::size_t>(count));
    for (int k = 0; k < count; ++k)
        v[static_cast<std::size_t>(k)] = double(k) / (count - 1);
    return v;
}

// The rate of species i at a point of the n_{1r}-n_{2r} plane.
double rate_at(const FluxModel& model, int i, double n1r, double n2r) {
    return model.rates({1 - n1r, 1 - n2r})[static_cast<std::size_t>(i)];
}

// Every root of f on [0, 1] that changes sign between `samples` equal subintervals.
template <class F>
std::vector<double> roots_on_unit_interval(F f, int samples) {
    std::vector<double> roots;
    const std::vector<double> t = linspace(samples + 1);
    double previous = f(t[0]);
    for (std::size_t k = 1; k < t.size(); ++k) {
        const double current = f(t[k]);
        if (previous == 0) {
            roots.push_back(t[k - 1]);
        } else if ((previous < 0) != (current < 0) && current != 0) {
            std::uintmax_t iterations = 100;
            const auto [a, b] = boost::math::tools::toms748_solve(
                f, t[k - 1], t[k], previous, current, boost::math::tools::eps_tolerance<double>(),
                iterations);
            roots.push_back(0.5 * (a + b));
        }
        previous = current;
    }
    return roots;
}

// Points of the nullcline of species i, found along rows (fixed n_{2r}) and columns
// (fixed n_{1r}) so that both its flat and its steep parts are sampled.
std::vector<State> nullcline(const FluxModel& model, int i, int samples) {
    std::vector<State> points;
    for (double fixed : linspace(samples)) {
        for (double n1r :
             roots_on_unit_interval([&](double x) { return rate_at(model, i, x, fixed); }, samples))
            points.push_back({n1r, fixed});
        for (double n2r :
             roots_on_unit_interval([&](double y) { return rate_at(model, i, fixed, y); }, samples))
            points.push_back({fixed, n2r});
    }
    return points;
}

} // namespace

FlowDiagram flow_diagram(const FluxModel& model, const ModelSettings& s) {
    FlowDiagram f;
    f.axis = linspace(s.field_grid);
    for (double n2r : f.axis) {
        std::vector<double> small_row, large_row;
        for (double n1r : f.axis) {
            small_row.push_back(rate_at(model, kSmall, n1r, n2r));
            large_row.push_back(-rate_at(model, kLarge, n1r, n2r)); // dn2r/dt = -dn2l/dt
        }
        f.dn1l_dt.push_back(std::move(small_row));
        f.dn2r_dt.push_back(std::move(large_row));
    }
    f.small_nullcline = nullcline(model, kSmall, s.nullcline_samples);
    f.large_nullcline = nullcline(model, kLarge, s.nullcline_samples);
    // A few starts spread over the plane, and one next to O (as (n1l, n2l)).
    const double kick = s.attractor.kick > 0 ? s.attractor.kick : 0.01;
    const State starts[] = {{0.9, 0.1},   {0.1, 0.9},   {0.5 + kick, 0.5},
                            {0.05, 0.05}, {0.95, 0.95}, {0.3, 0.7}};
    for (const State& start : starts)
        f.trajectories.push_back(integrate(model, start, s.attractor.integration));
    f.fixed_points = model.fixed_points();
    return f;
}

} // namespace granclock::flux
