#include "granclock/capture.hpp"

#include <algorithm>
#include <cstdio>

namespace granclock {

void MovieSampler::start(const Trajectory& trajectory, const RunLog&) {
    species_ = trajectory.species();
    recorder_ = std::make_unique<MovieRecorder>(settings_, view_, scene_, species_);
}

void MovieSampler::capture(const Trajectory& trajectory, RunLog& log) {
    for (; counts_seen_ < log.counts.size(); ++counts_seen_)
        recorder_->on_counts(log.counts[counts_seen_]);
    std::vector<float> positions;
    trajectory.positions(positions);
    const bool by_speed = view_.colours.by == render::ColourBy::Speed;
    recorder_->add(trajectory.time(), std::move(positions),
                   by_speed ? trajectory.speeds() : std::vector<float>{},
                   trajectory.floor_height());
    ++frames_;
}

std::vector<std::string> MovieSampler::finish() {
    if (!recorder_) return {};
    const std::string file = recorder_->finish();
    recorder_.reset();
    return {file};
}

StillsSampler::StillsSampler(render::Stills stills, std::string scene_name)
    : stills_(std::move(stills)), scene_name_(std::move(scene_name)) {}

// A resumed run draws only what lies ahead (the times are sorted).
void StillsSampler::start(const Trajectory& trajectory, const RunLog&) {
    const auto ahead =
        std::lower_bound(stills_.times.begin(), stills_.times.end(), trajectory.time());
    reschedule(Schedule(std::vector<double>(ahead, stills_.times.end())));
}

void StillsSampler::capture(const Trajectory& trajectory, RunLog&) {
    std::vector<float> positions, speeds;
    trajectory.positions(positions);
    if (stills_.options.colours.by == render::ColourBy::Speed) speeds = trajectory.speeds();
    const std::string path = stills_.path_for(scene_name_, trajectory.time());
    render::write_still(renderer_,
                        render::frame_of(trajectory.system(), positions, trajectory.species(),
                                         trajectory.floor_height(), speeds),
                        stills_.options, path, trajectory.time());
    written_.push_back(path);
}

std::vector<std::unique_ptr<Sampler>> picture_samplers(SceneReader& reader, const Scene& scene,
                                                       const PictureRequest& request) {
    render::Stills stills = render::read_stills(reader);
    if (request.no_stills) stills.times.clear();
    if (!stills.times.empty() && stills.times.back() > scene.outputs.duration) {
        char message[128];
        std::snprintf(message, sizeof message,
                      "t = %g lies after the run's end (output.duration = %g)", stills.times.back(),
                      scene.outputs.duration);
        throw reader.error("stills.times", message);
    }
    MovieSettings movie = read_movie_settings(reader, "out/" + scene.name + ".mp4");
    if (request.no_movie && !request.movie_file.empty())
        throw InputError("--no-movie: give it or --movie " + request.movie_file + ", not both");
    if (!request.movie_file.empty() || !request.codec.empty()) {
        MovieOverrides overrides;
        if (!request.movie_file.empty()) overrides.file = request.movie_file;
        if (!request.codec.empty()) overrides.codec = request.codec;
        apply_overrides(movie, overrides);
        movie.enabled = movie.enabled || !request.movie_file.empty();
    }
    if (request.no_movie) movie.enabled = false;
    std::vector<std::unique_ptr<Sampler>> samplers;
    if (movie.enabled && request.before_movie) request.before_movie(movie);
    if (movie.enabled)
        samplers.push_back(std::make_unique<MovieSampler>(movie, stills.options, scene));
    if (!stills.times.empty())
        samplers.push_back(std::make_unique<StillsSampler>(std::move(stills), scene.name));
    return samplers;
}

} // namespace granclock
