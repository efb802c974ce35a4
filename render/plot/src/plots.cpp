#include "drawing.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace granclock::plot {
namespace {

struct LineStyle {
    double gray;
    bool dashed;
};
// Fig. 2: dark solid n_{1l}, gray solid n_{1r}, dark dashed n_{2l}, gray dashed n_{2r}.
constexpr std::array<LineStyle, kPopulationCount> kPopulationStyle{
    {{0.1, false}, {0.6, false}, {0.1, true}, {0.6, true}}};
const std::array<std::string, kPopulationCount> kPopulationLabel{
    "<i>n</i><sub>1l</sub>", "<i>n</i><sub>1r</sub>", "<i>n</i><sub>2l</sub>",
    "<i>n</i><sub>2r</sub>"};

void apply_line_style(cairo_t* cr, const Style& style, const LineStyle& line) {
    set_gray(cr, line.gray);
    cairo_set_line_width(cr, style.line_width * 1.5);
    const double dashes[] = {style.line_width * 6, style.line_width * 3.5};
    cairo_set_dash(cr, dashes, line.dashed ? 2 : 0, 0);
}

// Adds one population's curve over [first, last) to the path. Where several samples
// share a device column only their first, lowest, highest and last values are kept:
// the same picture for a fraction of the path.
void add_curve(cairo_t* cr, const DataToDevice& map, const std::vector<double>& t,
               const std::vector<double>& n, std::size_t first, std::size_t last) {
    bool started = false;
    auto line_to = [&](double time, double value) {
        const Point p = map(time, value);
        if (started) {
            cairo_line_to(cr, p.x, p.y);
        } else {
            cairo_move_to(cr, p.x, p.y);
            started = true;
        }
    };
    std::size_t i = first;
    while (i < last) {
        const double column = std::floor(map(t[i], 0).x);
        std::size_t j = i, low = i, high = i;
        while (j + 1 < last && std::floor(map(t[j + 1], 0).x) == column) {
            ++j;
            if (n[j] < n[low]) low = j;
            if (n[j] > n[high]) high = j;
        }
        line_to(t[i], n[i]);
        if (j > i) {
            const auto [a, b] = std::minmax(low, high);
            line_to(t[a], n[a]);
            line_to(t[b], n[b]);
            line_to(t[j], n[j]);
        }
        i = j + 1;
    }
}

void draw_legend_row(cairo_t* cr, TextPainter& text, const Style& style, const Rect& area) {
    const double sample = style.font_size * 2.2;
    const double gap = style.font_size * 0.5;
    const double spacing = style.font_size * 1.4;
    double total = 0;
    for (const auto& label : kPopulationLabel)
        total += sample + gap + text.size(label).x;
    total += spacing * (kPopulationCount - 1);
    double x = area.x + area.width - total;
    const double y = area.y - text.size("0").y * 0.75;
    for (int k = 0; k < kPopulationCount; ++k) {
        cairo_save(cr);
        apply_line_style(cr, style, kPopulationStyle[k]);
        cairo_move_to(cr, x, y);
        cairo_line_to(cr, x + sample, y);
        cairo_stroke(cr);
        cairo_restore(cr);
        set_gray(cr, 0);
        text.draw(kPopulationLabel[k], x + sample + gap, y, Anchor::MiddleLeft);
        x += sample + gap + text.size(kPopulationLabel[k]).x + spacing;
    }
}

std::pair<double, double> time_range(const CountSeries& series, const CountPlotOptions& options) {
    if (options.t_max > options.t_min) return {options.t_min, options.t_max};
    if (series.size() < 2 || series.time.back() <= series.time.front()) {
        const double t0 = series.empty() ? 0 : series.time.front();
        return {t0, t0 + 1};
    }
    return {series.time.front(), series.time.back()};
}

void draw_arrow(cairo_t* cr, Point from, Point to, double head) {
    const double angle = std::atan2(to.y - from.y, to.x - from.x);
    cairo_move_to(cr, from.x, from.y);
    cairo_line_to(cr, to.x, to.y);
    cairo_stroke(cr);
    cairo_move_to(cr, to.x, to.y);
    cairo_line_to(cr, to.x - head * std::cos(angle - 0.45), to.y - head * std::sin(angle - 0.45));
    cairo_line_to(cr, to.x - head * std::cos(angle + 0.45), to.y - head * std::sin(angle + 0.45));
    cairo_close_path(cr);
    cairo_fill(cr);
}

AxesSpec fraction_plane(const std::string& title) {
    AxesSpec spec;
    spec.x_label = "<i>n</i><sub>1r</sub>";
    spec.y_label = "<i>n</i><sub>2r</sub>";
    spec.title = title;
    spec.square = true;
    return spec;
}

} // namespace

