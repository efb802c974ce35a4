#include "ffmpeg.hpp"

#include "granclock/errors.hpp"

extern "C" {
#include <libavutil/pixdesc.h>
}

namespace granclock::ffmpeg {

std::string error_text(int code) {
    char buffer[AV_ERROR_MAX_STRING_SIZE] = {};
    av_strerror(code, buffer, sizeof buffer);
    return buffer;
}

int check(int code, const std::string& what) {
    if (code < 0) throw RunError(what + ": " + error_text(code));
    return code;
}

Frame allocate_frame(int width, int height, AVPixelFormat format) {
    Frame frame(av_frame_alloc());
    if (!frame) throw RunError("cannot allocate a video frame");
    frame->width = width;
    frame->height = height;
    frame->format = format;
    check(av_frame_get_buffer(frame.get(), 0), "cannot allocate a video frame");
    return frame;
}

Packet allocate_packet() {
    Packet packet(av_packet_alloc());
    if (!packet) throw RunError("cannot allocate a video packet");
    return packet;
}

Scaler make_scaler(int width, int height, AVPixelFormat format, bool to_rgba) {
    const AVPixelFormat from = to_rgba ? format : AV_PIX_FMT_RGBA;
    const AVPixelFormat to = to_rgba ? AV_PIX_FMT_RGBA : format;
    Scaler scaler(sws_getContext(width, height, from, width, height, to, SWS_BILINEAR, nullptr,
                                 nullptr, nullptr));
    if (!scaler)
        throw RunError(std::string("no colour conversion from ") + av_get_pix_fmt_name(from) +
                       " to " + av_get_pix_fmt_name(to));
    const AVPixFmtDescriptor* descriptor = av_pix_fmt_desc_get(format);
    if ((descriptor->flags & AV_PIX_FMT_FLAG_RGB) == 0) {
        const int* bt709 = sws_getCoefficients(SWS_CS_ITU709);
        // Source and destination tables, full range for RGB, limited range for YUV.
        sws_setColorspaceDetails(scaler.get(), bt709, to_rgba ? 0 : 1, bt709, to_rgba ? 1 : 0, 0,
                                 1 << 16, 1 << 16);
    }
    return scaler;
}

} // namespace granclock::ffmpeg
