// Log-log plots of error against cost: what is drawn and what is left out.
#include "granclock/errors.hpp"
#include "granclock/loglog_plot.hpp"
#include "granclock/png.hpp"

#include "scratch_folder.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <limits>

using namespace granclock;

namespace {

Image drawn(const LogLogPlot& plot, const std::string& name) {
    const test::ScratchFolder folder("loglog");
    const std::string path = folder.file(name + ".png");
    save_loglog_plot(path, plot);
    return read_png(path);
}

long dark_pixels(const Image& image) {
    long n = 0;
    for (std::size_t i = 0; i < image.rgba.size(); i += 4)
        n += image.rgba[i] < 128;
    return n;
}

// An error falling as 1 / sqrt(duration), from 10^3 to 10^6.
LogLogSeries falling(bool dashed) {
    LogLogSeries s{"error", {}, dashed, 0};
    for (double x = 1e3; x <= 1e6; x *= 10)
        s.points.push_back({x, 1 / std::sqrt(x)});
    return s;
}

} // namespace

TEST_CASE("a log-log plot leaves out points it cannot place on log axes", "[plot]") {
    LogLogPlot clean;
    clean.series = {falling(false)};
    LogLogPlot with_bad = clean;
    for (const Point bad : {Point{0, 1}, Point{1e4, -1}, Point{1e4, std::nan("")},
                            Point{std::numeric_limits<double>::infinity(), 1}})
        with_bad.series[0].points.push_back(bad);
    const Image a = drawn(clean, "clean"), b = drawn(with_bad, "bad");
    REQUIRE(a.width == b.width);
    CHECK(a.rgba == b.rgba);
}

TEST_CASE("a log-log plot draws its series, dashed lighter than solid, at 300 dpi", "[plot]") {
    LogLogPlot empty;
    empty.x_label = "duration";
    empty.y_label = "error";
    LogLogPlot solid = empty, dashed = empty;
    solid.series = {falling(false)};
    dashed.series = {falling(true)};
    const Image none = drawn(empty, "empty"), line = drawn(solid, "solid"),
                dash = drawn(dashed, "dashed");
    CHECK(line.width == 1500); // 360 pt at 300 dpi
    CHECK(line.height == 1050);
    CHECK(dark_pixels(line) > dark_pixels(dash));
    CHECK(dark_pixels(dash) > dark_pixels(none));
}

TEST_CASE("a log-log plot refuses a file type it cannot write", "[plot]") {
    LogLogPlot plot;
    plot.series = {falling(false)};
    const test::ScratchFolder folder("loglog");
    CHECK_THROWS_AS(save_loglog_plot(folder.file("x.png.gif"), plot), InputError);
}
