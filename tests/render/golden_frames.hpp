// Fixed synthetic frames behind the golden references in tests/render/golden/.
// Regenerate the references (only after a deliberate change of the picture) with
//   build-render/tests/render/render_golden --write tests/render/golden
#pragma once

#include "granclock/render.hpp"

#include <string>
#include <vector>

namespace granclock::test {

struct GoldenFrame {
    std::string name; // the reference is golden/<name>.png
    Container container;
    std::vector<float> positions;
    std::vector<std::uint8_t> species;
    double floor_height = 0.0;
    render::RenderOptions options;

    render::FrameView view() const;
    void add(int species_index, float x, float y, float z);
};

// The empty box (oblique), a known arrangement of spheres (oblique) and the same
// arrangement from the front with the floor raised: 320x240, 4 samples each.
std::vector<GoldenFrame> golden_frames();

std::string golden_path(const std::string& name);

} // namespace granclock::test
