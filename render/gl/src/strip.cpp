#include "granclock/errors.hpp"
#include "granclock/render.hpp"

#include "cairo_canvas.hpp"

#include <algorithm>
#include <cstring>
#include <memory>

namespace granclock::render {
namespace {

void blit(Image& target, const Image& panel, int x0, int y0) {
    for (int y = 0; y < panel.height; ++y)
        std::memcpy(target.pixel(x0, y0 + y), panel.pixel(0, y),
                    static_cast<std::size_t>(panel.width) * 4);
}

} // namespace

void draw_label(Image& image, const std::string& text, double x, double y, double size_px,
                Rgb colour) {
    const detail::CairoCanvas canvas(image, 0, 0, image.width, image.height);
    canvas.text(text, x, y, size_px, colour, true);
}

Image draw_strip(Renderer& renderer, std::span<const FrameView> frames,
                 const RenderOptions& options, const std::vector<std::string>& labels) {
    if (frames.empty()) throw InputError("render: a strip needs at least one frame");
    const int band = std::max(12, options.height / 8);
    Image strip(options.width * static_cast<int>(frames.size()), options.height + band);
    const auto& bg = options.colours.background;
    for (int y = 0; y < strip.height; ++y)
        for (int x = 0; x < strip.width; ++x) {
            std::uint8_t* p = strip.pixel(x, y);
            p[0] = static_cast<std::uint8_t>(bg.r * 255 + 0.5f);
            p[1] = static_cast<std::uint8_t>(bg.g * 255 + 0.5f);
            p[2] = static_cast<std::uint8_t>(bg.b * 255 + 0.5f);
            p[3] = 255;
        }
    Image panel;
    RenderOptions later = options; // the key once, on the first panel
    later.colours.key = false;
    for (std::size_t i = 0; i < frames.size(); ++i) {
        renderer.draw(frames[i], i == 0 ? options : later, panel);
        blit(strip, panel, static_cast<int>(i) * options.width, 0);
    }
    for (std::size_t i = 0; i < frames.size() && i < labels.size(); ++i)
        draw_label(strip, labels[i], (static_cast<double>(i) + 0.5) * options.width,
                   options.height + 0.5 * band, 0.6 * band, options.colours.edges);
    return strip;
}

} // namespace granclock::render