DataToDevice draw_count_plot(cairo_t* cr, TextPainter& text, const Style& style, Rect outer,
                             const CountSeries& series, const CountPlotOptions& options) {
    AxesSpec spec;
    std::tie(spec.x_min, spec.x_max) = time_range(series, options);
    spec.y_min = 0;
    spec.y_max = 1;
    spec.x_label = "<i>t</i> / (<i>r</i><sub>1</sub>/<i>g</i>)<sup>1/2</sup>";
    spec.y_label = "<i>n</i><sub><i>i</i>σ</sub>";
    spec.title = options.title;
    spec.top_reserve = options.show_legend ? text.size("0").y * 1.2 : 0;
    const DataToDevice map = draw_axes(cr, text, style, outer, spec);

    // Samples inside the window, plus one on each side so curves reach the frame.
    const auto& t = series.time;
    std::size_t first = std::lower_bound(t.begin(), t.end(), spec.x_min) - t.begin();
    std::size_t last = std::upper_bound(t.begin(), t.end(), spec.x_max) - t.begin();
    first = first > 0 ? first - 1 : 0;
    last = std::min(t.size(), last + 1);

    cairo_save(cr);
    clip_to(cr, map.area);
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    for (int k = 0; k < kPopulationCount; ++k) {
        apply_line_style(cr, style, kPopulationStyle[k]);
        add_curve(cr, map, t, series.n[k], first, last);
        cairo_stroke(cr);
    }
    if (options.show_cursor) {
        const double x = map(options.cursor_time, 0).x;
        cairo_set_dash(cr, nullptr, 0, 0);
        cairo_set_source_rgb(cr, 0.8, 0.15, 0.1);
        cairo_set_line_width(cr, style.line_width);
        cairo_move_to(cr, x, map.area.y);
        cairo_line_to(cr, x, map.area.y + map.area.height);
        cairo_stroke(cr);
    }
    cairo_restore(cr);
    if (options.show_legend) draw_legend_row(cr, text, style, map.area);
    return map;
}

namespace {

// What the orbit's line and dot are, above the axes: "line: moving average over 600
// (r1/g)^1/2; dot: the last state"; empty when the line is the raw orbit and has no dot.
std::string orbit_caption(const OrbitPlotOptions& options) {
    std::string caption;
    if (options.smoothing > 0) {
        char text[128];
        std::snprintf(
            text, sizeof text,
            "line: moving average over %.3g (<i>r</i><sub>1</sub>/<i>g</i>)<sup>1/2</sup>",
            options.smoothing);
        caption = text;
    }
    if (options.mark_last_point) caption += caption.empty() ? "dot: now" : "; dot: the last state";
    return caption;
}

} // namespace

DataToDevice draw_orbit(cairo_t* cr, TextPainter& text, const Style& style, Rect outer,
                        const CountSeries& raw, const OrbitPlotOptions& options) {
    AxesSpec spec = fraction_plane(options.title);
    const std::string caption = orbit_caption(options);
    if (!caption.empty()) spec.top_reserve = text.size("0").y * 1.2;
    const DataToDevice map = draw_axes(cr, text, style, outer, spec);
    if (!caption.empty()) {
        set_gray(cr, 0);
        text.draw(caption, map.area.x, map.area.y - 0.75 * text.size("0").y, Anchor::MiddleLeft);
    }
    const bool smoothed = options.smoothing > 0;
    const CountSeries series = smoothed ? moving_average(raw, options.smoothing) : raw;
    cairo_save(cr);
    clip_to(cr, map.area);
    set_gray(cr, 0.1);
    cairo_set_line_width(cr, style.line_width);
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    Polyline orbit(series.size());
    for (std::size_t i = 0; i < series.size(); ++i)
        orbit[i] = {series.n[kN1Right][i], series.n[kN2Right][i]};
    stroke_polyline(cr, map, orbit);
    if (options.mark_last_point && !orbit.empty()) {
        const Point p = map(orbit.back().x, orbit.back().y);
        cairo_set_source_rgb(cr, 0.8, 0.15, 0.1);
        cairo_arc(cr, p.x, p.y, style.font_size * 0.35, 0, 2 * M_PI);
        cairo_fill(cr);
    }
    cairo_restore(cr);
    return map;
}

