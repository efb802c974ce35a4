#include "granclock/scene_reader.hpp"
#include "granclock/video.hpp"

#include "codecs.hpp"
#include "ffmpeg.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace granclock {

const std::vector<CodecInfo>& codec_table() {
    static const std::vector<CodecInfo> table{
        {"libx264",
         {".mp4", ".mkv"},
         true,
         51,
         20,
         {"ultrafast", "superfast", "veryfast", "faster", "fast", "medium", "slow", "slower",
          "veryslow", "placebo"},
         0,
         0,
         "veryfast",
         "preset",
         {}},
        {"libsvtav1", {".webm", ".mkv", ".mp4"}, true, 63, 35, {}, 0, 13, "10", "preset", {}},
        // Constant quality needs the bit rate off; row-mt spreads a frame over threads.
        {"libvpx-vp9",
         {".webm", ".mkv"},
         true,
         63,
         32,
         {},
         0,
         8,
         "6",
         "cpu-used",
         {{"b", "0"}, {"row-mt", "1"}}},
        // FFV1 version 3 has slices, so that it runs on several threads.
        {"ffv1", {".mkv"}, false, 0, 0, {}, 0, -1, "", "", {{"level", "3"}, {"slicecrc", "1"}}},
    };
    return table;
}

const CodecInfo* find_codec(const std::string& name) {
    for (const auto& info : codec_table())
        if (info.name == name) return &info;
    return nullptr;
}

namespace {

std::string joined(const std::vector<std::string>& words) {
    std::string text;
    for (const auto& word : words)
        text += (text.empty() ? "" : ", ") + word;
    return text;
}

std::optional<SettingsProblem> check_preset(const CodecInfo& codec, const std::string& preset) {
    if (preset.empty()) return std::nullopt;
    if (codec.preset_max < codec.preset_min && codec.presets.empty())
        return SettingsProblem{"preset", codec.name + " takes no preset (got '" + preset + "')"};
    if (!codec.presets.empty()) {
        if (std::find(codec.presets.begin(), codec.presets.end(), preset) != codec.presets.end())
            return std::nullopt;
        return SettingsProblem{"preset", "'" + preset + "' is not a " + codec.name +
                                             " preset; allowed: " + joined(codec.presets)};
    }
    std::size_t used = 0;
    int value = 0;
    try {
        value = std::stoi(preset, &used);
    } catch (const std::exception&) {
        used = 0;
    }
    if (used != preset.size() || value < codec.preset_min || value > codec.preset_max)
        return SettingsProblem{"preset", codec.name + " presets are integers from " +
                                             std::to_string(codec.preset_min) + " to " +
                                             std::to_string(codec.preset_max) + ", not '" + preset +
                                             "'"};
    return std::nullopt;
}

std::optional<SettingsProblem>
check_codec_and_file(const CodecInfo* codec, const EncoderSettings& s, const std::string& path) {
    if (codec == nullptr)
        return SettingsProblem{"codec", "unknown codec '" + s.codec +
                                            "'; allowed: " + joined(known_codecs())};
    if (avcodec_find_encoder_by_name(s.codec.c_str()) == nullptr)
        return SettingsProblem{"codec", "this FFmpeg build (libavcodec " LIBAVCODEC_IDENT
                                        ") has no " +
                                            s.codec + " encoder"};
    const std::string extension = std::filesystem::path(path).extension().string();
    if (extension != ".mp4" && extension != ".webm" && extension != ".mkv")
        return SettingsProblem{"file", "'" + path + "': a movie file ends in .mp4, .webm or .mkv"};
    const auto& allowed = codec->containers;
    if (std::find(allowed.begin(), allowed.end(), extension) == allowed.end())
        return SettingsProblem{"codec", s.codec + " cannot go into a " + extension + " file; use " +
                                            joined(allowed)};
    return std::nullopt;
}

std::optional<SettingsProblem> check_picture(const CodecInfo& codec, const EncoderSettings& s) {
    if (!(s.fps > 0) || !std::isfinite(s.fps) || s.fps > 1000)
        return SettingsProblem{"fps", "frame rate " + std::to_string(s.fps) +
                                          " must be > 0 and at most 1000"};
    for (const auto& [field, value] : {std::pair{"width", s.width}, {"height", s.height}}) {
        if (value < 16 || value > 8192)
            return SettingsProblem{field, std::to_string(value) + " pixels is not in [16, 8192]"};
        if (codec.subsampled && value % 2 != 0)
            return SettingsProblem{field, std::to_string(value) + " pixels is odd; " + codec.name +
                                              " stores yuv420p, which needs even " +
                                              "width and height"};
    }
    if (s.crf != -1 && (s.crf < 0 || s.crf > codec.crf_max))
        return SettingsProblem{
            "crf", codec.crf_max == 0 ? codec.name + " is lossless and takes no crf"
                                      : "crf " + std::to_string(s.crf) + " is not in [0, " +
                                            std::to_string(codec.crf_max) + "] for " + codec.name};
    if (s.threads < 0 || s.threads > 64)
        return SettingsProblem{"threads", std::to_string(s.threads) + " is not in [0, 64]"};
    return std::nullopt;
}

} // namespace

