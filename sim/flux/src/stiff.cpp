// Rosenbrock 4 with dense output (Boost.Odeint); compiled as C++17, see sampling.hpp.
#include "sampling.hpp"

#include <boost/numeric/odeint.hpp>

#include <utility>

namespace granclock::flux::detail {

void integrate_stiff(const FluxModel& model, const State& start, const IntegrationOptions& o,
                     Trajectory& t, long& evaluations) {
    namespace odeint = boost::numeric::odeint;
    using Vector = boost::numeric::ublas::vector<double>;
    using Jacobian = boost::numeric::ublas::matrix<double>;
    auto rhs = [&](const Vector& n, Vector& dndt, double) {
        ++evaluations;
        const State r = model.rates({n[0], n[1]});
        dndt[0] = r[0];
        dndt[1] = r[1];
    };
    auto jac = [&](const Vector& n, Jacobian& J, double, Vector& dfdt) {
        const Matrix m = model.jacobian({n[0], n[1]});
        for (int i = 0; i < 2; ++i)
            for (int j = 0; j < 2; ++j)
                J(i, j) = m[i][j];
        dfdt[0] = dfdt[1] = 0; // autonomous
    };
    Vector x(2);
    x[0] = start[0];
    x[1] = start[1];
    integrate_sampled(odeint::make_dense_output(o.atol, o.rtol, odeint::rosenbrock4<double>()),
                      std::make_pair(rhs, jac), x, o, t);
}

} // namespace granclock::flux::detail
