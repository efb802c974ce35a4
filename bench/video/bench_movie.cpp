// bench_movie [frames]: how fast granclock films the clock at 1920x1080, and what the
// same movie costs the way users make one without granclock (PNG files, then the
// ffmpeg program). Prints "name: value" lines.
//
// The 3D view is a synthetic stand-in (moving rectangles) until the renderer is wired
// in; its cost is reported as its own stage.
#include "granclock/movie_frame.hpp"
#include "granclock/movie_pipeline.hpp"
#include "granclock/video.hpp"

#include <cairo.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <functional>
#include <string>
#include <thread>
#include <unistd.h>

using namespace granclock;

namespace {

constexpr double kFrameInterval = 2.0; // simulated time per frame
constexpr double kDuration = 2000;

double cpu_seconds() {
    timespec now{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &now);
    return now.tv_sec + 1e-9 * now.tv_nsec;
}
double wall_seconds() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

// An oscillation like Fig. 2(a2), sampled once per time unit.
CountSeries series_until(double t) {
    CountSeries series;
    for (double s = 0; s <= t; s += 1) {
        const double small = 0.5 + 0.4 * std::sin(2 * M_PI * s / 350);
        const double large = 0.5 + 0.45 * std::sin(2 * M_PI * s / 350 - 1.3);
        series.append_fractions(s, {small, 1 - small, large, 1 - large});
    }
    return series;
}

void synthetic_view(Image& view, int frame) {
    for (int y = 0; y < view.height; ++y) {
        std::uint8_t* row = view.pixel(0, y);
        for (int x = 0; x < view.width; ++x) {
            const bool sphere = ((x + 7 * frame) / 40 + (y + 3 * frame) / 40) % 5 == 0;
            row[4 * x] = sphere ? 30 : std::uint8_t(60 + x % 50);
            row[4 * x + 1] = sphere ? 30 : std::uint8_t(70 + y % 60);
            row[4 * x + 2] = sphere ? 40 : 110;
            row[4 * x + 3] = 255;
        }
    }
}

// CPU seconds per call of `stage`, over `count` calls.
double cpu_per_frame(int count, const std::function<void(int)>& stage) {
    const double start = cpu_seconds();
    for (int k = 0; k < count; ++k)
        stage(k);
    return (cpu_seconds() - start) / count;
}

struct Setup {
    LayoutOptions layout;
    EncoderSettings encoder;
    std::filesystem::path folder;
};

Caption caption_at(double t) {
    return {t, 0.72, 19, 400, "OSC"};
}

// Every worker gets its own view image and composer.
FrameRendererFactory synthetic_renderer(const LayoutOptions& layout) {
    return [layout] {
        auto composer = std::make_shared<MovieFrameComposer>(layout);
        auto view = std::make_shared<Image>(int(composer->layout().view.width),
                                            int(composer->layout().view.height));
        return [composer, view](const FrameJob& job) -> const Image& {
            synthetic_view(*view, int(job.index));
            return composer->compose(*view, job.series, job.time, job.caption);
        };
    };
}

double end_to_end_fps(const Setup& s, int frames) {
    const std::string path = (s.folder / "pipeline.mp4").string();
    const double start = wall_seconds();
    {
        MovieWriter writer(path, s.encoder);
        MoviePipeline pipeline(writer, synthetic_renderer(s.layout));
        CountSeries series;
        for (int k = 0; k < frames; ++k) {
            const double t = k * kFrameInterval;
            FrameJob job;
            job.time = t;
            job.series = series_until(t);
            job.caption = caption_at(t);
            pipeline.push(std::move(job));
        }
        pipeline.finish();
    }
    return frames / (wall_seconds() - start);
}

void write_png(const Image& frame, const std::string& path) {
    cairo_surface_t* surface =
        cairo_image_surface_create(CAIRO_FORMAT_RGB24, frame.width, frame.height);
    unsigned char* data = cairo_image_surface_get_data(surface);
    const int stride = cairo_image_surface_get_stride(surface);
    for (int y = 0; y < frame.height; ++y)
        for (int x = 0; x < frame.width; ++x) {
            const std::uint8_t* p = frame.pixel(x, y);
            const std::uint32_t word = (0xffu << 24) | (p[0] << 16) | (p[1] << 8) | p[2];
            std::memcpy(data + y * stride + 4 * x, &word, 4);
        }
    cairo_surface_mark_dirty(surface);
    cairo_surface_write_to_png(surface, path.c_str());
    cairo_surface_destroy(surface);
}

// The route without granclock's encoder: every frame as PNG, then the ffmpeg program.
double png_route_fps(const Setup& s, int frames) {
    const auto pngs = s.folder / "png";
    std::filesystem::create_directories(pngs);
    const double start = wall_seconds();
    MovieFrameComposer composer(s.layout);
    Image view(int(composer.layout().view.width), int(composer.layout().view.height));
    for (int k = 0; k < frames; ++k) {
        const double t = k * kFrameInterval;
        synthetic_view(view, k);
        char name[32];
        std::snprintf(name, sizeof name, "%05d.png", k);
        write_png(composer.compose(view, series_until(t), t, caption_at(t)),
                  (pngs / name).string());
    }
    const std::string command =
        "ffmpeg -nostdin -y -loglevel error -framerate " + std::to_string(int(s.encoder.fps)) +
        " -i " + (pngs / "%05d.png").string() + " -c:v libx264 -preset " + s.encoder.preset +
        " -crf " + std::to_string(default_crf("libx264")) + " -pix_fmt yuv420p " +
        (s.folder / "png-route.mp4").string();
    if (std::system(command.c_str()) != 0) return 0;
    return frames / (wall_seconds() - start);
}

} // namespace

