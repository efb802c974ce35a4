// granclock plot: the paper's figures as PDF, SVG or PNG files (docs/plots.md).
//   plot RUN.h5 --counts F [--orbit F]                 Fig. 2 and Fig. 4(b) of a run
//   plot --model SCENE --flow F [--counts F] [--orbit F]  Fig. 3 and Fig. 2(b) of the model
// The figures are granclock_figures'; this file parses the flags, reads the run or the
// scenes, and says what was written.
#include "commands.hpp"
#include "option_checks.hpp"
#include "size_option.hpp"

#include "granclock/drives.hpp"
#include "granclock/errors.hpp"
#include "granclock/figures.hpp"
#include "granclock/input_file.hpp"
#include "granclock/runfile.hpp"
#include "granclock/sweep_figures.hpp"

#include <cstdio>
#include <memory>
#include <optional>

namespace granclock::cli {
namespace {

struct PlotArgs {
    std::string run_file;
    std::string model_scene;
    std::vector<std::string> sets;
    std::optional<double> D, vb;
    std::string counts, orbit, flow, phase_diagram; // output files
    std::optional<double> from, to;
    std::optional<double> smooth;     // --smooth T: the orbit's moving average
    bool with_model = false;          // --with-model: the run's flux model below its counts
    std::string size;                 // --size WxH in points; empty: each figure's own
    std::optional<std::string> title; // --title: replaces the figure's own
};

// --size, or each figure's own.
std::optional<FigureSize> size_of(const PlotArgs& a) {
    if (a.size.empty()) return std::nullopt;
    const auto [w, h] = parse_size(a.size);
    return FigureSize{static_cast<double>(w), static_cast<double>(h)};
}

SeriesFigures series_request(const PlotArgs& a) {
    return {a.counts, a.orbit, a.from, a.to, a.smooth, size_of(a), a.title};
}

void report(const std::vector<WrittenFigure>& written) {
    for (const WrittenFigure& figure : written)
        if (figure.holds.empty())
            std::printf("wrote %s\n", figure.path.c_str());
        else
            std::printf("wrote %s (%s)\n", figure.path.c_str(), figure.holds.c_str());
}

// `smoothing_share`: the orbit's default moving average, a share of the shown span.
void write_series_plots(const PlotArgs& a, const CountSeries& all, const std::string& own_title,
                        double smoothing_share) {
    report(save_series_figures(series_request(a), all, own_title, smoothing_share));
}

std::string drive_title(const Drive& drive) {
    return describe_drive(drive, "%.3g", TextStyle::Markup);
}

// The paper's Fig. 2 on one page: the run's counts above, below the flux model of the
// run's own scene at its V_b.
void write_counts_with_model(const PlotArgs& a, const RunReader& run, const CountSeries& all) {
    SceneReader reader(run.header().scene_text, a.run_file + " (scene)", {});
    const flux::ModelScene loaded = flux::read_model_scene(reader, {}, {});
    report({save_counts_with_model(series_request(a), all,
                                   drive_title(run.header().scene.system.drive), loaded)});
}

int plot_run(const PlotArgs& a) {
    if (!a.flow.empty())
        throw InputError("plot: --flow draws the flux model; use it with --model SCENE");
    const RunReader run(a.run_file);
    const auto counts = run.counts();
    if (counts.size() < 2)
        throw InputError(a.run_file + ": the run has fewer than two count samples "
                                      "(set output.count_interval)");
    if (a.with_model && a.counts.empty())
        throw InputError("plot: --with-model draws below the count plot; give --counts FILE");
    const CountSeries series = count_series(counts);
    PlotArgs rest = a; // what is left once --with-model has drawn the counts
    if (a.with_model) {
        write_counts_with_model(a, run, series);
        rest.counts.clear();
    }
    // Integer counts: the raw orbit is a staircase, a moving average over a fiftieth
    // of the span makes it a curve.
    write_series_plots(rest, series, drive_title(run.header().scene.system.drive), 1.0 / 50);
    return 0;
}

int plot_model(const PlotArgs& a) {
    if (a.with_model) throw InputError("plot: --with-model goes with a RUN file, not --model");
    const flux::ModelScene loaded = flux::load_model_scene(a.model_scene, a.sets, a.D, a.vb);
    report(save_model_figures(loaded, a.flow, series_request(a)));
    return 0;
}

// Fig. 5 from a sweep's results file, with the model of its base scene (or --model's).
int plot_phase_diagram(const PlotArgs& a) {
    if (a.run_file.empty())
        throw InputError("plot: --phase-diagram draws a sweep; give its results.h5");
    if (!a.counts.empty() || !a.orbit.empty() || !a.flow.empty() || !a.sets.empty() || a.D || a.vb)
        throw InputError("plot: --phase-diagram goes with a results file only (and --model)");
    const ModelReader read_model = [](const std::string& scene) {
        return flux::load_model_scene(scene, {}, {}, {});
    };
    report({save_sweep_figure(a.phase_diagram, a.run_file, a.model_scene, size_of(a), read_model)});
    return 0;
}

int plot_command(const PlotArgs& a) {
    require_separate_outputs(
        {{"run or results file", a.run_file}, {"--model scene", a.model_scene}},
        {{"--counts", a.counts},
         {"--orbit", a.orbit},
         {"--flow", a.flow},
         {"--phase-diagram", a.phase_diagram}});
    if (!a.phase_diagram.empty()) return plot_phase_diagram(a);
    if (a.run_file.empty() == a.model_scene.empty())
        throw InputError("plot: give a RUN file or --model SCENE (one of them)");
    if (a.counts.empty() && a.orbit.empty() && a.flow.empty())
        throw InputError("plot: nothing to draw; give --counts, --orbit or --flow FILE");
    if (!a.model_scene.empty()) return plot_model(a);
    if (!a.sets.empty() || a.D || a.vb)
        throw InputError("plot: --set, --D and --vb change the model; use them with --model");
    return plot_run(a);
}

} // namespace

void register_plot(CLI::App& app, Command& chosen) {
    auto args = std::make_shared<PlotArgs>();
    CLI::App* plot = app.add_subcommand(
        "plot", "the paper's figures as PDF, SVG or PNG (by extension): count series (Fig. 2), "
                "orbit (Fig. 4b) of a run or of the flux model, flow diagram (Fig. 3)");
    plot->add_option("run", args->run_file, "run file (.h5) with counts, or a sweep's results.h5");
    plot->add_option("--model", args->model_scene,
                     "draw the flux model of this scene (TOML) instead of a run");
    plot->add_option("--set", args->sets, "model: override a scene key, e.g. drive.vb=0.8")
        ->type_name("KEY=VALUE")
        ->check(one_line());
    auto* d = plot->add_option("--D", args->D, "model: use this D (v_b follows from it)")
                  ->check(finite_number(0, HUGE_VAL));
    plot->add_option("--vb", args->vb, "model: use this V_b (units of sqrt(4 g r1))")
        ->check(finite_number(0, HUGE_VAL))
        ->excludes(d);
    plot->add_option("--counts", args->counts, "n_{i,sigma}(t) plot (Fig. 2)");
    plot->add_option("--orbit", args->orbit, "the orbit in the n_1r-n_2r plane (Fig. 4b)");
    plot->add_option("--smooth", args->smooth,
                     "orbit: moving average over this many time units (0: the raw samples; "
                     "default: the span / 50 for a run, 0 for the model)")
        ->check(finite_number(0, HUGE_VAL));
    plot->add_flag("--with-model", args->with_model,
                   "counts of a run: the flux model of its scene and V_b below (Fig. 2)");
    plot->add_option("--flow", args->flow, "model: flow diagram (Fig. 3)");
    plot->add_option("--phase-diagram", args->phase_diagram,
                     "sweep results (results.h5): states over phi2 and V_b beside the flux "
                     "model's over phi2 and D, and the periods (Fig. 5)");
    plot->add_option("--from", args->from, "first time shown (counts, orbit)")
        ->check(finite_number());
    plot->add_option("--to", args->to, "last time shown (counts, orbit)")->check(finite_number());
    plot->add_option("--size", args->size,
                     "figure size WIDTHxHEIGHT in points (1/72 inch; PNG at 300 dpi); default: "
                     "360x252 counts, 252x252 orbit and flow, 612x540 phase diagram");
    plot->add_option("--title", args->title,
                     "title above the plot (Pango markup), instead of "
                     "its own");
    plot->callback([&chosen, args] { chosen = [args] { return plot_command(*args); }; });
}

} // namespace granclock::cli
