#include "frame_key.hpp"

#include "cairo_canvas.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>

namespace granclock::render::detail {
namespace {

// Sizes follow the picture's height: the text is 1/36 of it (20 px at 720).
struct KeyLayout {
    double text, margin;
    explicit KeyLayout(int height) : text(height / 36.0), margin(height / 30.0) {}
};

void fill(cairo_t* cr, Rgb colour) {
    cairo_set_source_rgb(cr, colour.r, colour.g, colour.b);
}

std::string number(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%.3g", value);
    return text;
}

void draw_species(const CairoCanvas& canvas, const FrameView& frame, const Colours& colours,
                  const KeyLayout& k) {
    cairo_t* cr = canvas.cr();
    const double largest = std::max(frame.radius[kSmall], frame.radius[kLarge]);
    for (const int s : {kSmall, kLarge}) {
        const double y = k.margin + (s == kSmall ? 0.5 : 2.0) * k.text;
        const double disc = 0.55 * k.text * frame.radius[s] / largest;
        const double centre = k.margin + 0.6 * k.text;
        cairo_new_path(cr); // the text leaves a current point the arc would start from
        cairo_arc(cr, centre, y, disc, 0, 2 * std::numbers::pi);
        fill(cr, s == kSmall ? colours.small : colours.large);
        cairo_fill_preserve(cr);
        fill(cr, colours.edges);
        cairo_set_line_width(cr, std::max(1.0, k.text / 16));
        cairo_stroke(cr);
        canvas.text(std::string(s == kSmall ? "small" : "large") +
                        ", r = " + number(frame.radius[s]),
                    k.margin + 1.5 * k.text, y, k.text, colours.edges, false);
    }
}

void draw_colour_bar(const CairoCanvas& canvas, std::array<double, 2> range, const Colours& colours,
                     const KeyLayout& k) {
    cairo_t* cr = canvas.cr();
    const double x = k.margin, top = k.margin + 1.8 * k.text, width = 0.8 * k.text,
                 length = 8 * k.text;
    constexpr int kSlices = 64;
    for (int i = 0; i < kSlices; ++i) { // the high end on top
        fill(cr, colour_map(1.0 - (i + 0.5) / kSlices));
        cairo_rectangle(cr, x, top + length * i / kSlices, width, length / kSlices + 0.5);
        cairo_fill(cr);
    }
    cairo_rectangle(cr, x, top, width, length);
    fill(cr, colours.edges);
    cairo_set_line_width(cr, std::max(1.0, k.text / 16));
    cairo_stroke(cr);
    canvas.text(colours.by == ColourBy::Speed ? "speed" : "height z", x, k.margin + 0.6 * k.text,
                k.text, colours.edges, false);
    canvas.text(number(range[1]), x + width + 0.4 * k.text, top, k.text, colours.edges, false);
    canvas.text(number(range[0]), x + width + 0.4 * k.text, top + length, k.text, colours.edges,
                false);
}

} // namespace

std::array<int, 2> key_size(const RenderOptions& options) {
    const KeyLayout k(options.height);
    return {static_cast<int>(k.margin + 9 * k.text), static_cast<int>(k.margin + 11 * k.text)};
}

void draw_key(Image& image, const FrameView& frame, const RenderOptions& options,
              std::array<double, 2> scale, int x0) {
    const KeyLayout k(options.height);
    const auto [width, height] = key_size(options);
    // The key's corner only: the rest of the picture stays as OpenGL drew it.
    const CairoCanvas canvas(image, x0, 0, width, height);
    cairo_translate(canvas.cr(), x0, 0);
    if (options.colours.by == ColourBy::Species)
        draw_species(canvas, frame, options.colours, k);
    else
        draw_colour_bar(canvas, scale, options.colours, k);
}

} // namespace granclock::render::detail
