// The check-frame comparison: what passes, what fails, what is an error.
#include "golden_frames.hpp"

#include "granclock/errors.hpp"
#include "granclock/frame_check.hpp"
#include "granclock/png.hpp"

#include "scratch_folder.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

using namespace granclock;
using namespace granclock::render;

namespace {

const test::GoldenFrame& spheres_frame() {
    static const auto frames = test::golden_frames();
    return frames[1];
}

const Image& spheres_image() {
    static const Image image = Renderer().draw(spheres_frame().view(), spheres_frame().options);
    return image;
}

} // namespace

TEST_CASE("identical pictures pass with infinite PSNR") {
    const Comparison c = compare_images(spheres_image(), spheres_image(), Tolerance{});
    CHECK(c.passed);
    CHECK(std::isinf(c.psnr));
    CHECK(c.max_raw_difference == 0);
    CHECK(c.pixels_over == 0);
}

TEST_CASE("a picture shifted by one pixel passes, by three it fails") {
    const Image& image = spheres_image();
    auto shifted = [&](int by) {
        Image out = image;
        for (int y = 0; y < image.height; ++y)
            for (int x = by; x < image.width; ++x)
                std::copy_n(image.pixel(x - by, y), 4, out.pixel(x, y));
        return out;
    };
    const Comparison one = compare_images(shifted(1), image, Tolerance{});
    CHECK(one.max_raw_difference > 100);
    CHECK(one.passed);
    CHECK_FALSE(compare_images(shifted(3), image, Tolerance{}).passed);
}

TEST_CASE("a moved sphere fails and leaves a difference image") {
    test::GoldenFrame changed = spheres_frame();
    changed.positions[0] += 4.0f; // the first small sphere, 4 radii along x
    const Image rendered = Renderer().draw(changed.view(), changed.options);
    const test::ScratchFolder folder("frame-check");
    const std::string reference = folder.file("reference.png");
    const std::string difference = folder.file("difference.png");
    write_png(spheres_image(), reference);
    const Comparison c = check_frame(rendered, reference, Tolerance{}, difference);
    CHECK_FALSE(c.passed);
    CHECK(c.pixels_over > 5);
    REQUIRE(std::filesystem::exists(difference));
    const Image diff = read_png(difference);
    long red = 0;
    for (int y = 0; y < diff.height; ++y)
        for (int x = 0; x < diff.width; ++x) {
            const std::uint8_t* p = diff.pixel(x, y);
            red += (p[0] == 255 && p[1] == 0) ? 1 : 0;
        }
    CHECK(red == c.pixels_over);
    CHECK_THAT(c.summary(), Catch::Contains("PSNR"));
}

TEST_CASE("a missing reference, a wrong size or a broken PNG are clear errors") {
    const test::ScratchFolder folder("frame-check");
    const std::string missing = folder.file("no_such_reference.png");
    CHECK_THROWS_WITH(check_frame(spheres_image(), missing, Tolerance{}, folder.file("d.png")),
                      Catch::Contains(missing));
    const std::string small = folder.file("small.png");
    write_png(Image(160, 120), small);
    CHECK_THROWS_WITH(check_frame(spheres_image(), small, Tolerance{}, folder.file("d.png")),
                      Catch::Contains("160x120") && Catch::Contains("320x240"));
    CHECK_THROWS_AS(compare_images(spheres_image(), Image(160, 120), Tolerance{}), InputError);
    std::ofstream(small, std::ios::trunc) << "text";
    CHECK_THROWS_AS(check_frame(spheres_image(), small, Tolerance{}, folder.file("d.png")),
                    InputError);
}
