// Pictures during a run: stills at the times a scene names, and a live movie.
#include "run_media.hpp"

#include "movie_recorder.hpp"

#include "granclock/render_scene.hpp"

#include <algorithm>
#include <cmath>

namespace granclock::cli {
namespace {

std::vector<float> speeds_of(const Simulator& sim) {
    std::vector<float> speeds(sim.particle_count());
    for (int i = 0; i < sim.particle_count(); ++i) {
        const auto v = sim.velocity_of(i);
        speeds[i] = static_cast<float>(std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]));
    }
    return speeds;
}

class PictureMedia final : public RunMedia {
  public:
    PictureMedia(SceneReader& reader, const Scene& scene, const MediaFlags& flags)
        : scene_(scene), stills_(render::read_stills(reader)) {
        MovieSettings movie = read_movie_settings(reader, "media/" + scene.name + ".mp4");
        if (!flags.movie_file.empty()) {
            MovieOverrides overrides;
            overrides.file = flags.movie_file;
            apply_overrides(movie, overrides);
            movie.enabled = true;
        }
        movie_settings_ = movie;
    }

    double next_time() const override {
        double t =
            next_still_ < stills_.times.size() ? stills_.times[next_still_] : RunMedia::next_time();
        if (recorder_) t = std::min(t, recorder_->next_time());
        return t;
    }

    void start(const Simulator& sim) override {
        species_ = sim.species();
        if (movie_settings_.enabled)
            recorder_ =
                std::make_unique<MovieRecorder>(movie_settings_, stills_.options, scene_, species_);
        // A resumed run films and draws only what lies ahead.
        while (next_still_ < stills_.times.size() && stills_.times[next_still_] < sim.time())
            ++next_still_;
    }

    void on_counts(const Counts& c) override {
        if (recorder_) recorder_->on_counts(c);
    }

    void capture(const Simulator& sim) override {
        std::vector<float> positions, speeds;
        sim.positions(positions);
        if (stills_.options.colours.by == render::ColourBy::Speed) speeds = speeds_of(sim);
        if (recorder_ && recorder_->next_time() <= sim.time())
            recorder_->add(sim.time(), positions, speeds, sim.floor_height());
        while (next_still_ < stills_.times.size() && stills_.times[next_still_] <= sim.time()) {
            const std::string path = stills_.path_for(scene_.name, sim.time());
            render::write_still(
                renderer_,
                render::frame_of(scene_.system, positions, species_, sim.floor_height(), speeds),
                stills_.options, path);
            written_.push_back(path);
            ++next_still_;
        }
    }

    std::vector<std::string> finish() override {
        if (recorder_) written_.push_back(recorder_->finish()), recorder_.reset();
        return written_;
    }

  private:
    Scene scene_;
    render::Stills stills_;
    MovieSettings movie_settings_;
    std::size_t next_still_ = 0;
    std::vector<std::uint8_t> species_;
    render::Renderer renderer_; // no GL context until the first still
    std::unique_ptr<MovieRecorder> recorder_;
    std::vector<std::string> written_;
};

} // namespace

std::unique_ptr<RunMedia> make_run_media(SceneReader& reader, const Scene& scene,
                                         const MediaFlags& flags) {
    return std::make_unique<PictureMedia>(reader, scene, flags);
}

} // namespace granclock::cli
