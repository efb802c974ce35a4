// What a frame's colours mean, drawn in its top left corner: the species with their radii,
// or, when colouring by speed or height, a colour bar with its ends' values.
#pragma once

#include "granclock/render.hpp"

#include <array>

namespace granclock::render::detail {

// `scale`: the values the renderer put at the ends of the colour scale (speed or height).
void draw_key(Image& image, const FrameView& frame, const RenderOptions& options,
              std::array<double, 2> scale);

} // namespace granclock::render::detail
