// Plots in the paper's style, drawn with Cairo and Pango: the population curves
// (Fig. 2), the orbit in the n_{1r}-n_{2r} plane (Fig. 4b) and the flow diagram
// (Fig. 3). Each plot can be drawn into a region of an Image (movie panels) or written
// as a PDF, SVG or PNG file for papers.
#pragma once

#include "granclock/image.hpp"

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace granclock {

// The four populations in the order of the paper's legend.
enum Population : int { kN1Left = 0, kN1Right = 1, kN2Left = 2, kN2Right = 3 };
inline constexpr int kPopulationCount = 4;

// Fractions n_{i,sigma}(t) = N_{i,sigma} / N_i, one entry per sample.
struct CountSeries {
    std::vector<double> time;
    std::array<std::vector<double>, kPopulationCount> n;

    // Adds one sample from counts (as in granclock::Counts: left and right per species).
    // A species with no spheres gets fractions of 0.
    void append_counts(double t, std::array<int, 2> left, std::array<int, 2> right);
    void append_fractions(double t, std::array<double, kPopulationCount> fractions);
    std::size_t size() const { return time.size(); }
    bool empty() const { return time.empty(); }
};

struct Point {
    double x = 0;
    double y = 0;
};
using Polyline = std::vector<Point>;

// A rectangle in device units (pixels for images, points for files); y grows downwards.
struct Rect {
    double x = 0;
    double y = 0;
    double width = 0;
    double height = 0;
};

// How data coordinates map to device units inside a plot's axes: linear in both,
// y up. Returned by every draw call so that callers (and tests) can find a value's pixel.
struct DataToDevice {
    Rect area; // the axes' inner rectangle
    double x_min = 0, x_max = 1, y_min = 0, y_max = 1;

    Point operator()(double x, double y) const {
        return {area.x + (x - x_min) / (x_max - x_min) * area.width,
                area.y + (y_max - y) / (y_max - y_min) * area.height};
    }
};

struct CountPlotOptions {
    // Time axis range; when t_max <= t_min it spans the data.
    double t_min = 0;
    double t_max = 0;
    bool show_cursor = false;
    double cursor_time = 0;
    bool show_legend = true;
    std::string title; // Pango markup; empty: none
};

struct OrbitPlotOptions {
    bool mark_last_point = true; // the current state, in movies
    // Moving average over this many time units (0: the raw samples), said in a caption
    // above the axes (with the last point's dot, when marked): integer counts make the
    // raw orbit a staircase.
    double smoothing = 0;
    std::string title;
};

// Each sample replaced by the mean of the samples within window / 2 of its time.
CountSeries moving_average(const CountSeries& series, double window);

// Fig. 3: a direction field with both nullclines and a few trajectories, in the
// n_{1r}-n_{2r} plane. The flux model fills it; all coordinates are fractions in [0, 1].
struct FlowArrow {
    Point at;      // (n_{1r}, n_{2r})
    Point towards; // (dn_{1r}/dt, dn_{2r}/dt); only the direction is drawn
};
struct PlotFixedPoint {
    Point at;
    std::string label; // e.g. "A", "B", "O"
    bool stable = true;
};
struct FlowPlot {
    std::vector<FlowArrow> field;
    std::vector<Polyline> small_nullcline; // dn_{1l}/dt = 0, dashed
    std::vector<Polyline> large_nullcline; // dn_{2r}/dt = 0, dash-dot
    std::vector<Polyline> trajectories;    // gray
    std::vector<PlotFixedPoint> fixed_points;
    std::string title;
};

// The rate of passage through the hole measured against a model's (granclock flux), on
// log-log axes: one point per population bin and species, with the line measured =
// scale * model and, dashed, measured = model.
struct FluxComparison {
    std::array<std::vector<Point>, 2> rates; // per species: (model rate, measured rate), > 0
    double scale = 0;                        // 0: no fitted line
    std::string title;
};

// A Cairo image surface kept from frame to frame, so that movie panels allocate
// nothing per frame. Draw calls clear the canvas to white first.
class PlotCanvas {
  public:
    // font_size in pixels; 0: from the canvas size. Lines scale with it.
    PlotCanvas(int width, int height, double font_size = 0);
    PlotCanvas(PlotCanvas&&) noexcept;
    PlotCanvas& operator=(PlotCanvas&&) noexcept;
    ~PlotCanvas();

    int width() const;
    int height() const;

    DataToDevice draw_count_plot(const CountSeries& series, const CountPlotOptions& options);
    DataToDevice draw_orbit(const CountSeries& series, const OrbitPlotOptions& options);
    DataToDevice draw_flow_plot(const FlowPlot& diagram);
    // One line of Pango markup, left-aligned and centred vertically (movie captions).
    void draw_text_line(const std::string& markup);

    // Copies the canvas into `target` with its top-left corner at (x, y), converting
    // Cairo's premultiplied native-endian ARGB32 into straight RGBA bytes.
    void copy_to(Image& target, int x, int y) const;
    Image to_image() const;

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

// Files for papers: the format follows the extension (.pdf, .svg: vector; .png: 300 dpi,
// stored in its pHYs chunk).
// width_pt and height_pt give the page in points (1/72 inch); fonts are 9 pt.
// Written to PATH.partial and renamed when complete; InputError for another extension.
struct FigureSize {
    double width_pt = 360;  // 5 inches
    double height_pt = 252; // 3.5 inches
};
// The figures' own sizes beside the default: a square panel (orbit, flow diagram, flux
// comparison), and two count plots stacked (the paper's Fig. 2, the model below the run).
inline constexpr FigureSize kSquareFigure{252, 252};
inline constexpr FigureSize kStackedCountsFigure{360, 432};
void save_count_plot(const std::string& path, const CountSeries& series,
                     const CountPlotOptions& options = {}, FigureSize size = {});
// Count plots stacked on one page, each a share of its height (the paper's Fig. 2: the
// simulation above, the flux model below). Returns where data go in each.
struct CountPanel {
    CountSeries series;
    CountPlotOptions options;
};
std::vector<DataToDevice> save_count_plots(const std::string& path,
                                           const std::vector<CountPanel>& panels,
                                           FigureSize size = kStackedCountsFigure);
void save_orbit(const std::string& path, const CountSeries& series,
                const OrbitPlotOptions& options = {}, FigureSize size = kSquareFigure);
void save_flow_plot(const std::string& path, const FlowPlot& diagram,
                    FigureSize size = kSquareFigure);
void save_flux_comparison(const std::string& path, const FluxComparison& comparison,
                          FigureSize size = kSquareFigure);

} // namespace granclock
