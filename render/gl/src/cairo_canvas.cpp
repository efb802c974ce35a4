#include "cairo_canvas.hpp"

#include <algorithm>
#include <cstdint>

namespace granclock::render::detail {
namespace {

// Cairo's ARGB32 is a native-endian 32-bit word per premultiplied pixel; Image is
// straight R, G, B, A bytes (alpha below 255 only over a transparent background).
std::uint32_t to_argb(const std::uint8_t* p) {
    const std::uint32_t a = p[3];
    auto times_alpha = [a](std::uint32_t c) { return (c * a + 127) / 255; };
    return (a << 24) | (times_alpha(p[0]) << 16) | (times_alpha(p[1]) << 8) | times_alpha(p[2]);
}
void from_argb(std::uint32_t v, std::uint8_t* p) {
    const std::uint32_t a = v >> 24;
    auto over_alpha = [a](std::uint32_t c) {
        return static_cast<std::uint8_t>(a == 0 ? 0 : std::min(255u, (c * 255 + a / 2) / a));
    };
    p[0] = over_alpha((v >> 16) & 0xff);
    p[1] = over_alpha((v >> 8) & 0xff);
    p[2] = over_alpha(v & 0xff);
    p[3] = static_cast<std::uint8_t>(a);
}

struct LayoutFree {
    void operator()(PangoLayout* l) const { g_object_unref(l); }
};
struct FontFree {
    void operator()(PangoFontDescription* f) const { pango_font_description_free(f); }
};

} // namespace

CairoCanvas::CairoCanvas(Image& image, int x, int y, int width, int height)
    : image_(image), x0_(std::clamp(x, 0, image.width)), y0_(std::clamp(y, 0, image.height)),
      width_(std::clamp(x + width, 0, image.width) - x0_),
      height_(std::clamp(y + height, 0, image.height) - y0_),
      surface_(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, std::max(width_, 1),
                                          std::max(height_, 1))) {
    const int stride = cairo_image_surface_get_stride(surface_.get());
    unsigned char* data = cairo_image_surface_get_data(surface_.get());
    for (int py = 0; py < height_; ++py)
        for (int px = 0; px < width_; ++px)
            reinterpret_cast<std::uint32_t*>(data + std::ptrdiff_t(py) * stride)[px] =
                to_argb(image_.pixel(x0_ + px, y0_ + py));
    cairo_surface_mark_dirty(surface_.get());
    cr_.reset(cairo_create(surface_.get()));
    cairo_translate(cr_.get(), -x0_, -y0_);
}

CairoCanvas::~CairoCanvas() {
    cr_.reset();
    cairo_surface_flush(surface_.get());
    const int stride = cairo_image_surface_get_stride(surface_.get());
    const unsigned char* data = cairo_image_surface_get_data(surface_.get());
    for (int py = 0; py < height_; ++py)
        for (int px = 0; px < width_; ++px)
            from_argb(
                reinterpret_cast<const std::uint32_t*>(data + std::ptrdiff_t(py) * stride)[px],
                image_.pixel(x0_ + px, y0_ + py));
}

void CairoCanvas::text(const std::string& text, double x, double y, double size_px, Rgb colour,
                       bool centred) const {
    std::unique_ptr<PangoLayout, LayoutFree> layout(pango_cairo_create_layout(cr()));
    std::unique_ptr<PangoFontDescription, FontFree> font(
        pango_font_description_from_string("Sans"));
    pango_font_description_set_absolute_size(font.get(), size_px * PANGO_SCALE);
    pango_layout_set_font_description(layout.get(), font.get());
    pango_layout_set_text(layout.get(), text.c_str(), -1);
    int w = 0, h = 0;
    pango_layout_get_pixel_size(layout.get(), &w, &h);
    cairo_set_source_rgb(cr(), colour.r, colour.g, colour.b);
    cairo_move_to(cr(), centred ? x - 0.5 * w : x, y - 0.5 * h);
    pango_cairo_show_layout(cr(), layout.get());
}

} // namespace granclock::render::detail
