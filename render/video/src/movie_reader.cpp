#include "granclock/movie_reader.hpp"

#include "granclock/errors.hpp"

#include "ffmpeg.hpp"

extern "C" {
#include <libavutil/pixdesc.h>
}

namespace granclock {
namespace {

struct Decoder {
    ffmpeg::InputFormat format;
    ffmpeg::CodecContext codec;
    int stream = -1;
};

Decoder open_decoder(const std::string& path) {
    Decoder d;
    AVFormatContext* raw = nullptr;
    ffmpeg::check(avformat_open_input(&raw, path.c_str(), nullptr, nullptr), path);
    d.format.reset(raw);
    ffmpeg::check(avformat_find_stream_info(raw, nullptr), path + ": no stream information");
    const AVCodec* decoder = nullptr;
    d.stream = ffmpeg::check(av_find_best_stream(raw, AVMEDIA_TYPE_VIDEO, -1, -1, &decoder, 0),
                             path + ": no video stream");
    d.codec.reset(avcodec_alloc_context3(decoder));
    if (!d.codec) throw RunError(path + ": cannot allocate a decoder");
    ffmpeg::check(avcodec_parameters_to_context(d.codec.get(), raw->streams[d.stream]->codecpar),
                  path + ": bad stream parameters");
    ffmpeg::check(avcodec_open2(d.codec.get(), decoder, nullptr), path + ": cannot open decoder");
    return d;
}

} // namespace

MovieInfo read_movie(const std::string& path, const std::function<void(const Image&)>& on_frame) {
    Decoder d = open_decoder(path);
    const AVStream* stream = d.format->streams[d.stream];
    MovieInfo info;
    info.codec = avcodec_get_name(stream->codecpar->codec_id);
    info.container = d.format->iformat->name;
    info.width = stream->codecpar->width;
    info.height = stream->codecpar->height;
    info.fps = av_q2d(stream->avg_frame_rate);
    if (d.format->duration > 0) info.duration = double(d.format->duration) / AV_TIME_BASE;
    const char* pixel_name = av_get_pix_fmt_name(AVPixelFormat(stream->codecpar->format));
    info.pixel_format = pixel_name ? pixel_name : "unknown";

    ffmpeg::Packet packet = ffmpeg::allocate_packet();
    ffmpeg::Frame frame(av_frame_alloc());
    ffmpeg::Scaler to_rgba;
    Image image(info.width, info.height);
    auto receive = [&] {
        for (;;) {
            const int status = avcodec_receive_frame(d.codec.get(), frame.get());
            if (status == AVERROR(EAGAIN) || status == AVERROR_EOF) return;
            ffmpeg::check(status, path + ": decoding failed");
            ++info.frames;
            if (on_frame) {
                if (!to_rgba)
                    to_rgba = ffmpeg::make_scaler(info.width, info.height,
                                                  AVPixelFormat(frame->format), true);
                std::uint8_t* target[] = {image.rgba.data()};
                const int target_stride[] = {info.width * 4};
                sws_scale(to_rgba.get(), frame->data, frame->linesize, 0, info.height, target,
                          target_stride);
                on_frame(image);
            }
            av_frame_unref(frame.get());
        }
    };
    for (;;) {
        const int status = av_read_frame(d.format.get(), packet.get());
        if (status == AVERROR_EOF) break;
        ffmpeg::check(status, path + ": cannot read");
        if (packet->stream_index == d.stream)
            ffmpeg::check(avcodec_send_packet(d.codec.get(), packet.get()), path + ": bad packet");
        av_packet_unref(packet.get());
        receive();
    }
    ffmpeg::check(avcodec_send_packet(d.codec.get(), nullptr), path + ": cannot flush decoder");
    receive();
    return info;
}

} // namespace granclock
