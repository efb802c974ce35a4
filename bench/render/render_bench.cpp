// Renderer speed on this machine (llvmpipe): frames per second at 1920x1080 for 400,
// 4000 and 40000 spheres with and without anti-aliasing, and the time of a 3840x2160
// anti-aliased still. --still FILE writes that still, --pov FILE the same frame as a
// POV-Ray scene (see compare_povray.sh).
//
// --accuracy TABLE [--figure FIGURE] instead measures anti-aliasing: a real frame (the default
// scene simulated to t = 200, its own camera and colours, 1280x720) drawn at 1, 2, 4, 8 and 16
// samples, each against a reference of 16 samples at twice the width and height
// averaged 2x2 (64 samples per pixel): PSNR, mean channel difference (everywhere and on
// the outlines), largest difference, and the median draw time of 5. The markdown table
// goes to TABLE, the mean differences against the draw time to FIGURE (docs/accuracy.md).
#include "bench_args.hpp"
#include "bench_timing.hpp"
#include "povray_scene.hpp"

#include "granclock/atomic_file.hpp"
#include "granclock/frame_check.hpp"
#include "granclock/phase_plot.hpp"
#include "granclock/png.hpp"
#include "granclock/render.hpp"
#include "granclock/render_scene.hpp"
#include "granclock/scene.hpp"
#include "granclock/simulator.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <random>

using namespace granclock;

namespace {

using granclock::bench::seconds_since;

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

// The default scene (what `granclock` with no arguments runs) simulated to `time`.
struct SimulatedFrame {
    Scene scene;
    render::RenderOptions options; // the scene's camera and colours
    std::vector<float> positions;
    std::vector<std::uint8_t> species;
    double floor_height = 0;

