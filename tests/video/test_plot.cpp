#include "granclock/errors.hpp"
#include "granclock/plot.hpp"

#include "scratch_folder.hpp"
#include "synthetic.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>

using namespace granclock;

namespace {

constexpr double kPeriod = 400;

double small_left(double t) {
    return 0.5 + 0.4 * std::sin(2 * M_PI * t / kPeriod);
}

// One sample per time unit of a known oscillation: n_{1l} a sine, the rest complementary
// or constant.
CountSeries sine_series() {
    CountSeries series;
    for (int i = 0; i <= 400; ++i) {
        const double t = i;
        series.append_fractions(t, {small_left(t), 1 - small_left(t), 0.2, 0.8});
    }
    return series;
}

int luminance(const Image& image, int x, int y) {
    return image.pixel(x, y)[1];
}

bool is_red(const std::uint8_t* p) {
    return p[0] > 150 && p[1] < 90 && p[2] < 90;
}

// Rows of the image inside the axes, away from the frame lines.
struct Column {
    int top, bottom;
};
Column inner_rows(const DataToDevice& map) {
    return {int(map.area.y) + 4, int(map.area.y + map.area.height) - 4};
}

} // namespace

TEST_CASE("count plot: a known curve's pixels land where its values say", "[plot]") {
    PlotCanvas canvas(800, 500);
    CountPlotOptions options;
    options.show_legend = false;
    const DataToDevice map = canvas.draw_count_plot(sine_series(), options);
    const Image image = canvas.to_image();
    REQUIRE(map.x_min == 0);
    REQUIRE(map.x_max == 400);

    const auto rows = inner_rows(map);
    // Steepest slope of n_{1l} in pixels per pixel, for the tolerance across a column.
    const double slope = 0.4 * 2 * M_PI / kPeriod * (map.area.height / (map.y_max - map.y_min)) /
                         (map.area.width / (map.x_max - map.x_min));
    const double tolerance = 4 + 2 * slope;
    int checked = 0;
    for (double t = 10; t < 390; t += 11) {
        const int x = int(map(t, 0).x);
        const double dark_y = map(t, small_left(t)).y;
        const double gray_y = map(t, 1 - small_left(t)).y;
        const double dashed_y = map(t, 0.2).y;
        // Where a dashed curve crosses a solid one the later drawn covers the other.
        if (std::abs(small_left(t) - 0.8) < 0.05 || std::abs(small_left(t) - 0.2) < 0.05) continue;
        bool found_dark = false, found_gray = false;
        for (int y = rows.top; y <= rows.bottom; ++y) {
            const int v = luminance(image, x, y);
            if (v < 60) { // dark: n_{1l} (solid) or n_{2l} (dashed at 0.2)
                const bool on_curve = std::abs(y - dark_y) <= tolerance;
                const bool on_dashed = std::abs(y - dashed_y) <= 3;
                CHECK((on_curve || on_dashed));
                found_dark |= on_curve;
            }
            if (std::abs(v - 153) < 20 && std::abs(y - gray_y) <= tolerance) found_gray = true;
        }
        CHECK(found_dark);
        CHECK(found_gray);
        ++checked;
    }
    CHECK(checked > 25);
}

