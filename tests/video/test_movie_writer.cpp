#include "granclock/errors.hpp"
#include "granclock/movie_pipeline.hpp"
#include "granclock/movie_reader.hpp"
#include "granclock/video.hpp"

#include "scratch_folder.hpp"
#include "synthetic.hpp"

#include <catch2/catch.hpp>

#include <chrono>
#include <csignal>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>
#include <vector>

using namespace granclock;

namespace {

EncoderSettings small(const std::string& codec, int width = 320, int height = 240,
                      double fps = 24) {
    EncoderSettings s;
    s.codec = codec;
    s.width = width;
    s.height = height;
    s.fps = fps;
    s.threads = 1;
    return s;
}

std::vector<Image> write_movie(const std::string& path, const EncoderSettings& s, int frames) {
    std::vector<Image> written;
    MovieWriter writer(path, s);
    for (int k = 0; k < frames; ++k) {
        written.push_back(testing::moving_rectangles(s.width, s.height, k));
        writer.write(written.back());
    }
    writer.finish();
    CHECK(writer.frames_written() == frames);
    return written;
}

std::vector<Image> decode(const std::string& path, MovieInfo* info = nullptr) {
    std::vector<Image> frames;
    const MovieInfo found = read_movie(path, [&](const Image& image) { frames.push_back(image); });
    if (info) *info = found;
    return frames;
}

} // namespace

TEST_CASE("an H.264 movie reads back with the codec, size, frame count and duration asked",
          "[video]") {
    const test::ScratchFolder scratch("video-h264");
    const std::filesystem::path& folder = scratch.path();
    const std::string path = (folder / "short.mp4").string();
    write_movie(path, small("libx264"), 48);
    CHECK_FALSE(std::filesystem::exists(path + ".partial"));
    const MovieInfo info = read_movie(path);
    CHECK(info.codec == "h264");
    CHECK(info.container.find("mp4") != std::string::npos);
    CHECK(info.pixel_format == "yuv420p");
    CHECK(info.width == 320);
    CHECK(info.height == 240);
    CHECK(info.frames == 48);
    CHECK(info.fps == Approx(24));
    CHECK(info.duration == Approx(2.0).margin(0.05));
}

TEST_CASE("a frame decoded from the H.264 movie matches the rendered one (PSNR)", "[video]") {
    const test::ScratchFolder scratch("video-psnr");
    const std::filesystem::path& folder = scratch.path();
    const std::string path = (folder / "quality.mp4").string();
    EncoderSettings s = small("libx264");
    s.crf = 18;
    const auto written = write_movie(path, s, 20);
    const auto decoded = decode(path);
    REQUIRE(decoded.size() == written.size());
    for (std::size_t k : {0u, 7u, 19u}) {
        const double quality = testing::psnr(written[k], decoded[k]);
        INFO("frame " << k << ": PSNR " << quality << " dB");
        // Saturated edges lose colour to 4:2:0 subsampling: ~31 dB even at crf 0.
        CHECK(quality > 29);
        // A neighbouring frame (the rectangles moved) is measurably further off.
        CHECK(testing::psnr(written[k == 0 ? 1 : k - 1], decoded[k]) < quality - 3);
    }
}

TEST_CASE("a flat colour survives H.264 with its hue (matching BT.709 matrices)", "[video]") {
    const test::ScratchFolder scratch("video-flat");
    const std::filesystem::path& folder = scratch.path();
    const std::string path = (folder / "flat.mp4").string();
    Image flat(320, 240);
    for (std::size_t i = 0; i < flat.rgba.size(); i += 4) {
        flat.rgba[i] = 200;
        flat.rgba[i + 1] = 60;
        flat.rgba[i + 2] = 30;
        flat.rgba[i + 3] = 255;
    }
    {
        MovieWriter writer(path, small("libx264"));
        for (int k = 0; k < 5; ++k)
            writer.write(flat);
    }
    long frames = 0;
    read_movie(path, [&](const Image& decoded) {
        ++frames;
        CHECK(testing::psnr(flat, decoded) > 40);
    });
    CHECK(frames == 5);
}

TEST_CASE("a lossless FFV1 movie decodes back to the very frames written", "[video]") {
    const test::ScratchFolder scratch("video-ffv1");
    const std::filesystem::path& folder = scratch.path();
    const std::string path = (folder / "exact.mkv").string();
    const auto written = write_movie(path, small("ffv1", 161, 97), 6); // odd sizes: RGB
    MovieInfo info;
    const auto decoded = decode(path, &info);
    CHECK(info.codec == "ffv1");
    CHECK(info.pixel_format == "bgr0");
    REQUIRE(decoded.size() == written.size());
    for (std::size_t k = 0; k < written.size(); ++k)
        CHECK(decoded[k].rgba == written[k].rgba);
}

