// Movies through FFmpeg's libraries (libavcodec, libavformat, libswscale): encoder
// settings, their [movie] scene keys, and a MovieWriter that always leaves either no
// file or a complete, playable one at the final path.
#pragma once

#include "granclock/image.hpp"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace granclock {

class SceneReader;

// The encoders granclock knows and where they may go:
//   libx264     H.264, yuv420p           .mp4, .mkv   (plays everywhere; the default)
//   libsvtav1   AV1, yuv420p             .webm, .mkv, .mp4
//   libvpx-vp9  VP9, yuv420p             .webm, .mkv
//   ffv1        FFV1, lossless RGB       .mkv         (archives, exact checks)
struct EncoderSettings {
    std::string codec = "libx264";
    int crf = -1;       // quality, lower is better; -1: the codec's default below
    std::string preset; // x264: ultrafast..veryslow; svtav1: 0..13; vp9: cpu-used 0..8;
                        // empty: veryfast, 10, 6 (ffv1 takes none)
    double fps = 30;
    int width = 1920;
    int height = 1080;
    int threads = 0; // encoder threads; 0: let the encoder choose
};

std::vector<std::string> known_codecs();
// The codec a movie file gets unless one is named: .mp4 libx264, .webm libvpx-vp9,
// .mkv ffv1 (lossless).
std::string codec_for_file(const std::string& path);
// The CRF used when EncoderSettings::crf is -1 (x264 20, svtav1 35, vp9 32; ffv1 none).
int default_crf(const std::string& codec);
std::string default_preset(const std::string& codec);

// What is wrong with settings for a movie at `path`, if anything: the field
// ("codec", "crf", "preset", "fps", "width", "height", "file") and a one-line message.
struct SettingsProblem {
    std::string field;
    std::string message;
};
std::optional<SettingsProblem> check_encoder_settings(const EncoderSettings& settings,
                                                      const std::string& path);

// Everything a scene's [movie] table says; the lead's command line may override fields.
struct MovieSettings {
    bool enabled = false; // the scene has a [movie] table
    std::string source;   // the scene the keys come from, for errors about them
    std::string file;     // output path; the extension picks the container
    EncoderSettings encoder;
    bool codec_from_file = true; // no movie.codec: a new file name picks the codec again
    double frame_interval = 1;   // simulated time between movie frames, sqrt(r1/g)
    double plot_window = 0;      // time span of the count plot; 0: the whole run
    bool orbit_panel = false;    // add the n_{1r}-n_{2r} orbit under the count plot
};

// Reads movie.file (default `default_file`), movie.codec, movie.crf, movie.preset,
// movie.fps, movie.width, movie.height, movie.threads, movie.frame_interval,
// movie.plot_window and movie.orbit_panel; errors name the scene and the key.
MovieSettings read_movie_settings(SceneReader& reader, const std::string& default_file);

// Command-line overrides: each set field replaces the scene's value. apply_overrides
// checks the result; its InputError names the flag that set the field (--movie, --codec,
// --crf, ...), or else the scene and its key (scene.toml: movie.crf: ...).
struct MovieOverrides {
    std::optional<std::string> file, codec, preset;
    std::optional<int> crf, width, height, threads;
    std::optional<double> fps, frame_interval, plot_window;
    std::optional<bool> orbit_panel;
};
void apply_overrides(MovieSettings& settings, const MovieOverrides& overrides);

// A picture already in the encoder's pixel format (opaque; owns an AVFrame).
struct EncoderFrame;
struct EncoderFrameDeleter {
    void operator()(EncoderFrame* frame) const;
};
using EncoderFramePtr = std::unique_ptr<EncoderFrame, EncoderFrameDeleter>;

class MovieWriter;

// Colour conversion (libswscale) from RGBA to a writer's pixel format, kept apart from
// the writer so that worker threads can convert while the encoder encodes. One per thread.
class FrameConverter {
  public:
    explicit FrameConverter(const MovieWriter& writer);
    FrameConverter(FrameConverter&&) noexcept;
    FrameConverter& operator=(FrameConverter&&) noexcept;
    ~FrameConverter();
    // std::invalid_argument when the image does not have the movie's size.
    EncoderFramePtr convert(const Image& image);

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

// Encodes RGBA images, one per frame, into `path` (written as path + ".partial" and
// renamed by finish(); missing parent folders are made). The destructor finishes too, so that every
// way out of a scope, an exception included, leaves a playable file of the frames written so far.
class MovieWriter {
  public:
    // InputError for settings check_encoder_settings refuses (unknown codec, a codec
    // this FFmpeg lacks, wrong container, odd size for yuv420p, fps <= 0);
    // RunError when FFmpeg cannot open the file or the encoder.
    MovieWriter(const std::string& path, const EncoderSettings& settings);
    MovieWriter(MovieWriter&&) noexcept;
    MovieWriter& operator=(MovieWriter&&) noexcept;
    ~MovieWriter();

    // The image must have the movie's width and height (std::invalid_argument if not).
    void write(const Image& frame);
    void write(EncoderFramePtr frame); // from a FrameConverter of this writer
    // Flushes the encoder, writes the trailer and renames the file into place; once.
    void finish();

    long frames_written() const;
    const std::string& path() const;
    const EncoderSettings& settings() const;
    std::string pixel_format() const; // what the stream stores, e.g. "yuv420p", "bgr0"

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

} // namespace granclock
