// granclock render / check-frame: frames of a run file drawn off-screen (OSMesa), and
// the movie of a stored run with the layout of live movies.
#include "commands.hpp"
#include "file_names.hpp"
#include "movie_plan.hpp"
#include "option_checks.hpp"
#include "size_option.hpp"
#include "granclock/text_format.hpp"

#include "granclock/capture.hpp"
#include "granclock/errors.hpp"
#include "granclock/frame_check.hpp"
#include "granclock/input_file.hpp"
#include "granclock/interrupt.hpp"
#include "granclock/period.hpp"
#include "granclock/png.hpp"
#include "granclock/render_scene.hpp"
#include "granclock/runfile.hpp"
#include "granclock/samplers.hpp"
#include "granclock/trajectories.hpp"

#include <cmath>
#include <cstdio>
#include <memory>
#include <tuple>

#include <unistd.h>

namespace granclock::cli {
namespace {

// What both subcommands share: the run, how to draw it, and the flags that override
// the run's own [camera], [colours] and [stills] keys.
struct DrawArgs {
    std::string run_file;
    std::string size;
    int samples = 0;
    std::string camera;
    std::string colour_by;
    double dpi = 0;
    std::vector<std::string> sets;
};

struct RenderArgs : DrawArgs {
    std::string still;
    int strip = 0;
    double from = 0, to = 0;
    bool has_from = false, has_to = false;
    std::vector<double> times; // --times: the strip's panels at these times
    std::string out;
    // --movie and the flags that override the run's [movie] keys
    MovieOverrides movie;
    bool orbit = false;
    bool yes = false; // --yes: a long movie without asking
};

struct CheckArgs : DrawArgs {
    long frame = 0;
    std::string reference;
    int tolerance = render::Tolerance{}.max_difference;
    double min_psnr = render::Tolerance{}.min_psnr;
    std::string difference;
};

void add_draw_options(CLI::App* sub, DrawArgs& args) {
    sub->add_option("run", args.run_file, "run file (.h5) with frames")->required();
    sub->add_option("--size", args.size, "picture size WIDTHxHEIGHT (default: [stills] keys)");
    // As text: CLI11 reads an empty value into an int as 0, past any check.
    sub->add_option_function<std::string>(
        "--samples",
        [&args](const std::string& text) {
            for (const int allowed : {1, 2, 4, 8, 16})
                if (text == std::to_string(allowed)) {
                    args.samples = allowed;
                    return;
                }
            throw CLI::ValidationError("--samples", "value '" + text + "' not in {1,2,4,8,16}");
        },
        "anti-aliasing samples per pixel: 1, 2, 4, 8 or 16");
    sub->add_option("--camera", args.camera, "camera preset")
        ->check(CLI::IsMember(render::camera_preset_names()));
    sub->add_option("--colour-by", args.colour_by, "sphere colours")
        ->check(CLI::IsMember(render::colour_by_names()));
    sub->add_option("--dpi", args.dpi, "resolution stored in the PNG (default: stills.dpi)")
        ->check(finite_number(1.0, 1e5));
    sub->add_option("--set", args.sets, "override a scene key, e.g. colours.small=\"#202020\"")
        ->check(one_line());
}

// A --set key that `reader` has not read, among those `checked` picks, is refused: the
// stored scene's other keys (the simulation's) are not the renderer's to change.
void refuse_unread(const SceneReader& reader, bool (*checked)(const std::string&)) {
    for (const std::string& key : reader.unread_overrides())
        if (checked(key))
            throw InputError("--set " + key + ": not a key the renderer reads (it reads " +
                             "[camera], [colours], [stills] and, for a movie, [movie]; " +
                             "a simulation key changes only with a new run, granclock run)");
}

// Pictures that are not a movie: a [movie] key would do nothing.
void refuse_movie_sets(const std::vector<std::string>& sets) {
    for (const std::string& set : sets)
        if (set.starts_with("movie."))
            throw InputError("--set " + set +
                             ": a [movie] key does nothing for a still, a strip "
                             "or check-frame; use it with render --movie");
}

// The run's own render keys with --set applied, then the flags on top.
render::RenderOptions options_for(const RunReader& run, const DrawArgs& args) {
    std::vector<std::string> overrides = args.sets;
    if (!args.camera.empty()) overrides.push_back("camera.preset=" + args.camera);
    if (!args.colour_by.empty()) overrides.push_back("colours.by=" + args.colour_by);
    SceneReader reader(run.header().scene_text, args.run_file + " (scene)", overrides);
    render::RenderOptions options = render::read_render_options(reader);
    // [movie] keys are the movie's, checked where it reads them.
    refuse_unread(reader, [](const std::string& key) { return !key.starts_with("movie."); });
    if (!args.size.empty()) std::tie(options.width, options.height) = parse_size(args.size);
    if (args.samples != 0) options.samples = args.samples;
    if (args.dpi != 0) options.dpi = args.dpi;
    return options;
}

// A stored run and its frames, kept together (the trajectory reads the run).
class RunFrames {
  public:
    explicit RunFrames(const std::string& path) : run_(path), frames_(run_, path) {}
    const RunReader& run() const { return run_; }
    StoredTrajectory& frames() { return frames_; }
    const StoredTrajectory& frames() const { return frames_; }

