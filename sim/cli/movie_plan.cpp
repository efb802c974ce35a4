#include "movie_plan.hpp"

#include "granclock/text_format.hpp"

#include "granclock/errors.hpp"

#include <unistd.h>

#include <cstdio>

namespace granclock::cli {
namespace {

// Measured with `granclock run --movie` on the default scene (N = 400, x264 veryfast,
// movie.frame_interval = 1, 201 frames) on the 2-core development machine shared with
// another build: 36 ms of wall time a frame at 1920x1080, 7 ms at 640x360. The cost is
// rendering, colour conversion and encoding, so it grows with the pixels; a line through
// both points gives a fixed 3.5 ms and 16 ms per megapixel.
constexpr double kSecondsPerFrame = 3.5e-3;
constexpr double kSecondsPerMegapixel = 16e-3;

// Beyond this a slip (movie.frame_interval = 0.01) rather than a plan is likely.
constexpr double kConfirmAboveSeconds = 600;

std::string duration_text(double seconds) {
    char text[32];
    if (seconds < 1) return "under 1 s";
    if (seconds < 90)
        std::snprintf(text, sizeof text, "%.0f s", seconds);
    else if (seconds < 5400)
        std::snprintf(text, sizeof text, "%.0f min", seconds / 60);
    else
        std::snprintf(text, sizeof text, "%.1f h", seconds / 3600);
    return text;
}

} // namespace

double estimated_seconds(const MoviePlan& plan) {
    const double megapixels = plan.width * static_cast<double>(plan.height) / 1e6;
    return static_cast<double>(plan.frames) *
           (kSecondsPerFrame + kSecondsPerMegapixel * megapixels);
}

void announce_movie(const MoviePlan& plan, bool yes) {
    const double seconds = estimated_seconds(plan);
    const std::string what = "movie " + plan.file + ": " + count_of(plan.frames, "frame") + " (" +
                             std::to_string(plan.width) + "x" + std::to_string(plan.height) +
                             "), about " + duration_text(seconds) + " to make";
    if (seconds > kConfirmAboveSeconds && !yes && isatty(STDIN_FILENO))
        throw InputError(what + ", over " + duration_text(kConfirmAboveSeconds) +
                         ": give --yes to make it, or " + plan.fewer_frames + " for fewer frames");
    std::fprintf(stderr, "granclock: %s\n", what.c_str());
}

} // namespace granclock::cli
