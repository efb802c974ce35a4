#include "granclock/movie_frame.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace granclock;

namespace {

Image filled(int w, int h, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
    Image image(w, h);
    for (int i = 0; i < w * h; ++i) {
        image.rgba[4 * i] = r;
        image.rgba[4 * i + 1] = g;
        image.rgba[4 * i + 2] = b;
        image.rgba[4 * i + 3] = 255;
    }
    return image;
}

CountSeries ramp(double until) {
    CountSeries series;
    for (double t = 0; t <= until; t += 1)
        series.append_fractions(t, {t / 1000, 1 - t / 1000, 0.3, 0.7});
    return series;
}

bool same_colour(const std::uint8_t* p, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
    return p[0] == r && p[1] == g && p[2] == b && p[3] == 255;
}

bool reddish(const std::uint8_t* p) {
    return p[0] > 150 && p[1] < 90 && p[2] < 90;
}

} // namespace

TEST_CASE("movie layout: view left, plots right, caption below, no overlap", "[video]") {
    LayoutOptions o;
    o.orbit_panel = true;
    const MovieLayout layout = movie_layout(o);
    CHECK(layout.view.x == 0);
    CHECK(layout.view.width + layout.count_plot.width == o.width);
    CHECK(layout.count_plot.x == layout.view.width);
    CHECK(layout.orbit.y == layout.count_plot.height);
    CHECK(layout.orbit.y + layout.orbit.height == layout.caption.y);
    CHECK(layout.caption.y + layout.caption.height == o.height);
    CHECK(layout.view.height == layout.caption.y);
    o.orbit_panel = false;
    CHECK(movie_layout(o).orbit.width == 0);
    CHECK(movie_layout(o).count_plot.height == layout.caption.y);
}

TEST_CASE("a composed frame holds the 3D view, the plot with its cursor and the caption",
          "[video]") {
    LayoutOptions o;
    o.width = 960;
    o.height = 540;
    o.duration = 1000;
    MovieFrameComposer composer(o);
    const MovieLayout& layout = composer.layout();
    const Image view = filled(int(layout.view.width), int(layout.view.height), 10, 90, 200);
    Caption caption{412.5, "<i>V</i><sub>b</sub> = 0.72", 19, 400, "OSC"};
    CHECK_THAT(caption.text(), Catch::Contains("412.5") && Catch::Contains("0.72") &&
                                   Catch::Contains("19") && Catch::Contains("400") &&
                                   Catch::Contains("OSC"));
    const Image& frame = composer.compose(view, ramp(412.5), 412.5, caption);
    REQUIRE(frame.width == 960);
    REQUIRE(frame.height == 540);
    // The view is copied untouched.
    for (int y = 0; y < int(layout.view.height); y += 37)
        for (int x = 0; x < int(layout.view.width); x += 41)
            REQUIRE(same_colour(frame.pixel(x, y), 10, 90, 200));
    // The time axis spans the whole run and the cursor stands at t.
    const DataToDevice& map = composer.count_plot_mapping();
    CHECK(map.x_min == 0);
    CHECK(map.x_max == 1000);
    CHECK(map.area.x > layout.count_plot.x);
    const int cursor_x = int(map(412.5, 0).x);
    const int mid_y = int(map.area.y + map.area.height * 0.4);
    CHECK((reddish(frame.pixel(cursor_x, mid_y)) || reddish(frame.pixel(cursor_x + 1, mid_y))));
    // n_{1l} = t / 1000 is drawn dark at its value.
    const Point on_curve = map(200, 0.2);
    int darkest = 255;
    for (int dy = -3; dy <= 3; ++dy)
        darkest = std::min<int>(darkest, frame.pixel(int(on_curve.x), int(on_curve.y) + dy)[1]);
    CHECK(darkest < 80);
    // The caption line carries text (dark pixels) on white.
    int dark = 0;
    for (int y = int(layout.caption.y); y < o.height; ++y)
        for (int x = 0; x < o.width / 3; ++x)
            dark += frame.pixel(x, y)[0] < 100;
    CHECK(dark > 100);
    CHECK(same_colour(frame.pixel(o.width - 2, o.height - 2), 255, 255, 255));
}

TEST_CASE("a 3D view of another size is scaled to fit, keeping its aspect", "[video]") {
    LayoutOptions o;
    o.width = 800;
    o.height = 480;
    o.plot_window = 100;
    MovieFrameComposer composer(o);
    const MovieLayout& layout = composer.layout();
    const Image wide = filled(200, 50, 250, 250, 0); // much wider than the view area
    const Image& frame = composer.compose(wide, ramp(150), 150, {});
    const int cx = int(layout.view.width / 2), cy = int(layout.view.height / 2);
    CHECK(same_colour(frame.pixel(cx, cy), 250, 250, 0));
    CHECK(same_colour(frame.pixel(cx, 2), 0, 0, 0)); // letterbox above
    // A trailing window of 100 ending at t = 150.
    CHECK(composer.count_plot_mapping().x_min == 50);
    CHECK(composer.count_plot_mapping().x_max == 150);
}
