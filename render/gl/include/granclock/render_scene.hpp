// What a scene file says about drawing: tables [camera], [colours] and [stills].
#pragma once

#include "granclock/render.hpp"
#include "granclock/scene_reader.hpp"

#include <optional>
#include <string>
#include <vector>

namespace granclock::render {

// [camera]: preset ("oblique" | "front"), azimuth, elevation, fov, top, margin,
//           eye = [x, y, z] and target = [x, y, z] (both or neither: an explicit camera).
// [colours]: background, small, large, edges, wall, floor ("#rrggbb"), wall_opacity,
//            by ("species" | "speed" | "height"), range = [low, high].
//            background may also be "transparent" (alpha 0).
// [stills]: width, height, samples (the size of stills; also the defaults of `render`),
//           dpi (stored in the files), label and time_stamp (RenderOptions).
RenderOptions read_render_options(SceneReader& reader);
// The values camera.preset and colours.by take (kCameraPresets, kColourByNames), for the
// command line's checks.
std::vector<std::string> camera_preset_names();
std::vector<std::string> colour_by_names();

// Stills a scene asks `granclock run` for: [stills] times = [t1, t2, ...] (simulated
// times, sorted, each >= 0; empty: none) and folder (default "out", beside the run files:
// a command never writes into the tracked media/ unless told to).
struct Stills {
    std::vector<double> times;
    std::string folder = "out";
    RenderOptions options; // from [camera], [colours] and [stills] width, height, samples
    // <folder>/<scene name>_t<time>.png, e.g. out/fig2a_t1234.5.png
    std::string path_for(const std::string& scene_name, double time) const;
};
Stills read_stills(SceneReader& reader);

// Draws one frame with its label (and, given its time, the time stamp) and writes it
// as PNG at options.dpi (to its partial name, renamed when complete).
void write_still(Renderer& renderer, const FrameView& frame, const RenderOptions& options,
                 const std::string& path, std::optional<double> time = std::nullopt);
// The same with a renderer of its own (an OSMesa context per call: fine for a few stills).
void write_still(const FrameView& frame, const RenderOptions& options, const std::string& path);

} // namespace granclock::render
