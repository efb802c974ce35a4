#include "granclock/phase_plot.hpp"

#include "drawing.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace granclock {
namespace {

using namespace plot;

enum class Shape {
    Disc,
    Triangle,
    Square,
    OpenSquare,
    Cross,
    Ring,
    Dot,
    Diamond,
    OpenDisc,
    OpenTriangle
};

struct StateStyle {
    std::string state;
    Shape shape;
    double r, g, b;
};

// Okabe and Ito's palette, told apart with every common colour-vision deficiency.
constexpr double kOrange[] = {0.902, 0.624, 0.0}, kSkyBlue[] = {0.337, 0.706, 0.914},
                 kGreen[] = {0.0, 0.620, 0.451}, kYellow[] = {0.941, 0.894, 0.259},
                 kBlue[] = {0.0, 0.447, 0.698}, kVermillion[] = {0.835, 0.369, 0.0},
                 kPurple[] = {0.800, 0.475, 0.655}, kBlack[] = {0.0, 0.0, 0.0};
const double* const kPalette[] = {kBlue,   kVermillion, kGreen,  kOrange,
                                  kPurple, kSkyBlue,    kYellow, kBlack};

StateStyle state_style(const char* state, Shape shape, const double* rgb) {
    return {state, shape, rgb[0], rgb[1], rgb[2]};
}

// One marker a state, as in the paper's Fig. 5; the colours (Okabe-Ito) tell them
// apart on screen, the shapes in print and for any eye.
const std::vector<StateStyle>& state_styles() {
    static const std::vector<StateStyle> styles{
        state_style("OSC", Shape::Disc, kVermillion),
        state_style("d-OSC", Shape::Triangle, kOrange),
        state_style("s-HOM", Shape::Square, kBlue),
        state_style("ASC", Shape::Cross, kGreen),
        state_style("segregated", Shape::OpenSquare, kPurple),
        state_style("HOM", Shape::Ring, kBlack),
        state_style("no exchange", Shape::Dot, kSkyBlue),
        state_style("OSC-like", Shape::OpenDisc, kVermillion),
        state_style("d-OSC-like", Shape::OpenTriangle, kOrange),
        {"undetermined", Shape::Diamond, 0.6, 0.6, 0.6}};
    return styles;
}

const StateStyle& style_of(const std::string& state) {
    for (const auto& s : state_styles())
        if (s.state == state) return s;
    return state_styles().back();
}

void draw_mark(cairo_t* cr, const Style& style, Point p, const std::string& state, double alpha) {
    const StateStyle& s = style_of(state);
    const double r = style.font_size * 0.42;
    cairo_set_source_rgba(cr, s.r, s.g, s.b, std::clamp(alpha, 0.25, 1.0));
    cairo_set_line_width(cr, style.line_width * 1.3);
    cairo_new_path(cr);
    switch (s.shape) {
    case Shape::Disc:
        cairo_arc(cr, p.x, p.y, r, 0, 2 * M_PI);
        cairo_fill(cr);
        break;
    case Shape::Triangle:
    case Shape::OpenTriangle:
        cairo_move_to(cr, p.x, p.y - 1.15 * r);
        cairo_line_to(cr, p.x + r, p.y + 0.75 * r);
        cairo_line_to(cr, p.x - r, p.y + 0.75 * r);
        cairo_close_path(cr);
        if (s.shape == Shape::Triangle)
            cairo_fill(cr);
        else
            cairo_stroke(cr);
        break;
    case Shape::OpenDisc:
        cairo_arc(cr, p.x, p.y, r, 0, 2 * M_PI);
        cairo_stroke(cr);
        break;
    case Shape::Square:
    case Shape::OpenSquare:
        cairo_rectangle(cr, p.x - 0.85 * r, p.y - 0.85 * r, 1.7 * r, 1.7 * r);
        if (s.shape == Shape::Square)
            cairo_fill(cr);
        else
            cairo_stroke(cr);
        break;
    case Shape::Cross:
        cairo_move_to(cr, p.x - r, p.y - r);
        cairo_line_to(cr, p.x + r, p.y + r);
        cairo_move_to(cr, p.x - r, p.y + r);
        cairo_line_to(cr, p.x + r, p.y - r);
        cairo_stroke(cr);
        break;
    case Shape::Ring:
        cairo_arc(cr, p.x, p.y, 0.85 * r, 0, 2 * M_PI);
        cairo_stroke(cr);
        break;
    case Shape::Dot:
        cairo_arc(cr, p.x, p.y, 0.35 * r, 0, 2 * M_PI);
        cairo_fill(cr);
        break;
    case Shape::Diamond:
        cairo_move_to(cr, p.x, p.y - r);
        cairo_line_to(cr, p.x + r, p.y);
        cairo_line_to(cr, p.x, p.y + r);
        cairo_line_to(cr, p.x - r, p.y);
        cairo_close_path(cr);
        cairo_stroke(cr);
        break;
    }
}

struct Bounds {
    double x_min = std::numeric_limits<double>::infinity(), x_max = -x_min;
    double y_min = x_min, y_max = -x_min;
    void add(Point p) {
        if (!std::isfinite(p.x) || !std::isfinite(p.y)) return;
        x_min = std::min(x_min, p.x), x_max = std::max(x_max, p.x);
        y_min = std::min(y_min, p.y), y_max = std::max(y_max, p.y);
    }
    // Around a single value: a tenth of it (one unit around 0).
    static double alone(double v) { return v != 0 ? 0.1 * std::abs(v) : 1; }
    // A margin of `share` of the span on each side.
    AxesSpec axes(double share, bool from_zero_y) const {
        AxesSpec spec;
        if (!std::isfinite(x_min)) return spec;
        const double dx = x_max > x_min ? share * (x_max - x_min) : alone(x_min);
        const double dy = y_max > y_min ? share * (y_max - y_min) : alone(y_min);
        spec.x_min = x_min - dx, spec.x_max = x_max + dx;
        spec.y_min = from_zero_y ? 0 : y_min - dy, spec.y_max = y_max + dy;
        return spec;
    }
};

DataToDevice draw_state_map(cairo_t* cr, TextPainter& text, const Style& style, Rect outer,
                            const StateMap& map) {
    Bounds bounds;
    for (const auto& m : map.marks)
        bounds.add(m.at);
    AxesSpec spec = bounds.axes(0.08, false);
    spec.x_label = map.x_label, spec.y_label = map.y_label, spec.title = map.title;
    if (!map.line_label.empty()) spec.top_reserve = 1.2 * text.size("0").y;
    const DataToDevice to_device = draw_axes(cr, text, style, outer, spec);
    cairo_save(cr);
    clip_to(cr, to_device.area);
    const double w = style.line_width;
    const double dashed[] = {6 * w, 3.5 * w};
    cairo_set_dash(cr, dashed, 2, 0);
    cairo_set_line_width(cr, 1.5 * w);
    set_gray(cr, 0);
    for (const auto& line : map.lines)
        stroke_polyline(cr, to_device, line);
    cairo_set_dash(cr, nullptr, 0, 0);
    for (const auto& m : map.marks)
        draw_mark(cr, style, to_device(m.at.x, m.at.y), m.state, m.agreement);
    cairo_restore(cr);
    if (!map.line_label.empty()) { // legend of the line, above the axes: off the data
        const Rect& a = to_device.area;
        const double y = a.y - 0.75 * text.size("0").y;
        cairo_set_dash(cr, dashed, 2, 0);
        set_gray(cr, 0);
        cairo_move_to(cr, a.x + 0.5 * style.font_size, y);
        cairo_line_to(cr, a.x + 2.5 * style.font_size, y);
        cairo_stroke(cr);
        cairo_set_dash(cr, nullptr, 0, 0);
        text.draw(map.line_label, a.x + 3 * style.font_size, y, Anchor::MiddleLeft);
    }
    return to_device;
}

void curve_colour(cairo_t* cr, std::size_t k) {
    const double* rgb = kPalette[k % std::size(kPalette)];
    cairo_set_source_rgb(cr, rgb[0], rgb[1], rgb[2]);
}

// Each curve's marker and label, in a column from (x, top) or up from (x, bottom).
void draw_curve_legend(cairo_t* cr, TextPainter& text, const Style& style, const PeriodPlot& plot,
                       double x, double top, double bottom, Anchor anchor) {
    const std::size_t rows = plot.curves.size();
    for (std::size_t k = 0; k < rows; ++k) {
        curve_colour(cr, k);
        const auto from_top = static_cast<double>(plot.legend_below ? rows - 1 - k : k);
        const double offset = (1.0 + 1.3 * from_top) * style.font_size;
        const double y = plot.legend_below ? bottom - offset : top + offset;
        cairo_new_path(cr);
        cairo_arc(cr, x, y, style.font_size * 0.25, 0, 2 * M_PI);
        cairo_fill(cr);
        const double gap = (anchor == Anchor::MiddleLeft ? 0.6 : -0.6) * style.font_size;
        text.draw(plot.curves[k].label, x + gap, y, anchor);
    }
}

double widest_label(TextPainter& text, const PeriodPlot& plot) {
    double widest = 0;
    for (const auto& c : plot.curves)
        widest = std::max(widest, text.size(c.label).x);
    return widest;
}

DataToDevice draw_period_plot(cairo_t* cr, TextPainter& text, const Style& style, Rect outer,
                              const PeriodPlot& plot) {
    // Beside: the axes give up a column on the right for the legend.
    const double column = plot.legend_beside && !plot.curves.empty()
                              ? widest_label(text, plot) + 1.6 * style.font_size
                              : 0.0;
    outer.width -= column;
    Bounds bounds;
    for (const auto& c : plot.curves)
        for (std::size_t i = 0; i < c.points.size(); ++i) {
            const double e = i < c.errors.size() ? c.errors[i] : 0;
            bounds.add({c.points[i].x, c.points[i].y + e});
        }
    AxesSpec spec = bounds.axes(0.08, plot.y_from_zero);
    spec.x_label = plot.x_label, spec.y_label = plot.y_label, spec.title = plot.title;
    const DataToDevice map = draw_axes(cr, text, style, outer, spec);
    if (plot.curves.empty())
        text.draw("<i>no oscillating state</i>", map.area.x + 0.5 * map.area.width,
                  map.area.y + 0.5 * map.area.height, Anchor::Center);
    cairo_save(cr);
    clip_to(cr, map.area);
    cairo_set_line_width(cr, style.line_width * 1.2);
    for (std::size_t k = 0; k < plot.curves.size(); ++k) {
        const PeriodCurve& c = plot.curves[k];
        curve_colour(cr, k);
        stroke_polyline(cr, map, c.points);
        for (std::size_t i = 0; i < c.points.size(); ++i) {
            const Point p = map(c.points[i].x, c.points[i].y);
            cairo_new_path(cr);
            cairo_arc(cr, p.x, p.y, style.font_size * 0.25, 0, 2 * M_PI);
            if (i < c.open.size() && c.open[i])
                cairo_stroke(cr);
            else
                cairo_fill(cr);
            if (i < c.errors.size() && c.errors[i] > 0) {
                const Point lo = map(c.points[i].x, c.points[i].y - c.errors[i]);
                const Point hi = map(c.points[i].x, c.points[i].y + c.errors[i]);
                cairo_move_to(cr, lo.x, lo.y);
                cairo_line_to(cr, hi.x, hi.y);
                cairo_stroke(cr);
            }
        }
    }
    cairo_restore(cr);
    const double right = map.area.x + map.area.width;
    if (column > 0)
        draw_curve_legend(cr, text, style, plot, right + 0.8 * style.font_size, map.area.y,
                          map.area.y + map.area.height, Anchor::MiddleLeft);
    else
        draw_curve_legend(cr, text, style, plot, right - 0.5 * style.font_size, map.area.y,
                          map.area.y + map.area.height, Anchor::MiddleRight);
    return map;
}

// A row of every state's marker and name across the top of the page.
void draw_state_legend(cairo_t* cr, TextPainter& text, const Style& style, Rect area) {
    double x = area.x + style.font_size;
    const double y = area.y + 0.5 * area.height;
    for (const auto& s : state_styles()) {
        draw_mark(cr, style, {x, y}, s.state, 1);
        x += 0.8 * style.font_size;
        text.draw(s.state, x, y, Anchor::MiddleLeft);
        x += text.size(s.state).x + 1.4 * style.font_size;
    }
}

} // namespace

