// Cairo and Pango drawing on a region of an Image: the region is copied into a Cairo
// surface, drawn on, and copied back. For the labels of strips and the keys of frames.
#pragma once

#include "granclock/image.hpp"
#include "granclock/render.hpp"

#include <cairo.h>
#include <pango/pangocairo.h>

#include <memory>
#include <string>

namespace granclock::render::detail {

class CairoCanvas {
  public:
    // The region [x, x + width) x [y, y + height), clipped to the image.
    CairoCanvas(Image& image, int x, int y, int width, int height);
    ~CairoCanvas(); // copies the region back into the image
    CairoCanvas(const CairoCanvas&) = delete;
    CairoCanvas& operator=(const CairoCanvas&) = delete;

    // Cairo's context, in the image's pixel coordinates.
    cairo_t* cr() const { return cr_.get(); }
    // Text of `size_px` (sans serif) with its left edge (or its centre) at x and its
    // middle at y.
    void text(const std::string& text, double x, double y, double size_px, Rgb colour,
              bool centred) const;

  private:
    struct SurfaceFree {
        void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
    };
    struct CairoFree {
        void operator()(cairo_t* c) const { cairo_destroy(c); }
    };
    Image& image_;
    int x0_, y0_, width_, height_;
    std::unique_ptr<cairo_surface_t, SurfaceFree> surface_;
    std::unique_ptr<cairo_t, CairoFree> cr_;
};

} // namespace granclock::render::detail
