// What a frame's colours mean, drawn in its top left corner: the species with their radii,
// or, when colouring by speed or height, a colour bar with its ends' values.
#pragma once

#include "granclock/render.hpp"

#include <array>

namespace granclock::render::detail {

// `scale`: the values the renderer put at the ends of the colour scale (speed or height);
// `x0`: the key's left edge (a strip's key column starts at 0, a panel's key too).
void draw_key(Image& image, const FrameView& frame, const RenderOptions& options,
              std::array<double, 2> scale, int x0 = 0);
// The width and height of the region the key draws in, for a picture of options.height.
std::array<int, 2> key_size(const RenderOptions& options);

} // namespace granclock::render::detail
