#include "granclock/run.hpp"

#include "granclock/errors.hpp"
#include "granclock/samplers.hpp"
#include "granclock/trajectories.hpp"

#include "granclock/atomic_file.hpp"
#include "granclock/disk_space.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>

namespace granclock {
namespace {

template <class... Args>
std::string format(const char* pattern, Args... args) {
    char text[256];
    std::snprintf(text, sizeof text, pattern, args...);
    return text;
}

// The kinetic energy gravity and the drive can give the spheres, at most and by far: each
// one lifted to the ceiling and moving at the floor's speed, plus the drive's and the
// first state's temperatures. A gas above many times this is heated by something else.
double energy_scale(const Scene& scene) {
    const System& system = scene.system;
    double scale = 0;
    const Drive& drive = system.drive;
    const double v = drive.speed_scale() ? drive.floor_speed() : 0.0;
    const double wall_temperature = drive.has(DriveValue::Temperature) ? drive.temperature() : 0.0;
    for (const Species& s : system.species)
        scale += s.count * (s.mass * (system.gravity * system.container.height + 0.5 * v * v) +
                            1.5 * (wall_temperature + scene.initial.temperature));
    return scale;
}

// Stops a run gone wrong, at each boundary of the rebase grid: a kinetic energy grown far
// beyond what the drive gives (a runaway), or a projected wall time beyond the limit.
class Watchdog final : public Sampler {
  public:
    Watchdog(const Simulator& sim, const Scene& scene)
        : sim_(sim), scene_(scene), start_time_(sim.time()), scale_(energy_scale(scene)),
          next_(boundary_after(sim.time())) {}
    double next_time() const override { return next_; }
    void capture(const Trajectory&, RunLog&) override {
        check_energy();
        check_wall_time();
        next_ = boundary_after(next_);
    }

  private:
    double boundary_after(double t) const {
        return sim_.boundary_at_or_after(std::nextafter(t, kNoSample));
    }
    void check_energy() const {
        const double kinetic = sim_.energy().kinetic;
        if (kinetic <= scene_.limits.energy_growth * scale_) return;
        const Restitution& e = scene_.system.restitution;
        const std::string cause =
            e.particle == 1 && e.wall == 1
                ? "with restitution 1 the shaken floor heats the gas without bound; lower "
                  "collisions.particle_restitution or collisions.wall_restitution"
                : "the gas gains energy faster than it loses it";
        throw RunError(format("runaway at t = %.0f: the kinetic energy is %.3g, %.0f times what "
                              "gravity and the drive can give (limits.energy_growth = %g); ",
                              sim_.time(), kinetic, kinetic / scale_, scene_.limits.energy_growth) +
                       cause);
    }

    void check_wall_time() const {
        // A few seconds first, so that the rate is not that of the first events alone.
        const double wall = std::chrono::duration<double>(Clock::now() - wall_start_).count();
        const double done = sim_.time() - start_time_;
        if (wall < 2.0 || done <= 0) return;
        const double projected = wall * (scene_.outputs.duration - start_time_) / done;
        if (projected <= scene_.limits.max_wall_hours * 3600) return;
        throw RunError(format("the run would take about %.0f hours at its present rate of %.3g "
                              "time units per second (limits.max_wall_hours = %g); shorten "
                              "output.duration or raise the limit",
                              projected / 3600, done / wall, scene_.limits.max_wall_hours));
    }