TEST_CASE("count plot: line styles follow Fig. 2 (dark/gray, solid/dashed)", "[plot]") {
    CountSeries flat;
    for (int i = 0; i <= 100; ++i)
        flat.append_fractions(i, {0.85, 0.6, 0.4, 0.15});
    PlotCanvas canvas(900, 600);
    CountPlotOptions options;
    options.show_legend = false;
    const DataToDevice map = canvas.draw_count_plot(flat, options);
    const Image image = canvas.to_image();
    // Share of the pixels along each curve's row that have the curve's gray level.
    auto coverage = [&](double value, int level) {
        const int y = int(std::lround(map(0, value).y));
        int hits = 0, total = 0;
        for (int x = int(map.area.x) + 5; x < int(map.area.x + map.area.width) - 5; ++x, ++total)
            for (int dy = -1; dy <= 1; ++dy)
                if (std::abs(luminance(image, x, y + dy) - level) < 25) {
                    ++hits;
                    break;
                }
        return double(hits) / total;
    };
    CHECK(coverage(0.85, 26) > 0.97); // n_{1l}: dark solid
    CHECK(coverage(0.6, 153) > 0.97); // n_{1r}: gray solid
    const double dark_dashed = coverage(0.4, 26);
    const double gray_dashed = coverage(0.15, 153);
    CHECK(dark_dashed > 0.45);
    CHECK(dark_dashed < 0.85);
    CHECK(gray_dashed > 0.45);
    CHECK(gray_dashed < 0.85);
    CHECK(coverage(0.5, 26) < 0.02); // nothing where no curve is
}

TEST_CASE("count plot: cursor, time window and RGBA channel order", "[plot]") {
    PlotCanvas canvas(640, 400);
    CountPlotOptions options;
    options.t_min = 100;
    options.t_max = 300;
    options.show_cursor = true;
    options.cursor_time = 250;
    const DataToDevice map = canvas.draw_count_plot(sine_series(), options);
    CHECK(map.x_min == 100);
    CHECK(map.x_max == 300);
    const Image image = canvas.to_image();
    const auto rows = inner_rows(map);
    auto red_share = [&](int x) {
        int red = 0;
        for (int y = rows.top; y <= rows.bottom; ++y)
            red += is_red(image.pixel(x, y));
        return double(red) / (rows.bottom - rows.top + 1);
    };
    const int cursor_x = int(map(250, 0).x);
    CHECK(std::max(red_share(cursor_x), red_share(cursor_x + 1)) > 0.8);
    CHECK(red_share(int(map(150, 0).x)) == 0);
    // The cursor is (0.8, 0.15, 0.1): red first in the bytes, opaque.
    const std::uint8_t* p = image.pixel(cursor_x, (rows.top + rows.bottom) / 2);
    if (!is_red(p)) p = image.pixel(cursor_x + 1, (rows.top + rows.bottom) / 2);
    CHECK(int(p[0]) == Approx(204).margin(8));
    CHECK(int(p[2]) == Approx(26).margin(8));
    CHECK(int(p[3]) == 255);
    // Outside the axes the canvas is white.
    const std::uint8_t* corner = image.pixel(1, 1);
    CHECK((corner[0] == 255 && corner[1] == 255 && corner[2] == 255 && corner[3] == 255));
}

TEST_CASE("counts become fractions n_{i,sigma} = N_{i,sigma} / N_i", "[plot]") {
    CountSeries series;
    series.append_counts(2.5, {300, 5}, {80, 15});
    REQUIRE(series.size() == 1);
    CHECK(series.n[kN1Left][0] == Approx(300.0 / 380));
    CHECK(series.n[kN1Right][0] == Approx(80.0 / 380));
    CHECK(series.n[kN2Left][0] == Approx(5.0 / 20));
    CHECK(series.n[kN2Right][0] == Approx(15.0 / 20));
    series.append_counts(3, {10, 0}, {0, 0});
    CHECK(series.n[kN2Left][1] == 0);
}

