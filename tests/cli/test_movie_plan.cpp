// What a movie says before it starts (its frames and time), the refusal of a long one
// at a terminal without --yes, the frames render --movie takes from --from and --to,
// and errors that blame the scene's movie keys rather than flags never given.
#include "cli_support.hpp"

#include "granclock/movie_reader.hpp"

#include <catch2/catch.hpp>

#include <filesystem>

using namespace granclock;
using namespace granclock::test;
using Catch::Matchers::Contains;

namespace {

const std::string kSmallMovie = " --set movie.width=640 --set movie.height=360";

// A stored run with a frame every 0.1 time units: 2 001 frames, cheap to simulate.
const std::string& dense_run() {
    static const std::string path = [] {
        const std::string file = in_scratch("dense.h5");
        const Result r = run_granclock("run '" + ci_scene() +
                                       "' --quiet --set output.frame_interval=0.1 --out '" + file +
                                       "' </dev/null");
        INFO(r.err);
        REQUIRE(r.exit_code == 0);
        return file;
    }();
    return path;
}

} // namespace

TEST_CASE("a movie says its frames and its time before it starts, off a terminal too",
          "[cli][movie]") {
    const std::string movie = in_scratch("plan/live.mp4");
    const Result r = run_granclock("run '" + ci_scene() + "' --quiet" + kSmallMovie +
                                   " --set movie.frame_interval=5 --movie '" + movie + "' --out '" +
                                   in_scratch("plan/live.h5") + "' </dev/null");
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    // t = 0, 5, ..., 200.
    CHECK_THAT(r.err, Contains("granclock: movie " + movie + ": 41 frames (640x360), about ") &&
                          Contains(" s to make"));
    CHECK(read_movie(movie).frames == 41);
}

TEST_CASE("a long movie off a terminal is warned of, not refused", "[cli][movie]") {
    // 200 001 frames: hours. A file size limit stops the run before its first frame, after
    // the warning, so that the test does not film them.
    const Result r = run_granclock(
        "run '" + ci_scene() + "' --quiet --set movie.frame_interval=0.001 --movie '" +
            in_scratch("plan/long.mp4") + "' --out '" + in_scratch("plan/long.h5") + "' </dev/null",
        "trap '' XFSZ; ulimit -f 1; ");
    CHECK_THAT(r.err, Contains("200 001 frames (1920x1080), about ") && Contains(" h to make"));
    CHECK_THAT(r.err, !Contains("--yes") && Contains("the file size limit allows"));
    CHECK(r.exit_code == 2);
}

TEST_CASE("a long movie at a terminal needs --yes", "[cli][movie]") {
    const std::string movie = in_scratch("plan/refused.mp4"), run = in_scratch("plan/refused.h5");
    const Result r =
        run_on_terminal("run '" + ci_scene() + "' --set movie.frame_interval=0.001 --movie '" +
                            movie + "' --out '" + run + "'",
                        120);
    INFO(r.out);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.out, Contains("granclock: error: movie " + movie + ": 200 001 frames") &&
                          Contains("over 10 min: give --yes") &&
                          Contains("a larger movie.frame_interval"));
    CHECK_FALSE(std::filesystem::exists(run));
    CHECK_FALSE(std::filesystem::exists(run + ".partial"));
    CHECK_FALSE(std::filesystem::exists(movie));

    // render --movie of 2 001 frames at 8192x8192 pixels: the same refusal, with its own
    // way to fewer frames.
    const Result stored =
        run_on_terminal("render '" + dense_run() + "' --size 8192x8192 --movie '" +
                            in_scratch("plan/refused-stored.mp4") + "'",
                        120);
    INFO(stored.out);
    CHECK(stored.exit_code == 2);
    CHECK_THAT(stored.out, Contains("2 001 frames (8192x8192)") && Contains("--yes") &&
                               Contains("--from and --to"));
}

TEST_CASE("render --movie films the frames from --from to --to", "[cli][movie]") {
    // The CI run has a frame every 5 time units: 50, 55, ..., 100 are 11.
    const std::string movie = in_scratch("plan/range.mp4");
    const Result r = run_granclock("render '" + ci_run() + "' --movie '" + movie +
                                   "' --size 320x180 --from 50 --to 100 </dev/null");
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    CHECK(read_movie(movie).frames == 11);
    CHECK_THAT(r.err, Contains(": 11 frames (320x180)"));
    CHECK_THAT(r.out, Contains("(11 frames, "));

    const std::string tail = in_scratch("plan/tail.mp4");
    REQUIRE(run_granclock("render '" + ci_run() + "' --movie '" + tail +
                          "' --size 320x180 --from 190 </dev/null")
                .exit_code == 0);
    CHECK(read_movie(tail).frames == 3); // 190, 195, 200

    const Result outside = run_granclock("render '" + ci_run() + "' --movie '" +
                                         in_scratch("plan/none.mp4") + "' --from 5000");
    CHECK(outside.exit_code == 2);
    CHECK_THAT(outside.err, Contains("--from 5000: the run's frames span t = 0 to 200"));
    const Result backwards = run_granclock("render '" + ci_run() + "' --movie '" +
                                           in_scratch("plan/none.mp4") + "' --from 100 --to 50");
    CHECK(backwards.exit_code == 2);
    CHECK_THAT(backwards.err, Contains("--to must be later than --from"));
}

TEST_CASE("a scene's movie.crf with a lossless movie is blamed on the scene's key, not --crf",
          "[cli][movie]") {
    const Result live = run_granclock("run '" + ci_scene() + "' --set movie.crf=20 --movie '" +
                                      in_scratch("plan/lossless.mkv") + "' --out '" +
                                      in_scratch("plan/lossless.h5") + "'");
    CHECK(live.exit_code == 2);
    CHECK_THAT(live.err, Contains("ci-small.toml: movie.crf: ffv1 is lossless and takes no crf") &&
                             Contains("--set movie.crf=") && !Contains("--crf"));
    const Result stored = run_granclock("render '" + ci_run() + "' --set movie.crf=20 --movie '" +
                                        in_scratch("plan/lossless-stored.mkv") + "'");
    CHECK(stored.exit_code == 2);
    CHECK_THAT(stored.err, Contains("movie.crf: ffv1 is lossless") && !Contains("--crf"));
    // A --crf the user gives is still named as the flag.
    const Result flag = run_granclock("render '" + ci_run() + "' --crf 20 --movie '" +
                                      in_scratch("plan/lossless-flag.mkv") + "'");
    CHECK(flag.exit_code == 2);
    CHECK_THAT(flag.err, Contains("--crf: ffv1 is lossless"));
}
