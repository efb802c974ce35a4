// A scene: the physical system, the first state and what the run should write.
#pragma once

#include "granclock/engine_types.hpp"
#include "granclock/scene_reader.hpp"
#include "granclock/system.hpp"

#include <cmath>
#include <cstddef>
#include <string>

namespace granclock {

// What a run computes and stores. An interval of 0 means "not asked for".
struct Outputs {
    double duration = 2000.0;         // simulated time, in sqrt(r1/g)
    double count_interval = 1.0;      // sampling of N_{i,l}, N_{i,r}
    double frame_interval = 0.0;      // positions of all spheres
    double energy_interval = 0.0;     // total energy samples
    double checkpoint_interval = 0.0; // full state (always one at the end)
    double profile_interval = 0.0;    // height profiles of density and velocity moments
    double profile_bin_height = 5.0;  // their bins, from z = 0 to the ceiling
    std::string file;                 // run file; empty: out/<name>.h5
};

// Longer runs are refused: beyond it the rebase grid's origin loses the precision of
// its own steps (and no run of this program could get there).
inline constexpr double kLongestDuration = 1e12;

// Guards that refuse or stop a run gone wrong (docs/scene-keys.md, [limits]).
struct Limits {
    bool check_disk_space = true; // refuse a run whose run file would not fit on the disk
    double max_wall_hours = 168;  // stop a run whose projected wall time is longer
    double energy_growth = 1000;  // stop a run whose kinetic energy grows beyond this
                                  // multiple of what gravity and the drive can give
};

struct Scene {
    std::string name = "scene";
    System system;
    InitialState initial;
    Outputs outputs;
    EngineOptions engine;
    Limits limits;
};

// The height bins of the profiles (output.profile_bin_height), floor to ceiling.
inline std::size_t profile_bin_count(const Scene& scene) {
    return static_cast<std::size_t>(
        std::ceil(scene.system.container.height / scene.outputs.profile_bin_height - 1e-9));
}

// Reads the keys of the simulator's tables ([container], [small], [large],
// [collisions], [drive], [initial], [output], [engine], [limits]) and checks them
// together.
Scene read_scene(SceneReader& reader);

// The default scene compiled into the binary: Fig. 2(a2), Psi = 19, N = 400, V_b = 0.72.
const std::string& default_scene_text();

} // namespace granclock
