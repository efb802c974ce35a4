// bench_movie [frames]: how fast granclock films the clock at 1920x1080, and what the
// same movie costs the way users make one without granclock (PNG files, then the
// ffmpeg program). Prints "name: value" lines.
//
// bench_movie --quality TABLE FIGURE [frames]: what each encoder setting costs and loses.
// The default scene is filmed live (as above) losslessly (FFV1); those frames are
// encoded again by the program's MovieWriter for each codec, preset and CRF (the median
// wall time of 5), decoded with libavcodec and compared with them: PSNR and SSIM
// (libavfilter, frame_ssim.hpp) over all frames and of the worst frame, encode fps
// (MovieWriter::write, colour conversion included, and finish), file size. The markdown
// table goes to TABLE, PSNR against bit rate to FIGURE.
//
// Stages are timed alone on one thread: simulating one movie frame interval of the
// default scene, rendering it (OSMesa), plotting and layout, colour conversion and
// encoding. The live movie of `granclock run --movie` is then timed end to end with the
// program's own MovieRecorder fed by a Simulator; a synthetic 3D view (moving
// rectangles) isolates the plotting and encoding part and drives the PNG + ffmpeg route.
#include "bench_args.hpp"
#include "bench_timing.hpp"
#include "frame_ssim.hpp"

#include "granclock/atomic_file.hpp"
#include "granclock/capture.hpp"
#include "granclock/movie_frame.hpp"
#include "granclock/movie_pipeline.hpp"
#include "granclock/movie_reader.hpp"
#include "granclock/phase_plot.hpp"
#include "granclock/render.hpp"
#include "granclock/render_scene.hpp"
#include "granclock/samplers.hpp"
#include "granclock/scene.hpp"
#include "granclock/simulator.hpp"
#include "granclock/trajectories.hpp"
#include "granclock/video.hpp"

#include <cairo.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <thread>
#include <unistd.h>

using namespace granclock;

namespace {

using granclock::bench::median;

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
    return {t, "<i>V</i><sub>b</sub> = 0.72", 19, 400, "OSC"};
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

// The default scene (what `granclock` with no arguments runs) with its movie settings.
struct DefaultScene {
    Scene scene;
    MovieSettings movie;
    render::RenderOptions view;

