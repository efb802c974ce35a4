// Golden frames: fixed synthetic frames against the references in tests/render/golden/,
// with the check-frame tolerance. They must survive tiny rasterisation changes (stood
// in for here by a sub-pixel turn of the camera) and catch real changes of the picture.
#include "golden_frames.hpp"

#include "granclock/frame_check.hpp"
#include "granclock/png.hpp"

#include <catch2/catch.hpp>

using namespace granclock;
using namespace granclock::render;

namespace {

Comparison against_reference(const test::GoldenFrame& frame, const std::string& name) {
    static Renderer renderer;
    const Image image = renderer.draw(frame.view(), frame.options);
    return compare_images(image, read_png(test::golden_path(name)), Tolerance{});
}

test::GoldenFrame golden(int index) {
    return test::golden_frames()[index];
}

} // namespace

TEST_CASE("the golden frames match their references") {
    for (const auto& frame : test::golden_frames()) {
        INFO(frame.name);
        const Comparison c = against_reference(frame, frame.name);
        INFO(c.summary());
        CHECK(c.passed);
    }
}

TEST_CASE("a sub-pixel turn of the camera still matches") {
    for (int index : {0, 1}) {
        test::GoldenFrame frame = golden(index);
        frame.options.camera.azimuth_degrees += 0.05;
        frame.options.camera.elevation_degrees -= 0.05;
        const Comparison c = against_reference(frame, frame.name);
        INFO(c.summary());
        CHECK(c.max_raw_difference > 0);
        CHECK(c.passed);
    }
}

TEST_CASE("a missing sphere fails the golden check") {
    test::GoldenFrame frame = golden(1);
    const std::string name = frame.name;
    frame.positions.erase(frame.positions.begin(), frame.positions.begin() + 3);
    frame.species.erase(frame.species.begin());
    CHECK_FALSE(against_reference(frame, name).passed);
}

TEST_CASE("a wrong colour fails the golden check") {
    test::GoldenFrame frame = golden(2);
    const std::string name = frame.name;
    frame.options.colours.large = {0.85f, 0.85f, 0.6f};
    CHECK_FALSE(against_reference(frame, name).passed);
}

TEST_CASE("a moved wall fails the golden check") {
    test::GoldenFrame frame = golden(0);
    const std::string name = frame.name;
    frame.container.hole_center_z += 3.0;
    CHECK_FALSE(against_reference(frame, name).passed);
    frame = golden(2);
    frame.container.compartment_width += 2.0;
    CHECK_FALSE(against_reference(frame, frame.name).passed);
}
