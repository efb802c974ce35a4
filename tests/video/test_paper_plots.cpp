// Plots for papers: a smoothed orbit that says what it shows, legends beside the data,
// colour-blind safe state colours, Fig. 2 with the model below, the one-axis sweep.
#include "granclock/phase_plot.hpp"
#include "granclock/plot.hpp"
#include "granclock/png.hpp"

#include "scratch_folder.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace granclock;

namespace {

// Integer counts of 20 large spheres: n_2r moves in steps of 0.05, the staircase.
CountSeries staircase() {
    CountSeries series;
    for (int i = 0; i <= 1000; ++i) {
        const double phase = 2 * M_PI * i / 500.0;
        const int large = static_cast<int>(std::lround(10 + 8 * std::sin(phase)));
        const int small = static_cast<int>(std::lround(190 + 150 * std::cos(phase)));
        series.append_counts(i, {380 - small, 20 - large}, {small, large});
    }
    return series;
}

bool coloured(const std::uint8_t* p) {
    return std::abs(int(p[0]) - int(p[1])) > 40 || std::abs(int(p[1]) - int(p[2])) > 40;
}

int ink_rows(const Image& image, double x0, double x1, double y0, double y1) {
    int ink = 0;
    for (int y = int(y0); y < int(y1); ++y)
        for (int x = int(x0); x < int(x1); ++x)
            ink += image.pixel(x, y)[0] < 128 ? 1 : 0;
    return ink;
}

} // namespace

TEST_CASE("moving_average replaces each sample by the mean of its window") {
    CountSeries series;
    for (int i = 0; i < 10; ++i)
        series.append_fractions(i, {double(i % 2), 0, 0, 0});
    const CountSeries smooth = moving_average(series, 2.0); // samples i-1, i, i+1
    REQUIRE(smooth.size() == series.size());
    CHECK(smooth.n[0][0] == Approx(0.5));     // the first has one neighbour
    CHECK(smooth.n[0][4] == Approx(2.0 / 3)); // 1, 0, 1 at t = 3, 4, 5
    CHECK(smooth.n[0][5] == Approx(1.0 / 3)); // 0, 1, 0
    CHECK(smooth.n[0][9] == Approx(0.5));     // the last has one neighbour
    CHECK(smooth.time == series.time);
    // The staircase's steps of 0.05 become small ones.
    const CountSeries steps = staircase();
    const CountSeries smoothed = moving_average(steps, 20);
    double largest = 0;
    for (std::size_t i = 1; i < smoothed.size(); ++i)
        largest =
            std::max(largest, std::abs(smoothed.n[kN2Right][i] - smoothed.n[kN2Right][i - 1]));
    CHECK(largest < 0.01);
}

TEST_CASE("a file's orbit is smoothed, captioned above the axes, with no unexplained dot") {
    const test::ScratchFolder scratch("plot-orbit");
    OrbitPlotOptions options;
    options.mark_last_point = false;
    options.smoothing = 20;
    PlotCanvas canvas(600, 640, 14);
    const DataToDevice map = canvas.draw_orbit(staircase(), options);
    const Image image = canvas.to_image();
    // The caption's ink lies in the band above the axes.
    CHECK(ink_rows(image, map.area.x, map.area.x + map.area.width, 0, map.area.y - 2) > 100);
    int red = 0;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x)
            red += coloured(image.pixel(x, y)) ? 1 : 0;
    CHECK(red == 0); // black and gray only: the red dot is gone
    OrbitPlotOptions raw;
    raw.mark_last_point = false;
    const DataToDevice bare = canvas.draw_orbit(staircase(), raw);
    CHECK(bare.area.y < map.area.y); // no caption: no band reserved
}

TEST_CASE("Fig. 2 on one page: two count plots, the second below the first") {
    const test::ScratchFolder scratch("plot-fig2");
    const std::string path = scratch.file("fig2.png");
    CountPlotOptions above, below;
    above.title = "simulation";
    below.title = "flux model";
    const auto maps = save_count_plots(path, {{staircase(), above}, {staircase(), below}});
    REQUIRE(maps.size() == 2);
    CHECK(maps[1].area.y > maps[0].area.y + maps[0].area.height);
    CHECK(maps[0].area.x == Approx(maps[1].area.x));
    const Image image = read_png(path);
    CHECK(image.height == int(432 * 300.0 / 72.0 + 0.5));
    CHECK(maps[1].area.y + maps[1].area.height < image.height);
}

TEST_CASE("the one-axis sweep: Okabe-Ito state marks, periods with error bars, legend beside") {
    const test::ScratchFolder scratch("plot-sweep-line");
    SweepLineFigure figure;
    const std::vector<std::string> states{"OSC", "d-OSC", "s-HOM", "ASC", "HOM"};
    for (std::size_t k = 0; k < states.size(); ++k)
        figure.states.marks.push_back({{0.4 + 0.05 * double(k), 1.0}, states[k], 1.0});
    figure.periods.curves.push_back({"simulation", {{0.4, 8000}, {0.45, 9000}}, {800, 900}, {}});
    figure.periods.legend_beside = true;
    const std::string path = scratch.file("line.png");
    const SweepLineMaps maps = save_sweep_line_figure(path, figure);
    const Image image = read_png(path);
    // Each filled state's mark has its palette colour: OSC vermillion, d-OSC orange,
    // s-HOM blue.
    const std::array<std::array<int, 3>, 3> expected{{{213, 94, 0}, {230, 159, 0}, {0, 114, 178}}};
    for (std::size_t k = 0; k < expected.size(); ++k) {
        const Point at = maps.states(figure.states.marks[k].at.x, 1.0);
        const std::uint8_t* p = image.pixel(int(at.x), int(at.y));
        INFO(states[k]);
        for (int c = 0; c < 3; ++c)
            CHECK(std::abs(int(p[c]) - expected[k][c]) < 12);
    }
    // The error bar reaches above the point; the legend's marker is right of the axes.
    const Point high = maps.periods(0.4, 8000 + 700);
    CHECK(coloured(image.pixel(int(high.x), int(high.y))));
    const double right = maps.periods.area.x + maps.periods.area.width;
    int legend = 0;
    for (int y = int(maps.periods.area.y); y < int(maps.periods.area.y + 60); ++y)
        for (int x = int(right) + 2; x < image.width; ++x)
            legend += coloured(image.pixel(x, y)) ? 1 : 0;
    CHECK(legend > 10);
}
