#include "granclock/atomic_file.hpp"
#include "granclock/errors.hpp"
#include "granclock/video.hpp"

#include "codecs.hpp"
#include "ffmpeg.hpp"

extern "C" {
#include <libavutil/pixdesc.h>
}

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <mutex>
#include <stdexcept>

namespace granclock {

struct EncoderFrame {
    ffmpeg::Frame frame;
};
void EncoderFrameDeleter::operator()(EncoderFrame* frame) const {
    delete frame;
}

namespace {

// What the stream stores: yuv420p for the lossy codecs (what browsers play), an RGB
// layout FFV1 keeps bit for bit otherwise.
AVPixelFormat stream_pixel_format(const std::string& codec) {
    return find_codec(codec)->subsampled ? AV_PIX_FMT_YUV420P : AV_PIX_FMT_BGR0;
}

// Searching the children too, so that generic options ("b", "level") and the encoder's
// own ones are set the same way.
void set_option(AVCodecContext* context, const std::string& name, const std::string& value) {
    ffmpeg::check(av_opt_set(context, name.c_str(), value.c_str(), AV_OPT_SEARCH_CHILDREN),
                  "encoder option " + name + "=" + value);
}

// The settings are checked already, so the codec is in the table.
void set_codec_options(AVCodecContext* context, const EncoderSettings& s) {
    const CodecInfo& codec = *find_codec(s.codec);
    for (const auto& [name, value] : codec.fixed_options)
        set_option(context, name, value);
    if (codec.crf_max > 0)
        set_option(context, "crf", std::to_string(s.crf >= 0 ? s.crf : codec.crf_default));
    if (!codec.preset_option.empty())
        set_option(context, codec.preset_option,
                   s.preset.empty() ? codec.preset_default : s.preset);
}

} // namespace

struct FrameConverter::Impl {
    int width, height;
    AVPixelFormat format;
    ffmpeg::Scaler scaler;
};

FrameConverter::FrameConverter(const MovieWriter& writer) {
    const auto& s = writer.settings();
    const AVPixelFormat format = stream_pixel_format(s.codec);
    impl_ = std::make_unique<Impl>(
        Impl{s.width, s.height, format, ffmpeg::make_scaler(s.width, s.height, format, false)});
}
FrameConverter::FrameConverter(FrameConverter&&) noexcept = default;
FrameConverter& FrameConverter::operator=(FrameConverter&&) noexcept = default;
FrameConverter::~FrameConverter() = default;

EncoderFramePtr FrameConverter::convert(const Image& image) {
    if (image.width != impl_->width || image.height != impl_->height)
        throw std::invalid_argument(
            "movie frame is " + std::to_string(image.width) + "x" + std::to_string(image.height) +
            ", the movie " + std::to_string(impl_->width) + "x" + std::to_string(impl_->height));
    auto frame = ffmpeg::allocate_frame(impl_->width, impl_->height, impl_->format);
    const std::uint8_t* source[] = {image.rgba.data()};
    const int source_stride[] = {image.width * 4};
    sws_scale(impl_->scaler.get(), source, source_stride, 0, image.height, frame->data,
              frame->linesize);
    return EncoderFramePtr(new EncoderFrame{std::move(frame)});
}

struct MovieWriter::Impl {
    std::string path, partial;
    EncoderSettings settings;
    ffmpeg::OutputFormat format;
    ffmpeg::CodecContext codec;
    AVStream* stream = nullptr;
    ffmpeg::Packet packet = ffmpeg::allocate_packet();
    std::unique_ptr<FrameConverter> converter; // for write(const Image&), made on first use
    long frames = 0;
    bool finished = false;

