#include "granclock/loglog_plot.hpp"

#include "drawing.hpp"

#include <algorithm>
#include <cmath>

namespace granclock {
namespace {

using plot::Style;

void mark(cairo_t* cr, const Style& style, Point p, int kind) {
    if (kind < 0) return;
    const double size = style.font_size * 0.3;
    cairo_new_path(cr);
    switch (kind % 4) {
    case 0:
        cairo_arc(cr, p.x, p.y, size, 0, 2 * M_PI);
        cairo_fill(cr);
        return;
    case 1:
        cairo_rectangle(cr, p.x - size, p.y - size, 2 * size, 2 * size);
        break;
    case 2:
        cairo_move_to(cr, p.x, p.y - 1.2 * size);
        cairo_line_to(cr, p.x + 1.1 * size, p.y + 0.8 * size);
        cairo_line_to(cr, p.x - 1.1 * size, p.y + 0.8 * size);
        cairo_close_path(cr);
        break;
    default:
        cairo_move_to(cr, p.x, p.y - 1.3 * size);
        cairo_line_to(cr, p.x + size, p.y);
        cairo_line_to(cr, p.x, p.y + 1.3 * size);
        cairo_line_to(cr, p.x - size, p.y);
        cairo_close_path(cr);
    }
    cairo_set_line_width(cr, style.line_width);
    cairo_stroke(cr);
}

bool drawable(const LogLogPlot& plot, const Point& p) {
    return (plot.linear_x || p.x > 0) && p.y > 0 && std::isfinite(p.x * p.y);
}

// Where a point lies on the plot's axes: log10 of both, or of y alone.
Point axes_point(const LogLogPlot& plot, const Point& p) {
    return {plot.linear_x ? p.x : std::log10(p.x), std::log10(p.y)};
}

// The decades the points and references span, rounded out to whole decades.
plot::AxesSpec log_axes(const LogLogPlot& plot) {
    plot::AxesSpec spec;
    double x_lo = 1e300, x_hi = -1e300, y_lo = 1e300, y_hi = -1e300;
    for (const LogLogSeries& s : plot.series)
        for (const Point& p : s.points)
            if (drawable(plot, p)) {
                const Point q = axes_point(plot, p);
                x_lo = std::min(x_lo, q.x);
                x_hi = std::max(x_hi, q.x);
                y_lo = std::min(y_lo, q.y);
                y_hi = std::max(y_hi, q.y);
            }
    for (const double r : plot.references)
        if (r > 0) {
            y_lo = std::min(y_lo, std::log10(r));
            y_hi = std::max(y_hi, std::log10(r));
        }
    if (x_lo > x_hi) x_lo = 0, x_hi = 1;
    if (y_lo > y_hi) y_lo = 0, y_hi = 1;
    spec.x_min = plot.linear_x ? x_lo : std::floor(x_lo - 0.1);
    spec.x_max = plot.linear_x ? x_hi : std::ceil(x_hi + 0.1);
    spec.y_min = std::floor(y_lo - 0.1);
    spec.y_max = std::ceil(y_hi + 0.1);
    spec.x_label = plot.linear_x ? plot.x_label : "log<sub>10</sub> " + plot.x_label;
    spec.y_label = "log<sub>10</sub> " + plot.y_label;
    spec.title = plot.title;
    return spec;
}

void draw_series(cairo_t* cr, const Style& style, const DataToDevice& map, const LogLogPlot& plot,
                 const LogLogSeries& s) {
    Polyline line;
    for (const Point& p : s.points)
        if (drawable(plot, p)) line.push_back(axes_point(plot, p));
    cairo_set_line_width(cr, style.line_width);
    const double dashes[] = {style.line_width * 4, style.line_width * 3};
    cairo_set_dash(cr, dashes, s.dashed ? 2 : 0, 0);
    plot::stroke_polyline(cr, map, line);
    cairo_set_dash(cr, nullptr, 0, 0);
    for (const Point& p : line)
        mark(cr, style, map(p.x, p.y), s.mark);
}

// One row per series with its line style and mark, in the top or the lower right corner.
void draw_legend(cairo_t* cr, plot::TextPainter& text, const Style& style, const Rect& area,
                 const LogLogPlot& plot) {
    const double pad = style.font_size * 0.6, row = text.size("0").y;
    const bool below = plot.legend_below;
    const double line_start = area.x + area.width - pad * 5;
    const std::size_t rows = plot.series.size();
    for (std::size_t i = 0; i < rows; ++i) {
        const double k = static_cast<double>(below ? rows - 1 - i : i) + 0.5;
        const double y = below ? area.y + area.height - pad - row * k : area.y + pad + row * k;
        const LogLogSeries& s = plot.series[i];
        const double dashes[] = {style.line_width * 4, style.line_width * 3};
        cairo_set_dash(cr, dashes, s.dashed ? 2 : 0, 0);
        cairo_move_to(cr, line_start, y);
        cairo_line_to(cr, line_start + pad * 4, y);
        cairo_stroke(cr);
        cairo_set_dash(cr, nullptr, 0, 0);
        mark(cr, style, {line_start + pad * 2, y}, s.mark);
        text.draw(s.label, line_start - pad * 0.5, y, plot::Anchor::MiddleRight);
    }
}

void draw_loglog(cairo_t* cr, plot::TextPainter& text, const Style& style, Rect outer,
                 const LogLogPlot& plot) {
    const plot::AxesSpec spec = log_axes(plot);
    const DataToDevice map = plot::draw_axes(cr, text, style, outer, spec);
    cairo_save(cr);
    plot::clip_to(cr, map.area);
    plot::set_gray(cr, 0.6);
    cairo_set_line_width(cr, style.line_width * 0.6);
    for (const double r : plot.references) {
        if (r <= 0) continue;
        const Point a = map(spec.x_min, std::log10(r)), b = map(spec.x_max, std::log10(r));
        cairo_move_to(cr, a.x, a.y);
        cairo_line_to(cr, b.x, b.y);
        cairo_stroke(cr);
    }
    plot::set_gray(cr, 0);
    for (const LogLogSeries& s : plot.series)
        draw_series(cr, style, map, plot, s);
    cairo_restore(cr);
    draw_legend(cr, text, style, map.area, plot);
}

} // namespace

void save_loglog_plot(const std::string& path, const LogLogPlot& plot, FigureSize size) {
    plot::save_figure(path, size,
                      [&](cairo_t* cr, plot::TextPainter& text, const Style& style, Rect area) {
                          draw_loglog(cr, text, style, area, plot);
                      });
}

} // namespace granclock