    DefaultScene() {
        SceneReader reader(default_scene_text(), "<embedded>");
        scene = read_scene(reader);
        movie = read_movie_settings(reader, "unused.mp4");
        view = render::read_render_options(reader);
    }
    // Past the start-up transient, where the gas has spread over both compartments.
    Simulator settled_simulator(double settle_time = 200) const {
        Simulator sim(scene.system, scene.engine, scene.initial);
        sim.advance_to(settle_time);
        return sim;
    }
};

// `granclock run --movie` without the run file: the run loop over a Simulator with a
// count sampler (at the scene's count interval) and the movie sampler.
double live_movie_fps(const DefaultScene& d, const EncoderSettings& encoder,
                      const std::string& path, int frames) {
    MovieSettings movie = d.movie;
    movie.file = path;
    movie.encoder = encoder;
    Simulator sim(d.scene.system, d.scene.engine, d.scene.initial);
    SimulatedTrajectory trajectory(sim);
    const double start = wall_seconds();
    CountSampler counts(sim, Schedule(d.scene.outputs.count_interval, 0, true), nullptr);
    MovieSampler recorder(movie, d.view, d.scene);
    Sampler* const samplers[] = {&counts, &recorder};
    RunLog log;
    LoopOptions options;
    options.end = (frames - 1) * movie.frame_interval;
    run_loop(trajectory, samplers, log, options);
    recorder.finish();
    return frames / (wall_seconds() - start);
}

// One encoder setting of the quality table.
struct Encoding {
    std::string codec, preset;
    int crf;
    std::string extension;
};

// x264 at four presets and three CRFs, its default (veryfast, 20), AV1 and VP9 around
// their defaults (35 and 32) at the default speed and one slower; x264 at CRF 0
// (lossless in yuv420p: what the colour conversion alone loses) and FFV1 (lossless RGB:
// the check of the comparison itself, an infinite PSNR).
const std::vector<Encoding>& quality_cases() {
    static const std::vector<Encoding> cases = [] {
        std::vector<Encoding> c{{"libx264", "ultrafast", 0, ".mp4"}};
        for (const char* preset : {"ultrafast", "veryfast", "medium", "slow"})
            for (int crf : {18, 23, 28})
                c.push_back({"libx264", preset, crf, ".mp4"});
        c.push_back({"libx264", "veryfast", 20, ".mp4"});
        for (int crf : {28, 35, 45})
            c.push_back({"libsvtav1", "10", crf, ".webm"});
        c.push_back({"libsvtav1", "8", 35, ".webm"});
        for (int crf : {24, 32, 40})
            c.push_back({"libvpx-vp9", "6", crf, ".webm"});
        c.push_back({"libvpx-vp9", "4", 32, ".webm"});
        c.push_back({"ffv1", "", -1, ".mkv"});
        return c;
    }();
    return cases;
}

// Sum of squared RGB differences and the number of values compared.
struct SquaredError {
    double sum = 0;
    double count = 0;
    double psnr_db() const { return 10 * std::log10(255.0 * 255.0 * count / sum); }
};

SquaredError squared_rgb_error(const Image& a, const Image& b) {
    SquaredError e;
    for (std::size_t i = 0; i < a.rgba.size(); ++i)
        if (i % 4 != 3) {
            const double d = double(a.rgba[i]) - double(b.rgba[i]);
            e.sum += d * d;
            e.count += 1;
        }
    return e;
}

struct QualityRow {
    double encode_seconds = 0; // median
    std::uintmax_t bytes = 0;
    double psnr_db = 0;        // over every frame's RGB values
    double worst_frame_db = 0; // the lowest frame PSNR
    double ssim = 0;           // the mean over the frames
    double worst_ssim = 0;
};

QualityRow measure_encoding(const std::vector<Image>& frames, const Encoding& e,
                            const std::filesystem::path& folder, int repeats) {
    EncoderSettings settings;
    settings.codec = e.codec;
    settings.preset = e.preset;
    settings.crf = e.crf;
    settings.width = frames.front().width;
    settings.height = frames.front().height;
    const std::string path = (folder / ("quality" + e.extension)).string();
    std::vector<double> seconds;
    for (int k = 0; k < repeats; ++k) {
        const double start = wall_seconds();
        MovieWriter writer(path, settings);
        for (const Image& frame : frames)
            writer.write(frame);
        writer.finish();
        seconds.push_back(wall_seconds() - start);
    }
    QualityRow row;
    row.encode_seconds = median(seconds);
    row.bytes = std::filesystem::file_size(path);
    SquaredError total;
    row.worst_frame_db = INFINITY;
    std::size_t index = 0;
    bench::SsimMeter ssim(settings.width, settings.height);
    const MovieInfo info = read_movie(path, [&](const Image& decoded) {
        const Image& original = frames.at(index++);
        const SquaredError frame = squared_rgb_error(decoded, original);
        total.sum += frame.sum;
        total.count += frame.count;
        row.worst_frame_db = std::min(row.worst_frame_db, frame.psnr_db());
        ssim.add(decoded, original);
    });
    const std::vector<double> ssims = ssim.finish();
    if (ssims.size() != frames.size())
        throw std::runtime_error(path + ": " + std::to_string(ssims.size()) + " SSIM values for " +
                                 std::to_string(frames.size()) + " frames");
    row.ssim = 0;
    for (double v : ssims)
        row.ssim += v / double(ssims.size());
    row.worst_ssim = *std::min_element(ssims.begin(), ssims.end());
    if (std::size_t(info.frames) != frames.size())
        throw std::runtime_error(path + ": " + std::to_string(info.frames) + " frames decoded, " +
                                 std::to_string(frames.size()) + " written");
    row.psnr_db = total.psnr_db();
    return row;
}

// PSNR against bit rate, one curve per codec and preset measured at several CRFs, its
// label with the median encode fps.
struct MeasuredEncoding {
    Encoding encoding;
    double kbits, psnr_db, fps;
};

void save_quality_figure(const std::string& path, const std::vector<MeasuredEncoding>& rows) {
    std::vector<std::pair<std::string, std::vector<const MeasuredEncoding*>>> groups;
    for (const auto& r : rows) {
        if (!std::isfinite(r.psnr_db)) continue;
        const std::string name = r.encoding.codec + " " + r.encoding.preset;
        auto group = std::ranges::find(groups, name, &decltype(groups)::value_type::first);
        if (group == groups.end()) group = groups.insert(groups.end(), {name, {}});
        group->second.push_back(&r);
    }
    PeriodPlot plot;
    plot.x_label = "log<sub>10</sub> bit rate (kbit/s)";
    plot.y_label = "PSNR (dB)";
    plot.title = "encoders on the default scene's movie (1920x1080)";
    plot.y_from_zero = false;
    plot.legend_below = true; // the curves rise to the right
    for (auto& [name, group] : groups) {
        if (group.size() < 2) continue;
        std::sort(group.begin(), group.end(), [](auto* a, auto* b) { return a->kbits < b->kbits; });
        PeriodCurve curve;
        std::vector<double> fps;
        for (const MeasuredEncoding* r : group) {
            curve.points.push_back({std::log10(r->kbits), r->psnr_db});
            fps.push_back(r->fps);
        }
        char label[96];
        std::snprintf(label, sizeof label, "%s, %.0f fps", name.c_str(), median(fps));
        curve.label = label;
        plot.curves.push_back(std::move(curve));
    }
    save_curve_plot(path, plot, {396, 288});
}

int encoder_quality(const std::string& table_path, const std::string& figure_path,
                    int frame_count) {
    constexpr int kRepeats = 5;
    const DefaultScene scene;
    const auto folder =
        std::filesystem::temp_directory_path() / ("granclock-quality-" + std::to_string(getpid()));
    std::filesystem::create_directories(folder);
    EncoderSettings lossless;
    lossless.codec = "ffv1";
    const std::string source = (folder / "source.mkv").string();
    live_movie_fps(scene, lossless, source, frame_count);
    std::vector<Image> frames;
    read_movie(source, [&](const Image& frame) { frames.push_back(frame); });
    std::printf("frames: %zu of %dx%d (the default scene's live movie, t = 0..%g)\n", frames.size(),
                frames.front().width, frames.front().height,
                (frame_count - 1) * scene.movie.frame_interval);
    const double seconds_of_movie = frames.size() / lossless.fps;
    std::string table = "| codec | preset | CRF | PSNR (dB) | worst frame (dB) | SSIM | worst SSIM "
                        "| encode fps (median of 5) | kbit/s at 30 fps | file (KiB) |\n"
                        "| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n";
    std::vector<MeasuredEncoding> measured;
    for (const Encoding& e : quality_cases()) {
        const QualityRow r = measure_encoding(frames, e, folder, kRepeats);
        const double fps = frames.size() / r.encode_seconds;
        const double kbits = 8e-3 * r.bytes / seconds_of_movie;
        measured.push_back({e, kbits, r.psnr_db, fps});
        std::printf("%s_%s_crf%d: psnr %.2f dB, worst frame %.2f dB, ssim %.5f (worst %.5f), "
                    "%.2f fps, %ju bytes\n",
                    e.codec.c_str(), e.preset.c_str(), e.crf, r.psnr_db, r.worst_frame_db, r.ssim,
                    r.worst_ssim, fps, r.bytes);
        std::fflush(stdout);
        char line[256];
        std::snprintf(line, sizeof line,
                      "| %s | %s | %d | %.2f | %.2f | %.5f | %.5f | %.2f | %.0f | %.0f |\n",
                      e.codec.c_str(), e.preset.c_str(), e.crf, r.psnr_db, r.worst_frame_db, r.ssim,
                      r.worst_ssim, fps, kbits, r.bytes / 1024.0);
        table += line;
    }
    write_atomically(table_path,
                     [&](const std::string& partial) { std::ofstream(partial) << table; });
    save_quality_figure(figure_path, measured);
    std::printf("wrote %s and %s\n", table_path.c_str(), figure_path.c_str());
    std::filesystem::remove_all(folder);
    return 0;
}

} // namespace