const std::vector<std::string>& state_names() {
    static const std::vector<std::string> names = [] {
        std::vector<std::string> out;
        for (const auto& s : state_styles())
            out.push_back(s.state);
        return out;
    }();
    return names;
}

void save_phase_figure(const std::string& path, const PhaseFigure& figure, FigureSize size) {
    plot::save_figure(
        path, size, [&](cairo_t* cr, TextPainter& text, const Style& style, Rect page) {
            const double legend = 2.2 * style.font_size;
            draw_state_legend(cr, text, style, {page.x, page.y, page.width, legend});
            const double w = 0.5 * page.width, h = 0.5 * (page.height - legend);
            const double top = page.y + legend;
            draw_state_map(cr, text, style, {page.x, top, w, h}, figure.simulation);
            draw_state_map(cr, text, style, {page.x + w, top, w, h}, figure.model);
            draw_period_plot(cr, text, style, {page.x, top + h, w, h}, figure.simulation_period);
            draw_period_plot(cr, text, style, {page.x + w, top + h, w, h}, figure.model_period);
        });
}

SweepLineMaps save_sweep_line_figure(const std::string& path, const SweepLineFigure& figure,
                                     FigureSize size) {
    SweepLineMaps maps;
    plot::save_figure(
        path, size, [&](cairo_t* cr, TextPainter& text, const Style& style, Rect page) {
            const double legend = 2.2 * style.font_size;
            draw_state_legend(cr, text, style, {page.x, page.y, page.width, legend});
            const double h = 0.5 * (page.height - legend), top = page.y + legend;
            maps.states =
                draw_state_map(cr, text, style, {page.x, top, page.width, h}, figure.states);
            maps.periods =
                draw_period_plot(cr, text, style, {page.x, top + h, page.width, h}, figure.periods);
        });
    return maps;
}

DataToDevice save_curve_plot(const std::string& path, const PeriodPlot& plot, FigureSize size) {
    DataToDevice map;
    plot::save_figure(path, size,
                      [&](cairo_t* cr, TextPainter& text, const Style& style, Rect page) {
                          map = draw_period_plot(cr, text, style, page, plot);
                      });
    return map;
}

} // namespace granclock
