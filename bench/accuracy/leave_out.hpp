// What a counts-only run pays for the outputs it does not ask for: its speed beside the
// bare engine's, the GL contexts it makes, the frames it writes; and the hole-rim events
// of a run whose hole no sphere reaches.
#pragma once

#include <string>

namespace granclock::accuracy {

// `scene_path` read as `granclock run SCENE --no-movie --no-stills` reads it, run for
// `duration` into `run_file`, `repeats` times interleaved with the bare engine.
std::string counts_only_cost(const std::string& scene_path, double duration, int repeats,
                             const std::string& run_file);

// The scene beside the same one with the hole at the top of a box twice as high, out of
// the gas's reach: the divider and rim events of each and the passages.
std::string far_hole_events(const std::string& scene_path, double duration);

} // namespace granclock::accuracy
