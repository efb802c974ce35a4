// Pictures from the renderer, measured against the pinhole model and the colours asked.
#include "granclock/errors.hpp"
#include "granclock/frame_check.hpp"
#include "granclock/render.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <random>

using namespace granclock;
using namespace granclock::render;

namespace {

struct Spheres {
    Container container;
    std::vector<float> positions;
    std::vector<std::uint8_t> species;
    std::vector<float> speeds;
    void add(int kind, Vec3 p, float speed = 0.0f) {
        species.push_back(static_cast<std::uint8_t>(kind));
        positions.insert(positions.end(), {float(p[0]), float(p[1]), float(p[2])});
        speeds.push_back(speed);
    }
    FrameView view() const {
        FrameView v;
        v.container = &container;
        v.positions = positions;
        v.species = species;
        v.radius = {1.0, 5.0};
        v.speeds = speeds;
        return v;
    }
};

// Looking along +y from 60 in front of the box, at height 75 in the left compartment:
// the spheres placed near the target are far from every edge in the picture.
RenderOptions white_picture() {
    RenderOptions o;
    o.width = 320;
    o.height = 240;
    o.samples = 4;
    o.camera.look_at = true;
    o.camera.eye = {25.0, -60.0, 75.0};
    o.camera.target = {25.0, 25.0, 75.0};
    o.camera.fov_y_degrees = 30.0;
    o.colours.background = {1.0f, 1.0f, 1.0f};
    o.colours.large = {0.0f, 0.0f, 0.0f};
    return o;
}

struct Blob {
    double x = 0, y = 0, area = 0;
};

// The centroid and area of the non-white pixels in a window (fractional coverage
// from the anti-aliased outline counts in proportion).
Blob measure(const Image& image, int x0, int y0, int x1, int y1) {
    Blob b;
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) {
            const std::uint8_t* p = image.pixel(x, y);
            // The sphere is black with a white highlight: red channel alone is not enough,
            // so coverage is 1 inside the disc and read from the darkest channel at the rim.
            const double darkness = 1.0 - std::min({p[0], p[1], p[2]}) / 255.0;
            const double coverage = darkness > 0.5 ? 1.0 : 2.0 * darkness;
            b.area += coverage;
            b.x += coverage * (x + 0.5);
            b.y += coverage * (y + 0.5);
        }
    b.x /= b.area;
    b.y /= b.area;
    return b;
}

double mean_grey(const Image& image, int cx, int cy, int half) {
    double sum = 0;
    int n = 0;
    for (int y = cy - half; y <= cy + half; ++y)
        for (int x = cx - half; x <= cx + half; ++x, ++n) {
            const std::uint8_t* p = image.pixel(x, y);
            sum += (p[0] + p[1] + p[2]) / 3.0;
        }
    return sum / n;
}

} // namespace

TEST_CASE("a sphere on the line of sight lands at the centre with the projected radius") {
    Spheres s;
    s.add(kLarge, {25.0, 25.0, 75.0});
    const RenderOptions o = white_picture();
    Renderer renderer;
    const Image image = renderer.draw(s.view(), o);
    // Independent pinhole numbers: focal length in pixels, tangent-cone radius.
    const double f = 0.5 * o.height / std::tan(15.0 * std::numbers::pi / 180.0);
    const double d = 85.0, r = 5.0;
    const double radius = f * r / std::sqrt(d * d - r * r);
    const Blob blob = measure(image, 110, 70, 210, 170);
    CHECK(blob.x == Approx(160.0).margin(0.3));
    CHECK(blob.y == Approx(120.0).margin(0.3));
    CHECK(std::sqrt(blob.area / std::numbers::pi) == Approx(radius).epsilon(0.02));
}

