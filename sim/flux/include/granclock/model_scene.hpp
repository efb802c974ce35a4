// A scene read for the flux model (granclock model, granclock plot --model, the
// figures): the simulator's tables, the [model] table, and the drawing tables skipped.
#pragma once

#include "granclock/flux_io.hpp"
#include "granclock/scene.hpp"
#include "granclock/scene_keys.hpp"

#include <optional>
#include <string>
#include <vector>

namespace granclock::flux {

struct ModelScene {
    Scene scene;
    ModelSettings settings;
    Parameters parameters;
};

// D or V_b, when given, replace what the scene's drive implies (parameters_of).
inline ModelScene read_model_scene(SceneReader& reader, std::optional<double> D,
                                   std::optional<double> vb) {
    ModelScene loaded{read_scene(reader), read_model_settings(reader), {}};
    for (const char* table : {"output", "engine"})
        reader.skip(table);
    skip_other_tables(reader, "pictures");
    reader.finish();
    loaded.parameters = parameters_of(loaded.scene.system, D, vb);
    loaded.parameters.temperature_law = loaded.settings.temperature_law;
    return loaded;
}

inline ModelScene load_model_scene(const std::string& path, const std::vector<std::string>& sets,
                                   std::optional<double> D, std::optional<double> vb) {
    SceneReader reader = SceneReader::from_file(path, sets);
    return read_model_scene(reader, D, vb);
}

} // namespace granclock::flux
