// Pictures during a run: the capture library's samplers.
#include "run_media.hpp"

#include "granclock/capture.hpp"

namespace granclock::cli {

std::vector<std::unique_ptr<Sampler>> make_run_media(SceneReader& reader, const Scene& scene,
                                                     const MediaFlags& flags) {
    return picture_samplers(
        reader, scene,
        PictureRequest{flags.movie_file, flags.codec, flags.no_movie, flags.no_stills});
}

} // namespace granclock::cli