    // Frame k as the renderer sees it, its speeds estimated when the view needs them.
    struct Drawn {
        std::vector<float> positions, speeds;
        double floor_height = 0;
    };
    Drawn draw(std::size_t k, const render::RenderOptions& options) {
        frames_.go_to_frame(k);
        Drawn d;
        frames_.positions(d.positions);
        if (options.colours.by == render::ColourBy::Speed) d.speeds = frames_.speeds();
        d.floor_height = frames_.floor_height();
        return d;
    }
    render::FrameView view_of(const Drawn& d) const {
        return render::frame_of(run_.header().scene.system, d.positions, run_.header().species,
                                d.floor_height, d.speeds);
    }

  private:
    RunReader run_;
    StoredTrajectory frames_;
};

// The frame nearest t, when t lies among the frames (half a frame spacing beyond them
// at most); otherwise InputError saying where the frames are.
std::size_t frame_near(const StoredTrajectory& frames, const std::vector<double>& times, double t,
                       const char* option) {
    const double half_spacing =
        times.size() > 1 ? 0.5 * (times.back() - times.front()) / double(times.size() - 1) : 0;
    if (!std::isfinite(t) || t < times.front() - half_spacing || t > times.back() + half_spacing) {
        char message[160];
        std::snprintf(message, sizeof message, "%s%g: the run's frames span t = %g to %g", option,
                      t, times.front(), times.back());
        throw InputError(message);
    }
    return frames.nearest_frame(t);
}

// "--still t=1234.5" (the frame nearest that time) or "--still 17" (frame index).
std::size_t still_frame(const StoredTrajectory& frames, const std::vector<double>& times,
                        const std::string& still) {
    try {
        std::size_t used = 0;
        if (still.rfind("t=", 0) == 0) {
            const double t = std::stod(still.substr(2), &used);
            if (used + 2 == still.size()) return frame_near(frames, times, t, "--still t=");
        } else {
            const long k = std::stol(still, &used);
            if (used == still.size()) return frames.checked_index(k);
        }
    } catch (const std::invalid_argument&) {
    } catch (const std::out_of_range&) {
    }
    throw InputError("--still: '" + still + "' is neither t=TIME nor a frame index");
}

// Times of the strip's snapshots: as given, across [from, to), or across one period of
// n_1l(t).
std::vector<double> strip_times(const RunFrames& frames, const RenderArgs& args) {
    if (!args.times.empty()) {
        if (args.has_from || args.has_to) throw InputError("--times: give it or --from/--to");
        if (args.strip != 0 && args.strip != static_cast<int>(args.times.size()))
            throw InputError("--strip " + std::to_string(args.strip) + ": --times gives " +
                             std::to_string(args.times.size()) + " panels");
        for (const double t : args.times)
            frame_near(frames.frames(), frames.frames().frame_times(), t, "--times ");
        return args.times;
    }
    if (args.has_from != args.has_to) throw InputError("--from and --to go together");
    if (args.has_from) {
        if (!(args.to > args.from)) throw InputError("--to must be later than --from");
        std::vector<double> times;
        for (int k = 0; k < args.strip; ++k)
            times.push_back(args.from + (args.to - args.from) * k / args.strip);
        return times;
    }
    const auto counts = frames.run().counts();
    const int n_small = frames.run().header().scene.system.species[kSmall].count;
    std::vector<double> t, n1l;
    for (const auto& c : counts) {
        t.push_back(c.time);
        n1l.push_back(n_small > 0 ? double(c.left[kSmall]) / n_small : 0.0);
    }
    return one_period_times(t, n1l, args.strip);
}

// The run's [movie] keys, the flags on top; every stored frame is a movie frame.
MovieSettings movie_settings_for(const RunReader& run, const RenderArgs& args) {
    SceneReader reader(run.header().scene_text, args.run_file + " (scene)", args.sets);
    MovieSettings settings = read_movie_settings(reader, "out/" + run.header().scene.name + ".mp4");
    refuse_unread(reader, [](const std::string& key) { return key.starts_with("movie."); });
    MovieOverrides overrides = args.movie;
    if (!args.size.empty()) std::tie(overrides.width, overrides.height) = parse_size(args.size);
    if (args.orbit) overrides.orbit_panel = true;
    overrides.frame_interval = run.header().scene.outputs.frame_interval;
    apply_overrides(settings, overrides);
    settings.enabled = true;
    return settings;
}

// Progress on a terminal: one line rewritten in place.
void show_progress(std::size_t done, std::size_t total) {
    if (!isatty(STDERR_FILENO)) return;
    std::fprintf(stderr, "\rframe %zu / %zu", done, total);
    if (done == total) std::fprintf(stderr, "\n");
}

// The stored frames a movie films: all of them, or those nearest --from and --to and
// the ones between.
struct FrameRange {
    std::size_t first = 0, last = 0;
    std::size_t count() const { return last - first + 1; }
};

FrameRange movie_frames(const StoredTrajectory& frames, const RenderArgs& args) {
    const std::vector<double>& times = frames.frame_times();
    FrameRange range{0, times.size() - 1};
    if (args.has_from) range.first = frame_near(frames, times, args.from, "--from ");
    if (args.has_to) range.last = frame_near(frames, times, args.to, "--to ");
    if (args.has_from && args.has_to && !(args.to > args.from))
        throw InputError("--to must be later than --from");
    return range;
}

// The stored run walked by the run loop from the first frame of the range to its last:
// its count samples into the log (those before the range too, for the plot), a movie
// frame at every stored frame.
int movie_command(const RenderArgs& args) {
    if (!args.still.empty() || args.strip != 0 || !args.times.empty() || !args.out.empty())
        throw InputError("render: --movie writes its own file; give no --still, --strip or --out");
    require_separate_outputs({{"run file", args.run_file}}, {{"--movie", *args.movie.file}});
    RunFrames stored(args.run_file);
    const RunReader& run = stored.run();
    const MovieSettings settings = movie_settings_for(run, args);
    const FrameRange range = movie_frames(stored.frames(), args);
    const std::size_t total = range.count();
    announce_movie(
        {settings.file, total, settings.encoder.width, settings.encoder.height, "--from and --to"},
        args.yes);
    StoredCountSampler counts(run.counts());
    MovieSampler movie(settings, options_for(run, args), run.header().scene);
    Sampler* const samplers[] = {&counts, &movie};
    RunLog log;
    LoopOptions options;
    stored.frames().go_to_frame(range.first);
    options.end = stored.frames().frame_times()[range.last];
    options.stop_requested = interrupted;
    options.on_step = [&](const Trajectory&) { show_progress(movie.frames(), total); };
    const InterruptGuard interrupt_guard;
    const LoopEnd end = run_loop(stored.frames(), samplers, log, options);
    const std::size_t frames = movie.frames();
    const std::string path = movie.finish().front();
    if (end == LoopEnd::Stopped) {
        std::fprintf(stderr, "\ngranclock: interrupted; %s holds the first %s\n", path.c_str(),
                     count_of(static_cast<long long>(frames), "frame").c_str());
        return 1;
    }
    std::printf("wrote %s (%s, %g fps)\n", path.c_str(),
                count_of(static_cast<long long>(frames), "frame").c_str(), settings.encoder.fps);
    return 0;
}

int render_command(const RenderArgs& args) {
    if (args.movie.file) return movie_command(args);
    const bool strip = args.strip != 0 || !args.times.empty();
    if (args.still.empty() == !strip)
        throw InputError("render: give one of --still, --strip (or --times) or --movie");
    if (args.out.empty()) throw InputError("render: --still and --strip need --out FILE.png");
    require_extension("--out", args.out, args.still.empty() ? "a strip" : "a still", {".png"});
    refuse_movie_sets(args.sets);
    require_separate_outputs({{"run file", args.run_file}}, {{"--out", args.out}});
    RunFrames stored(args.run_file);
    const render::RenderOptions options = options_for(stored.run(), args);
    const auto& times = stored.frames().frame_times();
    render::Renderer renderer;
    if (!args.still.empty()) {
        const std::size_t k = still_frame(stored.frames(), times, args.still);
        render::write_still(renderer, stored.view_of(stored.draw(k, options)), options, args.out,
                            times[k]);
        std::printf("wrote %s (frame %zu, t = %g)\n", args.out.c_str(), k, times[k]);
        return 0;
    }
    // A panel as narrow as the box it shows, unless --size says otherwise: the still's
    // 16:9 would leave most of each panel empty.
    render::RenderOptions panel = options;
    if (args.size.empty()) panel.width = std::min(options.width, options.height * 7 / 10);
    std::vector<RunFrames::Drawn> drawn;
    std::vector<std::string> labels;
    for (double t : strip_times(stored, args)) {
        const std::size_t k = stored.frames().nearest_frame(t);
        drawn.push_back(stored.draw(k, panel));
        labels.push_back(render::panel_label(panel, static_cast<int>(drawn.size()), times[k]));
        std::printf("%s: frame %zu\n", labels.back().c_str(), k);
    }
    std::vector<render::FrameView> views;
    for (const auto& d : drawn)
        views.push_back(stored.view_of(d));
    write_png(render::draw_strip(renderer, views, panel, labels), args.out, panel.dpi);
    std::printf("wrote %s\n", args.out.c_str());
    return 0;
}

int check_frame_command(const CheckArgs& args) {
    refuse_movie_sets(args.sets);
    RunFrames stored(args.run_file);
    render::RenderOptions options = options_for(stored.run(), args);
    const Image reference = read_png(args.reference);
    if (args.size.empty()) { // a --size that differs from the reference is an error below
        options.width = reference.width;
        options.height = reference.height;
    }
    render::Renderer renderer;
    const Image image = renderer.draw(
        stored.view_of(stored.draw(stored.frames().checked_index(args.frame), options)), options);
    render::Tolerance tolerance;
    tolerance.max_difference = args.tolerance;
    tolerance.min_psnr = args.min_psnr;
    std::string difference = args.difference;
    if (difference.empty()) {
        const auto dot = args.reference.rfind(".png");
        difference = args.reference.substr(0, dot) + ".diff.png";
    }
    require_separate_outputs({{"run file", args.run_file}, {"--reference", args.reference}},
                             {{"--difference", difference}});
    const auto result = render::check_frame(image, args.reference, tolerance, difference);
    std::printf("check-frame: %s: %s\n", result.passed ? "passed" : "FAILED",
                result.summary().c_str());
    if (result.passed) return 0;
    std::printf("check-frame: difference image written to %s\n", difference.c_str());
    return 1;
}

} // namespace

void register_render(CLI::App& app, Command& chosen) {
    auto render_args = std::make_shared<RenderArgs>();
    CLI::App* render = app.add_subcommand("render", "draw a still or a strip of a run's frames");
    add_draw_options(render, *render_args);
    render->add_option("--still", render_args->still, "one frame: t=TIME (nearest) or an index");
    render
        ->add_option("--strip", render_args->strip,
                     "N snapshots across one oscillation period, labelled (b1)..(bN)")
        ->check(CLI::Range(1, 26));
    render
        ->add_option("--from", render_args->from,
                     "strip: first time (with --to); movie: from the frame nearest this time")
        ->check(finite_number())
        ->each([render_args](const std::string&) { render_args->has_from = true; });
    render
        ->add_option(
            "--to", render_args->to,
            "strip: the span of the N panels ends here; movie: up to the frame nearest this time")
        ->check(finite_number())
        ->each([render_args](const std::string&) { render_args->has_to = true; });
    render
        ->add_option("--times", render_args->times,
                     "strip: one panel at each of these times, e.g. --times 0,2000,4000 (for a "
                     "run without a period)")
        ->delimiter(',')
        ->check(finite_number());
    render->add_option("--out", render_args->out, "PNG file to write (--still, --strip)");
    MovieOverrides& movie = render_args->movie;
    render->add_option("--movie", movie.file,
                       "film every stored frame into this file (.mp4, .webm, .mkv); --size is "
                       "then the movie's size");
    render->add_option("--codec", movie.codec, "movie: libx264, libsvtav1, libvpx-vp9 or ffv1");
    render->add_option("--crf", movie.crf, "movie: quality, lower is better");
    render->add_option("--preset", movie.preset, "movie: encoder speed preset");
    render->add_option("--fps", movie.fps, "movie: frames per second");
    render->add_option("--plot-window", movie.plot_window,
                       "movie: time span of the count plot (0: the whole run)");
    render->add_flag("--orbit", render_args->orbit, "movie: add the n_1r-n_2r orbit panel");
    render->add_flag("--yes", render_args->yes,
                     "movie: make one estimated over 10 minutes without refusing it on a "
                     "terminal");
    render->callback([&chosen, render_args] {
        chosen = [render_args] { return render_command(*render_args); };
    });

    auto check_args = std::make_shared<CheckArgs>();
    CLI::App* check = app.add_subcommand(
        "check-frame", "render a frame headless and compare it with a reference PNG");
    add_draw_options(check, *check_args);
    check->add_option("--frame", check_args->frame, "frame index")->required();
    check->add_option("--reference", check_args->reference, "reference PNG")->required();
    check
        ->add_option("--tolerance", check_args->tolerance,
                     "largest channel difference (0-254; 255 would pass anything) allowed "
                     "beyond a 1-pixel shift")
        ->capture_default_str()
        ->check(CLI::Range(0, 254));
    check->add_option("--min-psnr", check_args->min_psnr, "also require this PSNR (dB); 0: off")
        ->capture_default_str()
        ->check(finite_number(0.0, 200.0));
    check->add_option("--diff", check_args->difference,
                      "difference image on failure (default: REFERENCE.diff.png)");
    check->callback([&chosen, check_args] {
        chosen = [check_args] { return check_frame_command(*check_args); };
    });
}

} // namespace granclock::cli
