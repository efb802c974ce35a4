#include "povray_scene.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>

namespace granclock::bench {
namespace {

std::string vec(double x, double y, double z) {
    char text[96];
    std::snprintf(text, sizeof text, "<%.4f, %.4f, %.4f>", x, z, y);
    return text;
}
std::string vec(const render::Vec3& p) {
    return vec(p[0], p[1], p[2]);
}
std::string rgb(render::Rgb c) {
    char text[96];
    std::snprintf(text, sizeof text, "rgb <%.4f, %.4f, %.4f>", c.r, c.g, c.b);
    return text;
}

} // namespace

void write_povray_scene(const render::FrameView& frame, const render::RenderOptions& options,
                        const std::string& path) {
    const Container& c = *frame.container;
    const render::View view = render::make_view(options.camera, c, options.width, options.height);
    // The view matrix's third row is minus the viewing direction.
    const render::Vec3 target{view.eye[0] - view.view[2], view.eye[1] - view.view[6],
                              view.eye[2] - view.view[10]};
    const double aspect = double(options.width) / options.height;
    const double fov_x =
        2.0 *
        std::atan(std::tan(0.5 * options.camera.fov_y_degrees * std::numbers::pi / 180.0) *
                  aspect) *
        180.0 / std::numbers::pi;
    const auto& k = options.colours;
    std::ofstream out(path);
    out << "#version 3.7;\nglobal_settings { assumed_gamma 1.0 }\n"
        << "background { " << rgb(k.background) << " }\n"
        << "camera { perspective location " << vec(view.eye) << " right x*" << aspect
        << " up y angle " << fov_x << " look_at " << vec(target) << " }\n"
        << "light_source { " << vec(view.eye[0] - 150, view.eye[1], view.eye[2] + 200)
        << " color rgb 1 }\n"
        << "#declare Small = texture { pigment { " << rgb(k.small)
        << " } finish { ambient 0.28 diffuse 0.72 specular 0.45 roughness 0.02 } }\n"
        << "#declare Large = texture { pigment { " << rgb(k.large)
        << " } finish { ambient 0.28 diffuse 0.72 specular 0.45 roughness 0.02 } }\n";
    for (std::size_t i = 0; i < frame.species.size(); ++i) {
        const bool large = frame.species[i] == kLarge;
        out << "sphere { "
            << vec(frame.positions[3 * i], frame.positions[3 * i + 1], frame.positions[3 * i + 2])
            << ", " << frame.radius[large ? 1 : 0] << " texture { " << (large ? "Large" : "Small")
            << " } }\n";
    }
    // Edges as thin cylinders, the floor as a thin box, the divider as translucent boxes.
    const double L = c.length(), D = c.depth, H = c.height, X = c.divider_x(), e = 0.25;
    auto edge = [&](render::Vec3 a, render::Vec3 b) {
        out << "cylinder { " << vec(a) << ", " << vec(b) << ", " << e << " pigment { "
            << rgb(k.edges) << " } finish { ambient 1 diffuse 0 } }\n";
    };
    for (double z : {0.0, H}) {
        edge({0, 0, z}, {L, 0, z});
        edge({L, 0, z}, {L, D, z});
        edge({L, D, z}, {0, D, z});
        edge({0, D, z}, {0, 0, z});
        edge({X, 0, z}, {X, D, z});
    }
    for (double x : {0.0, X, L})
        for (double y : {0.0, D})
            edge({x, y, 0}, {x, y, H});
    const double y0 = c.hole_y_min(), y1 = c.hole_y_max(), z0 = c.hole_z_min(), z1 = c.hole_z_max();
    edge({X, y0, z0}, {X, y1, z0});
    edge({X, y1, z0}, {X, y1, z1});
    edge({X, y1, z1}, {X, y0, z1});
    edge({X, y0, z1}, {X, y0, z0});
    out << "box { " << vec(0, 0, frame.floor_height - 0.1) << ", " << vec(L, D, frame.floor_height)
        << " pigment { " << rgb(k.floor) << " } finish { ambient 1 diffuse 0 } }\n";
    auto panel = [&](double ya, double yb, double za, double zb) {
        out << "box { " << vec(X - 0.05, ya, za) << ", " << vec(X + 0.05, yb, zb) << " pigment { "
            << rgb(k.wall) << " transmit " << 1.0 - k.wall_opacity
            << " } finish { ambient 1 diffuse 0 } }\n";
    };
    panel(0, D, 0, z0);
    panel(0, D, z1, H);
    panel(0, y0, z0, z1);
    panel(y1, D, z0, z1);
}

} // namespace granclock::bench
