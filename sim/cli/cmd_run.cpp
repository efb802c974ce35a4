// granclock run: simulate a scene and write its run file (and, if asked, pictures).
// The run itself is granclock_run's; this file parses the flags and reports.
#include "analysis_report.hpp"
#include "commands.hpp"
#include "option_checks.hpp"
#include "run_media.hpp"
#include "granclock/text_format.hpp"

#include "granclock/atomic_file.hpp"
#include "granclock/input_file.hpp"
#include "granclock/interrupt.hpp"
#include "granclock/run.hpp"
#include "granclock/scene.hpp"
#include "granclock/scene_keys.hpp"

#include <sys/ioctl.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <cstdlib>

namespace granclock::cli {
namespace {

struct RunFlags {
    std::string scene;
    std::vector<std::string> sets;
    std::string out;
    std::string resume;
    double until = 0; // with --resume: continue the finished run to this time
    MediaFlags media;
    bool quiet = false;
};

// The terminal's width in columns: the terminal's own (it follows a resize), else
// COLUMNS, else 80.
std::size_t terminal_columns() {
    winsize size{};
    if (ioctl(STDERR_FILENO, TIOCGWINSZ, &size) == 0 && size.ws_col > 0) return size.ws_col;
    const char* columns = std::getenv("COLUMNS");
    const long from_env = columns ? std::strtol(columns, nullptr, 10) : 0;
    return from_env > 0 ? static_cast<std::size_t>(from_env) : 80;
}

// One line on a terminal, rewritten in place about twice a second; silent otherwise.
class Progress {
  public:
    Progress(const Simulator& sim, double duration, bool quiet)
        : on_(!quiet && isatty(STDERR_FILENO)), start_(sim.time()), duration_(duration),
          collisions_at_start_(sim.stats().collisions()) {}

    // Shows the latest count sample, if any.
    void update(const Simulator& sim, const RunLog& log) {
        if (!on_) return;
        const auto now = std::chrono::steady_clock::now();
        if (now - last_ < std::chrono::milliseconds(500)) return;
        show(line(sim, log, std::chrono::duration<double>(now - begin_).count()));
        last_ = now;
    }
    void done() {
        if (shown_) std::fprintf(stderr, "\n");
    }

  private:
    std::string line(const Simulator& sim, const RunLog& log, double wall) const {
        const double rate =
            static_cast<double>(sim.stats().collisions() - collisions_at_start_) / wall;
        const double done = (sim.time() - start_) / (duration_ - start_);
        const double left = done > 0 ? wall * (1 - done) / done : 0;
        char text[160];
        std::snprintf(text, sizeof text, "t = %.0f / %.0f  %s  %.0f s left", sim.time(), duration_,
                      per_second(rate, "collisions").c_str(), left);
        std::string shown = text;
        if (!log.counts.empty()) {
            const Counts& c = log.counts.back();
            std::snprintf(text, sizeof text, "  small %d|%d  large %d|%d", c.left[kSmall],
                          c.right[kSmall], c.left[kLarge], c.right[kLarge]);
            shown += text;
        }
        return shown;
    }

    // Cut to one column less than the terminal's, so that it never wraps onto a second
    // line that "\r" cannot reach; "\x1b[K" clears what a longer line left behind.
    void show(std::string text) {
        shown_ = true;
        text.resize(std::min(text.size(), terminal_columns() - 1));
        std::fprintf(stderr, "\r%s\x1b[K", text.c_str());
        std::fflush(stderr);
    }

