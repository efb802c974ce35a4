// What a frame's colours mean, drawn in its top left corner: the species with their radii,
// or, when colouring by speed or height, a colour bar with its ends' values.
#pragma once

#include "granclock/render.hpp"

#include <array>
#include <span>

namespace granclock::render::detail {

// The values mapped to the ends of colour_map: `asked` unless its ends are equal, else
// the values' own range.
std::array<double, 2> value_range(std::span<const float> values, std::array<double, 2> asked);

void draw_key(Image& image, const FrameView& frame, const RenderOptions& options);

} // namespace granclock::render::detail
