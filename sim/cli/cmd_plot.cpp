// granclock plot: the paper's figures as PDF, SVG or PNG files (docs/plots.md).
//   plot RUN.h5 --counts F [--orbit F]                 Fig. 2 and Fig. 4(b) of a run
//   plot --model SCENE --flow F [--counts F] [--orbit F]  Fig. 3 and Fig. 2(b) of the model
#include "commands.hpp"
#include "model_scene.hpp"
#include "option_checks.hpp"
#include "phase_figure.hpp"
#include "size_option.hpp"
#include "text_format.hpp"

#include "granclock/errors.hpp"
#include "granclock/flux_io.hpp"
#include "granclock/input_file.hpp"
#include "granclock/plot.hpp"
#include "granclock/runfile.hpp"
#include "granclock/scene.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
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

// The figure's size: --size, or the figure's own default.
FigureSize size_or(const PlotArgs& a, FigureSize fallback) {
    if (a.size.empty()) return fallback;
    const auto [w, h] = parse_size(a.size);
    return {static_cast<double>(w), static_cast<double>(h)};
}

// ---- Conversions from the simulator's and the model's data to the plots' ---------------

CountSeries series_of(const std::vector<Counts>& counts) {
    CountSeries series;
    for (const Counts& c : counts)
        series.append_counts(c.time, c.left, c.right);
    return series;
}

// The model's state is (n_1l, n_2l); the right fractions are their complements.
CountSeries series_of(const flux::Trajectory& trajectory) {
    CountSeries series;
    for (std::size_t k = 0; k < trajectory.time.size(); ++k) {
        const auto [n1l, n2l] = trajectory.n[k];
        series.append_fractions(trajectory.time[k], {n1l, 1 - n1l, n2l, 1 - n2l});
    }
    return series;
}

Point right_fractions(const flux::State& left) {
    return {1 - left[0], 1 - left[1]};
}

// The model samples a nullcline as scattered points (roots along rows and columns of a
// grid); the plot draws lines. Points are chained to their nearest neighbour, and a new
// line starts where the nearest one is farther than `max_gap` (a separate branch).
std::vector<Polyline> chain_points(const std::vector<flux::State>& points, double max_gap) {
    std::vector<bool> used(points.size(), false);
    const auto nearest = [&](const Point& from) {
        std::size_t best = points.size();
        double best_distance = max_gap;
        for (std::size_t k = 0; k < points.size(); ++k) {
            const double d = std::hypot(points[k][0] - from.x, points[k][1] - from.y);
            if (!used[k] && d <= best_distance) best = k, best_distance = d;
        }
        return best;
    };
    std::vector<Polyline> lines;
    for (std::size_t seed = 0; seed < points.size(); ++seed) {
        if (used[seed]) continue;
        used[seed] = true;
        Polyline line{{points[seed][0], points[seed][1]}};
        for (int end = 0; end < 2; ++end) { // grow one way, then the other
            for (std::size_t k = nearest(line.back()); k < points.size();
                 k = nearest(line.back())) {
                used[k] = true;
                line.push_back({points[k][0], points[k][1]});
            }
            std::reverse(line.begin(), line.end());
        }
        if (line.size() > 1) lines.push_back(std::move(line));
    }
    return lines;
}

// The fixed points as the paper labels them: O the symmetric one, A, B, ... the others.
std::vector<PlotFixedPoint> labelled(const std::vector<flux::FixedPoint>& fixed_points) {
    std::vector<PlotFixedPoint> out;
    char next = 'A';
    for (const flux::FixedPoint& fp : fixed_points)
        out.push_back({right_fractions(fp.n), fp.symmetric() ? "O" : std::string(1, next++),
                       flux::is_stable(fp.stability)});
    return out;
}

FlowPlot flow_plot_of(const flux::FlowDiagram& f, int nullcline_samples) {
    FlowPlot d;
    for (std::size_t j = 0; j < f.axis.size(); ++j)
        for (std::size_t i = 0; i < f.axis.size(); ++i) // dn_1r/dt = -dn_1l/dt
            d.field.push_back({{f.axis[i], f.axis[j]}, {-f.dn1l_dt[j][i], f.dn2r_dt[j][i]}});
    // Neighbouring roots lie about one sampling step apart; branches much farther.
    const double gap = 4.0 / (nullcline_samples - 1);
    d.small_nullcline = chain_points(f.small_nullcline, gap);
    d.large_nullcline = chain_points(f.large_nullcline, gap);
    for (const flux::Trajectory& t : f.trajectories) {
        Polyline line;
        for (const flux::State& n : t.n)
            line.push_back(right_fractions(n));
        d.trajectories.push_back(std::move(line));
    }
    d.fixed_points = labelled(f.fixed_points);
    return d;
}

// ---- The command ----------------------------------------------------------------------

// Samples inside [--from, --to]; the count plot's time axis spans the same window.
struct Window {
    double from = -std::numeric_limits<double>::infinity();
    double to = std::numeric_limits<double>::infinity();