TEST_CASE("an off-axis sphere lands where the pinhole model puts it") {
    Spheres s;
    s.add(kLarge, {37.0, 25.0, 67.0}); // 12 right of and 8 below the target
    const RenderOptions o = white_picture();
    const double f = 0.5 * o.height / std::tan(15.0 * std::numbers::pi / 180.0);
    const Image image = Renderer().draw(s.view(), o);
    const double x = 160.0 + f * 12.0 / 85.0, y = 120.0 + f * 8.0 / 85.0;
    const Blob blob = measure(image, int(x) - 32, int(y) - 32, int(x) + 32, int(y) + 32);
    CHECK(blob.x == Approx(x).margin(0.5));
    CHECK(blob.y == Approx(y).margin(0.5));
}

TEST_CASE("small spheres are drawn black, large ones white, nearer ones in front") {
    Spheres s;
    s.add(kSmall, {18.0, 25.0, 75.0});
    s.add(kLarge, {32.0, 25.0, 75.0});
    // A small sphere hidden behind the large one, listed after it and before it.
    RenderOptions o = white_picture();
    o.colours = Colours{};
    o.colours.background = {0.5f, 0.5f, 0.5f};
    s.add(kSmall, {32.0, 40.0, 75.0});
    Renderer renderer;
    const Image image = renderer.draw(s.view(), o);
    const auto small = project_to_pixel(make_view(o.camera, s.container, 320, 240), {18, 25, 75});
    const auto large = project_to_pixel(make_view(o.camera, s.container, 320, 240), {32, 25, 75});
    CHECK(mean_grey(image, int(small[0]), int(small[1]), 1) < 60.0);
    CHECK(mean_grey(image, int(large[0]), int(large[1]), 3) > 170.0);

    std::swap_ranges(s.positions.begin() + 3, s.positions.begin() + 6, s.positions.begin() + 6);
    std::swap(s.species[1], s.species[2]);
    CHECK(renderer.draw(s.view(), o).rgba == image.rgba);
}

TEST_CASE("colouring by height and by speed follows the colour scale") {
    Spheres s;
    s.add(kLarge, {18.0, 25.0, 70.0}, 0.0f);
    s.add(kLarge, {32.0, 25.0, 80.0}, 4.0f);
    RenderOptions o = white_picture();
    const View view = make_view(o.camera, s.container, 320, 240);
    const auto low = project_to_pixel(view, {18, 25, 70});
    const auto high = project_to_pixel(view, {32, 25, 80});
    Renderer renderer;
    for (ColourBy by : {ColourBy::Height, ColourBy::Speed}) {
        o.colours.by = by;
        const Image image = renderer.draw(s.view(), o);
        // The lit side (upper left) of each sphere: violet for the low end, yellow for the high.
        const std::uint8_t* a = image.pixel(int(low[0]) - 3, int(low[1]) - 3);
        const std::uint8_t* b = image.pixel(int(high[0]) - 3, int(high[1]) - 3);
        CHECK(a[2] > a[1]);
        CHECK(b[0] > 150);
        CHECK(b[1] > 150);
        CHECK(b[2] < 100);
    }
}

TEST_CASE("the same frame renders to the same bytes") {
    Spheres s;
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> u(0.05f, 0.95f);
    for (int i = 0; i < 400; ++i)
        s.add(i % 10 == 0 ? kLarge : kSmall, {100.0 * u(rng), 50.0 * u(rng), 40.0 * u(rng)});
    RenderOptions o;
    o.width = 320;
    o.height = 240;
    Renderer renderer;
    const Image first = renderer.draw(s.view(), o);
    CHECK(renderer.draw(s.view(), o).rgba == first.rgba);
    CHECK(Renderer().draw(s.view(), o).rgba == first.rgba);
}

TEST_CASE("no GL context exists before the first draw") {
    Renderer renderer;
    CHECK_FALSE(renderer.has_context());
    CHECK(renderer.gl_renderer().empty());
    Spheres s;
    renderer.draw(s.view(), white_picture());
    CHECK(renderer.has_context());
    CHECK_FALSE(renderer.gl_renderer().empty());
}

