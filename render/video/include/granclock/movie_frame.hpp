// The layout of one movie frame: the 3D view on the left, the count plot (Fig. 2
// style, cursor at the current time) on the right, optionally the n_{1r}-n_{2r} orbit
// under it, and a caption line along the bottom.
#pragma once

#include "granclock/image.hpp"
#include "granclock/plot.hpp"

#include <memory>
#include <string>

namespace granclock {

struct Caption {
    double time = 0;
    std::string drive;        // markup, e.g. "<i>V</i><sub>b</sub> = 0.72" (describe_drive)
    double psi = 0;           // N1 / N2
    int particles = 0;        // N
    std::string state;        // e.g. "OSC"; empty: left out
    std::string text() const; // Pango markup of the whole line
};

struct LayoutOptions {
    int width = 1920;
    int height = 1080;
    double panel_fraction = 0.42; // share of the width given to the plots
    bool orbit_panel = false;
    double plot_window = 0; // time span shown; 0: from 0 to max(duration, t)
    double duration = 0;    // the run's length, for a time axis that does not jump
};

// Where each part of the frame goes, in pixels of the frame.
struct MovieLayout {
    Rect view; // the 3D view: render it at exactly this size to avoid scaling
    Rect count_plot;
    Rect orbit; // zero size without the orbit panel
    Rect caption;
};
MovieLayout movie_layout(const LayoutOptions& options);

// Keeps every surface from frame to frame; one per thread.
class MovieFrameComposer {
  public:
    explicit MovieFrameComposer(const LayoutOptions& options);
    MovieFrameComposer(MovieFrameComposer&&) noexcept;
    MovieFrameComposer& operator=(MovieFrameComposer&&) noexcept;
    ~MovieFrameComposer();

    const MovieLayout& layout() const;
    // The 3D view is copied when it has the view's size and scaled to fit otherwise.
    // The returned image lives until the next call.
    const Image& compose(const Image& view3d, const CountSeries& series_so_far, double t,
                         const Caption& caption);
    // The count plot's data-to-pixel mapping of the last frame, in frame pixels.
    const DataToDevice& count_plot_mapping() const;

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

// One frame with a fresh composer: convenient, but allocates every call.
Image compose_movie_frame(const Image& view3d, const CountSeries& series_so_far, double t,
                          const Caption& caption, const LayoutOptions& options);

} // namespace granclock