    bool on_;
    bool shown_ = false; // a line to end with a newline
    double start_, duration_;
    std::uint64_t collisions_at_start_;
    // The first line after half a second, when the rate means something.
    std::chrono::steady_clock::time_point begin_ = std::chrono::steady_clock::now(), last_ = begin_;
};

// The run file of a new run: --out, else output.file, else out/<name>.h5.
std::string run_path(const RunFlags& flags, const Scene& scene) {
    if (!flags.out.empty()) return flags.out;
    if (!scene.outputs.file.empty()) return scene.outputs.file;
    return "out/" + scene.name + ".h5";
}

// Keys that change what is drawn or guarded, not the run itself.
bool changes_the_run(const std::string& key) {
    for (const char* table : {"movie.", "stills.", "camera.", "colours.", "limits."})
        if (key.starts_with(table)) return false;
    return true;
}

// A run with --set overrides is named after them too (fig4-psi3-vb0.60+drive.vb=0.37), so
// that its run file and media never overwrite the scene's own; a --set name wins.
std::string run_name(const std::string& name, const std::vector<std::string>& sets) {
    std::string full = name;
    for (const std::string& set : sets) {
        const std::string key = set.substr(0, set.find('='));
        if (key == "name") return name;
        if (!changes_the_run(key)) continue;
        std::string part = set;
        for (char& c : part)
            if (!std::isalnum(static_cast<unsigned char>(c)) &&
                std::string("._+-=").find(c) == std::string::npos)
                c = '_';
        full += "+" + part;
    }
    return full;
}

Run prepare_new(const RunFlags& flags, std::vector<std::unique_ptr<Sampler>>& media) {
    SceneReader reader = flags.scene.empty()
                             ? SceneReader(default_scene_text(), "<embedded>", flags.sets)
                             : SceneReader::from_file(flags.scene, flags.sets);
    RunHeader header;
    header.scene = read_scene(reader);
    // The scene's own name: the run's (with its --set keys) is the file's scene_name.
    header.scene_text = resolved_scene_text(reader, header.scene);
    header.scene.name = run_name(header.scene.name, flags.sets);
    media = make_run_media(reader, header.scene, flags.media, 0);
    skip_other_tables(reader, "model"); // the flux model's (granclock model)
    reader.finish();
    header.program_version = GRANCLOCK_VERSION;
    header.scene_source = reader.source();
    const std::string path = run_path(flags, header.scene);
    require_separate_outputs({{"scene", flags.scene}},
                             {{"--out", path}, {"--movie", flags.media.movie_file}});
    return Run::create(std::move(header), path);
}

Run prepare_resume(const RunFlags& flags, std::vector<std::unique_ptr<Sampler>>& media) {
    if (!flags.scene.empty() || !flags.sets.empty())
        throw InputError("--resume " + flags.resume +
                         ": the run continues with its own scene; give no SCENE and no --set");
    // The run's own name, also when given as the partial file a killed run left.
    const std::string path = final_path_of(flags.resume);
    require_separate_outputs({{"run file", path}, {"run file", partial_path(path)}},
                             {{"--movie", flags.media.movie_file}});
    Run run = flags.until > 0 ? Run::extend(path, flags.until) : Run::resume(path);
    // The run's own scene for its drawing tables; the simulator's came with the header.
    SceneReader reader(run.header().scene_text, flags.resume);
    media = make_run_media(reader, run.header().scene, flags.media, run.simulator().time());
    return run;
}

// Where a stopped or failed run can be continued from, for the one line that ends it.
std::string resume_hint(const Run& run, const RunOutcome& outcome) {
    if (outcome.damaged)
        return run.path() + ".partial is damaged and cannot be continued; run the scene again";
    if (outcome.checkpoint_time < 0) return "no checkpoint was written";
    char hint[64];
    std::snprintf(hint, sizeof hint, "the checkpoint at t = %.1f", outcome.checkpoint_time);
    return std::string(hint) + " stays in " + run.path() +
           ".partial (continue with: granclock run --resume " + run.path() + ")";
}

void report_finished(const Run& run, const RunOutcome& outcome) {
    std::printf(
        "granclock: ran %s to t = %.1f in %.1f s (%s); wrote %s\n", run.header().scene.name.c_str(),
        outcome.time, outcome.wall_seconds,
        per_second(static_cast<double>(outcome.collisions) / outcome.wall_seconds, "collisions")
            .c_str(),
        run.path().c_str());
    for (const auto& file : outcome.files)
        std::printf("granclock: wrote %s\n", file.c_str());
    const Counts& c = outcome.counts;
    std::printf("granclock: final counts: small %d left, %d right; large %d left, %d right\n",
                c.left[kSmall], c.right[kSmall], c.left[kLarge], c.right[kLarge]);
    if (run.log().counts.size() >= 20)
        std::printf("granclock: %s\n", describe(summarize_populations(run.log().counts)).c_str());
}

int run_with(const RunFlags& flags) {
    std::vector<std::unique_ptr<Sampler>> media;
    Run run = flags.resume.empty() ? prepare_new(flags, media) : prepare_resume(flags, media);
    for (auto& sampler : media)
        run.add_sampler(std::move(sampler));
    Progress progress(run.simulator(), run.header().scene.outputs.duration, flags.quiet);
    const InterruptGuard interrupt_guard;
    const RunOutcome outcome = run.execute(
        interrupted, [&](const Simulator& sim, const RunLog& log) { progress.update(sim, log); });
    progress.done();
    if (outcome.kind == RunOutcome::Kind::Finished) {
        report_finished(run, outcome);
        return 0;
    }
    if (outcome.kind == RunOutcome::Kind::Failed)
        throw RunError(outcome.failure + "; " + resume_hint(run, outcome));
    std::fprintf(stderr, "granclock: interrupted at t = %.1f%s; %s\n", outcome.time,
                 outcome.between_checkpoints
                     ? " without a new checkpoint (the next rebase boundary did not come in "
                       "time; what ran since the last one is lost)"
                     : "",
                 resume_hint(run, outcome).c_str());
    return 1;
}

} // namespace

void register_run(CLI::App& app, Command& chosen) {
    auto flags = std::make_shared<RunFlags>();
    CLI::App* run = app.add_subcommand(
        "run", "Simulate a scene (the embedded default scene if none is given) and write its "
               "HDF5 run file; docs/scene-keys.md lists the keys.");
    run->add_option("scene", flags->scene, "scene file (TOML)");
    run->add_option("--set", flags->sets, "override a scene key, e.g. --set drive.vb=0.8")
        ->type_name("KEY=VALUE")
        ->check(one_line());
    CLI::Option* out =
        run->add_option("--out", flags->out, "run file (default: output.file or out/<name>.h5)")
            ->check(one_line());
    CLI::Option* resume = run->add_option("--resume", flags->resume,
                                          "continue a stopped or killed run from its last "
                                          "checkpoint (it keeps its own file)")
                              ->check(one_line())
                              ->excludes(out);
    run->add_option("--until", flags->until,
                    "with --resume: continue a finished run to this time (a longer "
                    "output.duration), by exact resume from its end")
        ->check(finite_number() & CLI::PositiveNumber)
        ->needs(resume);
    CLI::Option* movie = run->add_option("--movie", flags->media.movie_file,
                                         "also film the run into this file (.mp4, .webm, .mkv)");
    run->add_option("--codec", flags->media.codec,
                    "movie encoder: libx264, libsvtav1, libvpx-vp9 or ffv1 (default: by the "
                    "movie file's extension, .mp4 libx264, .webm libvpx-vp9, .mkv ffv1)")
        ->needs(movie);
    run->add_flag("--no-movie", flags->media.no_movie, "no movie, even if the scene has [movie]");
    run->add_flag("--no-stills", flags->media.no_stills,
                  "no stills, even if the scene has [stills]");
    run->add_flag("--yes", flags->media.yes,
                  "make a movie estimated over 10 minutes without refusing it on a terminal");
    run->add_flag("--quiet", flags->quiet, "no progress line");
    run->callback([&chosen, flags] { chosen = [flags] { return run_with(*flags); }; });
}

int run_default_scene() {
    return run_with(RunFlags{});
}

} // namespace granclock::cli
