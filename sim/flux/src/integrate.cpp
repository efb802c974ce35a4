// Time integration with Boost.Odeint: Dormand-Prince 5(4) (explicit, adaptive) or
// Rosenbrock 4 (implicit, for stiff cases), both with dense output so that samples fall
// on a regular grid whatever the step size.
#include "granclock/errors.hpp"
#include "granclock/flux.hpp"

#include "sampling.hpp"

#include <boost/numeric/odeint/stepper/generation.hpp>
#include <boost/numeric/odeint/stepper/runge_kutta_dopri5.hpp>

#include <algorithm>
#include <cmath>

namespace granclock::flux {
namespace odeint = boost::numeric::odeint;

std::string to_string(Method m) {
    return std::string(std::ranges::find(kMethodNames, m, &MethodName::first)->second);
}

Method method_from_string(const std::string& text) {
    const auto found = std::ranges::find(kMethodNames, text, &MethodName::second);
    if (found != kMethodNames.end()) return found->first;
    std::string allowed;
    for (const std::string& name : method_names())
        allowed += (allowed.empty() ? "" : ", ") + name;
    throw InputError("method \"" + text + "\": allowed are " + allowed);
}

std::vector<std::string> method_names() {
    std::vector<std::string> names;
    for (const auto& [method, name] : kMethodNames)
        names.emplace_back(name);
    return names;
}

namespace {

// |largest| / |smallest| real part of the Jacobian's eigenvalues at n.
double stiffness_ratio(const FluxModel& model, const State& n) {
    const FixedPoint local = model.classify(n); // eigenvalues of J(n), wherever n is
    const double a = std::abs(local.eigenvalues[0].real());
    const double b = std::abs(local.eigenvalues[1].real());
    const double small = std::min(a, b);
    return small > 0 ? std::max(a, b) / small : INFINITY;
}

void check_options(const IntegrationOptions& o) {
    if (!(o.duration > 0)) throw InputError("model.duration must be > 0");
    if (!(o.sample_interval > 0)) throw InputError("model.sample_interval must be > 0");
    if (!(o.rtol > 0) || !(o.atol > 0)) throw InputError("model.rtol and model.atol must be > 0");
}

} // namespace

Method choose_method(const FluxModel& model, const State& start) {
    // An explicit method's step is bounded by the fastest mode, the dynamics by the
    // slowest one; beyond this ratio the implicit method wins (bench/flux measures it).
    constexpr double stiff_ratio = 1e3;
    const double ratio =
        std::max(stiffness_ratio(model, start), stiffness_ratio(model, {0.5, 0.5}));
    return ratio > stiff_ratio ? Method::Stiff : Method::Explicit;
}

Trajectory integrate(const FluxModel& model, const State& start, const IntegrationOptions& o) {
    check_options(o);
    Trajectory t;
    t.method = o.method == Method::Auto ? choose_method(model, start) : o.method;
    long evaluations = 0;
    if (t.method == Method::Explicit) {
        auto rhs = [&](const State& n, State& dndt, double) {
            ++evaluations;
            dndt = model.rates(n);
        };
        detail::integrate_sampled(
            odeint::make_dense_output(o.atol, o.rtol, odeint::runge_kutta_dopri5<State>()), rhs,
            start, o, t);
    } else {
        detail::integrate_stiff(model, start, o, t, evaluations);
    }
    t.steps = evaluations;
    for (const State& n : t.n)
        if (!std::isfinite(n[0]) || !std::isfinite(n[1]))
            throw RunError("the flux model's integration left the finite numbers (method " +
                           to_string(t.method) + "); try --method stiff or a smaller rtol");
    return t;
}

} // namespace granclock::flux