TEST_CASE("forty thousand spheres are drawn") {
    Spheres s;
    for (int i = 0; i < 40000; ++i) // a 100 x 50 x 8 lattice of small spheres, spacing 1
        s.add(kSmall, {0.5 + i % 100, 0.5 + (i / 100) % 50, 1.0 + i / 5000});
    RenderOptions o;
    o.width = 320;
    o.height = 240;
    o.samples = 1;
    o.camera.top = 20.0;
    const Image image = Renderer().draw(s.view(), o);
    long dark = 0;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x)
            dark += image.pixel(x, y)[0] < 60 ? 1 : 0;
    CHECK(dark > image.width * image.height / 5);
}

TEST_CASE("options and frames the renderer cannot draw are input errors") {
    Spheres s;
    s.add(kSmall, {25.0, 25.0, 75.0});
    Renderer renderer;
    RenderOptions o = white_picture();
    o.samples = 3;
    CHECK_THROWS_AS(renderer.draw(s.view(), o), InputError);
    o.samples = 4;
    o.width = 100000;
    CHECK_THROWS_AS(renderer.draw(s.view(), o), InputError);
    o = white_picture();
    FrameView broken = s.view();
    broken.positions = broken.positions.subspan(1);
    CHECK_THROWS_AS(renderer.draw(broken, o), InputError);
    o.colours.by = ColourBy::Speed;
    FrameView no_speeds = s.view();
    no_speeds.speeds = {};
    CHECK_THROWS_AS(renderer.draw(no_speeds, o), InputError);
}

TEST_CASE("a strip puts the panels side by side with a label under each") {
    Spheres a, b;
    a.add(kLarge, {25.0, 25.0, 75.0});
    b.add(kLarge, {30.0, 25.0, 75.0});
    const std::vector<FrameView> frames{a.view(), b.view()};
    RenderOptions o = white_picture();
    Renderer renderer;
    const Image strip = draw_strip(renderer, frames, o, {"(b1)", "(b2)"});
    const int key = strip_key_width(o); // the key's column, left of the panels
    REQUIRE(strip.width == key + 2 * o.width);
    REQUIRE(strip.height == o.height + o.height / 8);
    RenderOptions without_key = o; // the key in its column only, on no panel
    without_key.colours.key = false;
    const Image first = renderer.draw(a.view(), without_key);
    const Image second = renderer.draw(b.view(), without_key);
    for (int y = 0; y < o.height; y += 7)
        for (int x = 0; x < o.width; x += 7) {
            CHECK(std::equal(first.pixel(x, y), first.pixel(x, y) + 4, strip.pixel(key + x, y)));
            CHECK(std::equal(second.pixel(x, y), second.pixel(x, y) + 4,
                             strip.pixel(key + o.width + x, y)));
        }
    // Text in each label band, none in the band's corners.
    for (int panel = 0; panel < 2; ++panel) {
        long ink = 0;
        const int left = key + panel * o.width;
        for (int y = o.height; y < strip.height; ++y)
            for (int x = left; x < left + o.width; ++x)
                ink += strip.pixel(x, y)[0] < 128 ? 1 : 0;
        CHECK(ink > 20);
        CHECK(strip.pixel(left + 2, strip.height - 2)[0] == 255);
    }
}

