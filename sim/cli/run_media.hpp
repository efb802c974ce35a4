// What a run draws while it goes (stills, a movie), as samplers of the run loop; a
// build without rendering refuses scenes that ask for pictures.
#pragma once

#include "granclock/run_loop.hpp"
#include "granclock/scene.hpp"

#include <memory>
#include <string>
#include <vector>

namespace granclock::cli {

struct MediaFlags {
    std::string movie_file; // --movie: ask for a movie even if the scene does not
    std::string codec;      // --codec: the movie's encoder (default: by the file's extension)
    bool no_movie = false;  // --no-movie, --no-stills: switch the scene's tables off
    bool no_stills = false;
    bool yes = false; // --yes: make a long movie without asking
};

// Reads [movie], [stills], [camera] and [colours] from the scene. Creates no GL
// context and no encoder unless the scene (or a flag) asks for pictures. A movie of a
// run that goes on from `start` is announced first (movie_plan.hpp).
std::vector<std::unique_ptr<Sampler>> make_run_media(SceneReader& reader, const Scene& scene,
                                                     const MediaFlags& flags, double start);

} // namespace granclock::cli
