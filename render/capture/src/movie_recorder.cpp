#include "granclock/movie_recorder.hpp"

#include "granclock/drives.hpp"

#include "granclock/populations.hpp"

namespace granclock {
namespace {

// One per worker thread: its own GL context, composer and image buffers.
FrameRendererFactory worker_factory(const MovieSettings& settings, render::RenderOptions view,
                                    const Scene& scene, const std::vector<std::uint8_t>& species) {
    LayoutOptions layout{settings.encoder.width, settings.encoder.height, 0.42,
                         settings.orbit_panel,   settings.plot_window,    scene.outputs.duration};
    const MovieLayout placement = movie_layout(layout);
    view.width = static_cast<int>(placement.view.width);
    view.height = static_cast<int>(placement.view.height);
    const System system = scene.system;
    return [=, &species]() -> FrameRenderer {
        auto renderer = std::make_shared<render::Renderer>();
        auto composer = std::make_shared<MovieFrameComposer>(layout);
        auto picture = std::make_shared<Image>();
        return [=, &species](const FrameJob& job) -> const Image& {
            renderer->draw(
                render::frame_of(system, job.positions, species, job.floor_height, job.speeds),
                view, *picture);
            return composer->compose(*picture, job.series, job.time, job.caption);
        };
    };
}

} // namespace

MovieRecorder::MovieRecorder(const MovieSettings& settings, const render::RenderOptions& view,
                             const Scene& scene, const std::vector<std::uint8_t>& species)
    : settings_(settings) {
    const System& s = scene.system;
    caption_.drive = describe_drive(s.drive, "%.2f", TextStyle::Markup);
    caption_.particles = s.particle_count();
    caption_.psi = s.species[kLarge].count > 0
                       ? static_cast<double>(s.species[kSmall].count) / s.species[kLarge].count
                       : 0;
    writer_ = std::make_unique<MovieWriter>(settings.file, settings.encoder);
    pipeline_ =
        std::make_unique<MoviePipeline>(*writer_, worker_factory(settings, view, scene, species));
}

MovieRecorder::~MovieRecorder() = default;

void MovieRecorder::on_counts(const Counts& c) {
    series_.append_counts(c.time, c.left, c.right);
    counts_.push_back(c);
}

void MovieRecorder::add(double time, std::vector<float> positions, std::vector<float> speeds,
                        double floor_height) {
    FrameJob job;
    job.time = time;
    job.positions = std::move(positions);
    job.speeds = std::move(speeds);
    job.floor_height = floor_height;
    job.series = series_;
    job.caption = caption_;
    job.caption.time = time;
    // The state so far, as `granclock analyze` would name it (docs/states.md).
    job.caption.state = state_label(summarize_populations(counts_));
    pipeline_->push(std::move(job));
}

std::string MovieRecorder::finish() {
    pipeline_->finish();
    return settings_.file;
}

} // namespace granclock