TEST_CASE("VP9 and AV1 go into WebM", "[video]") {
    const test::ScratchFolder scratch("video-webm");
    const std::filesystem::path& folder = scratch.path();
    for (const auto& [codec, name] : {std::pair{"libvpx-vp9", "vp9"}, {"libsvtav1", "av1"}}) {
        const std::string path = (folder / (std::string(name) + ".webm")).string();
        write_movie(path, small(codec, 128, 96, 10), 5);
        const MovieInfo info = read_movie(path);
        CHECK(info.codec == name);
        CHECK(info.container.find("webm") != std::string::npos);
        CHECK(info.frames == 5);
        CHECK(info.width == 128);
    }
}

TEST_CASE("a writer left without finish() still leaves a playable movie", "[video]") {
    const test::ScratchFolder scratch("video-unwound");
    const std::filesystem::path& folder = scratch.path();
    const std::string path = (folder / "cut.mp4").string();
    try {
        MovieWriter writer(path, small("libx264"));
        for (int k = 0; k < 13; ++k)
            writer.write(testing::moving_rectangles(320, 240, k));
        throw RunError("the simulation failed");
    } catch (const RunError&) {
    }
    CHECK(read_movie(path).frames == 13);
}

TEST_CASE("an encode interrupted by SIGINT leaves a playable file", "[video]") {
    const test::ScratchFolder scratch("video-sigint");
    const std::filesystem::path& folder = scratch.path();
    const std::string path = (folder / "interrupted.mp4").string();
    const pid_t child = fork();
    REQUIRE(child >= 0);
    if (child == 0) {
        // What a run does: poll interrupted() between frames, finish on the way out.
        InterruptGuard guard;
        MovieWriter writer(path, small("libx264"));
        for (int k = 0; k < 100000 && !interrupted(); ++k)
            writer.write(testing::moving_rectangles(320, 240, k));
        writer.finish();
        _exit(writer.frames_written() > 0 ? 0 : 3);
    }
    // Wait until the child is encoding, then press Ctrl-C.
    for (int i = 0; i < 400 && !std::filesystem::exists(path + ".partial"); ++i)
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    kill(child, SIGINT);
    int status = 0;
    REQUIRE(waitpid(child, &status, 0) == child);
    REQUIRE(WIFEXITED(status));
    CHECK(WEXITSTATUS(status) == 0);
    CHECK_FALSE(std::filesystem::exists(path + ".partial"));
    const MovieInfo info = read_movie(path);
    CHECK(info.codec == "h264");
    CHECK(info.frames > 0);
}

TEST_CASE("bad encoder settings are clear errors and leave no file", "[video]") {
    const test::ScratchFolder scratch("video-bad");
    const std::filesystem::path& folder = scratch.path();
    auto refused = [&](const std::string& name, const EncoderSettings& s, const std::string& says) {
        const std::string path = (folder / name).string();
        INFO(name);
        try {
            MovieWriter writer(path, s);
            FAIL("accepted");
        } catch (const InputError& e) {
            CHECK_THAT(e.what(), Catch::Contains(says));
            CHECK_THAT(e.what(), Catch::Contains(path));
        }
        CHECK_FALSE(std::filesystem::exists(path));
        CHECK_FALSE(std::filesystem::exists(path + ".partial"));
    };
    refused("a.mp4", small("h265"), "unknown codec 'h265'");
    refused("b.mp4", small("libx264", 321, 240), "odd");
    refused("c.mp4", small("libx264", 320, 241), "odd");
    refused("d.mp4", small("libx264", 320, 240, 0), "frame rate");
    refused("e.mp4", small("libx264", 320, 240, -5), "frame rate");
    refused("f.mp4", small("ffv1"), "cannot go into a .mp4");
    refused("g.webm", small("libx264"), "cannot go into a .webm");
    refused("h.avi", small("libx264"), ".mp4, .webm or .mkv");
    EncoderSettings bad_preset = small("libx264");
    bad_preset.preset = "warp";
    refused("i.mp4", bad_preset, "not a libx264 preset");
    EncoderSettings bad_crf = small("libx264");
    bad_crf.crf = 60;
    refused("j.mp4", bad_crf, "crf 60");
}

TEST_CASE("Ctrl-C while an InterruptGuard lives only sets the flag", "[video]") {
    {
        InterruptGuard guard;
        CHECK_FALSE(interrupted());
        std::raise(SIGINT);
        CHECK(interrupted());
    }
    InterruptGuard again; // a new guard starts with the flag cleared
    CHECK_FALSE(interrupted());
}
