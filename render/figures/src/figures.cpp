#include "granclock/figures.hpp"

#include "granclock/errors.hpp"
#include "granclock/text_format.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace granclock {
namespace {

Point right_fractions(const flux::State& left) {
    return {1 - left[0], 1 - left[1]};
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

// Samples inside [from, to]; the count plot's time axis spans the same window.
struct Window {
    double from = -std::numeric_limits<double>::infinity();
    double to = std::numeric_limits<double>::infinity();

    explicit Window(const SeriesFigures& request) {
        if (request.from) from = *request.from;
        if (request.to) to = *request.to;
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

std::string model_title(const flux::Parameters& parameters) {
    char title[96];
    std::snprintf(title, sizeof title, "flux model, <i>D</i> = %.4g", parameters.D);
    return title;
}

// The model's time series (Fig. 2(b)) from the scene's [initial] fractions.
CountSeries model_series(const flux::ModelScene& model) {
    const flux::FluxModel flux_model(model.parameters);
    const auto run = flux::find_attractor(flux_model, flux::initial_state(model.scene.initial),
                                          model.settings.attractor);
    return count_series(run.trajectory);
}

} // namespace

CountSeries count_series(const std::vector<Counts>& counts) {
    CountSeries series;
    for (const Counts& c : counts)
        series.append_counts(c.time, c.left, c.right);
    return series;
}

CountSeries count_series(const flux::Trajectory& trajectory) {
    CountSeries series;
    for (std::size_t k = 0; k < trajectory.time.size(); ++k) {
        const auto [n1l, n2l] = trajectory.n[k];
        series.append_fractions(trajectory.time[k], {n1l, 1 - n1l, n2l, 1 - n2l});
    }
    return series;
}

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

std::vector<WrittenFigure> save_series_figures(const SeriesFigures& request, const CountSeries& all,
                                               const std::string& own_title,
                                               double smoothing_share) {
    if (request.counts.empty() && request.orbit.empty()) return {};
    const std::string title = request.title.value_or(own_title);
    const Window window(request);
    const CountSeries series = window.cut(all);
    std::vector<WrittenFigure> written;
    if (!request.counts.empty()) {
        save_count_plot(request.counts, series, window.count_options(title),
                        request.size.value_or(FigureSize{}));
        written.push_back({request.counts, count_of(series.size(), "sample")});
    }
    if (!request.orbit.empty()) {
        OrbitPlotOptions o;
        o.title = title;
        o.mark_last_point = false; // a file has no "now"
        o.smoothing =
            request.smooth.value_or((series.time.back() - series.time.front()) * smoothing_share);
        save_orbit(request.orbit, series, o, request.size.value_or(kSquareFigure));
        written.push_back({request.orbit, ""});
    }
    return written;
}

WrittenFigure save_counts_with_model(const SeriesFigures& request, const CountSeries& run,
                                     const std::string& own_title, const flux::ModelScene& model) {
    const Window window(request);
    CountPlotOptions below;
    below.title = model_title(model.parameters);
    const CountSeries series = window.cut(run);
    save_count_plots(request.counts,
                     {{series, window.count_options(request.title.value_or(own_title))},
                      {model_series(model), below}},
                     request.size.value_or(kStackedCountsFigure));
    return {request.counts, count_of(series.size(), "sample") + " and the flux model"};
}

std::vector<WrittenFigure> save_model_figures(const flux::ModelScene& model,
                                              const std::string& flow,
                                              const SeriesFigures& request) {
    const std::string title = model_title(model.parameters);
    std::vector<WrittenFigure> written;
    if (!flow.empty()) {
        const flux::FluxModel flux_model(model.parameters);
        FlowPlot diagram = flow_plot_of(flux::flow_diagram(flux_model, model.settings),
                                        model.settings.nullcline_samples);
        diagram.title = request.title.value_or(title);
        save_flow_plot(flow, diagram, request.size.value_or(kSquareFigure));
        written.push_back({flow, count_of(diagram.fixed_points.size(), "fixed point")});
    }
    for (WrittenFigure& figure : save_series_figures(request, model_series(model), title, 0.0))
        written.push_back(std::move(figure)); // the model's series is smooth already
    return written;
}

} // namespace granclock