namespace {

// A dozen spheres across the view and the divider's edges: outlines at every angle.
Spheres outlines() {
    Spheres s;
    for (int i = 0; i < 12; ++i)
        s.add(i % 3 == 0 ? kLarge : kSmall,
              {14.0 + 2.2 * i, 25.0 + (i % 4) * 3.0, 67.0 + (i % 5) * 3.7});
    return s;
}

double mean_difference(const Image& a, const Image& b) {
    double sum = 0;
    for (std::size_t i = 0; i < a.rgba.size(); ++i)
        sum += std::abs(int(a.rgba[i]) - int(b.rgba[i]));
    return sum / double(a.rgba.size());
}

// The pixels on an outline of `reference`: a channel differs by more than 16 from the
// pixel to the right or below. Elsewhere every sample count gives the same colour up
// to rounding, which would hide the differences anti-aliasing makes.
std::vector<int> outline_pixels(const Image& reference) {
    std::vector<int> pixels;
    for (int y = 0; y + 1 < reference.height; ++y)
        for (int x = 0; x + 1 < reference.width; ++x)
            for (int c = 0; c < 3; ++c) {
                const int v = reference.pixel(x, y)[c];
                if (std::abs(v - reference.pixel(x + 1, y)[c]) > 16 ||
                    std::abs(v - reference.pixel(x, y + 1)[c]) > 16) {
                    pixels.push_back(y * reference.width + x);
                    break;
                }
            }
    return pixels;
}

double mean_difference_at(const Image& a, const Image& b, const std::vector<int>& pixels) {
    double sum = 0;
    for (int p : pixels)
        for (int c = 0; c < 3; ++c)
            sum += std::abs(int(a.rgba[4 * p + c]) - int(b.rgba[4 * p + c]));
    return sum / (3.0 * double(pixels.size()));
}

} // namespace

TEST_CASE("downsample averages each block, rounding to nearest") {
    Image big(4, 2);
    const std::uint8_t values[] = {0, 10, 200, 201, 1, 10, 255, 255};
    for (int i = 0; i < 8; ++i)
        big.pixel(i % 4, i / 4)[1] = values[i];
    const Image small = downsample(big, 2);
    REQUIRE(small.width == 2);
    REQUIRE(small.height == 1);
    CHECK(int(small.pixel(0, 0)[1]) == 5);   // 21 / 4 = 5.25
    CHECK(int(small.pixel(1, 0)[1]) == 228); // 911 / 4 = 227.75
    CHECK_THROWS_AS(downsample(big, 3), InputError);
}

TEST_CASE("more samples come closer to a supersampled reference") {
    const Spheres s = outlines();
    RenderOptions o = white_picture();
    o.width = 160;
    o.height = 120;
    o.colours = Colours{};
    o.colours.key = false;
    o.edge_width = 1.5;
    Renderer renderer;
    // 16 samples at four times the width and height: 256 samples per final pixel.
    RenderOptions large = o;
    large.width *= 4;
    large.height *= 4;
    large.edge_width *= 4;
    large.samples = 16;
    const Image reference = downsample(renderer.draw(s.view(), large), 4);
    const std::vector<int> outline = outline_pixels(reference);
    REQUIRE(outline.size() > 500);
    std::vector<double> error;
    for (int samples : {1, 2, 4, 8, 16}) {
        o.samples = samples;
        error.push_back(mean_difference_at(renderer.draw(s.view(), o), reference, outline));
    }
    INFO(outline.size() << " outline pixels; mean |difference| at 1, 2, 4, 8, 16 samples: "
                        << error[0] << " " << error[1] << " " << error[2] << " " << error[3] << " "
                        << error[4]);
    for (std::size_t k = 1; k < 4; ++k)
        CHECK(error[k] < error[k - 1]);
    CHECK(error[4] <= error[3]);      // 16 gain little over 8 (seen: 2.8 against 3.0)
    CHECK(error[3] < 0.5 * error[2]); // 8 halve the error of 4 at least
}

TEST_CASE("2, 8 and 16 samples keep the picture's size and colours") {
    const Spheres s = outlines();
    RenderOptions o = white_picture();
    o.colours = Colours{};
    o.colours.key = false;
    Renderer renderer;
    const Image four = renderer.draw(s.view(), o);
    for (int samples : {2, 8, 16}) {
        o.samples = samples;
        const Image image = renderer.draw(s.view(), o);
        REQUIRE(image.width == four.width);
        REQUIRE(image.height == four.height);
        // The same picture up to the outlines (of 2 samples, one thin edge pixel may lie
        // beyond check-frame's default tolerance).
        CHECK(mean_difference(image, four) < 1.0);
        if (samples > 4) CHECK(compare_images(image, four, Tolerance{}).passed);
    }
    o.samples = 32;
    CHECK_THROWS_AS(renderer.draw(s.view(), o), InputError);
}
