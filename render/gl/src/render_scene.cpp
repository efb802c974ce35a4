#include "granclock/render_scene.hpp"

#include "granclock/errors.hpp"
#include "granclock/png.hpp"

#include <algorithm>
#include <bit>
#include <cstdio>
#include <optional>
#include <stdexcept>

namespace granclock::render {
namespace {

Rgb colour_key(SceneReader& reader, const std::string& key, Rgb fallback) {
    if (!reader.has(key)) {
        reader.text(key, ""); // marks the key as known even when absent
        return fallback;
    }
    try {
        return parse_colour(reader.text(key, ""));
    } catch (const std::invalid_argument& e) {
        throw reader.error(key, e.what());
    }
}

std::optional<Vec3> point_key(SceneReader& reader, const std::string& key) {
    const auto values = reader.numbers(key);
    if (values.empty()) return std::nullopt;
    if (values.size() != 3) throw reader.error(key, "expected [x, y, z]");
    return Vec3{values[0], values[1], values[2]};
}

Camera read_camera(SceneReader& reader) {
    const std::string preset = reader.text(
        "camera.preset", std::string(kCameraPresets.front().first), camera_preset_names());
    Camera camera = std::ranges::find(kCameraPresets, preset, &CameraPreset::first)->second();
    camera.azimuth_degrees =
        reader.number("camera.azimuth", camera.azimuth_degrees, {-360.0, 360.0});
    camera.elevation_degrees =
        reader.number("camera.elevation", camera.elevation_degrees, {-89.0, 89.0});
    camera.fov_y_degrees = reader.number("camera.fov", camera.fov_y_degrees, {1.0, 120.0});
    camera.top = reader.number("camera.top", camera.top, non_negative());
    camera.margin = reader.number("camera.margin", camera.margin, {0.0, 0.5, false, true});
    const auto eye = point_key(reader, "camera.eye");
    const auto target = point_key(reader, "camera.target");
    if (eye.has_value() != target.has_value())
        throw reader.error(eye ? "camera.target" : "camera.eye",
                           "camera.eye and camera.target go together");
    if (eye) {
        camera.look_at = true;
        camera.eye = *eye;
        camera.target = *target;
    }
    return camera;
}

// "transparent" or a colour: alpha 0 behind the box, for figures laid over others.
void background_key(SceneReader& reader, Colours& c) {
    const std::string key = "colours.background";
    c.transparent_background = reader.has(key) && reader.text(key, "") == "transparent";
    if (c.transparent_background) return;
    try {
        c.background = colour_key(reader, key, c.background);
    } catch (const InputError&) {
        throw reader.error(key, "expected #rrggbb or \"transparent\"");
    }
}

Colours read_colours(SceneReader& reader) {
    Colours c;
    background_key(reader, c);
    c.small = colour_key(reader, "colours.small", c.small);
    c.large = colour_key(reader, "colours.large", c.large);
    c.edges = colour_key(reader, "colours.edges", c.edges);
    c.wall = colour_key(reader, "colours.wall", c.wall);
    c.floor = colour_key(reader, "colours.floor", c.floor);
    c.wall_opacity = reader.number("colours.wall_opacity", c.wall_opacity, unit_interval());
    c.key = reader.boolean("colours.key", c.key);
    const auto fallback = std::ranges::find(kColourByNames, c.by, &ColourByName::first)->second;
    const std::string by = reader.text("colours.by", std::string(fallback), colour_by_names());
    c.by = std::ranges::find(kColourByNames, by, &ColourByName::second)->first;
    const auto range = reader.numbers("colours.range");
    if (!range.empty()) {
        if (range.size() != 2 || !(range[0] < range[1]))
            throw reader.error("colours.range", "expected [low, high] with low < high");
        c.range = {range[0], range[1]};
    }
    return c;
}

} // namespace

std::vector<std::string> camera_preset_names() {
    std::vector<std::string> names;
    for (const auto& [name, camera] : kCameraPresets)
        names.emplace_back(name);
    return names;
}

std::vector<std::string> colour_by_names() {
    std::vector<std::string> names;
    for (const auto& [by, name] : kColourByNames)
        names.emplace_back(name);
    return names;
}

RenderOptions read_render_options(SceneReader& reader) {
    RenderOptions options;
    options.camera = read_camera(reader);
    options.colours = read_colours(reader);
    options.width = static_cast<int>(reader.integer("stills.width", options.width, 16, 16384));
    options.height = static_cast<int>(reader.integer("stills.height", options.height, 16, 16384));
    options.samples = static_cast<int>(reader.integer("stills.samples", options.samples, 1, 16));
    if (std::popcount(static_cast<unsigned>(options.samples)) != 1)
        throw reader.error("stills.samples", "expected 1, 2, 4, 8 or 16");
    options.dpi = reader.number("stills.dpi", options.dpi, {0.0, 1e5});
    options.label = reader.text("stills.label", options.label);
    if (reader.has("stills.time_stamp"))
        options.time_stamp = reader.boolean("stills.time_stamp", false);
    else
        reader.boolean("stills.time_stamp", false); // marks the key as known
    return options;
}

Stills read_stills(SceneReader& reader) {
    Stills stills;
    stills.options = read_render_options(reader);
    stills.times = reader.numbers("stills.times", non_negative());
    std::sort(stills.times.begin(), stills.times.end());
    stills.folder = reader.text("stills.folder", stills.folder);
    return stills;
}

std::string Stills::path_for(const std::string& scene_name, double time) const {
    char name[64];
    std::snprintf(name, sizeof name, "_t%g.png", time);
    return folder + "/" + scene_name + name;
}

void write_still(Renderer& renderer, const FrameView& frame, const RenderOptions& options,
                 const std::string& path, std::optional<double> time) {
    Image image = renderer.draw(frame, options);
    // Without a time, only the label: the stamp needs the frame's time.
    RenderOptions label = options;
    if (!time) label.time_stamp = false;
    draw_still_label(image, options, panel_label(label, 0, time.value_or(0.0)));
    write_png(image, path, options.dpi);
}

void write_still(const FrameView& frame, const RenderOptions& options, const std::string& path) {
    Renderer renderer;
    write_still(renderer, frame, options, path);
}

} // namespace granclock::render
