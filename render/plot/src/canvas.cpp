#include "drawing.hpp"

#include "granclock/atomic_file.hpp"
#include "granclock/errors.hpp"
#include "granclock/png.hpp"

#include <cairo-pdf.h>
#include <cairo-svg.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <functional>
#include <stdexcept>

namespace granclock {

void CountSeries::append_fractions(double t, std::array<double, kPopulationCount> fractions) {
    time.push_back(t);
    for (int k = 0; k < kPopulationCount; ++k)
        n[k].push_back(fractions[k]);
}

void CountSeries::append_counts(double t, std::array<int, 2> left, std::array<int, 2> right) {
    auto share = [](int part, int total) { return total > 0 ? double(part) / total : 0.0; };
    const int n1 = left[0] + right[0], n2 = left[1] + right[1];
    append_fractions(
        t, {share(left[0], n1), share(right[0], n1), share(left[1], n2), share(right[1], n2)});
}

CountSeries moving_average(const CountSeries& series, double window) {
    CountSeries out;
    out.time = series.time;
    const auto& t = series.time;
    for (int k = 0; k < kPopulationCount; ++k) {
        // Running sums: each window's mean from two differences, O(n) for any window.
        std::vector<double> sum(t.size() + 1, 0.0);
        for (std::size_t i = 0; i < t.size(); ++i)
            sum[i + 1] = sum[i] + series.n[k][i];
        std::size_t low = 0, high = 0;
        for (std::size_t i = 0; i < t.size(); ++i) {
            while (t[low] < t[i] - 0.5 * window)
                ++low;
            while (high < t.size() && t[high] <= t[i] + 0.5 * window)
                ++high;
            out.n[k].push_back((sum[high] - sum[low]) / static_cast<double>(high - low));
        }
    }
    return out;
}

struct PlotCanvas::Impl {
    cairo_surface_t* surface;
    cairo_t* cr;
    plot::Style style;
    plot::TextPainter text;

    Impl(int width, int height, double font_size)
        : surface(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width, height)),
          cr(cairo_create(surface)), style(plot::Style::for_pixels(width, height, font_size)),
          text(cr, style.font_size) {
        if (cairo_surface_status(surface) != CAIRO_STATUS_SUCCESS)
            throw RunError("plot canvas " + std::to_string(width) + "x" + std::to_string(height) +
                           ": " + cairo_status_to_string(cairo_surface_status(surface)));
    }
    ~Impl() {
        cairo_destroy(cr);
        cairo_surface_destroy(surface);
    }
    Impl(const Impl&) = delete;
    Impl& operator=(const Impl&) = delete;

    Rect whole() const {
        return {0, 0, double(cairo_image_surface_get_width(surface)),
                double(cairo_image_surface_get_height(surface))};
    }
    // Clears to white and hands the drawing the whole canvas.
    template <class Draw>
    DataToDevice draw(Draw&& drawing) {
        plot::fill_white(cr, whole());
        const DataToDevice map = drawing(cr, text, style, whole());
        cairo_surface_flush(surface);
        return map;
    }
};

PlotCanvas::PlotCanvas(int width, int height, double font_size) {
    if (width <= 0 || height <= 0)
        throw InputError("plot canvas: size " + std::to_string(width) + "x" +
                         std::to_string(height) + " must be positive");
    impl_ = std::make_unique<Impl>(width, height, font_size);
}
PlotCanvas::PlotCanvas(PlotCanvas&&) noexcept = default;
PlotCanvas& PlotCanvas::operator=(PlotCanvas&&) noexcept = default;
PlotCanvas::~PlotCanvas() = default;

int PlotCanvas::width() const {
    return cairo_image_surface_get_width(impl_->surface);
}
int PlotCanvas::height() const {
    return cairo_image_surface_get_height(impl_->surface);
}

