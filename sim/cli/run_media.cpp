// Pictures during a run: the capture library's samplers.
#include "run_media.hpp"

#include "movie_plan.hpp"

#include "granclock/capture.hpp"

#include <cmath>

namespace granclock::cli {
namespace {

// The movie recorder's frames: one at the run's first time, then at every multiple of
// the frame interval after it, up to the end (the 1e-9 absorbs round-off as Schedule does).
std::size_t live_frames(double start, double end, double interval) {
    const auto multiples_to = [interval](double t) { return std::floor(t / interval + 1e-9); };
    return 1 + static_cast<std::size_t>(std::max(0.0, multiples_to(end) - multiples_to(start)));
}

} // namespace

std::vector<std::unique_ptr<Sampler>> make_run_media(SceneReader& reader, const Scene& scene,
                                                     const MediaFlags& flags, double start) {
    PictureRequest request{flags.movie_file, flags.codec, flags.no_movie, flags.no_stills, {}};
    request.before_movie = [&](const MovieSettings& movie) {
        announce_movie({movie.file,
                        live_frames(start, scene.outputs.duration, movie.frame_interval),
                        movie.encoder.width, movie.encoder.height, "a larger movie.frame_interval"},
                       flags.yes);
    };
    return picture_samplers(reader, scene, request);
}

} // namespace granclock::cli
