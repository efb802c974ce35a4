// Owning handles for FFmpeg's C objects, and its errors as exceptions. Internal.
#pragma once

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/imgutils.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

#include <memory>
#include <string>

namespace granclock::ffmpeg {

struct OutputFormatDeleter {
    void operator()(AVFormatContext* context) const {
        if (context->pb != nullptr && (context->oformat->flags & AVFMT_NOFILE) == 0)
            avio_closep(&context->pb);
        avformat_free_context(context);
    }
};
struct InputFormatDeleter {
    void operator()(AVFormatContext* context) const { avformat_close_input(&context); }
};
struct CodecContextDeleter {
    void operator()(AVCodecContext* context) const { avcodec_free_context(&context); }
};
struct FrameDeleter {
    void operator()(AVFrame* frame) const { av_frame_free(&frame); }
};
struct PacketDeleter {
    void operator()(AVPacket* packet) const { av_packet_free(&packet); }
};
struct ScalerDeleter {
    void operator()(SwsContext* context) const { sws_freeContext(context); }
};

using OutputFormat = std::unique_ptr<AVFormatContext, OutputFormatDeleter>;
using InputFormat = std::unique_ptr<AVFormatContext, InputFormatDeleter>;
using CodecContext = std::unique_ptr<AVCodecContext, CodecContextDeleter>;
using Frame = std::unique_ptr<AVFrame, FrameDeleter>;
using Packet = std::unique_ptr<AVPacket, PacketDeleter>;
using Scaler = std::unique_ptr<SwsContext, ScalerDeleter>;

std::string error_text(int code);
// Throws RunError("<what>: <FFmpeg's message>") when code < 0; returns code otherwise.
int check(int code, const std::string& what);

Frame allocate_frame(int width, int height, AVPixelFormat format);
Packet allocate_packet();

// An RGBA -> `format` converter (or the reverse when to_rgba), BT.709 limited range
// for YUV, exact shuffles for RGB formats.
Scaler make_scaler(int width, int height, AVPixelFormat format, bool to_rgba);

} // namespace granclock::ffmpeg
