// The encoders granclock knows, in one table: what the settings checks allow and how
// the writer sets each one up. Internal.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace granclock {

struct CodecInfo {
    std::string name;                    // FFmpeg's encoder name, as in EncoderSettings::codec
    std::vector<std::string> containers; // extensions
    bool subsampled;                     // yuv420p (even width and height); else lossless RGB
    int crf_max;                         // 0: no CRF (lossless)
    int crf_default;
    std::vector<std::string> presets; // named presets, or empty with a numeric range
    int preset_min, preset_max;
    std::string preset_default;
    std::string preset_option; // the encoder option the preset goes to; empty: none
    // Options set on every movie (encoder-private or generic, such as "b" and "level").
    std::vector<std::pair<std::string, std::string>> fixed_options;
};

const std::vector<CodecInfo>& codec_table();
const CodecInfo* find_codec(const std::string& name); // nullptr: not in the table

} // namespace granclock