    void open();
    void open_encoder(const AVOutputFormat* container);
    void send(AVFrame* frame); // nullptr: flush
    void finish();
    void abandon() noexcept;
};

void MovieWriter::Impl::open_encoder(const AVOutputFormat* container) {
    const AVCodec* encoder = avcodec_find_encoder_by_name(settings.codec.c_str());
    codec.reset(avcodec_alloc_context3(encoder));
    if (!codec) throw RunError(path + ": cannot allocate the " + settings.codec + " encoder");
    const AVRational rate = av_d2q(settings.fps, 1 << 20);
    codec->width = settings.width;
    codec->height = settings.height;
    codec->pix_fmt = stream_pixel_format(settings.codec);
    codec->time_base = av_inv_q(rate);
    codec->framerate = rate;
    codec->sample_aspect_ratio = {1, 1};
    codec->thread_count = settings.threads;
    // A key frame every two seconds, so that players can seek.
    codec->gop_size = std::max(1, static_cast<int>(std::lround(2 * settings.fps)));
    if (codec->pix_fmt == AV_PIX_FMT_YUV420P) {
        codec->color_range = AVCOL_RANGE_MPEG;
        codec->color_primaries = AVCOL_PRI_BT709;
        codec->color_trc = AVCOL_TRC_BT709;
        codec->colorspace = AVCOL_SPC_BT709;
    }
    if ((container->flags & AVFMT_GLOBALHEADER) != 0) codec->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
    set_codec_options(codec.get(), settings);
    ffmpeg::check(avcodec_open2(codec.get(), encoder, nullptr),
                  path + ": cannot open the " + settings.codec + " encoder");
}

void MovieWriter::Impl::open() {
    // FFmpeg's own chatter (encoder statistics) stays out of granclock's output.
    static std::once_flag quiet;
    std::call_once(quiet, [] { av_log_set_level(AV_LOG_ERROR); });
    if (auto problem = check_encoder_settings(settings, path))
        throw InputError(path + ": " + problem->field + ": " + problem->message);
    make_parent_folders(path);
    partial = partial_path(path);
    // The container follows the final name: the partial one's extension says nothing.
    const AVOutputFormat* container = av_guess_format(nullptr, path.c_str(), nullptr);
    AVFormatContext* raw = nullptr;
    ffmpeg::check(avformat_alloc_output_context2(&raw, container, nullptr, partial.c_str()),
                  path + ": cannot set up the container");
    format.reset(raw);
    open_encoder(container);
    stream = avformat_new_stream(format.get(), nullptr);
    if (stream == nullptr) throw RunError(path + ": cannot add a video stream");
    ffmpeg::check(avcodec_parameters_from_context(stream->codecpar, codec.get()),
                  path + ": cannot describe the video stream");
    stream->time_base = codec->time_base;
    stream->avg_frame_rate = codec->framerate;
    ffmpeg::check(avio_open(&format->pb, partial.c_str(), AVIO_FLAG_WRITE),
                  partial + ": cannot open for writing");
    // MP4: the index goes to the front when finished, so that browsers start at once.
    AVDictionary* options = nullptr;
    if (std::filesystem::path(path).extension() == ".mp4")
        av_dict_set(&options, "movflags", "+faststart", 0);
    const int status = avformat_write_header(format.get(), &options);
    av_dict_free(&options);
    ffmpeg::check(status, path + ": cannot write the header");
}

void MovieWriter::Impl::send(AVFrame* frame) {
    ffmpeg::check(avcodec_send_frame(codec.get(), frame), path + ": encoding failed");
    for (;;) {
        const int status = avcodec_receive_packet(codec.get(), packet.get());
        if (status == AVERROR(EAGAIN) || status == AVERROR_EOF) return;
        ffmpeg::check(status, path + ": encoding failed");
        av_packet_rescale_ts(packet.get(), codec->time_base, stream->time_base);
        packet->stream_index = stream->index;
        ffmpeg::check(av_interleaved_write_frame(format.get(), packet.get()),
                      path + ": cannot write to the file");
    }
}

void MovieWriter::Impl::finish() {
    if (finished) return;
    finished = true; // even if what follows throws: a second try would only fail again
    send(nullptr);
    ffmpeg::check(av_write_trailer(format.get()), path + ": cannot finish the file");
    ffmpeg::check(avio_closep(&format->pb), path + ": cannot close the file");
    commit_file(partial, path);
}

void MovieWriter::Impl::abandon() noexcept {
    if (!format || format->pb == nullptr) return;
    avio_closep(&format->pb);
    discard_file(partial);
}

MovieWriter::MovieWriter(const std::string& path, const EncoderSettings& settings)
    : impl_(std::make_unique<Impl>()) {
    impl_->path = path;
    impl_->settings = settings;
    try {
        impl_->open();
    } catch (...) {
        impl_->abandon();
        throw;
    }
}
MovieWriter::MovieWriter(MovieWriter&&) noexcept = default;
MovieWriter& MovieWriter::operator=(MovieWriter&&) noexcept = default;

MovieWriter::~MovieWriter() {
    if (!impl_) return;
    try {
        impl_->finish();
    } catch (const std::exception& e) {
        std::fprintf(stderr, "granclock: %s\n", e.what());
        impl_->abandon();
    }
}

void MovieWriter::write(const Image& frame) {
    if (!impl_->converter) impl_->converter = std::make_unique<FrameConverter>(*this);
    write(impl_->converter->convert(frame));
}

void MovieWriter::write(EncoderFramePtr frame) {
    if (impl_->finished) throw std::logic_error(impl_->path + ": write after finish");
    AVFrame* picture = frame->frame.get();
    if (picture->width != impl_->settings.width || picture->height != impl_->settings.height ||
        picture->format != impl_->codec->pix_fmt)
        throw std::invalid_argument(impl_->path + ": frame from another movie's converter");
    picture->pts = impl_->frames++;
    impl_->send(picture);
}

void MovieWriter::finish() {
    impl_->finish();
}
long MovieWriter::frames_written() const {
    return impl_->frames;
}
const std::string& MovieWriter::path() const {
    return impl_->path;
}
const EncoderSettings& MovieWriter::settings() const {
    return impl_->settings;
}
std::string MovieWriter::pixel_format() const {
    return av_get_pix_fmt_name(impl_->codec->pix_fmt);
}

} // namespace granclock
