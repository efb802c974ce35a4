// Where the renderer looks from: presets that frame the whole container as the paper
// does, or an explicit eye and target; and the pinhole projection it implies.
#pragma once

#include "granclock/system.hpp"

#include <array>
#include <string_view>
#include <utility>

namespace granclock::render {

using Vec3 = std::array<double, 3>;

struct Camera {
    // Direction from the container's centre to the eye: azimuth 0 looks along +y at the
    // front face (y = 0), positive azimuth swings the eye towards +x; elevation is above
    // the horizontal. The distance is chosen so that the framed box fills the picture.
    double azimuth_degrees = 35.0;
    double elevation_degrees = 22.0;
    double fov_y_degrees = 30.0;
    double top = 0.0;     // frame the box from z = 0 up to this height; 0: the container's height
    double margin = 0.04; // free border, as a fraction of the half-width and half-height
    // Parallel rays (no perspective): for measurements on the picture, such as the hole
    // seen face-on; the fitted eye then only needs to stand outside the box.
    bool orthographic = false;
    // With look_at, eye and target are used as given (azimuth, elevation, top unused).
    bool look_at = false;
    Vec3 eye{50.0, -200.0, 60.0};
    Vec3 target{50.0, 25.0, 40.0};
};

// The paper's two views: front (both compartments side by side, divider edge-on) and
// oblique (the default: the hole in the divider visible); and side-ortho, from x < 0
// along +x without perspective: the divider face-on with the hole in its true shape.
Camera front_camera();
Camera oblique_camera();
Camera side_ortho_camera();
// The presets by name (scene key camera.preset, `render --camera`); the first is the default.
using CameraPreset = std::pair<std::string_view, Camera (*)()>;
inline constexpr std::array<CameraPreset, 3> kCameraPresets{{
    {"oblique", oblique_camera},
    {"front", front_camera},
    {"side-ortho", side_ortho_camera},
}};

// The matrices of a camera for one picture size, column-major as OpenGL takes them.
struct View {
    std::array<double, 16> view{};       // world -> eye space (eye at origin, looking down -z)
    std::array<double, 16> projection{}; // eye space -> clip space
    Vec3 eye{};
    double fov_y_degrees = 30.0;
    double ortho_half_height = 0.0; // world units from the centre to the top edge; 0: perspective
    int width = 0;
    int height = 0;
};

View make_view(const Camera& camera, const Container& container, int width, int height);

// Where a point lands, in pixels: x to the right, y downwards, (0, 0) the top-left
// corner of the picture, pixel (i, j) covering [i, i+1) x [j, j+1).
std::array<double, 2> project_to_pixel(const View& view, const Vec3& point);

// Radius in pixels of the outline of a sphere centred on the optical axis (exact there,
// a close estimate near it): the tangent cone's half-angle asin(r/d) through the pinhole.
double projected_radius(const View& view, const Vec3& centre, double radius);

} // namespace granclock::render