DataToDevice PlotCanvas::draw_count_plot(const CountSeries& series,
                                         const CountPlotOptions& options) {
    return impl_->draw(
        [&](cairo_t* cr, plot::TextPainter& text, const plot::Style& style, Rect area) {
            return plot::draw_count_plot(cr, text, style, area, series, options);
        });
}
DataToDevice PlotCanvas::draw_orbit(const CountSeries& series, const OrbitPlotOptions& options) {
    return impl_->draw(
        [&](cairo_t* cr, plot::TextPainter& text, const plot::Style& style, Rect area) {
            return plot::draw_orbit(cr, text, style, area, series, options);
        });
}
DataToDevice PlotCanvas::draw_flow_plot(const FlowPlot& diagram) {
    return impl_->draw(
        [&](cairo_t* cr, plot::TextPainter& text, const plot::Style& style, Rect area) {
            return plot::draw_flow_plot(cr, text, style, area, diagram);
        });
}

void PlotCanvas::draw_text_line(const std::string& markup) {
    impl_->draw([&](cairo_t* cr, plot::TextPainter& text, const plot::Style& style, Rect area) {
        plot::set_gray(cr, 0.1);
        text.draw(markup, area.x + style.font_size, area.y + area.height / 2,
                  plot::Anchor::MiddleLeft);
        return DataToDevice{area};
    });
}

namespace {

// Cairo's premultiplied native-endian ARGB32 as straight RGBA bytes, at (x0, y0) of target.
void copy_surface(cairo_surface_t* surface, Image& target, int x0, int y0) {
    cairo_surface_flush(surface);
    const int w = cairo_image_surface_get_width(surface);
    const int h = cairo_image_surface_get_height(surface);
    if (x0 < 0 || y0 < 0 || x0 + w > target.width || y0 + h > target.height)
        throw std::invalid_argument("PlotCanvas::copy_to: canvas does not fit the image");
    const unsigned char* data = cairo_image_surface_get_data(surface);
    const int stride = cairo_image_surface_get_stride(surface);
    for (int y = 0; y < h; ++y) {
        const auto* row = data + static_cast<std::ptrdiff_t>(y) * stride;
        std::uint8_t* out = target.pixel(x0, y0 + y);
        for (int x = 0; x < w; ++x, out += 4) {
            std::uint32_t argb; // native-endian word: a << 24 | r << 16 | g << 8 | b
            std::memcpy(&argb, row + 4 * x, 4);
            const unsigned a = argb >> 24;
            const unsigned rgb[3] = {(argb >> 16) & 0xff, (argb >> 8) & 0xff, argb & 0xff};
            for (int c = 0; c < 3; ++c)
                out[c] = a == 255 ? rgb[c] : a == 0 ? 0 : (rgb[c] * 255 + a / 2) / a;
            out[3] = static_cast<std::uint8_t>(a);
        }
    }
}

} // namespace

void PlotCanvas::copy_to(Image& target, int x0, int y0) const {
    copy_surface(impl_->surface, target, x0, y0);
}

Image PlotCanvas::to_image() const {
    Image image(width(), height());
    copy_to(image, 0, 0);
    return image;
}

