// Pictures as samplers of the run loop: stills at the times a scene names, and a movie
// (the 3D view beside the count plot). Live runs and stored runs film alike.
#pragma once

#include "granclock/movie_recorder.hpp"
#include "granclock/render_scene.hpp"
#include "granclock/run_loop.hpp"

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace granclock {

// A movie frame where the run starts, then at every multiple of the movie frame interval
// after it; the count plot shows the log's counts. The encoder starts with the run
// (start()), when the spheres are known.
class MovieSampler final : public Sampler {
  public:
    MovieSampler(MovieSettings settings, render::RenderOptions view, Scene scene)
        : Sampler(Schedule(settings.frame_interval, 0, true)), settings_(std::move(settings)),
          view_(std::move(view)), scene_(std::move(scene)) {}
    void start(const Trajectory& trajectory, const RunLog&) override;
    void capture(const Trajectory& trajectory, RunLog& log) override;
    std::vector<std::string> finish() override;
    std::size_t frames() const { return frames_; }

  private:
    MovieSettings settings_;
    render::RenderOptions view_;
    Scene scene_;
    std::vector<std::uint8_t> species_; // read by the recorder's workers
    std::unique_ptr<MovieRecorder> recorder_;
    std::size_t counts_seen_ = 0;
    std::size_t frames_ = 0;
};

// One PNG at each of the scene's [stills] times still ahead of the run.
class StillsSampler final : public Sampler {
  public:
    StillsSampler(render::Stills stills, std::string scene_name);
    void start(const Trajectory& trajectory, const RunLog&) override;
    void capture(const Trajectory& trajectory, RunLog&) override;
    std::vector<std::string> finish() override { return written_; }

  private:
    render::Stills stills_;
    std::string scene_name_;
    render::Renderer renderer_; // no GL context until the first still
    std::vector<std::string> written_;
};

struct PictureRequest {
    std::string movie_file; // --movie: a movie even if the scene asks for none
    std::string codec;      // --codec: the movie's encoder; empty: the scene's, or the file's
    bool no_movie = false;  // --no-movie: none, whatever the scene asks
    bool no_stills = false; // --no-stills: none, whatever the scene asks
    // Called with the movie's final settings before its sampler is made (the program
    // announces the movie there, and may refuse it); may be empty.
    std::function<void(const MovieSettings&)> before_movie;
};

// The samplers of a scene's [movie] and [stills] tables (and [camera], [colours]). Makes
// no GL context and no encoder unless the scene or the request asks for pictures.
std::vector<std::unique_ptr<Sampler>> picture_samplers(SceneReader& reader, const Scene& scene,
                                                       const PictureRequest& request);

} // namespace granclock
