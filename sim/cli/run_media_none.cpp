// A build without rendering (GRANCLOCK_WITH_RENDER=OFF): runs draw nothing, and a
// scene that asks for pictures is told so.
#include "run_media.hpp"

namespace granclock::cli {

std::vector<std::unique_ptr<Sampler>> make_run_media(SceneReader& reader, const Scene&,
                                                     const MediaFlags& flags) {
    if (!flags.movie_file.empty())
        throw InputError("--movie: this granclock was built without rendering "
                         "(GRANCLOCK_WITH_RENDER=OFF)");
    for (const char* table : {"movie", "stills", "camera", "colours"})
        if (reader.has(table))
            throw reader.error(table, "this granclock was built without rendering "
                                      "(GRANCLOCK_WITH_RENDER=OFF); remove the table");
    return {};
}

} // namespace granclock::cli
