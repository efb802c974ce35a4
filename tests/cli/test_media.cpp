// What granclock films and plots, read back with FFmpeg (read_movie) and by magic bytes.
#include "cli_support.hpp"

#include "granclock/movie_reader.hpp"
#include "granclock/png.hpp"
#include "granclock/runfile.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>

using namespace granclock;
using namespace granclock::test;

namespace {

constexpr double kMovieInterval = 5; // simulated time between movie frames
const std::string kSmallMovie = " --set movie.width=640 --set movie.height=360"
                                " --set movie.frame_interval=5";

struct LiveMovie {
    std::string movie = in_scratch("live.mp4");
    std::string run = in_scratch("live.h5");
    LiveMovie() {
        const Result r = run_granclock("run '" + ci_scene() + "' --quiet" + kSmallMovie +
                                       " --movie '" + movie + "' --out '" + run + "'");
        INFO(r.err);
        REQUIRE(r.exit_code == 0);
    }
};

std::vector<Image> frames_of(const std::string& movie, MovieInfo& info) {
    std::vector<Image> frames;
    info = read_movie(movie, [&](const Image& frame) { frames.push_back(frame); });
    return frames;
}

double mean_difference(const Image& a, const Image& b) {
    REQUIRE(a.width == b.width);
    REQUIRE(a.height == b.height);
    double sum = 0;
    for (std::size_t k = 0; k < a.rgba.size(); ++k)
        sum += std::abs(int(a.rgba[k]) - int(b.rgba[k]));
    return sum / a.rgba.size();
}

std::string first_bytes(const std::string& path, std::size_t count) {
    return read_file(path).substr(0, count);
}

} // namespace

TEST_CASE("granclock run --movie films every movie frame of the run", "[cli]") {
    const LiveMovie live;
    const MovieInfo info = read_movie(live.movie);
    CHECK(info.codec == "h264");
    CHECK(info.width == 640);
    CHECK(info.height == 360);
    CHECK(info.fps == Approx(30));
    const double duration = RunReader(live.run).header().scene.outputs.duration;
    // Frames at 0, 5, ..., duration.
    CHECK(info.frames == std::lround(duration / kMovieInterval) + 1);
    CHECK(info.duration == Approx(info.frames / 30.0).margin(1.0 / 30));
}

TEST_CASE("granclock render --movie films the stored frames like the live movie", "[cli]") {
    const LiveMovie live;
    const std::string movie = in_scratch("stored.mp4");
    const Result r =
        run_granclock("render '" + live.run + "' --movie '" + movie + "' --size 640x360 --fps 10");
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    MovieInfo stored_info, live_info;
    const auto stored = frames_of(movie, stored_info);
    const auto filmed = frames_of(live.movie, live_info);
    CHECK(stored_info.frames == long(RunReader(live.run).frame_count()));
    CHECK(stored_info.fps == Approx(10));
    CHECK(stored_info.duration == Approx(stored_info.frames / 10.0).margin(0.1));
    // The run stores a frame at every movie frame's time: the same pictures, up to the
    // encoder's losses.
    REQUIRE(stored.size() == filmed.size());
    for (std::size_t k = 0; k < stored.size(); ++k) {
        INFO("frame " << k);
        CHECK(mean_difference(stored[k], filmed[k]) < 1.0);
    }
    // Frames differ from each other (the spheres move, the plot grows).
    CHECK(mean_difference(stored.front(), stored.back()) > 1.0);
}

TEST_CASE("granclock plot writes the figures of a run and of the model", "[cli]") {
    const std::string counts = in_scratch("counts.pdf"), orbit = in_scratch("orbit.svg");
    REQUIRE(run_granclock("plot '" + ci_run() + "' --counts '" + counts + "' --orbit '" + orbit +
                          "' --from 50 --to 150")
                .exit_code == 0);
    CHECK(first_bytes(counts, 5) == "%PDF-");
    CHECK(read_file(orbit).find("<svg") != std::string::npos);

    const std::string flow = in_scratch("flow.png"), series = in_scratch("model.svg");
    const std::string model = std::string(GRANCLOCK_SOURCE_DIR) + "/scenes/model-psi19.toml";
    const Result r = run_granclock("plot --model '" + model + "' --D 144 --flow '" + flow +
                                   "' --counts '" + series + "' --to 20000");
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    CHECK(first_bytes(flow, 8) == "\x89PNG\r\n\x1a\n");
    CHECK(first_bytes(series, 5) == "<?xml");
    CHECK(read_file(series).find("<svg") != std::string::npos);
}

TEST_CASE("a movie's codec follows its file's extension unless --codec names one", "[cli]") {
    const std::string small = " --set movie.width=320 --set movie.height=240 --set "
                              "movie.frame_interval=50 --out '" +
                              in_scratch("codec.h5") + "'";
    const auto codec_of = [&](const std::string& file, const std::string& flags) {
        const Result r = run_granclock("run '" + ci_scene() + "' --quiet" + small + " --movie '" +
                                       in_scratch(file) + "'" + flags);
        INFO(r.err);
        REQUIRE(r.exit_code == 0);
        CHECK(r.out.find(file) != std::string::npos); // it says what it wrote
        return read_movie(in_scratch(file)).codec;
    };
    CHECK(codec_of("movie.mp4", "") == "h264");
    CHECK(codec_of("movie.webm", "") == "vp9");
    CHECK(codec_of("movie.mkv", "") == "ffv1");
    CHECK(codec_of("chosen.mkv", " --codec libx264") == "h264");
}

