// Error against run time of the flux model's integrators: for a few scenes, each method
// over a range of tolerances, error = max |n - n_ref| over the samples against a tight
// reference. Prints "name: value" lines and writes the table as CSV (argument 1, default
// flux_bench.csv).
#include "bench_args.hpp"

#include "granclock/flux.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

using namespace granclock;
using namespace granclock::flux;

namespace {

struct BenchScene {
    std::string name;
    System system;
    double D;
    State start;
};

System with(int N1, int N2, double r2, double e) {
    System s;
    s.species[kSmall].count = N1;
    s.species[kLarge] = {r2, r2 * r2 * r2, N2};
    s.restitution.particle = e;
    return s;
}

double max_error(const Trajectory& a, const Trajectory& ref) {
    double worst = 0;
    for (std::size_t k = 0; k < std::min(a.n.size(), ref.n.size()); ++k)
        for (int i = 0; i < 2; ++i)
            worst = std::max(worst, std::abs(a.n[k][i] - ref.n[k][i]));
    return worst;
}

// Seconds per integration, repeated until at least 50 ms have passed.
double seconds_per_run(const FluxModel& model, const State& start, const IntegrationOptions& o,
                       Trajectory& last) {
    using clock = std::chrono::steady_clock;
    const auto begin = clock::now();
    int runs = 0;
    double elapsed = 0;
    do {
        last = integrate(model, start, o);
        ++runs;
        elapsed = std::chrono::duration<double>(clock::now() - begin).count();
    } while (elapsed < 0.05);
    return elapsed / runs;
}

double stiffness(const FluxModel& model) {
    const FixedPoint o = model.classify({0.5, 0.5});
    const double a = std::abs(o.eigenvalues[0].real()), b = std::abs(o.eigenvalues[1].real());
    return std::max(a, b) / std::min(a, b);
}

} // namespace

int main(int argc, char** argv) {
    std::string csv_path = "flux_bench.csv";
    CLI::App app{"The flux model's integrators: error against run time per method", "bench_flux"};
    app.add_option("csv", csv_path, "CSV table to write")->capture_default_str();
    if (const auto exit_code = granclock::bench::parse_arguments(app, argc, argv))
        return *exit_code;
    const BenchScene scenes[] = {
        {"osc_D144", System{}, 144, {0.6, 0.5}},
        {"asc_D192", System{}, 192, {0.6, 0.5}},
        {"stiff_psi1over99_D144", with(4, 396, 2, 0.9), 144, {0.6, 0.5}},
    };
    std::ofstream csv(csv_path);
    csv << "scene,method,rtol,max_error,seconds,rhs_evaluations\n";
    for (const BenchScene& s : scenes) {
        const FluxModel model(parameters_of(s.system, s.D));
        std::printf("%s.stiffness_ratio_at_O: %.4g\n", s.name.c_str(), stiffness(model));
        std::printf("%s.auto_method: %s\n", s.name.c_str(),
                    to_string(choose_method(model, s.start)).c_str());
        IntegrationOptions o;
        o.duration = 20000;
        o.rtol = 1e-13;
        o.atol = 1e-15;
        o.method = Method::Explicit;
        const Trajectory ref = integrate(model, s.start, o);
        for (Method m : {Method::Explicit, Method::Stiff})
            for (double rtol : {1e-4, 1e-6, 1e-8, 1e-10}) {
                o.method = m;
                o.rtol = rtol;
                o.atol = 1e-2 * rtol;
                Trajectory t;
                const double seconds = seconds_per_run(model, s.start, o, t);
                const double error = max_error(t, ref);
                const std::string key = s.name + "." + to_string(m) + ".rtol" +
                                        std::to_string(static_cast<int>(std::log10(rtol)));
                std::printf("%s.max_error: %.3g\n%s.ms: %.4g\n%s.rhs_evaluations: %ld\n",
                            key.c_str(), error, key.c_str(), 1e3 * seconds, key.c_str(), t.steps);
                csv << s.name << ',' << to_string(m) << ',' << rtol << ',' << error << ','
                    << seconds << ',' << t.steps << '\n';
            }
    }
    std::printf("csv: %s\n", csv_path.c_str());
}
