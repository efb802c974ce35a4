// Stills for papers: the strip's key clear of the boxes, the resolution stored in the
// PNG, the side view without perspective, a transparent background and panel labels.
#include "granclock/camera.hpp"
#include "granclock/errors.hpp"
#include "granclock/png.hpp"
#include "granclock/render.hpp"
#include "granclock/render_scene.hpp"

#include "scratch_folder.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <fstream>
#include <iterator>

using namespace granclock;
using namespace granclock::render;

namespace {

// Spheres on both sides of the divider, near its hole.
struct Frame {
    Container container;
    std::vector<float> positions{20, 25, 20, 80, 25, 20, 30, 30, 110, 70, 40, 100};
    std::vector<std::uint8_t> species{kSmall, kLarge, kSmall, kLarge};
    FrameView view() const {
        FrameView v;
        v.container = &container;
        v.positions = positions;
        v.species = species;
        v.radius = {2.0, 4.0};
        return v;
    }
};

RenderOptions small_picture() {
    RenderOptions o;
    o.width = 168;
    o.height = 240;
    o.samples = 1;
    return o;
}

bool same_pixel(const Image& a, int ax, int ay, const Image& b, int bx, int by) {
    return std::equal(a.pixel(ax, ay), a.pixel(ax, ay) + 4, b.pixel(bx, by));
}

// The box's projected bounding rectangle, [x0, x1] x [y0, y1] in pixels of one panel.
std::array<double, 4> box_rectangle(const RenderOptions& o, const Container& c) {
    const View view = make_view(o.camera, c, o.width, o.height);
    std::array<double, 4> r{1e9, 1e9, -1e9, -1e9};
    for (int i = 0; i < 8; ++i) {
        const auto p = project_to_pixel(
            view, {(i & 1) ? c.length() : 0.0, (i & 2) ? c.depth : 0.0, (i & 4) ? c.height : 0.0});
        r = {std::min(r[0], p[0]), std::min(r[1], p[1]), std::max(r[2], p[0]),
             std::max(r[3], p[1])};
    }
    return r;
}

std::string file_bytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::uint32_t big_endian(const std::string& bytes, std::size_t at) {
    std::uint32_t v = 0;
    for (std::size_t i = 0; i < 4; ++i)
        v = (v << 8) | static_cast<unsigned char>(bytes[at + i]);
    return v;
}

} // namespace

TEST_CASE("a strip's key lies outside every box's projected rectangle, in a column of its own") {
    const Frame frame;
    const FrameView views[] = {frame.view(), frame.view()};
    Renderer renderer;
    for (const ColourBy by : {ColourBy::Species, ColourBy::Height}) {
        RenderOptions with_key = small_picture();
        with_key.colours.by = by;
        RenderOptions without = with_key;
        without.colours.key = false;
        const Image keyed = draw_strip(renderer, views, with_key, {"(b1)", "(b2)"});
        const Image bare = draw_strip(renderer, views, without, {"(b1)", "(b2)"});
        const int key = strip_key_width(with_key);
        REQUIRE(key > 0);
        REQUIRE(strip_key_width(without) == 0);
        REQUIRE(keyed.width == bare.width + key);
        // The panels are the bare strip's, untouched by the key.
        for (int y = 0; y < bare.height; ++y)
            for (int x = 0; x < bare.width; ++x)
                if (!same_pixel(keyed, key + x, y, bare, x, y)) FAIL("key ink on a panel");
        // The key's pixels (those unlike the background) lie outside every panel's box.
        const auto box = box_rectangle(with_key, frame.container);
        int ink = 0;
        for (int y = 0; y < with_key.height; ++y)
            for (int x = 0; x < key; ++x) {
                if (same_pixel(keyed, x, y, keyed, key - 1, with_key.height - 1)) continue;
                ++ink;
                for (int panel = 0; panel < 2; ++panel) {
                    const double left = key + panel * with_key.width;
                    const bool inside =
                        x >= left + box[0] && x <= left + box[2] && y >= box[1] && y <= box[3];
                    if (inside) FAIL("key pixel " << x << ", " << y << " inside a box");
                }
            }
        CHECK(ink > 50);
    }
}

TEST_CASE("the resolution of --dpi is stored in the PNG pHYs chunk as pixels per metre") {
    const test::ScratchFolder scratch("render-dpi");
    const Image image(8, 4);
    const std::string path = scratch.file("dpi.png");
    write_png(image, path, 300);
    const std::string bytes = file_bytes(path);
    const auto at = bytes.find("pHYs");
    REQUIRE(at != std::string::npos);
    CHECK(big_endian(bytes, at - 4) == 9);
    CHECK(big_endian(bytes, at + 4) == 11811); // 300 / 0.0254
    CHECK(big_endian(bytes, at + 8) == 11811);
    CHECK(bytes[at + 12] == 1);        // the unit is the metre
    const Image back = read_png(path); // libpng checks the chunk's CRC
    CHECK(back.width == 8);
    write_png(image, scratch.file("none.png"));
    CHECK(file_bytes(scratch.file("none.png")).find("pHYs") == std::string::npos);
}

