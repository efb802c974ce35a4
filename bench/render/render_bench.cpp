// Renderer speed on this machine (llvmpipe): frames per second at 1920x1080 for 400,
// 4000 and 40000 spheres with and without anti-aliasing, and the time of a 3840x2160
// anti-aliased still. --still FILE writes that still, --pov FILE the same frame as a
// POV-Ray scene (see compare_povray.sh).
#include "povray_scene.hpp"

#include "granclock/png.hpp"
#include "granclock/render.hpp"

#include <chrono>
#include <cstdio>
#include <cstring>
#include <random>

using namespace granclock;

namespace {

struct Frame {
    Container container;
    std::vector<float> positions;
    std::vector<std::uint8_t> species;
    render::FrameView view() const {
        render::FrameView v;
        v.container = &container;
        v.positions = positions;
        v.species = species;
        return v;
    }
};

// A gas in the lower part of the box, one sphere in ten large (Fig. 1's 360 + 40).
Frame gas(int n, unsigned seed) {
    Frame f;
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    const float top = 10.0f + 0.01f * n > 140.0f ? 140.0f : 10.0f + 0.01f * n;
    for (int i = 0; i < n; ++i) {
        f.species.push_back(i % 10 == 0 ? kLarge : kSmall);
        f.positions.insert(f.positions.end(), {2 + 96 * u(rng), 2 + 46 * u(rng), 2 + top * u(rng)});
    }
    return f;
}

double seconds_since(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

double frames_per_second(render::Renderer& renderer, int n, int samples) {
    render::RenderOptions o;
    o.width = 1920;
    o.height = 1080;
    o.samples = samples;
    std::vector<Frame> frames;
    for (unsigned k = 0; k < 4; ++k)
        frames.push_back(gas(n, k + 1));
    Image image;
    renderer.draw(frames[0].view(), o, image); // framebuffers and buffers sized
    const int count = n >= 40000 ? 4 : 12;
    const auto start = std::chrono::steady_clock::now();
    for (int i = 0; i < count; ++i)
        renderer.draw(frames[i % 4].view(), o, image);
    return count / seconds_since(start);
}

} // namespace

int main(int argc, char** argv) {
    const char* still_path = nullptr;
    const char* pov_path = nullptr;
    for (int i = 1; i + 1 < argc; i += 2) {
        if (std::strcmp(argv[i], "--still") == 0) still_path = argv[i + 1];
        if (std::strcmp(argv[i], "--pov") == 0) pov_path = argv[i + 1];
    }
    const auto cold = std::chrono::steady_clock::now();
    render::Renderer renderer;
    const Frame fig1 = gas(400, 42);
    render::RenderOptions small;
    small.width = 320;
    small.height = 240;
    renderer.draw(fig1.view(), small);
    std::printf("renderer: %s\n", renderer.gl_renderer().c_str());
    std::printf("first_draw_with_context_seconds: %.3f\n", seconds_since(cold));

    for (int n : {400, 4000, 40000})
        for (int samples : {1, 4})
            std::printf("fps_1920x1080_n%d_samples%d: %.1f\n", n, samples,
                        frames_per_second(renderer, n, samples));

    render::RenderOptions uhd;
    uhd.width = 3840;
    uhd.height = 2160;
    uhd.samples = 4;
    Image image;
    renderer.draw(fig1.view(), uhd, image); // warm: framebuffers allocated
    auto start = std::chrono::steady_clock::now();
    renderer.draw(fig1.view(), uhd, image);
    std::printf("still_3840x2160_samples4_n400_draw_seconds: %.3f\n", seconds_since(start));
    start = std::chrono::steady_clock::now();
    render::Renderer fresh;
    Image fresh_image = fresh.draw(fig1.view(), uhd);
    const std::string png = still_path ? still_path : "/tmp/granclock_bench_still.png";
    write_png(fresh_image, png);
    std::printf("still_3840x2160_samples4_n400_cold_with_png_seconds: %.3f\n",
                seconds_since(start));
    if (pov_path) bench::write_povray_scene(fig1.view(), uhd, pov_path);
    return 0;
}
