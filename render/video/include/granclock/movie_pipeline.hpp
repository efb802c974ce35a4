// Simulation, rendering and encoding at once: the simulation thread pushes frame jobs
// into a bounded queue, worker threads turn them into images (render + compose), and
// one encoder thread writes the images in frame order.
#pragma once

#include "granclock/interrupt.hpp"
#include "granclock/movie_frame.hpp"
#include "granclock/video.hpp"

#include <functional>
#include <memory>
#include <vector>

namespace granclock {

// What the simulation hands over for one frame.
struct FrameJob {
    long index = 0; // set by push(): 0, 1, 2, ...
    double time = 0;
    std::vector<float> positions; // x y z per sphere, as Simulator::positions gives them
    std::vector<float> speeds;    // per sphere; only when colouring by speed
    double floor_height = 0;
    CountSeries series; // the counts up to `time`
    Caption caption;
};

// Turns a job into the movie frame. Each worker thread gets its own from the factory,
// so that OpenGL contexts and composers are never shared between threads.
using FrameRenderer = std::function<const Image&(const FrameJob&)>;
using FrameRendererFactory = std::function<FrameRenderer()>;

struct PipelineOptions {
    int workers = 0;        // render threads; 0: one per core
    int queue_capacity = 0; // frames pushed but not yet encoded; 0: 2 per worker + 2
};

class MoviePipeline {
  public:
    MoviePipeline(MovieWriter& writer, FrameRendererFactory factory, PipelineOptions options = {});
    MoviePipeline(const MoviePipeline&) = delete;
    MoviePipeline& operator=(const MoviePipeline&) = delete;
    ~MoviePipeline(); // finish() without throwing

    // Blocks while the queue is full. Rethrows the first error of a worker or the encoder.
    void push(FrameJob job);
    // Waits for every pushed frame to be encoded, stops the threads, finishes the
    // writer; rethrows the first error of a worker or the encoder.
    void finish();
    long frames_encoded() const;

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

} // namespace granclock
