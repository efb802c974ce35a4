#include "granclock/camera.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace granclock::render {
namespace {

using Eigen::Matrix4d;
using Eigen::Vector3d;
using Eigen::Vector4d;

double radians(double degrees) {
    return degrees * std::numbers::pi / 180.0;
}
Vector3d vec(const Vec3& v) {
    return {v[0], v[1], v[2]};
}

std::array<double, 16> to_array(const Matrix4d& m) {
    std::array<double, 16> out{};
    Eigen::Map<Matrix4d>(out.data()) = m; // Eigen is column-major, as OpenGL
    return out;
}

Matrix4d look_at(const Vector3d& eye, const Vector3d& target) {
    const Vector3d forward = (target - eye).normalized();
    // z is up in the world; looking straight down, fall back to +y as "up" on screen.
    const Vector3d world_up = std::abs(forward.z()) > 0.999 ? Vector3d::UnitY() : Vector3d::UnitZ();
    const Vector3d right = forward.cross(world_up).normalized();
    const Vector3d up = right.cross(forward);
    Matrix4d m = Matrix4d::Identity();
    m.block<1, 3>(0, 0) = right.transpose();
    m.block<1, 3>(1, 0) = up.transpose();
    m.block<1, 3>(2, 0) = -forward.transpose();
    m(0, 3) = -right.dot(eye);
    m(1, 3) = -up.dot(eye);
    m(2, 3) = forward.dot(eye);
    return m;
}

Matrix4d perspective(double fov_y, double aspect, double near, double far) {
    const double f = 1.0 / std::tan(0.5 * fov_y);
    Matrix4d m = Matrix4d::Zero();
    m(0, 0) = f / aspect;
    m(1, 1) = f;
    m(2, 2) = (far + near) / (near - far);
    m(2, 3) = 2.0 * far * near / (near - far);
    m(3, 2) = -1.0;
    return m;
}

Matrix4d orthographic(double half_height, double aspect, double near, double far) {
    Matrix4d m = Matrix4d::Identity();
    m(0, 0) = 1.0 / (half_height * aspect);
    m(1, 1) = 1.0 / half_height;
    m(2, 2) = -2.0 / (far - near);
    m(2, 3) = -(far + near) / (far - near);
    return m;
}

std::array<Vector3d, 8> box_corners(const Vector3d& low, const Vector3d& high) {
    std::array<Vector3d, 8> corners;
    for (int i = 0; i < 8; ++i)
        corners[i] = {(i & 1) ? high.x() : low.x(), (i & 2) ? high.y() : low.y(),
                      (i & 4) ? high.z() : low.z()};
    return corners;
}

// The eye's frame for a preset's direction: towards the eye, right and up on screen.
struct Axes {
    Vector3d to_eye, right, up;
};

Axes preset_axes(const Camera& camera) {
    const double az = radians(camera.azimuth_degrees);
    const double el = radians(camera.elevation_degrees);
    const Vector3d to_eye(std::sin(az) * std::cos(el), -std::cos(az) * std::cos(el), std::sin(el));
    const Vector3d forward = -to_eye;
    const Vector3d world_up = std::abs(forward.z()) > 0.999 ? Vector3d::UnitY() : Vector3d::UnitZ();
    const Vector3d right = forward.cross(world_up).normalized();
    return {to_eye, right, right.cross(forward)};
}

// The eye on the preset's direction at the smallest distance from which every corner
// of the framed box lies inside the picture less its margin.
Vector3d fitted_eye(const Camera& camera, const std::array<Vector3d, 8>& corners,
                    const Vector3d& centre, double aspect) {
    const Axes a = preset_axes(camera);
    const double tan_y = std::tan(0.5 * radians(camera.fov_y_degrees)) * (1.0 - camera.margin);
    const double tan_x = tan_y * aspect;
    double distance = 0.0;
    for (const auto& corner : corners) {
        const Vector3d c = corner - centre;
        const double along = -c.dot(a.to_eye); // a corner nearer the eye needs more distance
        distance = std::max({distance, std::abs(c.dot(a.right)) / tan_x - along,
                             std::abs(c.dot(a.up)) / tan_y - along});
    }
    return centre + a.to_eye * distance;
}

// Without perspective, the half-height that holds every corner inside the margin, the
// target at the picture's centre.
double fitted_half_height(const Matrix4d& view, const std::array<Vector3d, 8>& corners,
                          double aspect, double margin) {
    double half = 0.0;
    for (const auto& corner : corners) {
        const Vector4d c = view * corner.homogeneous();
        half = std::max({half, std::abs(c.y()), std::abs(c.x()) / aspect});
    }
    return half / (1.0 - margin);
}

} // namespace