TEST_CASE("orbit plot: square axes in the n_1r-n_2r plane, the orbit where it should be",
          "[plot]") {
    CountSeries circle;
    for (int i = 0; i <= 360; ++i) {
        const double a = i * M_PI / 180;
        const double n1r = 0.5 + 0.3 * std::cos(a), n2r = 0.5 + 0.3 * std::sin(a);
        circle.append_fractions(i, {1 - n1r, n1r, 1 - n2r, n2r});
    }
    PlotCanvas canvas(500, 500);
    OrbitPlotOptions options;
    options.mark_last_point = false;
    const DataToDevice map = canvas.draw_orbit(circle, options);
    CHECK(map.area.width == Approx(map.area.height));
    const Image image = canvas.to_image();
    auto darkest_near = [&](Point p) {
        int darkest = 255;
        for (int dy = -2; dy <= 2; ++dy)
            for (int dx = -2; dx <= 2; ++dx)
                darkest = std::min(darkest, luminance(image, int(p.x) + dx, int(p.y) + dy));
        return darkest;
    };
    CHECK(darkest_near(map(0.8, 0.5)) < 80);
    CHECK(darkest_near(map(0.5, 0.8)) < 80);
    CHECK(darkest_near(map(0.5, 0.2)) < 80);
    CHECK(darkest_near(map(0.5, 0.5)) == 255);
    CHECK(darkest_near(map(0.65, 0.65)) == 255);
}

TEST_CASE("plot files: PDF, SVG and PNG by extension, written whole", "[plot]") {
    const test::ScratchFolder scratch("video-plots");
    const std::filesystem::path& folder = scratch.path();
    const CountSeries series = sine_series();
    FlowPlot flow;
    for (int i = 1; i < 10; ++i)
        for (int j = 1; j < 10; ++j)
            flow.field.push_back({{i / 10.0, j / 10.0}, {0.5 - i / 10.0, 0.5 - j / 10.0}});
    flow.small_nullcline = {{{0, 0.5}, {1, 0.5}}};
    flow.large_nullcline = {{{0.5, 0}, {0.5, 1}}};
    flow.trajectories = {{{0.1, 0.1}, {0.3, 0.35}, {0.5, 0.5}}};
    flow.fixed_points = {{{0.5, 0.5}, "O", true}};

    auto head = [](const std::filesystem::path& path, std::size_t n) {
        std::ifstream in(path, std::ios::binary);
        std::string bytes(n, '\0');
        in.read(bytes.data(), std::streamsize(n));
        return bytes;
    };
    save_count_plot((folder / "counts.pdf").string(), series);
    save_count_plot((folder / "counts.svg").string(), series);
    save_count_plot((folder / "counts.png").string(), series);
    save_orbit((folder / "orbit.pdf").string(), series);
    save_flow_plot((folder / "flow.svg").string(), flow);
    CHECK(head(folder / "counts.pdf", 5) == "%PDF-");
    CHECK(head(folder / "counts.svg", 400).find("<svg") != std::string::npos);
    CHECK(head(folder / "counts.png", 8) == "\x89PNG\r\n\x1a\n");
    CHECK(head(folder / "orbit.pdf", 5) == "%PDF-");
    CHECK(head(folder / "flow.svg", 400).find("<svg") != std::string::npos);
    // 5 x 3.5 inches at 300 dpi: width and height in the PNG header, big-endian, and the
    // 300 dpi in the pHYs chunk, as pixels per metre (300 / 0.0254), metre the unit.
    const std::string png = head(folder / "counts.png", 256);
    auto be32 = [&](std::size_t at) {
        return (std::uint8_t(png[at]) << 24) | (std::uint8_t(png[at + 1]) << 16) |
               (std::uint8_t(png[at + 2]) << 8) | std::uint8_t(png[at + 3]);
    };
    CHECK(be32(16) == 1500);
    CHECK(be32(20) == 1050);
    const std::size_t phys = png.find("pHYs");
    REQUIRE(phys != std::string::npos);
    CHECK(be32(phys + 4) == 11811);
    CHECK(be32(phys + 8) == 11811);
    CHECK(png[phys + 12] == 1);
    for (const auto& entry : std::filesystem::directory_iterator(folder))
        CHECK(entry.path().extension() != ".partial");
    CHECK_THROWS_AS(save_count_plot((folder / "counts.jpg").string(), series), InputError);
    CHECK_FALSE(std::filesystem::exists(folder / "counts.jpg"));
}
