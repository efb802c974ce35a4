// granclock run: simulate a scene and write its run file (and, if asked, pictures).
#include "analysis_report.hpp"
#include "commands.hpp"
#include "run_media.hpp"

#include "granclock/interrupt.hpp"
#include "granclock/runfile.hpp"
#include "granclock/scene.hpp"
#include "granclock/simulator.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <limits>
#include <optional>

namespace granclock::cli {
namespace {

constexpr double kNever = std::numeric_limits<double>::infinity();

struct RunFlags {
    std::string scene;
    std::vector<std::string> sets;
    std::string out;
    std::string resume;
    MediaFlags media;
    bool quiet = false;
};

// Output times k * interval; the first one after `start` (samples at `start` itself
// were written before the run was stopped, or at t = 0 by the caller).
class Schedule {
  public:
    Schedule(double interval, double start)
        : interval_(interval),
          index_(interval > 0 ? static_cast<long>(std::floor(start / interval + 1e-9)) + 1 : 0) {}
    double next() const { return interval_ > 0 ? index_ * interval_ : kNever; }
    bool due(double t) const { return next() <= t; }
    void advance() { ++index_; }

  private:
    double interval_;
    long index_;
};

// One line on a terminal, rewritten in place about twice a second; silent otherwise.
class Progress {
  public:
    Progress(const Simulator& sim, double duration, bool quiet)
        : on_(!quiet && isatty(STDERR_FILENO)), start_(sim.time()), duration_(duration),
          events_at_start_(sim.stats().total()) {}

    // Shows the latest count sample, if any.
    void update(const Simulator& sim, const std::vector<Counts>& series) {
        if (!on_) return;
        const auto now = std::chrono::steady_clock::now();
        if (now - last_ < std::chrono::milliseconds(500)) return;
        const double wall = std::chrono::duration<double>(now - begin_).count();
        const double rate = static_cast<double>(sim.stats().total() - events_at_start_) / wall;
        const double done = (sim.time() - start_) / (duration_ - start_);
        const double left = done > 0 ? wall * (1 - done) / done : 0;
        std::fprintf(stderr, "\rt = %.0f / %.0f  %.2f M events/s  %.0f s left", sim.time(),
                     duration_, rate / 1e6, left);
        if (!series.empty()) {
            const Counts& c = series.back();
            std::fprintf(stderr, "  small %d|%d  large %d|%d ", c.left[kSmall], c.right[kSmall],
                         c.left[kLarge], c.right[kLarge]);
        }
        last_ = now;
    }
    void done() {
        if (on_) std::fprintf(stderr, "\n");
    }

  private:
    bool on_;
    double start_, duration_;
    std::uint64_t events_at_start_;
    std::chrono::steady_clock::time_point begin_ = std::chrono::steady_clock::now(), last_{};
};

struct PreparedRun {
    RunHeader header;
    std::vector<Counts> counts; // the series so far (for the state at the end)
    std::string path;
    std::optional<Simulator> sim;
    std::optional<RunWriter> writer;
    std::unique_ptr<RunMedia> media;
};

PreparedRun prepare_new(const RunFlags& flags) {
    SceneReader reader = flags.scene.empty()
                             ? SceneReader(default_scene_text(), "<embedded>", flags.sets)
                             : SceneReader::from_file(flags.scene, flags.sets);
    PreparedRun run;
    run.header.scene = read_scene(reader);
    run.media = make_run_media(reader, run.header.scene, flags.media);
    reader.finish();
    const Scene& scene = run.header.scene;
    run.path = !flags.out.empty()            ? flags.out
               : !scene.outputs.file.empty() ? scene.outputs.file
                                             : "out/" + scene.name + ".h5";
    run.sim.emplace(scene.system, scene.engine, scene.initial);
    run.header.program_version = GRANCLOCK_VERSION;
    run.header.scene_source = reader.source();
    run.header.scene_text = reader.resolved_text();
    run.header.species = run.sim->species();
    run.writer.emplace(RunWriter::create(run.path, run.header));
    return run;
}

PreparedRun prepare_resume(const RunFlags& flags) {
    if (!flags.scene.empty() || !flags.sets.empty())
        throw InputError("--resume " + flags.resume +
                         ": the run continues with its own scene; give no SCENE and no --set");
    PreparedRun run;
    EngineState state;
    {
        // Closed before the writer reopens the same file for writing.
        const RunReader stored(flags.resume);
        if (!stored.has_checkpoint())
            throw InputError(flags.resume + ": no checkpoint to resume from");
        run.header = stored.header();
        state = stored.checkpoint();
        for (const Counts& c : stored.counts())
            if (c.time <= state.time) run.counts.push_back(c);
    }
    // The run's own scene for its drawing tables; the simulator's came with the header.
    SceneReader reader(run.header.scene_text, flags.resume);
    run.media = make_run_media(reader, run.header.scene, flags.media);
    run.path = flags.resume;
    const Scene& scene = run.header.scene;
    run.sim.emplace(scene.system, scene.engine, state);
    run.writer.emplace(RunWriter::resume(flags.resume));
    return run;
}

// Writes what is due at the simulator's current time.
struct OutputSchedules {
    Schedule counts, energy, frames, checkpoints;

