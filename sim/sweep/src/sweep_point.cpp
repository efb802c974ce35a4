#include "granclock/sweep_point.hpp"

#include "granclock/atomic_file.hpp"
#include "granclock/run.hpp"
#include "granclock/scene.hpp"

#include <filesystem>

namespace granclock {
namespace {

namespace fs = std::filesystem;

// A partial run file to go on from: one with a checkpoint that reads back.
bool resumable(const std::string& partial) {
    if (!fs::exists(partial)) return false;
    try {
        return RunReader(partial).has_checkpoint();
    } catch (const std::exception&) {
        return false; // killed while its file was being made
    }
}

Run start_run(const Sweep& sweep, const SweepPoint& point, const std::string& path) {
    const std::string partial = partial_path(path);
    if (resumable(partial)) return Run::resume(path);
    discard_file(partial); // killed before its first checkpoint: start again
    SceneReader reader = SceneReader::from_file(sweep.scene, point.assignments);
    RunHeader header;
    header.scene = read_scene(reader);
    for (const char* table : {"camera", "stills", "movie"})
        reader.skip(table);
    reader.finish();
    header.program_version = GRANCLOCK_VERSION;
    header.scene_source = sweep.scene;
    header.scene_text = reader.resolved_text();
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

PointResult failed(const SweepPoint& point, int exit_status, const std::string& message) {
    PointResult result;
    result.index = point.index;
    result.name = point.name;
    result.exit_status = exit_status;
    result.message = message;
    return result;
}

} // namespace

std::optional<PointResult> run_point(const Sweep& sweep, const SweepPoint& point,
                                     const std::function<bool()>& stop_requested) {
    const std::string path = point_run_path(sweep, point);
    PointResult result;
    try {
        double wall_seconds = 0;
        if (!fs::exists(path)) {
            Run run = start_run(sweep, point, path);
            const RunOutcome outcome = run.execute(stop_requested, {});
            if (outcome.kind == RunOutcome::Kind::Stopped) return std::nullopt;
            if (outcome.kind == RunOutcome::Kind::Failed) throw RunError(outcome.failure);
            wall_seconds = outcome.wall_seconds;
        }
        result = analyse(sweep, point, path);
        result.wall_seconds = wall_seconds;
    } catch (const InputError& e) {
        result = failed(point, 2, e.what());
    } catch (const RunError& e) {
        result = failed(point, 1, e.what());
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
