#include "drawing.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace granclock::plot {

Style Style::for_pixels(int width, int height, double font_size) {
    const double font =
        font_size > 0 ? font_size : std::clamp(std::min(width, height) / 26.0, 10.0, 40.0);
    return {font, std::max(1.0, font / 9.0)};
}

TextPainter::TextPainter(cairo_t* cr, double font_size)
    : cr_(cr), layout_(pango_cairo_create_layout(cr)) {
    PangoFontDescription* font = pango_font_description_from_string("DejaVu Sans, Sans");
    pango_font_description_set_absolute_size(font, font_size * PANGO_SCALE);
    pango_layout_set_font_description(layout_, font);
    pango_font_description_free(font);
}

TextPainter::~TextPainter() {
    g_object_unref(layout_);
}

Point TextPainter::size(const std::string& markup) {
    pango_layout_set_markup(layout_, markup.c_str(), -1);
    int w = 0, h = 0;
    pango_layout_get_size(layout_, &w, &h);
    return {static_cast<double>(w) / PANGO_SCALE, static_cast<double>(h) / PANGO_SCALE};
}

void TextPainter::draw(const std::string& markup, double x, double y, Anchor anchor,
                       bool vertical) {
    const Point extent = size(markup);
    double dx = 0, dy = 0; // offset of the layout's top-left corner from the anchor
    switch (anchor) {
    case Anchor::TopCenter:
        dx = -extent.x / 2;
        break;
    case Anchor::TopLeft:
        break;
    case Anchor::MiddleRight:
        dx = -extent.x;
        dy = -extent.y / 2;
        break;
    case Anchor::MiddleLeft:
        dy = -extent.y / 2;
        break;
    case Anchor::BottomCenter:
        dx = -extent.x / 2;
        dy = -extent.y;
        break;
    case Anchor::Center:
        dx = -extent.x / 2;
        dy = -extent.y / 2;
        break;
    }
    cairo_save(cr_);
    cairo_translate(cr_, x, y);
    if (vertical) cairo_rotate(cr_, -M_PI / 2);
    cairo_move_to(cr_, dx, dy);
    pango_cairo_update_layout(cr_, layout_);
    pango_cairo_show_layout(cr_, layout_);
    cairo_restore(cr_);
}

std::vector<double> nice_ticks(double min, double max, int target) {
    const double raw = (max - min) / std::max(1, target);
    const double power = std::pow(10.0, std::floor(std::log10(raw)));
    double step = 10 * power;
    for (double factor : {1.0, 2.0, 5.0})
        if (factor * power >= raw) {
            step = factor * power;
            break;
        }
    std::vector<double> ticks;
    const double tolerance = 1e-9 * step;
    for (double v = std::ceil((min - tolerance) / step) * step; v <= max + tolerance; v += step)
        ticks.push_back(std::abs(v) < tolerance ? 0.0 : v);
    return ticks;
}

std::string tick_label(double value, double step) {
    const int decimals = std::max(0, static_cast<int>(std::ceil(-std::log10(step) - 1e-9)));
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
    return buffer;
}

void clip_to(cairo_t* cr, const Rect& area) {
    cairo_rectangle(cr, area.x, area.y, area.width, area.height);
    cairo_clip(cr);
}

void set_gray(cairo_t* cr, double level) {
    cairo_set_source_rgb(cr, level, level, level);
}

void fill_white(cairo_t* cr, const Rect& area) {
    cairo_save(cr);
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_rectangle(cr, area.x, area.y, area.width, area.height);
    cairo_fill(cr);
    cairo_restore(cr);
}

namespace {

// Room the axes' labels need on each side, from the font size.
Rect inner_area(TextPainter& text, const Style& style, Rect outer, const AxesSpec& spec) {
    const double line = text.size("0").y;
    const double y_tick_width = std::max(text.size(tick_label(spec.y_max, 0.1)).x,
                                         text.size(tick_label(spec.y_min, 0.1)).x);
    const double left = line * 1.3 + y_tick_width + style.font_size * 0.8;
    const double bottom = line * 2.3 + style.font_size * 0.4;
    const double top = (spec.title.empty() ? 0.6 : 1.8) * line + spec.top_reserve;
    const double right = text.size(tick_label(spec.x_max, 1)).x * 0.6 + style.font_size * 0.5;
    Rect area{outer.x + left, outer.y + top, outer.width - left - right,
              outer.height - top - bottom};
    if (spec.square) {
        const double side = std::min(area.width, area.height);
        area.x += (area.width - side) / 2;
        area.y += (area.height - side) / 2;
        area.width = area.height = side;
    }
    return area;
}

} // namespace

DataToDevice draw_axes(cairo_t* cr, TextPainter& text, const Style& style, Rect outer,
                       const AxesSpec& spec) {
    const Rect area = inner_area(text, style, outer, spec);
    const DataToDevice map{area, spec.x_min, spec.x_max, spec.y_min, spec.y_max};
    const double tick = style.font_size * 0.4;
    cairo_save(cr);
    set_gray(cr, 0);
    cairo_set_line_width(cr, style.line_width * 0.8);
    cairo_rectangle(cr, area.x, area.y, area.width, area.height);
    cairo_stroke(cr);

    const auto x_ticks = nice_ticks(spec.x_min, spec.x_max, 6);
    const double x_step = x_ticks.size() > 1 ? x_ticks[1] - x_ticks[0] : 1;
    for (double v : x_ticks) {
        const double x = map(v, spec.y_min).x;
        cairo_move_to(cr, x, area.y + area.height);
        cairo_line_to(cr, x, area.y + area.height - tick);
        cairo_stroke(cr);
        text.draw(tick_label(v, x_step), x, area.y + area.height + tick * 0.5, Anchor::TopCenter);
    }
    const auto y_ticks = nice_ticks(spec.y_min, spec.y_max, 5);
    const double y_step = y_ticks.size() > 1 ? y_ticks[1] - y_ticks[0] : 1;
    double widest = 0;
    for (double v : y_ticks) {
        const double y = map(spec.x_min, v).y;
        cairo_move_to(cr, area.x, y);
        cairo_line_to(cr, area.x + tick, y);
        cairo_stroke(cr);
        const std::string label = tick_label(v, y_step);
        widest = std::max(widest, text.size(label).x);
        text.draw(label, area.x - tick * 0.8, y, Anchor::MiddleRight);
    }
    const double line = text.size("0").y;
    text.draw(spec.x_label, area.x + area.width / 2, area.y + area.height + tick * 0.5 + line * 1.1,
              Anchor::TopCenter);
    text.draw(spec.y_label, area.x - tick * 0.8 - widest - line * 0.7, area.y + area.height / 2,
              Anchor::Center, true);
    if (!spec.title.empty())
        text.draw(spec.title, area.x + area.width / 2, outer.y + line * 0.2, Anchor::TopCenter);
    cairo_restore(cr);
    return map;
}

} // namespace granclock::plot
