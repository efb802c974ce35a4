// Writes the golden references of test_render_gl: render_golden --write DIR.
// Not run by the tests: regenerate only after a deliberate change of the picture,
// look at the new files, and commit them with that change.
#include "golden_frames.hpp"

#include "granclock/png.hpp"

#include <cstdio>
#include <cstring>

int main(int argc, char** argv) {
    if (argc != 3 || std::strcmp(argv[1], "--write") != 0) {
        std::fprintf(stderr, "usage: render_golden --write DIR (e.g. tests/render/golden)\n");
        return 2;
    }
    granclock::render::Renderer renderer;
    for (const auto& frame : granclock::test::golden_frames()) {
        const std::string path = std::string(argv[2]) + "/" + frame.name + ".png";
        granclock::write_png(renderer.draw(frame.view(), frame.options), path);
        std::printf("wrote %s\n", path.c_str());
    }
    return 0;
}
