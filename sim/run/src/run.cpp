#include "granclock/run.hpp"

#include "granclock/errors.hpp"
#include "granclock/samplers.hpp"
#include "granclock/trajectories.hpp"

#include <chrono>
#include <optional>

namespace granclock {

struct Run::Impl {
    RunHeader header;
    std::string path;
    bool resumed = false;
    RunLog log;
    std::optional<Simulator> sim;
    std::optional<RunWriter> writer;
    std::vector<std::unique_ptr<Sampler>> extra;
    double checkpoint_time = -1;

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
        own.push_back(std::make_unique<CheckpointSampler>(
            *sim, Schedule(o.checkpoint_interval, start, false), *writer));
        return own;
    }

    // Every passage through the hole goes to the run file as it happens.
    void record_crossings() {
        sim->set_hole_crossing_observer(
            [](const HoleCrossing& c, void* w) { static_cast<RunWriter*>(w)->append_crossing(c); },
            &*writer);
    }

    void save_checkpoint() {
        writer->write_checkpoint(sim->checkpoint());
        checkpoint_time = sim->time();
    }
};

Run::Run(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Run::Run(Run&&) noexcept = default;
Run& Run::operator=(Run&&) noexcept = default;
Run::~Run() = default;

Run Run::create(RunHeader header, const std::string& path) {
    auto impl = std::make_unique<Impl>();
    const Scene& scene = header.scene;
    impl->sim.emplace(scene.system, scene.engine, scene.initial);
    header.species = impl->sim->species();
    impl->header = std::move(header);
    impl->path = path;
    impl->writer.emplace(RunWriter::create(path, impl->header));
    impl->record_crossings();
    return Run(std::move(impl));
}

Run Run::resume(const std::string& path) {
    auto impl = std::make_unique<Impl>();
    EngineState state;
    {
        // Closed before the writer reopens the same file for writing.
        const RunReader stored(path);
        if (!stored.has_checkpoint()) throw InputError(path + ": no checkpoint to resume from");
        impl->header = stored.header();
        state = stored.checkpoint();
        for (const Counts& c : stored.counts())
            if (c.time <= state.time) impl->log.counts.push_back(c);
    }
    const Scene& scene = impl->header.scene;
    impl->sim.emplace(scene.system, scene.engine, state);
    impl->path = path;
    impl->resumed = true;
    impl->checkpoint_time = state.time;
    impl->writer.emplace(RunWriter::resume(path));
    impl->record_crossings();
    return Run(std::move(impl));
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
    try {
        const LoopEnd end = run_loop(trajectory, samplers, run.log, options);
        outcome.kind =
            end == LoopEnd::Stopped ? RunOutcome::Kind::Stopped : RunOutcome::Kind::Finished;
        outcome.time = sim.time();
        outcome.counts = sim.counts();
        // The last state, saved where it can be continued from: at the end's boundary.
        sim.advance_to(sim.boundary_at_or_after(sim.time()));
        run.save_checkpoint();
    } catch (const RunError& error) {
        // The state between boundaries cannot be continued exactly; the last checkpoint
        // stays the one to resume from.
        outcome.kind = RunOutcome::Kind::Failed;
        outcome.failure = error.what();
        outcome.time = sim.time();
        outcome.counts = sim.counts();
    }
    outcome.wall_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    outcome.collisions = sim.stats().collisions() - collisions_at_start;
    outcome.checkpoint_time = run.checkpoint_time;
    run.writer->write_event_stats(sim.stats(), outcome.wall_seconds);
    for (Sampler* s : samplers)
        for (std::string& file : s->finish())
            outcome.files.push_back(std::move(file));
    if (outcome.kind == RunOutcome::Kind::Finished) run.writer->finish();
    return outcome;
}

} // namespace granclock