    using Clock = std::chrono::steady_clock;
    const Simulator& sim_;
    const Scene& scene_;
    double start_time_;
    double scale_; // energy_scale(scene_)
    double next_;
    Clock::time_point wall_start_ = Clock::now();
};

// Refuses, before anything is written, a run whose file cannot fit on the disk.
void check_disk_space(const Scene& scene, const std::string& path) {
    if (!scene.limits.check_disk_space) return;
    make_parent_folders(path);
    const std::uint64_t needed = run_file_bytes(scene, scene.outputs.duration);
    const Room room = room_for(partial_path(path));
    if (needed <= room.bytes) return;
    throw InputError(path + ": the run file would take up to " + describe_bytes(needed) + " and " +
                     (room.size_limited ? "the file size limit allows " : "the disk has ") +
                     describe_bytes(room.bytes) +
                     " more; lengthen the output intervals or shorten output.duration (or set "
                     "limits.check_disk_space = false)");
}

// A checkpoint's time as a run writes it: a boundary of the rebase grid from the start to
// the end's. Anything else is a damaged or forged file, refused before its resume would
// drop the samples after that time.
void check_checkpoint_time(const std::string& path, double time, const Scene& scene) {
    const double grid = scene.engine.rebase_interval;
    const double steps = time / grid;
    const bool on_grid = std::abs(steps - std::round(steps)) <= 1e-6 * std::max(1.0, steps);
    if (std::isfinite(time) && time >= 0 && time <= scene.outputs.duration + grid && on_grid)
        return;
    throw InputError(format("%s: /checkpoint: the time %g is not one a run writes (a multiple of "
                            "engine.rebase_interval = %g from 0 to output.duration = %g and one "
                            "interval more); the file is damaged",
                            path.c_str(), time, grid, scene.outputs.duration));
}

// Past the grace after a stop request, the simulator is told to give up where it is.
class StopDeadline {
  public:
    StopDeadline(const std::function<bool()>& stop_requested, double grace_seconds)
        : stop_requested_(stop_requested), grace_(grace_seconds) {}
    static bool passed(void* self) { return static_cast<StopDeadline*>(self)->passed(); }

  private:
    using Clock = std::chrono::steady_clock;
    bool passed() {
        if (!stop_requested_ || !stop_requested_()) return false;
        if (!asked_) asked_ = Clock::now();
        return std::chrono::duration<double>(Clock::now() - *asked_).count() >= grace_;
    }
    const std::function<bool()>& stop_requested_;
    double grace_;
    std::optional<Clock::time_point> asked_;
};

} // namespace

struct Run::Impl {
    explicit Impl(const std::string& final_path) : lock(final_path) {}
    // Held from before the run touches its files until it is done with them.
    OutputLock lock;
    RunHeader header;
    std::string path;
    bool resumed = false;
    RunLog log;
    std::optional<Simulator> sim;
    std::optional<RunWriter> writer;
    std::vector<std::unique_ptr<Sampler>> extra;
    double stop_grace = 10;

    // The run file's own samplers, in the order they see a shared sample time.
    std::vector<std::unique_ptr<Sampler>> own_samplers() {
        const Outputs& o = header.scene.outputs;
        const double start = sim->time();
        const bool at_start = !resumed; // a resumed run wrote its start samples before
        std::vector<std::unique_ptr<Sampler>> own;
        own.push_back(std::make_unique<CountSampler>(
            *sim, Schedule(o.count_interval, start, at_start), &*writer));
        own.push_back(std::make_unique<EnergySampler>(
            *sim, Schedule(o.energy_interval, start, at_start), *writer));
        own.push_back(
            std::make_unique<FrameSampler>(Schedule(o.frame_interval, start, at_start), *writer));
        if (o.profile_interval > 0)
            own.push_back(std::make_unique<ProfileSampler>(
                *sim, Schedule(o.profile_interval, start, at_start), o.profile_bin_height,
                *writer));
        own.push_back(std::make_unique<CheckpointSampler>(
            *sim, Schedule(o.checkpoint_interval, start, false), *writer));
        own.push_back(std::make_unique<Watchdog>(*sim, header.scene));
        return own;
    }

    // Every passage through the hole goes to the run file as it happens.
    void record_crossings() {
        sim->set_hole_crossing_observer(
            [](const HoleCrossing& c, void* w) { static_cast<RunWriter*>(w)->append_crossing(c); },
            &*writer);
    }