namespace {

// The small spheres' nullcline dashed, the large ones' dash-dotted (Fig. 3).
void set_nullcline_style(cairo_t* cr, const Style& style, int species) {
    const double w = style.line_width;
    const double dashed[] = {6 * w, 3.5 * w};
    const double dash_dot[] = {6 * w, 2.5 * w, 1.2 * w, 2.5 * w};
    cairo_set_line_width(cr, style.line_width * 1.5);
    if (species == 0)
        cairo_set_dash(cr, dashed, 2, 0);
    else
        cairo_set_dash(cr, dash_dot, 4, 0);
}

// A fixed point: a filled disc when stable, an open one when not.
void mark_fixed_point(cairo_t* cr, const Style& style, Point p, bool stable) {
    cairo_new_path(cr);
    cairo_arc(cr, p.x, p.y, style.font_size * 0.35, 0, 2 * M_PI);
    set_gray(cr, stable ? 0 : 1);
    cairo_fill_preserve(cr);
    set_gray(cr, 0);
    cairo_set_line_width(cr, style.line_width);
    cairo_stroke(cr);
}

// What the line styles and markers mean, in two rows above the plane's right corner.
void draw_flow_legend(cairo_t* cr, TextPainter& text, const Style& style, const Rect& area) {
    const std::string labels[] = {"d<i>n</i><sub>1r</sub>/d<i>t</i> = 0",
                                  "d<i>n</i><sub>2r</sub>/d<i>t</i> = 0", "stable", "unstable"};
    const double sample = style.font_size * 2.2, gap = style.font_size * 0.5;
    const double spacing = style.font_size * 1.4, row = text.size("0").y;
    for (int line = 0; line < 2; ++line) {
        const int first = 2 * line;
        double x = area.x + area.width - 2 * (sample + gap) - spacing - text.size(labels[first]).x -
                   text.size(labels[first + 1]).x;
        const double y = area.y - row * (2.1 - 1.05 * line) + 0.25 * row;
        for (int k = first; k < first + 2; ++k) {
            if (k < 2) {
                cairo_save(cr);
                set_nullcline_style(cr, style, k);
                cairo_move_to(cr, x, y);
                cairo_line_to(cr, x + sample, y);
                cairo_stroke(cr);
                cairo_restore(cr);
            } else {
                mark_fixed_point(cr, style, {x + 0.5 * sample, y}, k == 2);
            }
            set_gray(cr, 0);
            text.draw(labels[k], x + sample + gap, y, Anchor::MiddleLeft);
            x += sample + gap + text.size(labels[k]).x + spacing;
        }
    }
}

} // namespace

DataToDevice draw_flow_plot(cairo_t* cr, TextPainter& text, const Style& style, Rect outer,
                            const FlowPlot& diagram) {
    AxesSpec spec = fraction_plane(diagram.title);
    spec.top_reserve = text.size("0").y * 2.2; // the legend's two rows
    const DataToDevice map = draw_axes(cr, text, style, outer, spec);
    cairo_save(cr);
    clip_to(cr, map.area);
    cairo_set_line_width(cr, style.line_width * 0.8);
    set_gray(cr, 0.15);
    // Arrows of one length, a little shorter than the spacing of a square grid.
    const double spacing =
        map.area.width / std::max(1.0, std::sqrt(static_cast<double>(diagram.field.size())));
    const double length = 0.7 * spacing;
    for (const auto& arrow : diagram.field) {
        const Point from = map(arrow.at.x, arrow.at.y);
        // Device y points down: flip the y component of the direction.
        const double dx = arrow.towards.x, dy = -arrow.towards.y;
        const double norm = std::hypot(dx, dy);
        if (norm == 0 || !std::isfinite(norm)) continue;
        draw_arrow(cr, {from.x - 0.5 * length * dx / norm, from.y - 0.5 * length * dy / norm},
                   {from.x + 0.5 * length * dx / norm, from.y + 0.5 * length * dy / norm},
                   length * 0.3);
    }
    cairo_set_line_width(cr, style.line_width * 1.2);
    set_gray(cr, 0.55);
    for (const auto& track : diagram.trajectories)
        stroke_polyline(cr, map, track);
    set_gray(cr, 0);
    for (int species = 0; species < 2; ++species) {
        set_nullcline_style(cr, style, species);
        for (const auto& line : species == 0 ? diagram.small_nullcline : diagram.large_nullcline)
            stroke_polyline(cr, map, line);
    }
    cairo_set_dash(cr, nullptr, 0, 0);
    for (const auto& point : diagram.fixed_points) {
        const Point p = map(point.at.x, point.at.y);
        mark_fixed_point(cr, style, p, point.stable);
        char* label = g_markup_escape_text(point.label.c_str(), -1);
        text.draw(std::string("<b>") + label + "</b>", p.x + style.font_size * 0.5,
                  p.y - style.font_size * 0.5, Anchor::MiddleLeft);
        g_free(label);
    }
    cairo_restore(cr);
    draw_flow_legend(cr, text, style, map.area);
    return map;
}

