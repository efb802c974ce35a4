// granclock assumptions: the flux model's assumptions about the gas, each measured from a
// run's height profiles beside what the model takes (docs/flux-assumptions.md), and the
// outflow through the hole with the assumptions replaced one by one by what was measured.
#include "commands.hpp"
#include "option_checks.hpp"

#include "granclock/drives.hpp"
#include "granclock/errors.hpp"
#include "granclock/flux.hpp"
#include "granclock/gas_profiles.hpp"
#include "granclock/input_file.hpp"
#include "granclock/runfile.hpp"
#ifdef GRANCLOCK_WITH_RENDER
#include "granclock/loglog_plot.hpp"
#endif

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

namespace granclock::cli {
namespace {

using nlohmann::json;

struct AssumptionArgs {
    std::string run;
    double transient = 0.2;
    int small_bin = 20, large_bin = 2;
    int batches = 10;
    double min_samples = 20;
    double min_exposure = 200;
    bool json = false;
    std::string plot;
};

// A measured ratio within this share of the model's value counts as holding.
constexpr double kTolerance = 0.1;
// Profiles need this many samples for batch errors at all.
constexpr std::size_t kFewestSamples = 20;

// The outflows compared with the passages, from the paper's model to pure measurement.
struct OutflowRow {
    std::string name;
    FluxScale scale;
};

struct Checked {
    double from = 0, to = 0;
    const RunHeader* header = nullptr;
    GasPools pools;
    GasCheck check;
    std::vector<OutflowRow> outflow;
    flux::TemperatureLaw fitted_law;
};

void require_inputs(const std::string& path, const RunReader& run) {
    if (!run.has_profiles())
        throw InputError(path + ": the run kept no height profiles; run the scene again with "
                                "output.profile_interval > 0 (for example --set "
                                "output.profile_interval=10)");
    // The passages' populations are followed from the first count sample.
    if (run.counts().empty())
        throw InputError(path + ": the run kept no counts; run the scene again with "
                                "output.count_interval > 0");
}

std::vector<OutflowRow> outflow_rows(const AssumptionArgs& a, const RunReader& run,
                                     const Checked& c, const flux::FluxModel& paper,
                                     const flux::FluxModel& fitted) {
    const System& system = c.header->scene.system;
    const auto counts = run.counts();
    const auto crossings = run.crossings();
    const auto scale_of = [&](const OutflowModel& model) {
        return fit_flux_scale(
            bin_outflow(counts.front(), crossings, c.from, c.to, {a.small_bin, a.large_bin}, model),
            a.min_exposure);
    };
    const auto of = [](const flux::FluxModel& m) {
        return [&m](int i, double n1, double n2) { return m.outflow(i, n1, n2); };
    };
    return {
        {"the paper's model", scale_of(of(paper))},
        {"its formula, each species' measured T",
         scale_of(measured_outflow(c.pools, system, OutflowStep::MeasuredTemperature))},
        {"measured share in the hole's band",
         scale_of(measured_outflow(c.pools, system, OutflowStep::MeasuredHoleShare))},
        {"effusion at the band's density and mean speed",
         scale_of(measured_outflow(c.pools, system, OutflowStep::Effusion))},
        {"the model with the fitted temperature law", scale_of(of(fitted))},
    };
}

Checked check(const AssumptionArgs& a, const RunReader& run) {
    require_inputs(a.run, run);
    const auto samples = run.profiles();
    if (samples.size() < kFewestSamples)
        throw InputError(a.run + ": " + std::to_string(samples.size()) +
                         " profile samples; the checks need " + std::to_string(kFewestSamples) +
                         " (a longer run, or a shorter output.profile_interval)");
    Checked c;
    c.header = &run.header();
    const Scene& scene = c.header->scene;
    const double start = samples.front().time, end = samples.back().time;
    c.from = start + a.transient * (end - start);
    c.to = end;
    c.pools =
        pool_profiles(samples, profile_bin_count(scene), scene.outputs.profile_bin_height, c.from,
                      c.to, static_cast<std::size_t>(a.batches), {a.small_bin, a.large_bin});
    const flux::FluxModel paper(flux::parameters_of(scene.system));
    c.check = check_gas(
        c.pools, scene.system, [&](double n1, double n2) { return paper.temperature(n1, n2); },
        a.min_samples);
    for (int i : {kSmall, kLarge}) {
        c.fitted_law.scale[i] = c.check.fits[i].scale;
        c.fitted_law.exponent[i] = c.check.fits[i].exponent;
    }
    flux::Parameters with_fit = paper.parameters();
    with_fit.temperature_law = c.fitted_law;
    c.outflow = outflow_rows(a, run, c, paper, flux::FluxModel(with_fit));
    return c;
}

// ---- Text -----------------------------------------------------------------------------

std::string show(const Estimate& e) {
    char text[64];
    if (!std::isfinite(e.value)) return "-";
    if (e.error > 0)
        std::snprintf(text, sizeof text, "%.3g +- %.2g", e.value, e.error);
    else
        std::snprintf(text, sizeof text, "%.3g", e.value);
    return text;
}

std::string verdict(double measured, double model) {
    if (!std::isfinite(measured)) return "not measured";
    const double off = measured / model - 1;
    char text[48];
    std::snprintf(text, sizeof text, "%s (%+.0f%%)",
                  std::abs(off) <= kTolerance ? "holds" : "fails", 100 * off);
    return text;
}

const char* side_name(std::size_t side) {
    return side == kLeftSide ? "left" : "right";
}
const char* species_name(std::size_t species) {
    return species == kSmall ? "small" : "large";
}

void print_equipartition(const GasCheck& g) {
    std::printf("\n1. Equipartition: T_small / T_large in each compartment (the model: 1)\n");
    for (std::size_t side = 0; side < 2; ++side)
        std::printf("   %-5s  whole %-16s %-14s  hole's band %-16s %s\n", side_name(side),
                    show(g.equipartition_whole[side]).c_str(),
                    verdict(g.equipartition_whole[side].value, 1).c_str(),
                    show(g.equipartition_hole[side]).c_str(),
                    verdict(g.equipartition_hole[side].value, 1).c_str());
}

void print_barometric(const GasCheck& g) {
    std::printf("\n2. Barometric heights: n(z) ~ exp(-m g z / T)\n");
    std::printf("   %-5s %-5s %9s %13s %17s %17s %14s %14s\n", "side", "", "bed top", "fitted z",
                "T from n(z)", "T kinetic there", "band share", "barometric");
    for (std::size_t side = 0; side < 2; ++side)
        for (std::size_t i = 0; i < 2; ++i) {
            const Barometric& b = g.barometric[side][i];
            char range[32];
            std::snprintf(range, sizeof range, "%.0f..%.0f", b.fitted.from, b.fitted.to);
            std::printf("   %-5s %-5s %9.0f %13s %17s %17s %14s %14s\n", side_name(side),
                        species_name(i), b.bed_top, range, show(b.fitted_temperature).c_str(),
                        show(b.kinetic_temperature).c_str(), show(b.hole_share).c_str(),
                        show(b.barometric_hole_share).c_str());
        }
    std::printf("   (band share: the species' share in the hole's band, z in [%.0f, %.0f]; "
                "barometric: the share a barometric column at the kinetic T would put there)\n",
                g.hole.from, g.hole.to);
}

void print_maxwellian(const GasCheck& g) {
    std::printf("\n3. Maxwellian and isotropic, in the hole's band: kurtosis of v_x, v_y, v_z "
                "(3) and T_z / T_x (1)\n");
    for (std::size_t side = 0; side < 2; ++side)
        for (std::size_t i = 0; i < 2; ++i) {
            const SpeciesGas& s = g.gas_hole[side][i];
            std::printf("   %-5s %-5s  %-15s %-15s %-15s  T_z/T_x %-15s %s\n", side_name(side),
                        species_name(i), show(s.kurtosis[0]).c_str(), show(s.kurtosis[1]).c_str(),
                        show(s.kurtosis[2]).c_str(), show(s.anisotropy).c_str(),
                        verdict(s.anisotropy.value, 1).c_str());
        }
}

void print_temperature_law(const GasCheck& g) {
    std::printf("\n4. Temperature law k_B T = v_b^2 mu / [16 pi (1 - e^2)^2], by the compartment's "
                "state\n");
    std::printf("   %5s %4s %8s %9s %17s %9s %17s %17s %8s %17s %17s\n", "N_1", "N_2", "samples",
                "T model", "T mixture", "mix/model", "T_small", "T_large", "T_s/T_l",
                "T_small band", "T_large band");
    for (const StateTemperature& s : g.states)
        std::printf("   %5d %4d %8.0f %9.3g %17s %9.3g %17s %17s %8.3g %17s %17s\n", s.low[0],
                    s.low[1], s.samples, s.model, show(s.mixture).c_str(),
                    s.mixture.value / s.model, show(s.whole[kSmall]).c_str(),
                    show(s.whole[kLarge]).c_str(), s.whole[kSmall].value / s.whole[kLarge].value,
                    show(s.hole[kSmall]).c_str(), show(s.hole[kLarge]).c_str());
    std::printf("   (N_1, N_2: the state bin's lower edges; T_small, T_large: each species over "
                "the whole compartment; band: in the hole's band)\n");
    for (std::size_t i = 0; i < 2; ++i)
        std::printf("   fit over %d states: T_%s = %.4g T_model^%.4g\n", g.fits[i].bins,
                    species_name(i), g.fits[i].scale, g.fits[i].exponent);
}

void print_outflow(const Checked& c) {
    std::printf("\n5. Outflow through the hole, assumption by assumption (measured = c x model; "
                "deviance per degree of freedom, about 1 when the shape is right)\n");
    for (const OutflowRow& row : c.outflow)
        std::printf("   %-46s c = %-8.3g deviance %-8.3g (%d bins)\n", row.name.c_str(),
                    row.scale.common, row.scale.deviance_per_dof, row.scale.bins);
    const flux::TemperatureLaw& law = c.fitted_law;
    std::printf("   the fitted law as flux-model keys: --set model.small_temperature_scale=%.4g "
                "--set model.small_temperature_exponent=%.4g --set "
                "model.large_temperature_scale=%.4g --set model.large_temperature_exponent=%.4g\n",
                law.scale[kSmall], law.exponent[kSmall], law.scale[kLarge], law.exponent[kLarge]);
}

void print_text(const AssumptionArgs& a, const Checked& c) {
    const System& system = c.header->scene.system;
    std::printf("%s: %s, t in [%.0f, %.0f], %zu profile samples; errors from %d batches "
                "of %.0f time units\n",
                a.run.c_str(), describe_drive(system.drive, "%.3g").c_str(), c.from, c.to,
                c.pools.samples, a.batches, c.pools.batch_time);
    print_equipartition(c.check);
    print_barometric(c.check);
    print_maxwellian(c.check);
    print_temperature_law(c.check);
    print_outflow(c);
}

// ---- JSON -----------------------------------------------------------------------------

// NaN (an empty bin's temperature) as null, which JSON has.
json number_or_null(double x) {
    return std::isfinite(x) ? json(x) : json(nullptr);
}

// A thermal floor has no V_b.
json vb_or_null(const Drive& drive) {
    const auto vb = drive.speed_scale();
    return vb ? json(*vb) : json(nullptr);
}

json to_json(const Estimate& e) {
    return {{"value", number_or_null(e.value)}, {"error", e.error}};
}

json to_json(const SpeciesGas& s) {
    json t = json::array(), k = json::array();
    for (std::size_t axis = 0; axis < 3; ++axis) {
        t.push_back(to_json(s.temperature[axis]));
        k.push_back(to_json(s.kurtosis[axis]));
    }
    return {{"population", to_json(s.population)},
            {"temperature_xyz", t},
            {"temperature", to_json(s.mean_temperature)},
            {"kurtosis_xyz", k},
            {"anisotropy", to_json(s.anisotropy)}};
}

json to_json(const Barometric& b) {
    return {{"bed_top", b.bed_top},
            {"fitted_heights", {b.fitted.from, b.fitted.to}},
            {"fitted_temperature", to_json(b.fitted_temperature)},
            {"kinetic_temperature", to_json(b.kinetic_temperature)},
            {"hole_share", to_json(b.hole_share)},
            {"barometric_hole_share", to_json(b.barometric_hole_share)}};
}

json to_json(const HeightProfile& p) {
    json t = json::array();
    for (const auto& axes : p.temperature)
        t.push_back({number_or_null(axes[0]), number_or_null(axes[1]), number_or_null(axes[2])});
    return {{"height", p.height}, {"density", p.density}, {"temperature_xyz", t}};
}

json compartments(const Checked& c) {
    const System& system = c.header->scene.system;
    json sides = json::array();
    for (std::size_t side = 0; side < 2; ++side) {
        json species = json::object();
        for (std::size_t i = 0; i < 2; ++i)
            species[species_name(i)] = {
                {"whole", to_json(c.check.gas_whole[side][i])},
                {"hole", to_json(c.check.gas_hole[side][i])},
                {"barometric", to_json(c.check.barometric[side][i])},
                {"by_height", to_json(height_profile(c.pools, system, side, i))}};
        sides.push_back({{"side", side_name(side)},
                         {"equipartition_whole", to_json(c.check.equipartition_whole[side])},
                         {"equipartition_hole", to_json(c.check.equipartition_hole[side])},
                         {"species", species}});
    }
    return sides;
}

json report(const AssumptionArgs& a, const Checked& c) {
    json states = json::array();
    for (const StateTemperature& s : c.check.states)
        states.push_back({{"n_small", s.low[0]},
                          {"n_large", s.low[1]},
                          {"samples", s.samples},
                          {"mean_population", s.mean_population},
                          {"model", s.model},
                          {"mixture", to_json(s.mixture)},
                          {"whole", {to_json(s.whole[0]), to_json(s.whole[1])}},
                          {"hole", {to_json(s.hole[0]), to_json(s.hole[1])}}});
    json outflow = json::array();
    for (const OutflowRow& row : c.outflow)
        outflow.push_back({{"model", row.name},
                           {"scale", row.scale.common},
                           {"deviance_per_dof", row.scale.deviance_per_dof},
                           {"bins", row.scale.bins}});
    return {
        {"run", a.run},
        {"vb", vb_or_null(c.header->scene.system.drive)},
        {"from", c.from},
        {"to", c.to},
        {"samples", c.pools.samples},
        {"batches", a.batches},
        {"batch_time", c.pools.batch_time},
        {"hole_band", {c.check.hole.from, c.check.hole.to}},
        {"compartments", compartments(c)},
        {"states", states},
        {"temperature_law", {{"scale", c.fitted_law.scale}, {"exponent", c.fitted_law.exponent}}},
        {"outflow", outflow}};
}

#ifdef GRANCLOCK_WITH_RENDER
// The barometric profile exp(-m g (z - z0) / T) through the measured density at the
// fit's lowest height z0, T the kinetic temperature, down to the thinnest density measured.
LogLogSeries barometric_line(const HeightProfile& p, const Barometric& b, double mass,
                             double gravity, const std::string& label) {
    LogLogSeries line{label, {}, true, -1};
    const double t = b.kinetic_temperature.value;
    double start = 0, thinnest = INFINITY;
    for (const double n : p.density)
        if (n > 0) thinnest = std::min(thinnest, n);
    for (std::size_t k = 0; k < p.height.size(); ++k) {
        if (p.height[k] < b.fitted.from || !(p.density[k] > 0)) continue;
        if (start == 0) start = p.density[k];
        const double n = start * std::exp(-mass * gravity * (p.height[k] - b.fitted.from) / t);
        if (n < thinnest) break;
        line.points.push_back({p.height[k], n});
    }
    return line;
}

// Density against height, both compartments and species, beside the barometric profile
// each species would have in the left one at its kinetic temperature.
void save_plot(const AssumptionArgs& a, const Checked& c) {
    const System& system = c.header->scene.system;
    LogLogPlot plot;
    plot.linear_x = true;
    plot.legend_below = true;
    plot.x_label = "height <i>z</i> / <i>r</i><sub>1</sub>";
    plot.y_label = "centres per sample and unit height";
    int mark = 0;
    for (std::size_t i = 0; i < 2; ++i) {
        const std::string species = species_name(i);
        for (std::size_t side = 0; side < 2; ++side) {
            const HeightProfile p = height_profile(c.pools, system, side, i);
            LogLogSeries measured{species + ", " + side_name(side), {}, false, mark++};
            for (std::size_t k = 0; k < p.height.size(); ++k)
                measured.points.push_back({p.height[k], p.density[k]});
            plot.series.push_back(std::move(measured));
            if (side == kLeftSide)
                plot.series.push_back(barometric_line(p, c.check.barometric[side][i],
                                                      system.species[i].mass, system.gravity,
                                                      "barometric, " + species));
        }
    }
    char times[64];
    std::snprintf(times, sizeof times, ", t in [%.0f, %.0f]", c.from, c.to);
    plot.title = describe_drive(system.drive, "%.3g", TextStyle::Markup) + times;
    save_loglog_plot(a.plot, plot);
    std::fprintf(stderr, "granclock: wrote %s\n", a.plot.c_str());
}
#endif

} // namespace

void register_assumptions(CLI::App& app, Command& chosen) {
    auto a = std::make_shared<AssumptionArgs>();
    CLI::App* cmd = app.add_subcommand(
        "assumptions", "The flux model's assumptions (equipartition, barometric heights, "
                       "Maxwellian velocities, its temperature law) measured from a run's height "
                       "profiles, and the outflow with each replaced (docs/flux-assumptions.md)");
    cmd->add_option("run", a->run, "run file (.h5) of a scene with output.profile_interval > 0")
        ->required()
        ->check(one_line());
    cmd->add_option("--transient", a->transient, "share of the run left out at the start")
        ->check(finite_number(0.0, 0.95));
    cmd->add_option("--small-bin", a->small_bin, "state bin width in N_1")
        ->check(CLI::Range(1, 100000));
    cmd->add_option("--large-bin", a->large_bin, "state bin width in N_2")
        ->check(CLI::Range(1, 100000));
    cmd->add_option("--batches", a->batches, "batches of time for the errors")
        ->check(CLI::Range(2, 1000));
    cmd->add_option("--min-samples", a->min_samples,
                    "states seen in fewer compartment-samples are left out of the table and fits")
        ->check(finite_number(0));
    cmd->add_option("--min-time", a->min_exposure,
                    "state bins with less compartment-time are left out of the outflow fits")
        ->check(finite_number(0));
    cmd->add_flag("--json", a->json, "print one JSON object");
#ifdef GRANCLOCK_WITH_RENDER
    cmd->add_option("--plot", a->plot, "density against height, semi-log (.pdf, .svg, .png)")
        ->check(one_line());
#endif
    cmd->callback([&chosen, a] {
        chosen = [a] {
            require_separate_outputs({{"run file", a->run}}, {{"--plot", a->plot}});
            const RunReader run(a->run);
            const Checked c = check(*a, run);
            if (a->json)
                std::printf("%s\n", report(*a, c).dump(2).c_str());
            else
                print_text(*a, c);
#ifdef GRANCLOCK_WITH_RENDER
            if (!a->plot.empty()) save_plot(*a, c);
#endif
            return 0;
        };
    });
}

} // namespace granclock::cli