Camera front_camera() {
    Camera camera;
    camera.azimuth_degrees = 0.0;
    camera.elevation_degrees = 8.0;
    return camera;
}

Camera oblique_camera() {
    return Camera{};
}

Camera side_ortho_camera() {
    Camera camera;
    camera.azimuth_degrees = -90.0;
    camera.elevation_degrees = 0.0;
    camera.orthographic = true;
    return camera;
}

View make_view(const Camera& camera, const Container& container, int width, int height) {
    const double aspect = static_cast<double>(width) / height;
    const double top = camera.top > 0.0 ? camera.top : container.height;
    const auto corners = box_corners(Vector3d::Zero(), {container.length(), container.depth, top});
    const Vector3d centre(0.5 * container.length(), 0.5 * container.depth, 0.5 * top);
    // An orthographic eye stands a box diagonal away: any distance outside the box frames
    // the same picture.
    const double diagonal = Vector3d(container.length(), container.depth, container.height).norm();
    const Vector3d eye = camera.look_at        ? vec(camera.eye)
                         : camera.orthographic ? centre + preset_axes(camera).to_eye * diagonal
                                               : fitted_eye(camera, corners, centre, aspect);
    const Vector3d target = camera.look_at ? vec(camera.target) : centre;

    const Matrix4d view = look_at(eye, target);
    // Near and far planes bracket the whole container (spheres stay inside it), with
    // room for the largest sphere; the near plane never reaches the eye.
    const auto all =
        box_corners(Vector3d::Zero(), {container.length(), container.depth, container.height});
    double nearest = 1e300, farthest = 0.0;
    for (const auto& corner : all) {
        const double depth = -(view * corner.homogeneous()).z();
        nearest = std::min(nearest, depth);
        farthest = std::max(farthest, depth);
    }
    const double pad = 0.02 * (farthest - nearest) + 5.0;
    farthest += pad;
    nearest = std::max(nearest - pad, 1e-3 * farthest);

    View out;
    out.view = to_array(view);
    if (camera.orthographic) {
        out.ortho_half_height = fitted_half_height(view, corners, aspect, camera.margin);
        out.projection = to_array(orthographic(out.ortho_half_height, aspect, nearest, farthest));
    } else {
        out.projection =
            to_array(perspective(radians(camera.fov_y_degrees), aspect, nearest, farthest));
    }
    out.eye = {eye.x(), eye.y(), eye.z()};
    out.fov_y_degrees = camera.fov_y_degrees;
    out.width = width;
    out.height = height;
    return out;
}

std::array<double, 2> project_to_pixel(const View& view, const Vec3& point) {
    const Eigen::Map<const Matrix4d> v(view.view.data()), p(view.projection.data());
    const Vector4d clip = p * v * vec(point).homogeneous();
    const double ndc_x = clip.x() / clip.w(), ndc_y = clip.y() / clip.w();
    return {0.5 * (ndc_x + 1.0) * view.width, 0.5 * (1.0 - ndc_y) * view.height};
}

double projected_radius(const View& view, const Vec3& centre, double radius) {
    if (view.ortho_half_height > 0.0) return radius * 0.5 * view.height / view.ortho_half_height;
    const double distance = (vec(centre) - vec(view.eye)).norm();
    const double focal = 0.5 * view.height / std::tan(0.5 * radians(view.fov_y_degrees));
    return focal * std::tan(std::asin(std::min(1.0, radius / distance)));
}

} // namespace granclock::render