TEST_CASE("the side-ortho preset shows the divider face-on, the hole clear of its tint") {
    const Frame frame;
    Frame empty;
    empty.positions.clear();
    empty.species.clear();
    RenderOptions o = small_picture();
    o.width = 240;
    o.camera = std::ranges::find(kCameraPresets, "side-ortho", &CameraPreset::first)->second();
    o.colours.key = false;
    const View view = make_view(o.camera, frame.container, o.width, o.height);
    // Without perspective the near and far ends of an edge along x meet in one pixel.
    const auto near = project_to_pixel(view, {0, 0, 0}), far = project_to_pixel(view, {100, 0, 0});
    CHECK(near[0] == Approx(far[0]).margin(1e-6));
    CHECK(near[1] == Approx(far[1]).margin(1e-6));
    Renderer renderer;
    const Image image = renderer.draw(empty.view(), o);
    const Container& c = frame.container;
    const auto hole =
        project_to_pixel(view, {c.divider_x(), 0.5 * (c.hole_y_min() + c.hole_y_max()),
                                0.5 * (c.hole_z_min() + c.hole_z_max())});
    const auto wall = project_to_pixel(view, {c.divider_x(), 0.5 * c.hole_y_min(), 0.5 * c.height});
    const std::uint8_t* in_hole = image.pixel(int(hole[0]), int(hole[1]));
    const std::uint8_t* on_wall = image.pixel(int(wall[0]), int(wall[1]));
    const int difference =
        std::abs(int(in_hole[0]) - int(on_wall[0])) + std::abs(int(in_hole[2]) - int(on_wall[2]));
    CHECK(difference > 30);
    // A sphere comes out round, of its radius in the parallel projection.
    const Image spheres = renderer.draw(frame.view(), o);
    const double r = projected_radius(view, {30, 30, 110}, 2.0);
    const auto centre = project_to_pixel(view, {30, 30, 110});
    int dark = 0;
    for (int y = int(centre[1] - 2 * r); y <= int(centre[1] + 2 * r); ++y)
        for (int x = int(centre[0] - 2 * r); x <= int(centre[0] + 2 * r); ++x)
            dark += spheres.pixel(x, y)[0] < 100 ? 1 : 0;
    CHECK(dark == Approx(3.14159 * r * r).epsilon(0.2));
}

TEST_CASE("colours.background = \"transparent\" gives alpha 0 around the box, opaque spheres") {
    SceneReader reader("[colours]\nbackground = \"transparent\"\n", "s.toml");
    RenderOptions o = read_render_options(reader);
    REQUIRE(o.colours.transparent_background);
    o.width = 168;
    o.height = 240;
    o.samples = 4;
    const Frame frame;
    Renderer renderer;
    const Image image = renderer.draw(frame.view(), o);
    CHECK(int(image.pixel(o.width - 2, o.height - 2)[3]) == 0);
    CHECK(int(image.pixel(1, 1)[3]) == 0); // the key's corner stays clear around its text
    const View view = make_view(o.camera, frame.container, o.width, o.height);
    const auto sphere = project_to_pixel(view, {80, 25, 20});
    CHECK(int(image.pixel(int(sphere[0]), int(sphere[1]))[3]) == 255);
    // The divider tints: partly opaque, wall-blue rather than black.
    const auto divider = project_to_pixel(view, {50, 45, 120});
    const std::uint8_t* d = image.pixel(int(divider[0]), int(divider[1]));
    CHECK(int(d[3]) > 20);
    CHECK(int(d[3]) < 120);
    CHECK(int(d[2]) > 150);
    const test::ScratchFolder scratch("render-transparent");
    write_png(image, scratch.file("t.png"));
    CHECK(read_png(scratch.file("t.png")).rgba == image.rgba);
    SceneReader bad("[colours]\nbackground = \"clear\"\n", "s.toml");
    CHECK_THROWS_WITH(read_render_options(bad),
                      Catch::Contains("colours.background") && Catch::Contains("transparent"));
}

TEST_CASE("stills.label and stills.time_stamp set a panel's label and a still's stamp") {
    SceneReader reader("[stills]\nlabel = \"(c#)\"\ntime_stamp = false\ndpi = 600\n", "s.toml");
    RenderOptions o = read_render_options(reader);
    CHECK(o.dpi == 600);
    CHECK(panel_label(o, 2, 1200) == "(c2)");
    o.time_stamp = true;
    CHECK(panel_label(o, 2, 1200) == "(c2) t = 1200");
    RenderOptions plain;
    CHECK(panel_label(plain, 3, 50) == "(b3) t = 50"); // strips as Fig. 1(b)
    CHECK(panel_label(plain, 0, 50).empty());          // a still: nothing unless asked
    plain.label = "(a)";
    CHECK(panel_label(plain, 0, 50) == "(a)");
    plain.time_stamp = true;
    CHECK(panel_label(plain, 0, 50) == "(a) t = 50");
    // Drawn in the still's bottom left corner, nowhere else.
    RenderOptions still = small_picture();
    still.colours.key = false;
    const Frame frame;
    Renderer renderer;
    const Image bare = renderer.draw(frame.view(), still);
    Image labelled = bare;
    draw_still_label(labelled, still, "(a) t = 50");
    int ink = 0;
    for (int y = 0; y < still.height; ++y)
        for (int x = 0; x < still.width; ++x)
            if (!same_pixel(bare, x, y, labelled, x, y)) {
                ++ink;
                CHECK((x < still.width * 3 / 4 && y > still.height * 8 / 10));
            }
    CHECK(ink > 20);
}
