#include "granclock/movie_pipeline.hpp"

#include <algorithm>
#include <condition_variable>
#include <deque>
#include <exception>
#include <map>
#include <mutex>
#include <thread>

namespace granclock {

struct MoviePipeline::Impl {
    MovieWriter& writer;
    FrameRendererFactory factory;
    long capacity;

    std::mutex mutex;
    std::condition_variable changed;           // any change of the fields below
    std::deque<FrameJob> jobs;                 // pushed, not yet taken by a worker
    std::map<long, EncoderFramePtr> converted; // rendered, waiting for their turn
    long pushed = 0;
    long encoded = 0;
    bool closing = false; // no more pushes
    std::exception_ptr error;

    std::vector<std::thread> workers;
    std::thread encoder;
    bool finished = false;

    Impl(MovieWriter& w, FrameRendererFactory f, long cap)
        : writer(w), factory(std::move(f)), capacity(cap) {}

    void fail(std::exception_ptr e) {
        std::lock_guard lock(mutex);
        if (!error) error = e;
        changed.notify_all();
    }
    void rethrow_error() {
        if (error) std::rethrow_exception(error);
    }
    void work();
    void encode();
};

// Renders and converts jobs in any order; the encoder puts them back in order.
void MoviePipeline::Impl::work() {
    try {
        FrameRenderer render = factory();
        FrameConverter converter(writer);
        for (;;) {
            FrameJob job;
            {
                std::unique_lock lock(mutex);
                changed.wait(lock, [&] { return error || !jobs.empty() || closing; });
                if (error || jobs.empty()) return;
                job = std::move(jobs.front());
                jobs.pop_front();
            }
            EncoderFramePtr frame = converter.convert(render(job));
            std::lock_guard lock(mutex);
            converted.emplace(job.index, std::move(frame));
            changed.notify_all();
        }
    } catch (...) {
        fail(std::current_exception());
    }
}

void MoviePipeline::Impl::encode() {
    try {
        for (;;) {
            EncoderFramePtr frame;
            {
                std::unique_lock lock(mutex);
                changed.wait(lock, [&] {
                    return error || converted.count(encoded) != 0 || (closing && encoded == pushed);
                });
                // After a worker's error the frames before it are still written.
                if (converted.count(encoded) == 0) return;
                auto next = converted.find(encoded);
                frame = std::move(next->second);
                converted.erase(next);
            }
            writer.write(std::move(frame));
            std::lock_guard lock(mutex);
            ++encoded;
            changed.notify_all();
        }
    } catch (...) {
        fail(std::current_exception());
    }
}

MoviePipeline::MoviePipeline(MovieWriter& writer, FrameRendererFactory factory,
                             PipelineOptions options) {
    const int workers = options.workers > 0
                            ? options.workers
                            : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
    const long capacity = options.queue_capacity > 0 ? options.queue_capacity : 2L * workers + 2;
    impl_ = std::make_unique<Impl>(writer, std::move(factory), capacity);
    for (int i = 0; i < workers; ++i)
        impl_->workers.emplace_back([this] { impl_->work(); });
    impl_->encoder = std::thread([this] { impl_->encode(); });
}

MoviePipeline::~MoviePipeline() {
    try {
        finish();
    } catch (...) {
        // The writer's owner finishes the file; an error was already reported by push().
    }
}

void MoviePipeline::push(FrameJob job) {
    std::unique_lock lock(impl_->mutex);
    impl_->changed.wait(
        lock, [&] { return impl_->error || impl_->pushed - impl_->encoded < impl_->capacity; });
    impl_->rethrow_error();
    job.index = impl_->pushed++;
    impl_->jobs.push_back(std::move(job));
    impl_->changed.notify_all();
}

void MoviePipeline::finish() {
    if (impl_->finished) return;
    impl_->finished = true;
    {
        std::lock_guard lock(impl_->mutex);
        impl_->closing = true;
        impl_->changed.notify_all();
    }
    for (auto& worker : impl_->workers)
        worker.join();
    impl_->encoder.join();
    impl_->rethrow_error();
    impl_->writer.finish();
}

long MoviePipeline::frames_encoded() const {
    std::lock_guard lock(impl_->mutex);
    return impl_->encoded;
}

} // namespace granclock