std::string codec_for_file(const std::string& path) {
    // What a user of each container expects: H.264 plays everywhere, VP9 is the web's
    // open codec, Matroska is where lossless archives go.
    static const std::pair<const char*, const char*> kByExtension[] = {
        {".mp4", "libx264"}, {".webm", "libvpx-vp9"}, {".mkv", "ffv1"}};
    const std::string extension = std::filesystem::path(path).extension().string();
    for (const auto& [ending, codec] : kByExtension)
        if (extension == ending) return codec;
    return EncoderSettings{}.codec;
}

std::vector<std::string> known_codecs() {
    std::vector<std::string> names;
    for (const auto& info : codec_table())
        names.push_back(info.name);
    return names;
}

int default_crf(const std::string& codec) {
    const CodecInfo* info = find_codec(codec);
    return info ? info->crf_default : 0;
}

std::string default_preset(const std::string& codec) {
    const CodecInfo* info = find_codec(codec);
    return info ? info->preset_default : "";
}

std::optional<SettingsProblem> check_encoder_settings(const EncoderSettings& settings,
                                                      const std::string& path) {
    const CodecInfo* codec = find_codec(settings.codec);
    if (auto problem = check_codec_and_file(codec, settings, path)) return problem;
    if (auto problem = check_picture(*codec, settings)) return problem;
    return check_preset(*codec, settings.preset);
}

MovieSettings read_movie_settings(SceneReader& r, const std::string& default_file) {
    MovieSettings m;
    m.source = r.source();
    m.enabled = r.has("movie");
    m.file = r.text("movie.file", default_file);
    EncoderSettings& e = m.encoder;
    m.codec_from_file = !r.has("movie.codec");
    e.codec = r.text("movie.codec", codec_for_file(m.file), known_codecs());
    e.crf = static_cast<int>(r.integer("movie.crf", e.crf, -1, 63));
    e.preset = r.text("movie.preset", e.preset);
    e.fps = r.number("movie.fps", e.fps, {0.0, 1000.0, true, false});
    e.width = static_cast<int>(r.integer("movie.width", e.width, 16, 8192));
    e.height = static_cast<int>(r.integer("movie.height", e.height, 16, 8192));
    e.threads = static_cast<int>(r.integer("movie.threads", e.threads, 0, 64));
    m.frame_interval = r.number("movie.frame_interval", m.frame_interval, positive());
    m.plot_window = r.number("movie.plot_window", m.plot_window, non_negative());
    m.orbit_panel = r.boolean("movie.orbit_panel", m.orbit_panel);
    if (auto problem = check_encoder_settings(e, m.file))
        throw r.error("movie." + problem->field, problem->message);
    return m;
}

namespace {

// The flag that set the field a problem names, or "" when the scene set it.
std::string flag_for(const std::string& field, const MovieOverrides& o) {
    const std::pair<const char*, bool> kFlags[] = {
        {"file", o.file.has_value()},     {"codec", o.codec.has_value()},
        {"crf", o.crf.has_value()},       {"preset", o.preset.has_value()},
        {"fps", o.fps.has_value()},       {"width", o.width.has_value()},
        {"height", o.height.has_value()}, {"threads", o.threads.has_value()}};
    for (const auto& [name, given] : kFlags)
        if (field == name && given)
            return field == "file"                         ? "--movie"
                   : field == "width" || field == "height" ? "--size"
                                                           : "--" + field;
    return "";
}

// A problem blames the flag that set the field, or else the scene's key: a scene's
// movie.crf = 20 with --movie clip.mkv (lossless FFV1) is the scene's key, not a --crf
// the user never gave.
InputError blamed(const SettingsProblem& problem, const MovieSettings& m, const MovieOverrides& o) {
    const std::string flag = flag_for(problem.field, o);
    if (!flag.empty()) return InputError(flag + ": " + problem.message);
    return InputError(m.source + ": movie." + problem.field + ": " + problem.message +
                      " (a key of the scene; override it with --set movie." + problem.field +
                      "=...)");
}

} // namespace

void apply_overrides(MovieSettings& m, const MovieOverrides& o) {
    auto take = [](auto& field, const auto& value) {
        if (value) field = *value;
    };
    take(m.file, o.file);
    if (o.file && !o.codec && m.codec_from_file) m.encoder.codec = codec_for_file(m.file);
    take(m.encoder.codec, o.codec);
    if (o.codec) m.codec_from_file = false;
    take(m.encoder.preset, o.preset);
    take(m.encoder.crf, o.crf);
    take(m.encoder.width, o.width);
    take(m.encoder.height, o.height);
    take(m.encoder.threads, o.threads);
    take(m.encoder.fps, o.fps);
    take(m.frame_interval, o.frame_interval);
    take(m.plot_window, o.plot_window);
    take(m.orbit_panel, o.orbit_panel);
    if (auto problem = check_encoder_settings(m.encoder, m.file)) throw blamed(*problem, m, o);
    if (!(m.frame_interval > 0))
        throw InputError("--frame-interval: must be > 0, got " + std::to_string(m.frame_interval));
    if (!(m.plot_window >= 0))
        throw InputError("--plot-window: must be >= 0, got " + std::to_string(m.plot_window));
}

} // namespace granclock