namespace {

// Small spheres as filled black discs, large ones as open squares.
void mark_rate(cairo_t* cr, const Style& style, Point p, int species) {
    const double size = style.font_size * 0.3;
    cairo_new_path(cr);
    set_gray(cr, 0);
    if (species == 0) {
        cairo_arc(cr, p.x, p.y, size, 0, 2 * M_PI);
        cairo_fill(cr);
        return;
    }
    cairo_set_line_width(cr, style.line_width);
    cairo_rectangle(cr, p.x - size, p.y - size, 2 * size, 2 * size);
    cairo_stroke(cr);
}

// The decades spanned by every rate, one decade of margin rounded out.
std::pair<double, double> log_range(const FluxComparison& comparison) {
    double low = 1e300, high = -1e300;
    for (const auto& rates : comparison.rates)
        for (const Point& p : rates)
            for (const double v : {p.x, p.y}) {
                low = std::min(low, std::log10(v));
                high = std::max(high, std::log10(v));
            }
    if (low > high) return {-1, 0};
    return {std::floor(low - 0.25), std::ceil(high + 0.25)};
}

} // namespace

DataToDevice draw_flux_comparison(cairo_t* cr, TextPainter& text, const Style& style, Rect outer,
                                  const FluxComparison& comparison) {
    AxesSpec spec;
    std::tie(spec.x_min, spec.x_max) = log_range(comparison);
    spec.y_min = spec.x_min;
    spec.y_max = spec.x_max;
    spec.x_label = "log<sub>10</sub> <i>F<sub>i</sub></i> of the flux model";
    spec.y_label = "log<sub>10</sub> <i>F<sub>i</sub></i> measured";
    spec.title = comparison.title;
    spec.square = true;
    const DataToDevice map = draw_axes(cr, text, style, outer, spec);
    cairo_save(cr);
    clip_to(cr, map.area);
    const auto line = [&](double offset) {
        const Point a = map(spec.x_min, spec.x_min + offset),
                    b = map(spec.x_max, spec.x_max + offset);
        cairo_move_to(cr, a.x, a.y);
        cairo_line_to(cr, b.x, b.y);
        cairo_stroke(cr);
    };
    cairo_set_line_width(cr, style.line_width);
    set_gray(cr, 0.5);
    const double dashes[] = {style.line_width * 4, style.line_width * 3};
    cairo_set_dash(cr, dashes, 2, 0);
    line(0);
    cairo_set_dash(cr, nullptr, 0, 0);
    if (comparison.scale > 0) {
        set_gray(cr, 0);
        line(std::log10(comparison.scale));
    }
    for (int species = 0; species < 2; ++species)
        for (const Point& p : comparison.rates[species])
            mark_rate(cr, style, map(std::log10(p.x), std::log10(p.y)), species);
    cairo_restore(cr);
    set_gray(cr, 0);
    const double pad = style.font_size * 0.6;
    const double row = text.size("0").y;
    mark_rate(cr, style, {map.area.x + pad * 1.5, map.area.y + pad + row * 0.5}, 0);
    text.draw("small", map.area.x + pad * 2.5, map.area.y + pad + row * 0.5, Anchor::MiddleLeft);
    mark_rate(cr, style, {map.area.x + pad * 1.5, map.area.y + pad + row * 1.5}, 1);
    text.draw("large", map.area.x + pad * 2.5, map.area.y + pad + row * 1.5, Anchor::MiddleLeft);
    return map;
}

void stroke_polyline(cairo_t* cr, const DataToDevice& map, const Polyline& line) {
    for (std::size_t i = 0; i < line.size(); ++i) {
        const Point p = map(line[i].x, line[i].y);
        if (i == 0)
            cairo_move_to(cr, p.x, p.y);
        else
            cairo_line_to(cr, p.x, p.y);
    }
    cairo_stroke(cr);
}

} // namespace granclock::plot
