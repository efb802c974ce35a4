// The same frame and camera as a POV-Ray scene, for timing POV-Ray against OSMesa.
#pragma once

#include "granclock/render.hpp"

#include <string>

namespace granclock::bench {

// POV-Ray is left-handed with y up: our (x, y, z) with z up becomes <x, z, y>.
void write_povray_scene(const render::FrameView& frame, const render::RenderOptions& options,
                        const std::string& path);

} // namespace granclock::bench
