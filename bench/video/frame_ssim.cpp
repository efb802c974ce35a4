#include "frame_ssim.hpp"

extern "C" {
#include <libavfilter/avfilter.h>
#include <libavfilter/buffersink.h>
#include <libavfilter/buffersrc.h>
#include <libavutil/dict.h>
#include <libavutil/frame.h>
#include <libavutil/pixfmt.h>
}

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>

namespace granclock::bench {
namespace {

void check(int status, const std::string& what) {
    if (status >= 0) return;
    char text[AV_ERROR_MAX_STRING_SIZE] = {};
    av_strerror(status, text, sizeof text);
    throw std::runtime_error("ssim: " + what + ": " + text);
}

// An open end of the graph description, named `label`, at pad 0 of `filter`.
AVFilterInOut* open_end(const char* label, AVFilterContext* filter, AVFilterInOut* next) {
    AVFilterInOut* end = avfilter_inout_alloc();
    end->name = av_strdup(label);
    end->filter_ctx = filter;
    end->pad_idx = 0;
    end->next = next;
    return end;
}

} // namespace

struct SsimMeter::Impl {
    AVFilterGraph* graph = avfilter_graph_alloc();
    AVFilterContext* sources[2] = {};
    AVFilterContext* sink = nullptr;
    AVFrame* frame = av_frame_alloc();
    int width = 0, height = 0;
    std::int64_t next_pts = 0;
    std::vector<double> values;

    void push(int input, const Image& image);
    void drain(); // collects what the graph has ready
    ~Impl() {
        av_frame_free(&frame);
        avfilter_graph_free(&graph);
    }
};

SsimMeter::SsimMeter(int width, int height) : impl_(std::make_unique<Impl>()) {
    Impl& m = *impl_;
    m.width = width;
    m.height = height;
    char args[160];
    std::snprintf(args, sizeof args, "video_size=%dx%d:pix_fmt=%d:time_base=1/30:pixel_aspect=1/1",
                  width, height, int(AV_PIX_FMT_RGBA));
    const char* names[2] = {"in0", "in1"};
    for (int k = 0; k < 2; ++k)
        check(avfilter_graph_create_filter(&m.sources[k], avfilter_get_by_name("buffer"), names[k],
                                           args, nullptr, m.graph),
              "buffer source");
    check(avfilter_graph_create_filter(&m.sink, avfilter_get_by_name("buffersink"), "out", nullptr,
                                       nullptr, m.graph),
          "buffer sink");
    AVFilterInOut* outputs = open_end("in0", m.sources[0], open_end("in1", m.sources[1], nullptr));
    AVFilterInOut* inputs = open_end("out", m.sink, nullptr);
    const int parsed =
        avfilter_graph_parse_ptr(m.graph, "[in0]format=gbrp[a];[in1]format=gbrp[b];[a][b]ssim[out]",
                                 &inputs, &outputs, nullptr);
    avfilter_inout_free(&inputs);
    avfilter_inout_free(&outputs);
    check(parsed, "filter graph");
    check(avfilter_graph_config(m.graph, nullptr), "filter graph configuration");
}

SsimMeter::~SsimMeter() = default;

void SsimMeter::Impl::push(int input, const Image& image) {
    if (image.width != width || image.height != height)
        throw std::invalid_argument("ssim: pictures of another size");
    av_frame_unref(frame);
    frame->format = AV_PIX_FMT_RGBA;
    frame->width = width;
    frame->height = height;
    check(av_frame_get_buffer(frame, 0), "frame");
    for (int y = 0; y < height; ++y)
        std::memcpy(frame->data[0] + std::ptrdiff_t(y) * frame->linesize[0], image.pixel(0, y),
                    std::size_t(width) * 4);
    frame->pts = next_pts;
    check(av_buffersrc_add_frame(sources[input], frame), "adding a frame");
}

void SsimMeter::Impl::drain() {
    for (;;) {
        const int status = av_buffersink_get_frame(sink, frame);
        if (status == AVERROR(EAGAIN) || status == AVERROR_EOF) return;
        check(status, "filtering");
        const AVDictionaryEntry* all = av_dict_get(frame->metadata, "lavfi.ssim.All", nullptr, 0);
        if (!all) throw std::runtime_error("ssim: the filter gave no lavfi.ssim.All");
        values.push_back(std::strtod(all->value, nullptr));
        av_frame_unref(frame);
    }
}

void SsimMeter::add(const Image& a, const Image& b) {
    Impl& m = *impl_;
    m.push(0, a);
    m.push(1, b);
    ++m.next_pts;
    m.drain();
}

std::vector<double> SsimMeter::finish() {
    Impl& m = *impl_;
    for (AVFilterContext* source : m.sources)
        check(av_buffersrc_add_frame(source, nullptr), "closing the input");
    m.drain();
    return m.values;
}

} // namespace granclock::bench
