#include "granclock/errors.hpp"
#include "granclock/render.hpp"

#include "cairo_canvas.hpp"
#include "frame_key.hpp"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <memory>

namespace granclock::render {
namespace {

void blit(Image& target, const Image& panel, int x0, int y0) {
    for (int y = 0; y < panel.height; ++y)
        std::memcpy(target.pixel(x0, y0 + y), panel.pixel(0, y),
                    static_cast<std::size_t>(panel.width) * 4);
}

void fill_background(Image& image, const Colours& colours) {
    const bool clear = colours.transparent_background;
    auto channel = [clear](float c) {
        return static_cast<std::uint8_t>(clear ? 0 : c * 255 + 0.5f);
    };
    const auto& bg = colours.background;
    const std::uint8_t rgba[4] = {channel(bg.r), channel(bg.g), channel(bg.b),
                                  static_cast<std::uint8_t>(clear ? 0 : 255)};
    for (std::size_t i = 0; i < image.rgba.size(); i += 4)
        std::memcpy(&image.rgba[i], rgba, 4);
}

} // namespace

void draw_label(Image& image, const std::string& text, double x, double y, double size_px,
                Rgb colour) {
    const detail::CairoCanvas canvas(image, 0, 0, image.width, image.height);
    canvas.text(text, x, y, size_px, colour, true);
}

int strip_key_width(const RenderOptions& options) {
    return options.colours.key ? detail::key_size(options)[0] : 0;
}

std::string panel_label(const RenderOptions& options, int number, double time) {
    std::string label = options.label.empty() && number > 0 ? "(b#)" : options.label;
    if (const auto hash = label.find('#'); hash != std::string::npos && number > 0)
        label.replace(hash, 1, std::to_string(number));
    if (options.time_stamp.value_or(number > 0)) {
        char stamp[48];
        std::snprintf(stamp, sizeof stamp, "%st = %g", label.empty() ? "" : " ", time);
        label += stamp;
    }
    return label;
}

void draw_still_label(Image& image, const RenderOptions& options, const std::string& text) {
    if (text.empty()) return;
    const double size = image.height / 30.0;
    const detail::CairoCanvas canvas(image, 0, 0, image.width, image.height);
    canvas.text(text, size, image.height - 1.2 * size, size, options.colours.edges, false);
}

Image draw_strip(Renderer& renderer, std::span<const FrameView> frames,
                 const RenderOptions& options, const std::vector<std::string>& labels) {
    if (frames.empty()) throw InputError("render: a strip needs at least one frame");
    const int band = std::max(12, options.height / 8);
    const int key = strip_key_width(options);
    Image strip(key + options.width * static_cast<int>(frames.size()), options.height + band);
    fill_background(strip, options.colours);
    Image panel;
    RenderOptions bare = options; // the key once, in its own column
    bare.colours.key = false;
    for (std::size_t i = 0; i < frames.size(); ++i) {
        renderer.draw(frames[i], bare, panel);
        blit(strip, panel, key + static_cast<int>(i) * options.width, 0);
        if (i == 0 && key > 0)
            detail::draw_key(strip, frames[0], options, renderer.colour_scale(), 0);
    }
    for (std::size_t i = 0; i < frames.size() && i < labels.size(); ++i)
        draw_label(strip, labels[i], key + (static_cast<double>(i) + 0.5) * options.width,
                   options.height + 0.5 * band, 0.6 * band, options.colours.edges);
    return strip;
}

} // namespace granclock::render
