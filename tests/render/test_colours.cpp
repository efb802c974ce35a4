// Colours: parsing, the colour scale, and the scene keys of [camera], [colours], [stills].
#include "granclock/render_scene.hpp"

#include <catch2/catch.hpp>

#include <stdexcept>

using namespace granclock;
using namespace granclock::render;

TEST_CASE("colours parse from #rrggbb") {
    const Rgb c = parse_colour("#ff8000");
    CHECK(c.r == Approx(1.0));
    CHECK(c.g == Approx(128.0 / 255.0));
    CHECK(c.b == Approx(0.0));
    CHECK(parse_colour("0a0B0c") == Rgb{10 / 255.0f, 11 / 255.0f, 12 / 255.0f});
    for (const char* bad : {"", "#fff", "#gg0000", "red", "#1234567"})
        CHECK_THROWS_AS(parse_colour(bad), std::invalid_argument);
}

TEST_CASE("the colour scale runs from dark violet to bright yellow, brighter all the way") {
    const Rgb low = colour_map(0.0), high = colour_map(1.0);
    CHECK(low.b > low.g); // violet
    CHECK(high.r > 0.9f); // yellow
    CHECK(high.b < 0.2f);
    auto luminance = [](Rgb c) { return 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b; };
    for (double t = 0.0; t < 1.0; t += 0.01)
        CHECK(luminance(colour_map(t + 0.01)) > luminance(colour_map(t)));
    CHECK(colour_map(-3.0) == low);
    CHECK(colour_map(7.0) == high);
}

TEST_CASE("the colour scale is matplotlib's viridis, entry for entry") {
    // Entries 0, 64, 128, 191 and 255 of matplotlib's published 256-entry table.
    const std::pair<int, Rgb> published[] = {{0, {0.267004f, 0.004874f, 0.329415f}},
                                             {64, {0.229739f, 0.322361f, 0.545706f}},
                                             {128, {0.127568f, 0.566949f, 0.550556f}},
                                             {191, {0.360741f, 0.785964f, 0.387814f}},
                                             {255, {0.993248f, 0.906157f, 0.143936f}}};
    for (const auto& [entry, colour] : published) {
        const Rgb ours = colour_map(entry / 255.0);
        INFO("entry " << entry);
        CHECK(ours.r == Approx(colour.r).margin(1e-6));
        CHECK(ours.g == Approx(colour.g).margin(1e-6));
        CHECK(ours.b == Approx(colour.b).margin(1e-6));
    }
}

TEST_CASE("scene keys set the camera, the colours and the stills") {
    SceneReader reader(R"(
[camera]
preset = "front"
fov = 25
[colours]
small = "#ff0000"
by = "height"
range = [0, 40]
[stills]
times = [300, 100.5]
width = 640
height = 480
samples = 16
folder = "figs"
)",
                       "test.toml");
    const Stills stills = read_stills(reader);
    CHECK_NOTHROW(reader.finish());
    const RenderOptions& o = stills.options;
    CHECK(o.camera.azimuth_degrees == front_camera().azimuth_degrees);
    CHECK(o.camera.fov_y_degrees == 25.0);
    CHECK(o.colours.small == Rgb{1.0f, 0.0f, 0.0f});
    CHECK(o.colours.large == Colours{}.large);
    CHECK(o.colours.by == ColourBy::Height);
    CHECK(o.colours.range == std::array<double, 2>{0.0, 40.0});
    CHECK(o.width == 640);
    CHECK(o.samples == 16);
    CHECK(stills.times == std::vector<double>{100.5, 300.0});
    CHECK(stills.path_for("fig1", 100.5) == "figs/fig1_t100.5.png");
}

TEST_CASE("bad render keys are errors naming the key") {
    auto error_of = [](const std::string& text) {
        SceneReader reader(text, "s.toml");
        try {
            read_stills(reader);
        } catch (const InputError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    CHECK_THAT(error_of("[colours]\nwall = \"blue\"\n"), Catch::Contains("colours.wall"));
    CHECK_THAT(error_of("[camera]\npreset = \"top\"\n"), Catch::Contains("camera.preset"));
    CHECK_THAT(error_of("[camera]\neye = [0, 0, 1]\n"), Catch::Contains("camera.target"));
    CHECK_THAT(error_of("[stills]\nsamples = 3\n"), Catch::Contains("stills.samples"));
    CHECK_THAT(error_of("[stills]\nsamples = 12\n"), Catch::Contains("1, 2, 4, 8 or 16"));
    CHECK_THAT(error_of("[stills]\nsamples = 32\n"), Catch::Contains("stills.samples"));
    CHECK_THAT(error_of("[stills]\ntimes = [-1]\n"), Catch::Contains("stills.times"));
    CHECK_THAT(error_of("[colours]\nrange = [5, 1]\n"), Catch::Contains("colours.range"));
}