int main(int argc, char** argv) {
    const int frames = argc > 1 ? std::max(10, std::atoi(argv[1])) : 90;
    Setup s;
    s.encoder.preset = "veryfast";
    s.layout.duration = kDuration;
    s.folder =
        std::filesystem::temp_directory_path() / ("granclock-bench-" + std::to_string(getpid()));
    std::filesystem::create_directories(s.folder);
    const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
    std::printf("frame_size: %dx%d\n", s.encoder.width, s.encoder.height);
    std::printf("codec: libx264\npreset: %s\ncrf: %d\nframes: %d\ncores: %u\n",
                s.encoder.preset.c_str(), default_crf("libx264"), frames, cores);

    // Stages alone, one thread each (the encoder uses its own threads).
    MovieFrameComposer composer(s.layout);
    Image view(int(composer.layout().view.width), int(composer.layout().view.height));
    const int stage_frames = std::min(frames, 40);
    const double view_cpu = cpu_per_frame(stage_frames, [&](int k) { synthetic_view(view, k); });
    std::vector<CountSeries> series;
    for (int k = 0; k < stage_frames; ++k)
        series.push_back(series_until(k * kFrameInterval));
    const double plot_cpu = cpu_per_frame(stage_frames, [&](int k) {
        composer.compose(view, series[k], k * kFrameInterval, caption_at(k * kFrameInterval));
    });
    std::vector<Image> composed;
    for (int k = 0; k < stage_frames; ++k) {
        synthetic_view(view, k);
        composed.push_back(composer.compose(view, series[k], k * kFrameInterval, caption_at(k)));
    }
    std::vector<EncoderFramePtr> converted;
    double convert_cpu = 0, encode_cpu = 0;
    {
        MovieWriter writer((s.folder / "stages.mp4").string(), s.encoder);
        FrameConverter converter(writer);
        convert_cpu = cpu_per_frame(
            stage_frames, [&](int k) { converted.push_back(converter.convert(composed[k])); });
        encode_cpu =
            cpu_per_frame(stage_frames, [&](int k) { writer.write(std::move(converted[k])); });
        const double flush_start = cpu_seconds();
        writer.finish(); // the encoder's look-ahead frames are encoded here
        encode_cpu += (cpu_seconds() - flush_start) / stage_frames;
    }
    std::printf("cpu_ms_per_frame_view_synthetic: %.2f\n", 1e3 * view_cpu);
    std::printf("cpu_ms_per_frame_plotting_and_layout: %.2f\n", 1e3 * plot_cpu);
    std::printf("cpu_ms_per_frame_colour_conversion: %.2f\n", 1e3 * convert_cpu);
    std::printf("cpu_ms_per_frame_encoding: %.2f\n", 1e3 * encode_cpu);
    const double summed = view_cpu + plot_cpu + convert_cpu + encode_cpu;
    const double bound = cores / summed;
    std::printf("cpu_ms_per_frame_total: %.2f\n", 1e3 * summed);
    std::printf("fps_bound_from_stages: %.2f\n", bound);

    const double pipeline_fps = end_to_end_fps(s, frames);
    std::printf("fps_end_to_end: %.2f\n", pipeline_fps);
    std::printf("fraction_of_bound: %.3f\n", pipeline_fps / bound);
    const double png_fps = png_route_fps(s, frames);
    if (png_fps > 0) {
        std::printf("fps_png_then_ffmpeg_cli: %.2f\n", png_fps);
        std::printf("speedup_over_png_route: %.2f\n", pipeline_fps / png_fps);
    } else {
        std::printf("fps_png_then_ffmpeg_cli: unavailable (the ffmpeg program failed)\n");
    }
    std::filesystem::remove_all(s.folder);
    return 0;
}
