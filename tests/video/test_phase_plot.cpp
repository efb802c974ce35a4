// The curve plot of phase_plot.hpp on its own page: points where their values say.
#include "granclock/phase_plot.hpp"
#include "granclock/png.hpp"

#include "scratch_folder.hpp"
#include "synthetic.hpp"

#include <catch2/catch.hpp>

using namespace granclock;

TEST_CASE("curve plot: each point is drawn where its values say, the y axis around the data",
          "[plot]") {
    const test::ScratchFolder scratch("video-curve-plot");
    const std::filesystem::path& folder = scratch.path();
    PeriodPlot plot;
    plot.curves.push_back({"one curve", {{1, 40}, {2, 42}, {3, 43}}, {}, {}});
    plot.x_label = "log<sub>10</sub> cost";
    plot.y_label = "PSNR (dB)";
    plot.y_from_zero = false;
    const std::string path = (folder / "curve.png").string();
    const DataToDevice map = save_curve_plot(path, plot);
    const Image image = read_png(path);
    // The map is in the file's units: pixels of a PNG (300 dpi).
    CHECK(image.width == int(FigureSize{}.width_pt * 300.0 / 72.0 + 0.5));
    CHECK(map.area.x + map.area.width < image.width);
    CHECK(map.y_min > 35); // spans the data, not 0..43
    CHECK(map.y_max < 45);
    for (const Point& p : plot.curves[0].points) {
        const Point at = map(p.x, p.y);
        const std::uint8_t* rgba = image.pixel(int(at.x), int(at.y));
        INFO("point " << p.x << ", " << p.y);
        CHECK(int(rgba[2]) > 150); // the single curve's colour: blue
        CHECK(int(rgba[0]) < 100);
    }
    // Below the curve, between its first two points: the white of the plot.
    const Point empty = map(1.5, 40);
    const std::uint8_t* rgba = image.pixel(int(empty.x), int(empty.y));
    CHECK(int(rgba[0]) == 255);
    CHECK(int(rgba[1]) == 255);
}

TEST_CASE("curve plot: the legend's marker top right, or bottom right when asked", "[plot]") {
    const test::ScratchFolder scratch("video-curve-legend");
    const std::filesystem::path& folder = scratch.path();
    PeriodPlot plot;
    plot.curves.push_back({"one curve", {{0, 0}, {1, 1}}, {}, {}});
    const double font = 9.0 * 300.0 / 72.0; // 9 pt at 300 dpi, in pixels
    auto blue_at = [&](const std::string& name, bool legend_below, bool top) {
        plot.legend_below = legend_below;
        const std::string path = (folder / name).string();
        const DataToDevice map = save_curve_plot(path, plot);
        const double x = map.area.x + map.area.width - 0.5 * font;
        const double y = top ? map.area.y + font : map.area.y + map.area.height - font;
        const Image image = read_png(path);
        const std::uint8_t* rgba = image.pixel(int(x), int(y));
        return rgba[2] > 150 && rgba[0] < 100;
    };
    CHECK(blue_at("top.png", false, true));
    CHECK_FALSE(blue_at("top.png", false, false));
    CHECK(blue_at("below.png", true, false));
    CHECK_FALSE(blue_at("below.png", true, true));
}