TEST_CASE("a scene's movie and stills are switched off by --no-movie and --no-stills", "[cli]") {
    const std::string media = in_scratch("switched");
    const std::string sets = " --set 'stills.times=[10]' --set 'stills.folder=\"" + media +
                             "\"' --set 'movie.file=\"" + media +
                             "/m.mp4\"' --set movie.width=320" + " --set movie.height=240 --out '" +
                             in_scratch("switched.h5") + "'";
    const Result off =
        run_granclock("run '" + ci_scene() + "' --quiet --no-movie --no-stills" + sets);
    INFO(off.err);
    REQUIRE(off.exit_code == 0);
    CHECK_FALSE(std::filesystem::exists(media));
    REQUIRE(run_granclock("run '" + ci_scene() + "' --quiet" + sets).exit_code == 0);
    CHECK(std::filesystem::exists(media + "/m.mp4"));
    CHECK(std::filesystem::exists(media + "/ci-small_t10.png"));
}

TEST_CASE("granclock export writes extended XYZ, H5MD and XDMF, and refuses other names", "[cli]") {
    const std::string xyz = in_scratch("export/run.xyz"), h5md = in_scratch("export/run.h5md"),
                      xdmf = in_scratch("export/run.xdmf");
    const Result r = run_granclock("export '" + ci_run() + "' --xyz '" + xyz + "' --h5md '" + h5md +
                                   "' --xdmf '" + xdmf + "'");
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    for (const std::string& file : {xyz, h5md, xdmf}) {
        CHECK(std::filesystem::exists(file));
        CHECK(r.out.find("wrote " + file) != std::string::npos);
    }
    CHECK(first_bytes(h5md, 4) == "\x89HDF");
    CHECK(run_granclock("export '" + ci_run() + "'").exit_code == 2);
    CHECK(run_granclock("export '" + ci_run() + "' --xyz x.txt").exit_code == 2);
}

TEST_CASE("a strip takes explicit times, labels each panel with its time, and fits the box",
          "[cli]") {
    const std::string strip = in_scratch("strip.png");
    const Result r =
        run_granclock("render '" + ci_run() + "' --times 0,50,100 --out '" + strip + "'");
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    CHECK(r.out.find("(b2) t = 50: frame 10") != std::string::npos);
    CHECK(r.out.find("wrote " + strip) != std::string::npos);
    const Image image = read_png(strip);
    // Three panels as narrow as the box, after the key's column: at a height of 720 its
    // text is 20 px, 9 of them wide plus a margin of 24.
    CHECK(image.width == 204 + 3 * (720 * 7 / 10));
    const Result outside = run_granclock("render '" + ci_run() + "' --times 0,5000 --out x.png");
    CHECK(outside.exit_code == 2);
    CHECK(outside.err.find("--times 5000: the run's frames span t = 0 to 200") !=
          std::string::npos);
}

TEST_CASE("stills for papers: --dpi in the PNG, the side-ortho view, labels, Fig. 2 with the model",
          "[cli]") {
    const std::string still = in_scratch("side.png");
    const Result r =
        run_granclock("render '" + ci_run() + "' --still t=100 --dpi 600 " +
                      "--camera side-ortho --size 320x320 --set 'stills.label=\"(c)\"'" +
                      " --out '" + still + "'");
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    const std::string bytes = read_file(still);
    const auto at = bytes.find("pHYs");
    REQUIRE(at != std::string::npos);
    CHECK(bytes.substr(at + 4, 4) == std::string("\x00\x00\x5c\x46", 4)); // 23622 per metre
    const Result labels =
        run_granclock("render '" + ci_run() + "' --times 0,50 --set 'stills.label=\"(a#)\"' " +
                      "--set stills.time_stamp=false --out '" + in_scratch("labels.png") + "'");
    CHECK(labels.out.find("(a2): frame 10") != std::string::npos);
    const Result bad = run_granclock("render '" + ci_run() + "' --still 0 --out x.png " +
                                     "--set 'colours.background=\"none\"'");
    CHECK(bad.exit_code == 2);
    CHECK(bad.err.find("colours.background") != std::string::npos);
    const std::string fig2 = in_scratch("fig2.png");
    const Result plot =
        run_granclock("plot '" + ci_run() + "' --counts '" + fig2 + "' --with-model --orbit '" +
                      in_scratch("orbit.png") + "' --smooth 10");
    INFO(plot.err);
    REQUIRE(plot.exit_code == 0);
    CHECK(plot.out.find("and the flux model") != std::string::npos);
    CHECK(read_png(fig2).height == 432 * 300 / 72); // two plots stacked: a taller page
    CHECK(run_granclock("plot --model scenes/model-psi19.toml --counts x.png --with-model")
              .exit_code == 2);
}

TEST_CASE("plot takes the figure's size in points and its title", "[cli]") {
    const std::string png = in_scratch("sized.png");
    const Result r = run_granclock("plot '" + ci_run() + "' --counts '" + png +
                                   "' --size 504x360 --title 'my run'");
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    const Image image = read_png(png);
    CHECK(image.width == 504 * 300 / 72); // PNG pages at 300 dpi
    CHECK(image.height == 360 * 300 / 72);
    CHECK(run_granclock("plot '" + ci_run() + "' --counts x.png --size 5x").exit_code == 2);
}
