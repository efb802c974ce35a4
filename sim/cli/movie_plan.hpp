// Before a movie starts: how many frames it will have and about how long it will take,
// so that a job of hours is not started by a slip of movie.frame_interval.
#pragma once

#include <cstddef>
#include <string>

namespace granclock::cli {

struct MoviePlan {
    std::string file;
    std::size_t frames = 0;
    int width = 0, height = 0;
    std::string fewer_frames; // what the user changes for fewer frames, for the refusal
};

// Wall seconds the movie is expected to take on the development machine.
double estimated_seconds(const MoviePlan& plan);

// Prints the frame count and the estimate (stderr). On a terminal (stdin) a movie
// estimated over 10 minutes needs `yes` (--yes), else InputError; elsewhere (CI, pipes)
// it only warns, since nobody is there to answer.
void announce_movie(const MoviePlan& plan, bool yes);

} // namespace granclock::cli
