#include "granclock/sweep_point.hpp"

#include "granclock/atomic_file.hpp"
#include "granclock/run.hpp"
#include "granclock/scene.hpp"
#include "granclock/scene_keys.hpp"

#include <filesystem>

namespace granclock {
namespace {

namespace fs = std::filesystem;

Run start_run(const Sweep& sweep, const SweepPoint& point, const std::string& path) {
    const std::string partial = partial_path(path);
    if (has_resumable_checkpoint(partial)) return Run::resume(path);
    discard_file(partial); // killed before its first checkpoint: start again
    SceneReader reader = SceneReader::from_file(sweep.scene, point.assignments);
    RunHeader header;
    header.scene = read_scene(reader);
    skip_other_tables(reader);
    reader.finish();
    header.program_version = GRANCLOCK_VERSION;
    header.scene_source = sweep.scene;
    header.scene_text = resolved_scene_text(reader, header.scene);
    return Run::create(std::move(header), path);
}

// The outcome as the finished run file tells it, so that a point run in one go and one
// resumed after a kill give the same row (only the wall time differs).
PointResult analyse(const Sweep& sweep, const SweepPoint& point, const std::string& path) {
    const RunReader run(path);
    PointResult result;
    result.index = point.index;
    result.name = point.name;
    result.ok = true;
    const StateRules rules{sweep.analysis.transient, sweep.analysis.min_periods};
    result.summary = summarize_populations(run.counts(), rules);
    result.message = result.summary.reason;
    const EngineState end = run.checkpoint();
    result.simulated_time = end.time;
    result.events = end.stats.total();
    return result;
}

// The finished run continued to `duration`, or nothing when it lasts that long already.
std::optional<Run> continue_run(const std::string& path, double duration) {
    if (!has_resumable_checkpoint(partial_path(path)) &&
        RunReader(path).header().scene.outputs.duration >= duration)
        return std::nullopt;
    return Run::extend(path, duration);
}

struct Progress {
    bool stopped = false;
    double wall_seconds = 0; // of this session's part of the run
};

// Runs the point's run to its end, or on to `continue_to`. Its lock is gone on return:
// that of a finished run with nothing to do too, which a worker killed between the
// run's end and its lock's removal leaves behind.
Progress bring_up_to_date(const Sweep& sweep, const SweepPoint& point, const std::string& path,
                          const std::function<bool()>& stop_requested, double continue_to) {
    std::optional<Run> run;
    if (!fs::exists(path))
        run.emplace(start_run(sweep, point, path));
    else if (continue_to > 0)
        run = continue_run(path, continue_to);
    if (!run) {
        const OutputLock nobody_else_writes_it(path);
        return {};
    }
    const RunOutcome outcome = run->execute(stop_requested, {});
    if (outcome.kind == RunOutcome::Kind::Failed) throw RunError(outcome.failure);
    return {outcome.kind == RunOutcome::Kind::Stopped, outcome.wall_seconds};
}

} // namespace

std::optional<PointResult> run_point(const Sweep& sweep, const SweepPoint& point,
                                     const std::function<bool()>& stop_requested,
                                     double continue_to) {
    const std::string path = point_run_path(sweep, point);
    PointResult result;
    try {
        const Progress progress = bring_up_to_date(sweep, point, path, stop_requested, continue_to);
        if (progress.stopped) {
            // A stopped continuation: the finished, shorter run stands until it is done.
            if (fs::exists(path))
                write_point_result(point_result_path(sweep, point), analyse(sweep, point, path));
            return std::nullopt;
        }
        result = analyse(sweep, point, path);
        result.wall_seconds = progress.wall_seconds;
    } catch (const InputError& e) {
        result = failed_point(point, 2, e.what());
    } catch (const RunError& e) {
        result = failed_point(point, 1, e.what());
    }
    write_point_result(point_result_path(sweep, point), result);
    return result;
}

bool reanalyse_point(const Sweep& sweep, const SweepPoint& point) {
    const std::string path = point_run_path(sweep, point);
    const auto before = read_point_result(point_result_path(sweep, point));
    if (!before || !before->ok || !fs::exists(path)) return false;
    PointResult result = analyse(sweep, point, path);
    result.wall_seconds = before->wall_seconds;
    write_point_result(point_result_path(sweep, point), result);
    return true;
}

} // namespace granclock