    void save_checkpoint() { writer->write_checkpoint(sim->checkpoint()); }
};

Run::Run(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Run::Run(Run&&) noexcept = default;
Run& Run::operator=(Run&&) noexcept = default;
Run::~Run() = default;

Run Run::create(RunHeader header, const std::string& path) {
    auto impl = std::make_unique<Impl>(path);
    const Scene& scene = header.scene;
    impl->sim.emplace(scene.system, scene.engine, scene.initial);
    header.species = impl->sim->species();
    impl->header = std::move(header);
    impl->path = path;
    check_disk_space(scene, path);
    impl->writer.emplace(RunWriter::create(path, impl->header));
    impl->record_crossings();
    return Run(std::move(impl));
}

Run Run::resume(const std::string& path) {
    auto impl = std::make_unique<Impl>(path);
    EngineState state;
    {
        // Closed before the writer reopens the same file for writing.
        const RunReader stored(resume_source(path));
        if (!stored.has_checkpoint()) throw InputError(path + ": no checkpoint to resume from");
        impl->header = stored.header();
        state = stored.checkpoint();
        check_checkpoint_time(path, state.time, impl->header.scene);
        for (const Counts& c : stored.counts())
            if (c.time <= state.time) impl->log.counts.push_back(c);
    }
    const Scene& scene = impl->header.scene;
    try {
        impl->sim.emplace(scene.system, scene.engine, state);
    } catch (const InputError& bad_state) {
        throw InputError(
            format("%s: the checkpoint at t = %g cannot be resumed: ", path.c_str(), state.time) +
            bad_state.what());
    }
    impl->path = path;
    impl->resumed = true;
    impl->writer.emplace(RunWriter::resume(path));
    impl->record_crossings();
    return Run(std::move(impl));
}

Run Run::extend(const std::string& path, double duration) {
    const std::string source = resume_source(path);
    if (source == path || RunReader(source).header().scene.outputs.duration != duration)
        extend_run_file(path, duration);
    return resume(path);
}

const RunHeader& Run::header() const {
    return impl_->header;
}
const std::string& Run::path() const {
    return impl_->writer->final_path();
}
const RunLog& Run::log() const {
    return impl_->log;
}
const Simulator& Run::simulator() const {
    return *impl_->sim;
}
bool Run::resumed() const {
    return impl_->resumed;
}

void Run::set_stop_grace(double seconds) {
    impl_->stop_grace = seconds;
}

void Run::add_sampler(std::unique_ptr<Sampler> sampler) {
    impl_->extra.push_back(std::move(sampler));
}

RunOutcome Run::execute(const std::function<bool()>& stop_requested,
                        const std::function<void(const Simulator&, const RunLog&)>& on_step) {
    Impl& run = *impl_;
    Simulator& sim = *run.sim;
    const std::vector<std::unique_ptr<Sampler>> own = run.own_samplers();
    std::vector<Sampler*> samplers;
    for (const auto& s : own)
        samplers.push_back(s.get());
    for (const auto& s : run.extra)
        samplers.push_back(s.get());

    SimulatedTrajectory trajectory(sim);
    LoopOptions options;
    options.end = run.header.scene.outputs.duration;
    options.stop_requested = stop_requested;
    if (on_step) options.on_step = [&](const Trajectory&) { on_step(sim, run.log); };

    RunOutcome outcome;
    const auto wall_start = std::chrono::steady_clock::now();
    const std::uint64_t collisions_at_start = sim.stats().collisions();
    StopDeadline deadline(stop_requested, run.stop_grace);
    sim.set_abandon_check(&StopDeadline::passed, &deadline);
    try {
        const LoopEnd end = run_loop(trajectory, samplers, run.log, options);
        outcome.kind =
            end == LoopEnd::Stopped ? RunOutcome::Kind::Stopped : RunOutcome::Kind::Finished;
        outcome.time = sim.time();
        outcome.counts = sim.counts();
        // The last state, saved where it can be continued from: at the end's boundary.
        sim.advance_to(sim.boundary_at_or_after(sim.time()));
        run.save_checkpoint();
    } catch (const RunAbandoned&) {
        // The state between boundaries cannot be continued exactly: the file's last
        // checkpoint is the one to resume from.
        outcome.kind = RunOutcome::Kind::Stopped;
        outcome.between_checkpoints = true;
        outcome.time = sim.time();
        outcome.counts = sim.counts();
    } catch (const RunError& error) {
        // The state between boundaries cannot be continued exactly; the last checkpoint
        // stays the one to resume from.
        outcome.kind = RunOutcome::Kind::Failed;
        outcome.failure = error.what();
        outcome.damaged = dynamic_cast<const DamagedFile*>(&error) != nullptr;
        outcome.time = sim.time();
        outcome.counts = sim.counts();
    }
    sim.set_abandon_check(nullptr, nullptr);
    outcome.wall_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    outcome.collisions = sim.stats().collisions() - collisions_at_start;
    outcome.checkpoint_time = run.writer->checkpoint_time();
    // A failed run's last checkpoint holds its counts; the file may have no room for more.
    if (outcome.kind != RunOutcome::Kind::Failed && !outcome.between_checkpoints)
        run.writer->write_event_stats(sim.stats(), outcome.wall_seconds);
    for (Sampler* s : samplers)
        for (std::string& file : s->finish())
            outcome.files.push_back(std::move(file));
    if (outcome.kind == RunOutcome::Kind::Finished) run.writer->finish();
    return outcome;
}

} // namespace granclock
