// Shared pieces of every plot: sizes that scale with the figure, text through Pango,
// and axes with ticks. Internal to granclock_plot.
#pragma once

#include "granclock/plot.hpp"

#include <cairo.h>
#include <pango/pangocairo.h>

#include <functional>
#include <string>
#include <vector>

namespace granclock::plot {

// Font size and line width in device units; everything else is a multiple of them.
struct Style {
    double font_size = 9;
    double line_width = 1.0;

    static Style for_print() { return {9.0, 1.0}; }
    static Style for_pixels(int width, int height, double font_size); // 0: from the size
};

enum class Anchor { TopCenter, TopLeft, MiddleRight, MiddleLeft, BottomCenter, Center };

// One Pango layout reused for all text drawn on one Cairo context.
class TextPainter {
  public:
    TextPainter(cairo_t* cr, double font_size);
    ~TextPainter();
    TextPainter(const TextPainter&) = delete;
    TextPainter& operator=(const TextPainter&) = delete;

    // Draws Pango markup with its anchor at (x, y); rotated by -90 degrees when vertical.
    void draw(const std::string& markup, double x, double y, Anchor anchor, bool vertical = false);
    Point size(const std::string& markup); // width, height in device units

  private:
    cairo_t* cr_;
    PangoLayout* layout_;
};

// Tick positions at 1, 2 or 5 times a power of ten, about `target` of them.
std::vector<double> nice_ticks(double min, double max, int target);
std::string tick_label(double value, double step);

struct AxesSpec {
    double x_min = 0, x_max = 1, y_min = 0, y_max = 1;
    std::string x_label, y_label, title; // Pango markup
    bool square = false;                 // equal device lengths per unit on both axes
    double top_reserve = 0;              // extra room above the axes (e.g. a legend row)
};

// Draws frame, ticks, tick labels and axis labels inside `outer`; returns the mapping
// of the inner area where data go.
DataToDevice draw_axes(cairo_t* cr, TextPainter& text, const Style& style, Rect outer,
                       const AxesSpec& spec);

void clip_to(cairo_t* cr, const Rect& area);
void set_gray(cairo_t* cr, double level);
void fill_white(cairo_t* cr, const Rect& area);

// The drawings themselves, into `outer` of any Cairo context.
DataToDevice draw_count_plot(cairo_t* cr, TextPainter& text, const Style& style, Rect outer,
                             const CountSeries& series, const CountPlotOptions& options);
DataToDevice draw_orbit(cairo_t* cr, TextPainter& text, const Style& style, Rect outer,
                        const CountSeries& series, const OrbitPlotOptions& options);
DataToDevice draw_flow_plot(cairo_t* cr, TextPainter& text, const Style& style, Rect outer,
                            const FlowPlot& diagram);
DataToDevice draw_flux_comparison(cairo_t* cr, TextPainter& text, const Style& style, Rect outer,
                                  const FluxComparison& comparison);

// Writes a figure file (PDF, SVG or PNG by the extension of `path`) drawn by `drawing`
// into the whole page; InputError for another extension.
using Drawing = std::function<void(cairo_t*, TextPainter&, const Style&, Rect)>;
void save_figure(const std::string& path, FigureSize size, const Drawing& drawing);

void stroke_polyline(cairo_t* cr, const DataToDevice& map, const Polyline& line);

} // namespace granclock::plot
