#include "granclock/errors.hpp"
#include "granclock/scene_reader.hpp"
#include "granclock/video.hpp"

#include <catch2/catch.hpp>

using namespace granclock;

namespace {

MovieSettings read(const std::string& toml) {
    SceneReader reader(toml, "test.toml");
    MovieSettings settings = read_movie_settings(reader, "media/test.mp4");
    reader.finish();
    return settings;
}

std::string error_of(const std::string& toml) {
    try {
        read(toml);
    } catch (const InputError& e) {
        return e.what();
    }
    return "accepted";
}

} // namespace

TEST_CASE("[movie] keys are read into the settings", "[video]") {
    const MovieSettings m = read(R"(
[movie]
file = "out/clock.webm"
codec = "libvpx-vp9"
crf = 30
preset = "4"
fps = 25
width = 1280
height = 720
threads = 2
frame_interval = 0.5
plot_window = 300
orbit_panel = true
)");
    CHECK(m.enabled);
    CHECK(m.file == "out/clock.webm");
    CHECK(m.encoder.codec == "libvpx-vp9");
    CHECK(m.encoder.crf == 30);
    CHECK(m.encoder.preset == "4");
    CHECK(m.encoder.fps == 25);
    CHECK(m.encoder.width == 1280);
    CHECK(m.encoder.height == 720);
    CHECK(m.encoder.threads == 2);
    CHECK(m.frame_interval == 0.5);
    CHECK(m.plot_window == 300);
    CHECK(m.orbit_panel);
}

TEST_CASE("without a [movie] table the defaults hold and no movie is asked for", "[video]") {
    const MovieSettings m = read("");
    CHECK_FALSE(m.enabled);
    CHECK(m.file == "media/test.mp4");
    CHECK(m.encoder.codec == "libx264");
    CHECK(m.encoder.width == 1920);
    CHECK(m.encoder.height == 1080);
}

TEST_CASE("bad [movie] keys name the scene and the key", "[video]") {
    CHECK_THAT(error_of("[movie]\ncodec = \"divx\""),
               Catch::Contains("test.toml: movie.codec") && Catch::Contains("libx264"));
    CHECK_THAT(error_of("[movie]\nwidth = 1921"),
               Catch::Contains("movie.width") && Catch::Contains("odd"));
    CHECK_THAT(error_of("[movie]\nfps = 0"), Catch::Contains("movie.fps"));
    CHECK_THAT(error_of("[movie]\nfile = \"a.mp4\"\ncodec = \"libvpx-vp9\""),
               Catch::Contains("movie.codec") && Catch::Contains(".webm"));
    CHECK_THAT(error_of("[movie]\nfile = \"a.gif\""), Catch::Contains("movie.file"));
    CHECK_THAT(error_of("[movie]\ncodec = \"libsvtav1\"\nfile = \"a.webm\"\npreset = \"20\""),
               Catch::Contains("movie.preset") && Catch::Contains("0 to 13"));
    CHECK_THAT(error_of("[movie]\nframe_interval = 0"), Catch::Contains("movie.frame_interval"));
    CHECK_THAT(error_of("[movie]\nspeed = 2"), Catch::Contains("movie.speed"));
}

TEST_CASE("command-line overrides replace scene values and name the flag", "[video]") {
    MovieSettings m = read("[movie]\ncrf = 25");
    MovieOverrides o;
    o.file = "x.mkv";
    o.codec = "ffv1";
    o.crf = -1;
    o.fps = 60;
    apply_overrides(m, o);
    CHECK(m.file == "x.mkv");
    CHECK(m.encoder.codec == "ffv1");
    CHECK(m.encoder.fps == 60);

    MovieSettings h264 = read("");
    MovieOverrides odd;
    odd.height = 1081;
    CHECK_THROWS_WITH(apply_overrides(h264, odd),
                      Catch::StartsWith("--size") && Catch::Contains("odd"));
    MovieOverrides lossy_crf;
    lossy_crf.crf = 20;
    CHECK_THROWS_WITH(apply_overrides(m, lossy_crf), Catch::StartsWith("--crf"));
    MovieOverrides wrong_container;
    wrong_container.codec = "ffv1";
    wrong_container.file = "x.mp4";
    CHECK_THROWS_WITH(apply_overrides(h264, wrong_container), Catch::StartsWith("--codec"));
}

TEST_CASE("a problem with a key the scene set names that key, not a flag never given", "[video]") {
    // The scene's crf was for its .mp4; the user asked only for a lossless .mkv.
    MovieSettings crf = read("[movie]\ncrf = 25");
    MovieOverrides lossless;
    lossless.file = "x.mkv";
    CHECK_THROWS_WITH(apply_overrides(crf, lossless),
                      Catch::StartsWith("test.toml: movie.crf: ffv1 is lossless") &&
                          Catch::Contains("--set movie.crf=") && !Catch::Contains("--crf"));
    MovieSettings ffv1 = read("[movie]\ncodec = \"ffv1\"\nfile = \"x.mkv\"");
    MovieOverrides mp4;
    mp4.file = "x.mp4";
    CHECK_THROWS_WITH(apply_overrides(ffv1, mp4),
                      Catch::StartsWith("test.toml: movie.codec: ffv1 cannot go into a .mp4"));
}
