// What a run draws while it goes (a movie, stills), behind one small interface so that
// the run loop needs no rendering; a build without rendering refuses scenes asking for it.
#pragma once

#include "granclock/scene.hpp"
#include "granclock/simulator.hpp"

#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace granclock::cli {

class RunMedia {
  public:
    virtual ~RunMedia() = default;
    // The next simulated time at which a picture is wanted; infinity when none is.
    virtual double next_time() const { return std::numeric_limits<double>::infinity(); }
    // Called once the simulator exists, before the first capture.
    virtual void start(const Simulator&) {}
    virtual void on_counts(const Counts&) {}
    // Called with the simulator at next_time().
    virtual void capture(const Simulator&) {}
    // Finalises what was written (also after an interruption); returns the files.
    virtual std::vector<std::string> finish() { return {}; }
};

struct MediaFlags {
    std::string movie_file; // --movie: ask for a movie even if the scene does not
};

// Reads [movie], [stills], [camera] and [colours] from the scene. Creates no GL
// context and no encoder unless the scene (or a flag) asks for pictures.
std::unique_ptr<RunMedia> make_run_media(SceneReader& reader, const Scene& scene,
                                         const MediaFlags& flags);

} // namespace granclock::cli