namespace {

using plot::Drawing;

constexpr double kPngDpi = 300;

// PNG pages are drawn in pixels at 300 dpi rather than through a scaled context:
// Pango sizes sub- and superscripts wrongly under a scaling transform.
double units_per_point(const std::string& kind) {
    return kind == ".png" ? kPngDpi / 72 : 1.0;
}

cairo_surface_t* create_file_surface(const std::string& kind, const std::string& temp,
                                     FigureSize size) {
    if (kind == ".pdf")
        return cairo_pdf_surface_create(temp.c_str(), size.width_pt, size.height_pt);
    if (kind == ".svg")
        return cairo_svg_surface_create(temp.c_str(), size.width_pt, size.height_pt);
    const double scale = units_per_point(kind);
    return cairo_image_surface_create(CAIRO_FORMAT_ARGB32, int(size.width_pt * scale + 0.5),
                                      int(size.height_pt * scale + 0.5));
}

// Draws at print size into `partial`, in the format the final path's extension names.
void draw_figure(const std::string& kind, const std::string& partial, FigureSize size,
                 const Drawing& drawing) {
    cairo_surface_t* surface = create_file_surface(kind, partial, size);
    cairo_t* cr = cairo_create(surface);
    const double scale = units_per_point(kind);
    const Rect page{0, 0, size.width_pt * scale, size.height_pt * scale};
    plot::fill_white(cr, page);
    {
        const plot::Style print = plot::Style::for_print();
        const plot::Style style{print.font_size * scale, print.line_width * scale};
        plot::TextPainter text(cr, style.font_size);
        drawing(cr, text, style, page);
    }
    cairo_destroy(cr);
    if (kind == ".png") {
        // Through libpng rather than Cairo's writer, which stores no resolution: the
        // page's 300 dpi goes into pHYs, so that page layout sizes the figure as drawn.
        Image image(cairo_image_surface_get_width(surface),
                    cairo_image_surface_get_height(surface));
        copy_surface(surface, image, 0, 0);
        cairo_surface_destroy(surface);
        write_png(image, partial, kPngDpi);
        return;
    }
    cairo_status_t status = CAIRO_STATUS_SUCCESS;
    cairo_surface_finish(surface);
    if (status == CAIRO_STATUS_SUCCESS) status = cairo_surface_status(surface);
    cairo_surface_destroy(surface);
    if (status != CAIRO_STATUS_SUCCESS)
        throw RunError(partial + ": cannot write the plot: " + cairo_status_to_string(status));
}

} // namespace

void plot::save_figure(const std::string& path, FigureSize size, const Drawing& drawing) {
    const std::string kind = std::filesystem::path(path).extension().string();
    if (kind != ".pdf" && kind != ".svg" && kind != ".png")
        throw InputError(path + ": plot files are .pdf, .svg or .png, not '" + kind + "'");
    if (!(size.width_pt > 0 && size.height_pt > 0))
        throw InputError(path + ": figure size must be positive");
    write_atomically(
        path, [&](const std::string& partial) { draw_figure(kind, partial, size, drawing); });
}

void save_count_plot(const std::string& path, const CountSeries& series,
                     const CountPlotOptions& options, FigureSize size) {
    plot::save_figure(
        path, size, [&](cairo_t* cr, plot::TextPainter& text, const plot::Style& style, Rect area) {
            plot::draw_count_plot(cr, text, style, area, series, options);
        });
}
std::vector<DataToDevice> save_count_plots(const std::string& path,
                                           const std::vector<CountPanel>& panels, FigureSize size) {
    std::vector<DataToDevice> maps;
    plot::save_figure(
        path, size, [&](cairo_t* cr, plot::TextPainter& text, const plot::Style& style, Rect area) {
            const double share =
                area.height / static_cast<double>(std::max<std::size_t>(1, panels.size()));
            for (std::size_t k = 0; k < panels.size(); ++k)
                maps.push_back(plot::draw_count_plot(
                    cr, text, style,
                    {area.x, area.y + share * static_cast<double>(k), area.width, share},
                    panels[k].series, panels[k].options));
        });
    return maps;
}

void save_orbit(const std::string& path, const CountSeries& series, const OrbitPlotOptions& options,
                FigureSize size) {
    plot::save_figure(path, size,
                      [&](cairo_t* cr, plot::TextPainter& text, const plot::Style& style,
                          Rect area) { plot::draw_orbit(cr, text, style, area, series, options); });
}
void save_flow_plot(const std::string& path, const FlowPlot& diagram, FigureSize size) {
    plot::save_figure(path, size,
                      [&](cairo_t* cr, plot::TextPainter& text, const plot::Style& style,
                          Rect area) { plot::draw_flow_plot(cr, text, style, area, diagram); });
}

void save_flux_comparison(const std::string& path, const FluxComparison& comparison,
                          FigureSize size) {
    plot::save_figure(
        path, size, [&](cairo_t* cr, plot::TextPainter& text, const plot::Style& style, Rect area) {
            plot::draw_flux_comparison(cr, text, style, area, comparison);
        });
}

} // namespace granclock
