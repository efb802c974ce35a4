#include "golden_frames.hpp"

namespace granclock::test {

render::FrameView GoldenFrame::view() const {
    render::FrameView view;
    view.container = &container;
    view.positions = positions;
    view.species = species;
    view.floor_height = floor_height;
    return view;
}

void GoldenFrame::add(int species_index, float x, float y, float z) {
    species.push_back(static_cast<std::uint8_t>(species_index));
    positions.insert(positions.end(), {x, y, z});
}

namespace {

render::RenderOptions small_picture(const render::Camera& camera) {
    render::RenderOptions options;
    options.width = 320;
    options.height = 240;
    options.samples = 4;
    options.camera = camera;
    options.camera.top = 80.0;   // the lower half, where the spheres are
    options.colours.key = false; // the key has frames of its own below
    return options;
}

// A 5 x 3 block of small spheres resting on the left floor, four large ones on the
// right floor, one small sphere passing through the hole and one large in mid-air.
void arrange(GoldenFrame& frame) {
    for (int i = 0; i < 5; ++i)
        for (int j = 0; j < 3; ++j)
            frame.add(kSmall, 10.0f + 6.0f * i, 12.0f + 12.0f * j, 1.0f);
    for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 2; ++j)
            frame.add(kLarge, 65.0f + 18.0f * i, 15.0f + 20.0f * j, 2.0f);
    frame.add(kSmall, 50.0f, 25.0f, 50.0f);
    frame.add(kLarge, 12.0f, 38.0f, 28.0f);
}

} // namespace

std::vector<GoldenFrame> golden_frames() {
    std::vector<GoldenFrame> frames(5);
    frames[0].name = "empty_box";
    frames[0].options = small_picture(render::oblique_camera());
    frames[1].name = "spheres_oblique";
    frames[1].options = small_picture(render::oblique_camera());
    arrange(frames[1]);
    frames[2].name = "spheres_front";
    frames[2].options = small_picture(render::front_camera());
    frames[2].floor_height = 0.5;
    arrange(frames[2]);
    // The key: the species with their radii, and the colour bar of colouring by height.
    frames[3].name = "key_species";
    frames[3].options = small_picture(render::oblique_camera());
    frames[3].options.colours.key = true;
    arrange(frames[3]);
    frames[4].name = "key_height";
    frames[4].options = frames[3].options;
    frames[4].options.colours.by = render::ColourBy::Height;
    arrange(frames[4]);
    return frames;
}

std::string golden_path(const std::string& name) {
    return std::string(GRANCLOCK_SOURCE_DIR) + "/tests/render/golden/" + name + ".png";
}

} // namespace granclock::test
