#include "granclock/errors.hpp"
#include "granclock/render.hpp"

#include <cairo.h>
#include <pango/pangocairo.h>

#include <algorithm>
#include <cstring>
#include <memory>

namespace granclock::render {
namespace {

template <class T, void (*Free)(T*)>
struct Deleter {
    void operator()(T* p) const { Free(p); }
};
using Surface = std::unique_ptr<cairo_surface_t, Deleter<cairo_surface_t, cairo_surface_destroy>>;
using Cairo = std::unique_ptr<cairo_t, Deleter<cairo_t, cairo_destroy>>;

void free_layout(PangoLayout* layout) {
    g_object_unref(layout);
}
using Layout = std::unique_ptr<PangoLayout, Deleter<PangoLayout, free_layout>>;
using Font = std::unique_ptr<PangoFontDescription,
                             Deleter<PangoFontDescription, pango_font_description_free>>;

// Cairo's ARGB32 is a native-endian 32-bit word per pixel; Image is R, G, B, A bytes.
// Only opaque pictures pass here, so premultiplication changes nothing.
std::uint32_t to_argb(const std::uint8_t* p) {
    return 0xff000000u | (std::uint32_t(p[0]) << 16) | (std::uint32_t(p[1]) << 8) | p[2];
}
void from_argb(std::uint32_t v, std::uint8_t* p) {
    p[0] = (v >> 16) & 0xff;
    p[1] = (v >> 8) & 0xff;
    p[2] = v & 0xff;
    p[3] = 0xff;
}

void blit(Image& target, const Image& panel, int x0, int y0) {
    for (int y = 0; y < panel.height; ++y)
        std::memcpy(target.pixel(x0, y0 + y), panel.pixel(0, y),
                    static_cast<std::size_t>(panel.width) * 4);
}

} // namespace

void draw_label(Image& image, const std::string& text, double x, double y, double size_px,
                Rgb colour) {
    Surface surface(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, image.width, image.height));
    const int stride = cairo_image_surface_get_stride(surface.get());
    unsigned char* data = cairo_image_surface_get_data(surface.get());
    auto word = [&](int px, int py) {
        return reinterpret_cast<std::uint32_t*>(data + static_cast<std::ptrdiff_t>(py) * stride) +
               px;
    };
    for (int py = 0; py < image.height; ++py)
        for (int px = 0; px < image.width; ++px)
            *word(px, py) = to_argb(image.pixel(px, py));
    cairo_surface_mark_dirty(surface.get());

    Cairo cr(cairo_create(surface.get()));
    Layout layout(pango_cairo_create_layout(cr.get()));
    Font font(pango_font_description_from_string("Sans"));
    pango_font_description_set_absolute_size(font.get(), size_px * PANGO_SCALE);
    pango_layout_set_font_description(layout.get(), font.get());
    pango_layout_set_text(layout.get(), text.c_str(), -1);
    int w = 0, h = 0;
    pango_layout_get_pixel_size(layout.get(), &w, &h);
    cairo_set_source_rgb(cr.get(), colour.r, colour.g, colour.b);
    cairo_move_to(cr.get(), x - 0.5 * w, y - 0.5 * h);
    pango_cairo_show_layout(cr.get(), layout.get());
    cairo_surface_flush(surface.get());

    for (int py = 0; py < image.height; ++py)
        for (int px = 0; px < image.width; ++px)
            from_argb(*word(px, py), image.pixel(px, py));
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
    for (std::size_t i = 0; i < frames.size(); ++i) {
        renderer.draw(frames[i], options, panel);
        blit(strip, panel, static_cast<int>(i) * options.width, 0);
    }
    for (std::size_t i = 0; i < frames.size() && i < labels.size(); ++i)
        draw_label(strip, labels[i], (static_cast<double>(i) + 0.5) * options.width,
                   options.height + 0.5 * band, 0.6 * band, options.colours.edges);
    return strip;
}

} // namespace granclock::render