    explicit Window(const PlotArgs& a) {
        if (a.from) from = *a.from;
        if (a.to) to = *a.to;
        if (!(to > from)) throw InputError("plot: --to must be later than --from");
    }
    CountSeries cut(const CountSeries& all) const {
        CountSeries out;
        for (std::size_t k = 0; k < all.size(); ++k)
            if (all.time[k] >= from && all.time[k] <= to)
                out.append_fractions(all.time[k],
                                     {all.n[0][k], all.n[1][k], all.n[2][k], all.n[3][k]});
        if (out.size() < 2)
            throw InputError("plot: fewer than two samples between --from and --to");
        return out;
    }
    CountPlotOptions count_options(const std::string& title) const {
        CountPlotOptions o;
        if (std::isfinite(from)) o.t_min = from;
        if (std::isfinite(to)) o.t_max = to;
        if (o.t_max <= o.t_min) o.t_min = o.t_max = 0; // one side open: span the data
        o.title = title;
        return o;
    }
};

// `smoothing_share`: the orbit's default moving average, a share of the shown span.
void write_series_plots(const PlotArgs& a, const CountSeries& all, const std::string& own_title,
                        double smoothing_share) {
    const std::string title = a.title.value_or(own_title);
    const Window window(a);
    const CountSeries series = window.cut(all);
    if (!a.counts.empty()) {
        save_count_plot(a.counts, series, window.count_options(title), size_or(a, {}));
        std::printf("wrote %s (%zu samples)\n", a.counts.c_str(), series.size());
    }
    if (!a.orbit.empty()) {
        OrbitPlotOptions o;
        o.title = title;
        o.mark_last_point = false; // a file has no "now"
        o.smoothing =
            a.smooth.value_or((series.time.back() - series.time.front()) * smoothing_share);
        save_orbit(a.orbit, series, o, size_or(a, {252, 252}));
        std::printf("wrote %s\n", a.orbit.c_str());
    }
}

std::string drive_title(double vb) {
    char text[64];
    std::snprintf(text, sizeof text, "<i>V</i><sub>b</sub> = %.3g", vb);
    return text;
}

// The model's time series (Fig. 2(b)) from the scene's [initial] fractions.
CountSeries model_series(const ModelScene& loaded) {
    const flux::FluxModel model(loaded.parameters);
    const auto run = flux::find_attractor(model, flux::initial_state(loaded.scene.initial),
                                          loaded.settings.attractor);
    return series_of(run.trajectory);
}

// The paper's Fig. 2 on one page: the run's counts above, below the flux model of the
// run's own scene at its V_b.
void write_counts_with_model(const PlotArgs& a, const RunReader& run, const CountSeries& all) {
    SceneReader reader(run.header().scene_text, a.run_file + " (scene)", {});
    const ModelScene loaded = read_model_scene(reader, {}, {});
    const Window window(a);
    const std::string title = a.title.value_or(drive_title(run.header().scene.system.drive.vb));
    char model_title[96];
    std::snprintf(model_title, sizeof model_title, "flux model, <i>D</i> = %.4g",
                  loaded.parameters.D);
    CountPlotOptions below;
    below.title = model_title;
    const CountSeries series = window.cut(all);
    save_count_plots(a.counts,
                     {{series, window.count_options(title)}, {model_series(loaded), below}},
                     size_or(a, {360, 432}));
    std::printf("wrote %s (%zu samples and the flux model)\n", a.counts.c_str(), series.size());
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
    const CountSeries series = series_of(counts);
    PlotArgs rest = a; // what is left once --with-model has drawn the counts
    if (a.with_model) {
        write_counts_with_model(a, run, series);
        rest.counts.clear();
    }
    // Integer counts: the raw orbit is a staircase, a moving average over a fiftieth
    // of the span makes it a curve.
    if (!rest.counts.empty() || !rest.orbit.empty())
        write_series_plots(rest, series, drive_title(run.header().scene.system.drive.vb), 1.0 / 50);
    return 0;
}

int plot_model(const PlotArgs& a) {
    if (a.with_model) throw InputError("plot: --with-model goes with a RUN file, not --model");
    const ModelScene loaded = load_model_scene(a.model_scene, a.sets, a.D, a.vb);
    const auto& [scene, settings, parameters] = loaded;
    const flux::FluxModel model(parameters);
    char title[96];
    std::snprintf(title, sizeof title, "flux model, <i>D</i> = %.4g", model.parameters().D);
    if (!a.flow.empty()) {
        FlowPlot diagram =
            flow_plot_of(flux::flow_diagram(model, settings), settings.nullcline_samples);
        diagram.title = a.title.value_or(title);
        save_flow_plot(a.flow, diagram, size_or(a, {252, 252}));
        std::printf(
            "wrote %s (%s)\n", a.flow.c_str(),
            count_of(static_cast<long long>(diagram.fixed_points.size()), "fixed point").c_str());
    }
    if (!a.counts.empty() || !a.orbit.empty())
        write_series_plots(a, model_series(loaded), title, 0.0); // already smooth
    return 0;
}

// Fig. 5 from a sweep's results file, with the model of its base scene (or --model's).
int plot_phase_diagram(const PlotArgs& a) {
    if (a.run_file.empty())
        throw InputError("plot: --phase-diagram draws a sweep; give its results.h5");
    if (!a.counts.empty() || !a.orbit.empty() || !a.flow.empty() || !a.sets.empty() || a.D || a.vb)
        throw InputError("plot: --phase-diagram goes with a results file only (and --model)");
    save_sweep_figure(a.phase_diagram, a.run_file, a.model_scene, size_or(a, {0, 0}));
    std::printf("wrote %s\n", a.phase_diagram.c_str());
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
