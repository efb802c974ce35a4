#include "granclock/errors.hpp"
#include "granclock/movie_pipeline.hpp"
#include "granclock/movie_reader.hpp"

#include "scratch_folder.hpp"
#include "synthetic.hpp"

#include <catch2/catch.hpp>

#include <atomic>
#include <set>
#include <thread>

using namespace granclock;

namespace {

EncoderSettings lossless(int w, int h) {
    EncoderSettings s;
    s.codec = "ffv1";
    s.width = w;
    s.height = h;
    s.fps = 25;
    s.threads = 1;
    return s;
}

// A renderer whose picture says which job it drew: the frame index in the red channel,
// the job's time in green.
FrameRendererFactory index_painter(int w, int h, std::atomic<int>* renderers = nullptr) {
    return [=] {
        if (renderers) ++*renderers;
        auto image = std::make_shared<Image>(w, h);
        return [image](const FrameJob& job) -> const Image& {
            for (std::size_t i = 0; i < image->rgba.size(); i += 4) {
                image->rgba[i] = std::uint8_t(job.index * 5);
                image->rgba[i + 1] = std::uint8_t(job.time);
                image->rgba[i + 2] = std::uint8_t(job.positions.size());
                image->rgba[i + 3] = 255;
            }
            // Uneven work, so that workers finish out of order.
            if (job.index % 3 == 0) std::this_thread::sleep_for(std::chrono::milliseconds(4));
            return *image;
        };
    };
}

} // namespace

TEST_CASE("the pipeline renders on several workers and encodes in frame order", "[video]") {
    const test::ScratchFolder scratch("video-pipeline");
    const std::filesystem::path& folder = scratch.path();
    const std::string path = (folder / "ordered.mkv").string();
    std::atomic<int> renderers{0};
    {
        MovieWriter writer(path, lossless(64, 48));
        MoviePipeline pipeline(writer, index_painter(64, 48, &renderers), {3, 4});
        for (int k = 0; k < 40; ++k) {
            FrameJob job;
            job.time = 2.0 * k;
            job.positions.assign(3 * 7, 0.f);
            pipeline.push(std::move(job));
        }
        pipeline.finish();
        CHECK(pipeline.frames_encoded() == 40);
    }
    CHECK(renderers == 3);
    std::vector<std::array<int, 3>> seen;
    const MovieInfo info = read_movie(path, [&](const Image& image) {
        seen.push_back({image.rgba[0], image.rgba[1], image.rgba[2]});
    });
    CHECK(info.frames == 40);
    REQUIRE(seen.size() == 40);
    for (int k = 0; k < 40; ++k) {
        CHECK(seen[k][0] == k * 5);
        CHECK(seen[k][1] == 2 * k);
        CHECK(seen[k][2] == 21);
    }
}

TEST_CASE("a renderer's error reaches the producer and the movie keeps what came before",
          "[video]") {
    const test::ScratchFolder scratch("video-pipeline-error");
    const std::filesystem::path& folder = scratch.path();
    const std::string path = (folder / "failed.mkv").string();
    auto failing = [] {
        auto image = std::make_shared<Image>(testing::moving_rectangles(64, 48, 0));
        return FrameRenderer([image](const FrameJob& job) -> const Image& {
            if (job.index == 6) throw RunError("renderer failed at frame 6");
            return *image;
        });
    };
    {
        MovieWriter writer(path, lossless(64, 48));
        MoviePipeline pipeline(writer, failing, {1, 2});
        auto run = [&] {
            for (int k = 0; k < 200; ++k)
                pipeline.push(FrameJob{});
            pipeline.finish();
        };
        CHECK_THROWS_WITH(run(), Catch::Contains("frame 6"));
    }
    CHECK(read_movie(path).frames == 6);
}

TEST_CASE("the queue is bounded: the producer waits for the encoder", "[video]") {
    const test::ScratchFolder scratch("video-pipeline-bound");
    const std::filesystem::path& folder = scratch.path();
    const std::string path = (folder / "bounded.mkv").string();
    std::atomic<long> rendered{0};
    long most_ahead = 0;
    {
        MovieWriter writer(path, lossless(64, 48));
        auto slow = [&rendered] {
            auto image = std::make_shared<Image>(testing::moving_rectangles(64, 48, 0));
            return FrameRenderer([image, &rendered](const FrameJob&) -> const Image& {
                std::this_thread::sleep_for(std::chrono::milliseconds(3));
                ++rendered;
                return *image;
            });
        };
        MoviePipeline pipeline(writer, slow, {1, 3});
        for (long k = 0; k < 30; ++k) {
            pipeline.push(FrameJob{});
            most_ahead = std::max(most_ahead, k + 1 - pipeline.frames_encoded());
        }
    } // the destructor drains and finishes
    CHECK(most_ahead <= 3);
    CHECK(rendered == 30);
    CHECK(read_movie(path).frames == 30);
}