int main(int argc, char** argv) {
    int frames = 0; // 0: 90, or 40 for --quality
    std::vector<std::string> quality;
    CLI::App app{"Movie speed: the CPU time of each stage and the live movie's frames per "
                 "second; --quality: PSNR and bit rate of each codec, preset and CRF",
                 "bench_movie"};
    app.add_option("frames", frames, "frames to film (at least 10)")->check(CLI::Range(10, 100000));
    app.add_option("--quality", quality, "re-encode at each setting: write TABLE and FIGURE")
        ->expected(2)
        ->type_name("TABLE FIGURE");
    if (const auto exit_code = granclock::bench::parse_arguments(app, argc, argv))
        return *exit_code;
    if (!quality.empty()) return encoder_quality(quality[0], quality[1], frames ? frames : 40);
    if (frames == 0) frames = 90;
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
    const DefaultScene scene;
    std::printf("scene: default (N = %d, movie.frame_interval = %g)\n",
                scene.scene.system.particle_count(), scene.movie.frame_interval);
    MovieFrameComposer composer(s.layout);
    Image view(int(composer.layout().view.width), int(composer.layout().view.height));
    const int stage_frames = std::min(frames, 40);
    Simulator sim = scene.settled_simulator();
    std::vector<std::vector<float>> positions(stage_frames);
    const double sim_cpu = cpu_per_frame(stage_frames, [&](int k) {
        sim.advance_to(sim.time() + scene.movie.frame_interval);
        sim.positions(positions[k]);
    });
    const std::vector<std::uint8_t> species = sim.species();
    render::Renderer renderer;
    render::RenderOptions view_options = scene.view;
    view_options.width = view.width;
    view_options.height = view.height;
    const auto frame_view = [&](int k) {
        return render::frame_of(scene.scene.system, positions[k], species, sim.floor_height());
    };
    renderer.draw(frame_view(0), view_options, view); // creates the GL context
    const double render_cpu = cpu_per_frame(
        stage_frames, [&](int k) { renderer.draw(frame_view(k), view_options, view); });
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
    std::printf("cpu_ms_per_frame_simulation: %.2f\n", 1e3 * sim_cpu);
    std::printf("cpu_ms_per_frame_rendering: %.2f\n", 1e3 * render_cpu);
    std::printf("render_size: %dx%d\n", view.width, view.height);
    std::printf("cpu_ms_per_frame_view_synthetic: %.2f\n", 1e3 * view_cpu);
    std::printf("cpu_ms_per_frame_plotting_and_layout: %.2f\n", 1e3 * plot_cpu);
    std::printf("cpu_ms_per_frame_colour_conversion: %.2f\n", 1e3 * convert_cpu);
    std::printf("cpu_ms_per_frame_encoding: %.2f\n", 1e3 * encode_cpu);
    // The live movie: every stage on the cores, but the simulation alone on its thread.
    const double live_summed = sim_cpu + render_cpu + plot_cpu + convert_cpu + encode_cpu;
    const double live_bound = std::min(cores / live_summed, 1 / sim_cpu);
    std::printf("cpu_ms_per_frame_total_live: %.2f\n", 1e3 * live_summed);
    std::printf("fps_bound_live: %.2f\n", live_bound);
    const double live_fps =
        live_movie_fps(scene, s.encoder, (s.folder / "live.mp4").string(), frames);
    std::printf("fps_live_movie_end_to_end: %.2f\n", live_fps);
    std::printf("fraction_of_bound_live: %.3f\n", live_fps / live_bound);

    // The same without simulation and renderer (synthetic view): plots and encoding.
    const double summed = view_cpu + plot_cpu + convert_cpu + encode_cpu;
    const double bound = cores / summed;
    std::printf("cpu_ms_per_frame_total_synthetic: %.2f\n", 1e3 * summed);
    std::printf("fps_bound_synthetic: %.2f\n", bound);
    const double pipeline_fps = end_to_end_fps(s, frames);
    std::printf("fps_end_to_end_synthetic: %.2f\n", pipeline_fps);
    std::printf("fraction_of_bound_synthetic: %.3f\n", pipeline_fps / bound);
    const double png_fps = png_route_fps(s, frames);
    if (png_fps > 0) {
        std::printf("fps_png_then_ffmpeg_cli: %.2f\n", png_fps);
        std::printf("speedup_over_png_route_synthetic: %.2f\n", pipeline_fps / png_fps);
    } else {
        std::printf("fps_png_then_ffmpeg_cli: unavailable (the ffmpeg program failed)\n");
    }
    std::filesystem::remove_all(s.folder);
    return 0;
}
