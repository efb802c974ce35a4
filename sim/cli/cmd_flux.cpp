// granclock flux: the passages through the hole of a run, binned by the populations of
// the compartment they left, beside the flux model's F_i there (at the model's D for the
// run's V_b), and the one constant that maps the measured rates onto the model's.
#include "commands.hpp"
#include "flux_report.hpp"
#include "option_checks.hpp"
#include "granclock/text_format.hpp"

#include "granclock/errors.hpp"
#include "granclock/flux.hpp"
#include "granclock/hole_flux.hpp"
#include "granclock/input_file.hpp"
#include "granclock/runfile.hpp"
#ifdef GRANCLOCK_WITH_RENDER
#include "granclock/plot.hpp"
#endif

#include <cstdio>
#include <memory>

namespace granclock::cli {
namespace {

struct FluxArgs {
    std::string run;
    double transient = 0.2;
    int small_bin = 20, large_bin = 2;
    double min_exposure = 200;
    bool json = false;
    std::string plot;
};

// One constant explains the bins when its Poisson deviance is about one per degree of
// freedom; twice that is far beyond chance for tens of bins.
constexpr double kOneConstantDeviance = 2.0;

struct Measured {
    double vb = 0, D = 0;
    HoleFlux mean;
    std::vector<FluxBin> bins;
    FluxScale scale;
};

Measured measure(const FluxArgs& a) {
    require_separate_outputs({{"run file", a.run}}, {{"--plot", a.plot}});
    const RunReader run(a.run);
    if (!run.has_crossings())
        throw InputError(a.run + ": a run file of format 1.0 keeps no passages through the "
                                 "hole; run the scene again");
    const auto counts = run.counts();
    if (counts.size() < 2) throw InputError(a.run + ": fewer than two count samples");
    const double start = counts.front().time, end = counts.back().time;
    const double from = start + a.transient * (end - start);
    const auto crossings = run.crossings();
    const flux::FluxModel model(flux::parameters_of(run.header().scene.system));
    Measured m;
    m.vb = 0.5 * model.parameters().floor_speed; // V_b, in units of sqrt(4 g r1)
    m.D = model.parameters().D;
    m.mean = measure_hole_flux(counts.front(), crossings, from, end);
    m.bins = bin_outflow(counts.front(), crossings, from, end, {a.small_bin, a.large_bin},
                         [&](int i, double n1, double n2) { return model.outflow(i, n1, n2); });
    m.scale = fit_flux_scale(m.bins, a.min_exposure);
    return m;
}

std::string verdict(const FluxScale& s) {
    if (s.bins < 2) return "too few bins for a fit";
    return s.deviance_per_dof < kOneConstantDeviance ? "one constant explains the bins"
                                                     : "no one constant explains the bins";
}

void print_text(const FluxArgs& a, const Measured& m) {
    std::printf("%s: V_b %.3g, flux model D %.4g, t in [%.0f, %.0f]\n", a.run.c_str(), m.vb, m.D,
                m.mean.from, m.mean.to);
    std::printf("%s", describe(m.mean).c_str());
    std::printf("%6s %5s %10s %12s %12s %12s %12s\n", "N_1", "N_2", "time", "F_1 measured",
                "F_1 model", "F_2 measured", "F_2 model");
    for (const FluxBin& b : m.bins) {
        if (b.exposure < a.min_exposure) continue;
        std::printf("%6d %5d %10.0f %12.4g %12.4g %12.4g %12.4g\n", b.low[0], b.low[1], b.exposure,
                    b.measured_rate(0), b.model_rate(0), b.measured_rate(1), b.model_rate(1));
    }
    std::printf("measured = c x model: c = %.4g (small alone %.4g, large alone %.4g); deviance "
                "per degree of freedom %.3g over %s: %s\n",
                m.scale.common, m.scale.species[0], m.scale.species[1], m.scale.deviance_per_dof,
                count_of(m.scale.bins, "bin").c_str(), verdict(m.scale).c_str());
}

nlohmann::json report(const FluxArgs& a, const Measured& m) {
    nlohmann::json bins = nlohmann::json::array();
    for (const FluxBin& b : m.bins)
        bins.push_back({{"n_small", b.low[0]},
                        {"n_large", b.low[1]},
                        {"time", b.exposure},
                        {"crossings", b.crossings},
                        {"model_crossings", b.expected}});
    return {
        {"run", a.run},
        {"vb", m.vb},
        {"D", m.D},
        {"mean", to_json(m.mean)},
        {"bin_widths", {a.small_bin, a.large_bin}},
        {"bins", bins},
        {"scale",
         {{"common", m.scale.common},
          {"small", m.scale.species[0]},
          {"large", m.scale.species[1]},
          {"deviance_per_dof", m.scale.deviance_per_dof},
          {"bins", m.scale.bins},
          {"one_constant", m.scale.bins >= 2 && m.scale.deviance_per_dof < kOneConstantDeviance}}}};
}

#ifdef GRANCLOCK_WITH_RENDER
void save_plot(const FluxArgs& a, const Measured& m) {
    FluxComparison comparison;
    for (const FluxBin& b : m.bins) {
        if (b.exposure < a.min_exposure) continue;
        for (int i = 0; i < 2; ++i)
            if (b.crossings[i] > 0 && b.expected[i] > 0)
                comparison.rates[i].push_back({b.model_rate(i), b.measured_rate(i)});
    }
    comparison.scale = m.scale.common;
    char title[160];
    std::snprintf(title, sizeof title,
                  "<i>V</i><sub>b</sub> = %.3g, <i>D</i> = %.3g, <i>c</i> = %.3g", m.vb, m.D,
                  m.scale.common);
    comparison.title = title;
    save_flux_comparison(a.plot, comparison);
    std::fprintf(stderr, "granclock: wrote %s\n", a.plot.c_str());
}
#endif

} // namespace

void register_flux(CLI::App& app, Command& chosen) {
    auto a = std::make_shared<FluxArgs>();
    CLI::App* cmd = app.add_subcommand(
        "flux", "The rate of passage through the hole against the compartment's populations, "
                "beside the flux model's F_i (docs/flux-model.md)");
    cmd->add_option("run", a->run, "run file (.h5)")->required();
    cmd->add_option("--transient", a->transient, "share of the run left out at the start")
        ->check(finite_number(0.0, 0.95));
    cmd->add_option("--small-bin", a->small_bin, "bin width in N_1")->check(CLI::Range(1, 100000));
    cmd->add_option("--large-bin", a->large_bin, "bin width in N_2")->check(CLI::Range(1, 100000));
    cmd->add_option("--min-time", a->min_exposure,
                    "bins with less compartment-time are not shown nor fitted")
        ->check(finite_number(0));
    cmd->add_flag("--json", a->json, "print one JSON object");
#ifdef GRANCLOCK_WITH_RENDER
    cmd->add_option("--plot", a->plot, "measured against model rates, log-log (.pdf, .svg, .png)");
#endif
    cmd->callback([&chosen, a] {
        chosen = [a] {
            const Measured m = measure(*a);
            if (a->json)
                std::printf("%s\n", report(*a, m).dump(2).c_str());
            else
                print_text(*a, m);
#ifdef GRANCLOCK_WITH_RENDER
            if (!a->plot.empty()) save_plot(*a, m);
#endif
            return 0;
        };
    });
}

} // namespace granclock::cli
