#include "granclock/movie_frame.hpp"

#include "granclock/errors.hpp"

#include "ffmpeg.hpp"

#include <glib.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <optional>

namespace granclock {

std::string Caption::text() const {
    char time_text[32], numbers[96];
    std::snprintf(time_text, sizeof time_text, "<i>t</i> = %.1f     ", time);
    std::snprintf(numbers, sizeof numbers, "     Ψ = %.3g     <i>N</i> = %d", psi, particles);
    std::string line = time_text + drive + numbers;
    if (!state.empty()) {
        char* escaped = g_markup_escape_text(state.c_str(), -1);
        line += std::string("     <b>") + escaped + "</b>";
        g_free(escaped);
    }
    return line;
}

MovieLayout movie_layout(const LayoutOptions& o) {
    if (o.width < 64 || o.height < 64 || !(o.panel_fraction > 0 && o.panel_fraction < 1))
        throw InputError("movie layout: the frame must be at least 64x64 pixels and the plot "
                         "panel a fraction in (0, 1)");
    const int caption = std::max(20, o.height / 24);
    const int panel = static_cast<int>(std::lround(o.width * o.panel_fraction));
    const int body = o.height - caption;
    const int count_height = o.orbit_panel ? static_cast<int>(std::lround(body * 0.55)) : body;
    MovieLayout layout;
    layout.view = {0, 0, double(o.width - panel), double(body)};
    layout.count_plot = {double(o.width - panel), 0, double(panel), double(count_height)};
    if (o.orbit_panel)
        layout.orbit = {double(o.width - panel), double(count_height), double(panel),
                        double(body - count_height)};
    layout.caption = {0, double(body), double(o.width), double(caption)};
    return layout;
}

namespace {

PlotCanvas canvas_for(const Rect& r, double font_size) {
    return PlotCanvas(static_cast<int>(r.width), static_cast<int>(r.height), font_size);
}

} // namespace

struct MovieFrameComposer::Impl {
    LayoutOptions options;
    MovieLayout layout;
    double font_size;
    Image frame;
    PlotCanvas count, caption;
    std::optional<PlotCanvas> orbit;
    ffmpeg::Scaler view_scaler; // only for a 3D view of another size
    DataToDevice count_mapping;

    explicit Impl(const LayoutOptions& o)
        : options(o), layout(movie_layout(o)), font_size(std::max(11.0, o.height / 45.0)),
          frame(o.width, o.height), count(canvas_for(layout.count_plot, font_size)),
          caption(canvas_for(layout.caption, std::max(11.0, layout.caption.height * 0.5))) {
        if (o.orbit_panel) orbit.emplace(canvas_for(layout.orbit, font_size));
    }

    void place_view(const Image& view);
    CountPlotOptions plot_options(double t) const;
};

void MovieFrameComposer::Impl::place_view(const Image& view) {
    const int w = static_cast<int>(layout.view.width), h = static_cast<int>(layout.view.height);
    if (view.width == w && view.height == h) {
        for (int y = 0; y < h; ++y)
            std::memcpy(frame.pixel(0, y), view.pixel(0, y), w * 4u);
        return;
    }
    if (view.width <= 0 || view.height <= 0) throw std::invalid_argument("compose: empty 3D view");
    // Fit inside the view area keeping the aspect ratio, on black.
    const double scale = std::min(double(w) / view.width, double(h) / view.height);
    const int fit_w = std::max(1, int(view.width * scale)),
              fit_h = std::max(1, int(view.height * scale));
    const int x0 = (w - fit_w) / 2, y0 = (h - fit_h) / 2;
    for (int y = 0; y < h; ++y) {
        std::uint8_t* row = frame.pixel(0, y);
        std::memset(row, 0, w * 4u);
        for (int x = 0; x < w; ++x)
            row[4 * x + 3] = 255;
    }
    view_scaler.reset(sws_getCachedContext(view_scaler.release(), view.width, view.height,
                                           AV_PIX_FMT_RGBA, fit_w, fit_h, AV_PIX_FMT_RGBA,
                                           SWS_BILINEAR, nullptr, nullptr, nullptr));
    const std::uint8_t* source[] = {view.rgba.data()};
    const int source_stride[] = {view.width * 4};
    std::uint8_t* target[] = {frame.pixel(x0, y0)};
    const int target_stride[] = {frame.width * 4};
    sws_scale(view_scaler.get(), source, source_stride, 0, view.height, target, target_stride);
}

CountPlotOptions MovieFrameComposer::Impl::plot_options(double t) const {
    CountPlotOptions plot;
    plot.show_cursor = true;
    plot.cursor_time = t;
    if (options.plot_window > 0) {
        plot.t_max = std::max(t, options.plot_window);
        plot.t_min = plot.t_max - options.plot_window;
    } else {
        plot.t_min = 0;
        plot.t_max = std::max(options.duration, t);
    }
    return plot;
}

MovieFrameComposer::MovieFrameComposer(const LayoutOptions& options)
    : impl_(std::make_unique<Impl>(options)) {}
MovieFrameComposer::MovieFrameComposer(MovieFrameComposer&&) noexcept = default;
MovieFrameComposer& MovieFrameComposer::operator=(MovieFrameComposer&&) noexcept = default;
MovieFrameComposer::~MovieFrameComposer() = default;

const MovieLayout& MovieFrameComposer::layout() const {
    return impl_->layout;
}
const DataToDevice& MovieFrameComposer::count_plot_mapping() const {
    return impl_->count_mapping;
}

const Image& MovieFrameComposer::compose(const Image& view3d, const CountSeries& series, double t,
                                         const Caption& caption) {
    Impl& m = *impl_;
    m.place_view(view3d);
    const Rect& plot_area = m.layout.count_plot;
    m.count_mapping = m.count.draw_count_plot(series, m.plot_options(t));
    m.count_mapping.area.x += plot_area.x;
    m.count_mapping.area.y += plot_area.y;
    m.count.copy_to(m.frame, int(plot_area.x), int(plot_area.y));
    if (m.orbit) {
        m.orbit->draw_orbit(series, {});
        m.orbit->copy_to(m.frame, int(m.layout.orbit.x), int(m.layout.orbit.y));
    }
    m.caption.draw_text_line(caption.text());
    m.caption.copy_to(m.frame, int(m.layout.caption.x), int(m.layout.caption.y));
    return m.frame;
}

Image compose_movie_frame(const Image& view3d, const CountSeries& series_so_far, double t,
                          const Caption& caption, const LayoutOptions& options) {
    MovieFrameComposer composer(options);
    return composer.compose(view3d, series_so_far, t, caption);
}

} // namespace granclock
