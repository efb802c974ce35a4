// The camera against the pinhole model written out independently here.
#include "granclock/camera.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

using namespace granclock;
using namespace granclock::render;

namespace {

// A camera on the y axis of the point it looks at: screen x is world x, screen up is z.
Camera looking_along_y(double distance, double fov) {
    Camera camera;
    camera.look_at = true;
    camera.eye = {25.0, 25.0 - distance, 40.0};
    camera.target = {25.0, 25.0, 40.0};
    camera.fov_y_degrees = fov;
    return camera;
}

double focal_pixels(int height, double fov_degrees) {
    return 0.5 * height / std::tan(0.5 * fov_degrees * std::numbers::pi / 180.0);
}

} // namespace

TEST_CASE("a point on the line of sight lands at the picture's centre") {
    const View view = make_view(looking_along_y(100.0, 40.0), Container{}, 320, 240);
    const auto pixel = project_to_pixel(view, {25.0, 25.0, 40.0});
    CHECK(pixel[0] == Approx(160.0).margin(1e-9));
    CHECK(pixel[1] == Approx(120.0).margin(1e-9));
}

TEST_CASE("off-axis points land where the pinhole model puts them") {
    const double distance = 100.0, fov = 40.0;
    const View view = make_view(looking_along_y(distance, fov), Container{}, 320, 240);
    const double f = focal_pixels(240, fov);
    // 10 to the right, 6 up, 20 farther away than the target.
    const auto pixel = project_to_pixel(view, {35.0, 45.0, 46.0});
    CHECK(pixel[0] == Approx(160.0 + f * 10.0 / 120.0));
    CHECK(pixel[1] == Approx(120.0 - f * 6.0 / 120.0));
}

TEST_CASE("a sphere's outline radius follows its tangent cone") {
    const double distance = 80.0, fov = 30.0, r = 4.0;
    const View view = make_view(looking_along_y(distance, fov), Container{}, 640, 480);
    const double expected = focal_pixels(480, fov) * r / std::sqrt(distance * distance - r * r);
    CHECK(projected_radius(view, {25.0, 25.0, 40.0}, r) == Approx(expected));
}

TEST_CASE("the presets frame the whole container tightly") {
    const Container container;
    for (const Camera& camera : {front_camera(), oblique_camera()}) {
        for (const auto& [w, h] : {std::pair{1920, 1080}, std::pair{320, 240}}) {
            const View view = make_view(camera, container, w, h);
            double left = 1e9, right = -1e9, top = 1e9, bottom = -1e9;
            for (int i = 0; i < 8; ++i) {
                const auto p = project_to_pixel(view, {(i & 1) ? container.length() : 0.0,
                                                       (i & 2) ? container.depth : 0.0,
                                                       (i & 4) ? container.height : 0.0});
                left = std::min(left, p[0]);
                right = std::max(right, p[0]);
                top = std::min(top, p[1]);
                bottom = std::max(bottom, p[1]);
            }
            const double mx = 0.5 * camera.margin * w, my = 0.5 * camera.margin * h;
            CHECK(left >= mx - 1e-6);
            CHECK(right <= w - mx + 1e-6);
            CHECK(top >= my - 1e-6);
            CHECK(bottom <= h - my + 1e-6);
            // Tight: the box touches the margin on one side at least.
            const double slack = std::min({left - mx, w - mx - right, top - my, h - my - bottom});
            CHECK(slack < 1.0);
        }
    }
}

TEST_CASE("the front preset looks along +y with the compartments side by side") {
    const Container container;
    const View view = make_view(front_camera(), container, 800, 600);
    const auto left = project_to_pixel(view, {25.0, 25.0, 20.0});
    const auto right = project_to_pixel(view, {75.0, 25.0, 20.0});
    CHECK(left[0] < 400.0);
    CHECK(right[0] > 400.0);
    CHECK(left[1] == Approx(right[1]));
}