    explicit SimulatedFrame(double time) {
        SceneReader reader(default_scene_text(), "<embedded>");
        scene = read_scene(reader);
        options = render::read_render_options(reader);
        Simulator sim(scene.system, scene.engine, scene.initial);
        sim.advance_to(time);
        sim.positions(positions);
        species = sim.species();
        floor_height = sim.floor_height();
    }
    render::FrameView view() const {
        return render::frame_of(scene.system, positions, species, floor_height);
    }
};

constexpr int kRepeats = 5;

// The median draw time of each of `options` over kRepeats rounds, the options taking
// turns so that the load of a busy machine falls on all alike; each timed draw follows
// an untimed one that sizes the framebuffers. `images` gets the pictures.
std::vector<double> median_draw_seconds(render::Renderer& renderer, const render::FrameView& frame,
                                        const std::vector<render::RenderOptions>& options,
                                        std::vector<Image>& images) {
    images.resize(options.size());
    std::vector<std::vector<double>> seconds(options.size());
    for (int round = 0; round < kRepeats; ++round)
        for (std::size_t k = 0; k < options.size(); ++k) {
            renderer.draw(frame, options[k], images[k]);
            const auto start = std::chrono::steady_clock::now();
            renderer.draw(frame, options[k], images[k]);
            seconds[k].push_back(seconds_since(start));
        }
    std::vector<double> medians;
    for (const auto& s : seconds)
        medians.push_back(bench::median(s));
    return medians;
}

// Mean |difference| of the RGB channels (the ones PSNR counts; alpha is always 255).
double mean_rgb_difference(const Image& a, const Image& b) {
    double sum = 0;
    for (std::size_t i = 0; i < a.rgba.size(); ++i)
        if (i % 4 != 3) sum += std::abs(int(a.rgba[i]) - int(b.rgba[i]));
    return sum / (0.75 * double(a.rgba.size()));
}

// Mean |difference| of the RGB channels on the outlines of `reference` only: pixels
// where a channel differs by more than 16 from the pixel to the right or below. Away
// from them every sample count gives the same colour up to rounding.
double mean_outline_difference(const Image& image, const Image& reference) {
    double sum = 0;
    long values = 0;
    for (int y = 0; y + 1 < reference.height; ++y)
        for (int x = 0; x + 1 < reference.width; ++x) {
            const std::uint8_t* r = reference.pixel(x, y);
            bool outline = false;
            for (int c = 0; c < 3; ++c)
                outline = outline || std::abs(r[c] - reference.pixel(x + 1, y)[c]) > 16 ||
                          std::abs(r[c] - reference.pixel(x, y + 1)[c]) > 16;
            if (!outline) continue;
            for (int c = 0; c < 3; ++c)
                sum += std::abs(int(image.pixel(x, y)[c]) - int(r[c]));
            values += 3;
        }
    return sum / double(values);
}

const char* sampling_method(int samples) {
    switch (samples) {
    case 1:
        return "one sample";
    case 2:
        return "2 shifted passes";
    case 4:
        return "4 multisamples";
    case 8:
        return "2 shifted passes of 4 multisamples";
    default:
        return "4 shifted passes of 4 multisamples";
    }
}

int anti_aliasing_accuracy(const std::string& table_path, const std::string& figure_path) {
    const SimulatedFrame frame(200.0);
    render::RenderOptions o = frame.options;
    o.width = 1280;
    o.height = 720;
    o.colours.key = false; // text drawn after the picture, the same at every sample count
    o.edge_width = 1.5;    // the default at 720 rows, fixed so the reference scales it
    render::RenderOptions large = o;
    large.width *= 2;
    large.height *= 2;
    large.edge_width *= 2;
    large.samples = 16;
    const std::vector<int> sample_counts{1, 2, 4, 8, 16};
    std::vector<render::RenderOptions> options{large};
    for (int samples : sample_counts) {
        options.push_back(o);
        options.back().samples = samples;
    }
    render::Renderer renderer;
    std::vector<Image> images;
    const std::vector<double> seconds =
        median_draw_seconds(renderer, frame.view(), options, images);
    const Image reference = render::downsample(images[0], 2);
    const double reference_seconds = seconds[0];
    std::printf("frame: default scene at t = 200, N = %zu, %dx%d\n", frame.species.size(), o.width,
                o.height);
    std::printf("reference: 16 samples at %dx%d averaged 2x2, draw %.3f s\n", large.width,
                large.height, reference_seconds);
    std::string table =
        "| samples | method | PSNR (dB) | mean \\|diff\\| | on outlines | max \\|diff\\| | draw ms "
        "(median of 5) | time / 1 sample |\n| ---: | --- | ---: | ---: | ---: | ---: | ---: | ---: "
        "|\n";
    PeriodCurve outline_curve{"on the outlines", {}, {}, {}};
    PeriodCurve all_curve{"all pixels", {}, {}, {}};
    for (std::size_t k = 0; k < sample_counts.size(); ++k) {
        const int samples = sample_counts[k];
        const Image& image = images[k + 1];
        const double ms = 1e3 * seconds[k + 1];
        const auto c = render::compare_images(image, reference, render::Tolerance{});
        const double mean = mean_rgb_difference(image, reference);
        const double outline = mean_outline_difference(image, reference);
        std::printf("samples%d_psnr_db: %.2f\nsamples%d_mean_difference: %.3f\n"
                    "samples%d_mean_outline_difference: %.3f\nsamples%d_max_difference: %d\n"
                    "samples%d_draw_ms: %.1f\n",
                    samples, c.psnr, samples, mean, samples, outline, samples, c.max_raw_difference,
                    samples, ms);
        char row[256];
        std::snprintf(row, sizeof row, "| %d | %s | %.2f | %.3f | %.2f | %d | %.1f | %.2f |\n",
                      samples, sampling_method(samples), c.psnr, mean, outline,
                      c.max_raw_difference, ms, seconds[k + 1] / seconds[1]);
        table += row;
        outline_curve.points.push_back({std::log10(ms), std::log10(outline)});
        all_curve.points.push_back({std::log10(ms), std::log10(mean)});
    }
    PeriodPlot plot;
    plot.curves = {outline_curve, all_curve};
    plot.x_label = "log<sub>10</sub> draw time (ms)";
    plot.y_label = "log<sub>10</sub> mean |difference| (of 255)";
    plot.title = "1, 2, 4, 8, 16 samples against 64 (1280x720)";
    plot.y_from_zero = false;
    save_curve_plot(figure_path, plot);
    char note[256];
    std::snprintf(note, sizeof note,
                  "\nReference: 16 samples at %dx%d averaged 2x2 (64 per pixel), drawn in "
                  "%.0f ms (median of 5).\n",
                  large.width, large.height, 1e3 * reference_seconds);
    table += note;
    write_atomically(table_path,
                     [&](const std::string& partial) { std::ofstream(partial) << table; });
    std::printf("wrote %s and %s\n", table_path.c_str(), figure_path.c_str());
    return 0;
}

} // namespace

int main(int argc, char** argv) {
    std::string still, pov, accuracy_table, accuracy_figure = "anti-aliasing.png";
    CLI::App app{"Renderer speed: frames per second and the time of a 4K still", "render_bench"};
    app.add_option("--still", still, "also write the 4K still to this PNG");
    app.add_option("--pov", pov, "also write the same frame as a POV-Ray scene");
    CLI::Option* accuracy =
        app.add_option("--accuracy", accuracy_table,
                       "instead: anti-aliasing error against draw time, into this table");
    app.add_option("--figure", accuracy_figure, "with --accuracy: the figure to write")
        ->capture_default_str()
        ->needs(accuracy);
    if (const auto exit_code = granclock::bench::parse_arguments(app, argc, argv))
        return *exit_code;
    if (!accuracy_table.empty()) return anti_aliasing_accuracy(accuracy_table, accuracy_figure);
    const char* still_path = still.empty() ? nullptr : still.c_str();
    const char* pov_path = pov.empty() ? nullptr : pov.c_str();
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
