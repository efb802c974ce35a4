// Films frames (live from a run or from a stored one): the 3D view and the count plot
// side by side, rendered and encoded on worker threads while frames keep coming.
#pragma once

#include "granclock/movie_pipeline.hpp"
#include "granclock/render.hpp"
#include "granclock/runfile.hpp"
#include "granclock/video.hpp"

#include <memory>
#include <string>

namespace granclock {

class MovieRecorder {
  public:
    // `species` lives as long as the recorder (the workers read it).
    MovieRecorder(const MovieSettings& settings, const render::RenderOptions& view,
                  const Scene& scene, const std::vector<std::uint8_t>& species);
    ~MovieRecorder();

    void on_counts(const Counts& counts);
    // `speeds` (one per sphere) only when the view colours by speed; else empty.
    void add(double time, std::vector<float> positions, std::vector<float> speeds,
             double floor_height);
    // Flushes the encoder and renames the file; returns its path.
    std::string finish();

  private:
    MovieSettings settings_;
    Caption caption_;
    CountSeries series_;
    std::vector<Counts> counts_; // for the state named in the caption
    std::unique_ptr<MovieWriter> writer_;
    std::unique_ptr<MoviePipeline> pipeline_;
};

} // namespace granclock
