// Reading movies back through libavformat and libavcodec: what checks and tests use
// to see what a movie really holds.
#pragma once

#include "granclock/image.hpp"

#include <functional>
#include <string>

namespace granclock {

struct MovieInfo {
    std::string codec;        // FFmpeg's codec name: "h264", "ffv1", "av1", "vp9"
    std::string container;    // FFmpeg's format name, e.g. "mov,mp4,m4a,3gp,3g2,mj2"
    std::string pixel_format; // e.g. "yuv420p"
    int width = 0;
    int height = 0;
    double fps = 0;      // the stream's frame rate
    long frames = 0;     // frames decoded
    double duration = 0; // seconds, from the container
};

// Decodes every frame of the first video stream, hands each one to `frame` as RGBA
// (may be empty), and reports what it found. RunError when the file cannot be read.
MovieInfo read_movie(const std::string& path,
                     const std::function<void(const Image&)>& frame = nullptr);

} // namespace granclock
