// Error against cost: a few series of points on log-log axes (or a linear x axis), each
// joined by a line and marked, with a legend and optional horizontal reference lines
// (e.g. a 5% error).
#pragma once

#include "granclock/plot.hpp"

#include <string>
#include <vector>

namespace granclock {

struct LogLogSeries {
    std::string label;         // Pango markup, in the legend
    std::vector<Point> points; // x, y > 0; others are left out
    bool dashed = false;       // e.g. estimated errors dashed beside measured spreads
    int mark = 0;              // 0 disc, 1 square, 2 triangle, 3 diamond; -1 none (a line)
};

struct LogLogPlot {
    std::vector<LogLogSeries> series;
    std::vector<double> references; // y values drawn as thin gray lines
    bool linear_x = false;          // x linear, y logarithmic (an exponential is a line)
    bool legend_below = false;      // lower right, where falling data leave room; else top right
    std::string x_label, y_label, title;
};

// As the other figure files: PDF, SVG or PNG by the extension.
void save_loglog_plot(const std::string& path, const LogLogPlot& plot, FigureSize size = {});

} // namespace granclock
