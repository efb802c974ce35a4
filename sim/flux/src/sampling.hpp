// Internal: the sampled integration shared by both steppers (integrate.cpp, stiff.cpp).
#pragma once

#include "granclock/flux.hpp"

#include <boost/numeric/odeint/integrate/integrate_n_steps.hpp>

#include <cmath>

namespace granclock::flux::detail {

// Integrates `system` from x with a dense-output `stepper`, sampling every
// o.sample_interval up to o.duration into t.
template <class Stepper, class System, class Vector>
void integrate_sampled(Stepper stepper, System system, Vector x, const IntegrationOptions& o,
                       Trajectory& t) {
    const auto samples = static_cast<long>(std::floor(o.duration / o.sample_interval + 1e-9));
    t.time.reserve(static_cast<std::size_t>(samples) + 1);
    t.n.reserve(static_cast<std::size_t>(samples) + 1);
    boost::numeric::odeint::integrate_n_steps(stepper, system, x, 0.0, o.sample_interval, samples,
                                              [&t](const Vector& v, double time) {
                                                  t.time.push_back(time);
                                                  t.n.push_back({v[0], v[1]});
                                              });
}

// Rosenbrock 4 (implicit); in its own translation unit because Boost 1.74's uBLAS,
// which it needs, does not compile as C++20.
void integrate_stiff(const FluxModel& model, const State& start, const IntegrationOptions& o,
                     Trajectory& t, long& evaluations);

} // namespace granclock::flux::detail