    OutputSchedules(const Outputs& o, double start)
        : counts(o.count_interval, start), energy(o.energy_interval, start),
          frames(o.frame_interval, start), checkpoints(o.checkpoint_interval, start) {}

    double next(const RunMedia& media, double duration) const {
        return std::min({counts.next(), energy.next(), frames.next(), checkpoints.next(),
                         media.next_time(), duration});
    }
};

void write_frame(Simulator& sim, RunWriter& writer) {
    FrameData frame;
    frame.time = sim.time();
    frame.floor_height = sim.floor_height();
    sim.positions(frame.positions);
    writer.append_frame(frame);
}

// One sample of the populations: to the file, the media and the series for the state.
void record_counts(PreparedRun& run) {
    const Counts c = run.sim->counts();
    run.writer->append_counts(c);
    run.media->on_counts(c);
    run.counts.push_back(c);
}

// Samples at the start of a new run (t = 0): the first point of every series.
void write_initial_samples(PreparedRun& run) {
    const Outputs& o = run.header.scene.outputs;
    if (o.count_interval > 0) record_counts(run);
    if (o.energy_interval > 0) run.writer->append_energy(run.sim->energy());
    if (o.frame_interval > 0) write_frame(*run.sim, *run.writer);
}

int execute(PreparedRun run, bool resumed, bool quiet) {
    Simulator& sim = *run.sim;
    RunWriter& writer = *run.writer;
    const Outputs& o = run.header.scene.outputs;
    const double start = sim.time();
    run.media->start(sim);
    if (!resumed) write_initial_samples(run);
    OutputSchedules due(o, start);
    Progress progress(sim, o.duration, quiet);
    const InterruptGuard interrupt_guard;
    const auto wall_start = std::chrono::steady_clock::now();
    const std::uint64_t collisions_at_start = sim.stats().collisions();
    std::exception_ptr failure; // a RunError: the state is saved all the same
    try {
        while (sim.time() < o.duration && !interrupted()) {
            const double t = due.next(*run.media, o.duration);
            sim.advance_to(t);
            if (due.counts.due(t)) record_counts(run), due.counts.advance();
            if (due.energy.due(t)) writer.append_energy(sim.energy()), due.energy.advance();
            if (due.frames.due(t)) write_frame(sim, writer), due.frames.advance();
            if (run.media->next_time() <= t) run.media->capture(sim);
            if (due.checkpoints.due(t))
                writer.write_checkpoint(sim.checkpoint()), due.checkpoints.advance();
            progress.update(sim, run.counts);
        }
    } catch (const RunError&) {
        failure = std::current_exception();
    }
    progress.done();
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    writer.write_checkpoint(sim.checkpoint());
    writer.write_event_stats(sim.stats(), wall);
    const auto media_files = run.media->finish();
    if (failure) {
        std::fprintf(stderr, "granclock: state saved in %s.partial (resume with --resume)\n",
                     run.path.c_str());
        std::rethrow_exception(failure);
    }
    if (interrupted()) {
        std::fprintf(stderr,
                     "granclock: interrupted at t = %.1f; state saved in %s.partial "
                     "(continue with: granclock run --resume %s)\n",
                     sim.time(), run.path.c_str(), run.path.c_str());
        return 1;
    }
    writer.finish();
    const Counts c = sim.counts();
    std::printf("granclock: ran %s to t = %.1f in %.1f s (%.2f M collisions/s); wrote %s\n",
                run.header.scene.name.c_str(), sim.time(), wall,
                static_cast<double>(sim.stats().collisions() - collisions_at_start) / wall / 1e6,
                run.path.c_str());
    for (const auto& file : media_files)
        std::printf("granclock: wrote %s\n", file.c_str());
    std::printf("granclock: final counts: small %d left, %d right; large %d left, %d right\n",
                c.left[kSmall], c.right[kSmall], c.left[kLarge], c.right[kLarge]);
    if (run.counts.size() >= 20)
        std::printf("granclock: %s\n", describe(summarize_populations(run.counts)).c_str());
    return 0;
}

int run_with(const RunFlags& flags) {
    const bool resumed = !flags.resume.empty();
    return execute(resumed ? prepare_resume(flags) : prepare_new(flags), resumed, flags.quiet);
}

} // namespace

void register_run(CLI::App& app, Command& chosen) {
    auto flags = std::make_shared<RunFlags>();
    CLI::App* run = app.add_subcommand(
        "run", "Simulate a scene (the embedded default scene if none is given) and write its "
               "HDF5 run file; docs/scene-keys.md lists the keys.");
    run->add_option("scene", flags->scene, "scene file (TOML)");
    run->add_option("--set", flags->sets, "override a scene key, e.g. --set drive.vb=0.8")
        ->type_name("KEY=VALUE");
    run->add_option("--out", flags->out, "run file (default: output.file or out/<name>.h5)");
    run->add_option("--resume", flags->resume,
                    "continue a stopped or killed run from its last checkpoint");
    run->add_option("--movie", flags->media.movie_file,
                    "also film the run into this file (.mp4, .webm, .mkv)");
    run->add_flag("--quiet", flags->quiet, "no progress line");
    run->callback([&chosen, flags] { chosen = [flags] { return run_with(*flags); }; });
}

int run_default_scene() {
    return run_with(RunFlags{});
}

} // namespace granclock::cli
