// A build without rendering (GRANCLOCK_WITH_RENDER=OFF): runs draw nothing, and a
// scene that asks for pictures is told so.
#include "run_media.hpp"

#include "granclock/scene_keys.hpp"

namespace granclock::cli {

std::vector<std::unique_ptr<Sampler>> make_run_media(SceneReader& reader, const Scene&,
                                                     const MediaFlags& flags, double) {
    if (!flags.movie_file.empty() || !flags.codec.empty())
        throw InputError(std::string(flags.codec.empty() ? "--movie" : "--codec") +
                         ": this granclock was built without rendering "
                         "(GRANCLOCK_WITH_RENDER=OFF)");
    // Tables switched off by --no-movie and --no-stills are let through, unread.
    const auto switched_off = [&](const std::string& table) {
        return (table == "movie" && flags.no_movie) || (table == "stills" && flags.no_stills);
    };
    for (const OtherTable& picture : other_tables()) {
        const std::string table(picture.table);
        if (picture.owner != "pictures") continue;
        if (switched_off(table)) {
            reader.skip(table);
            continue;
        }
        if (reader.has(table))
            throw reader.error(table, "this granclock was built without rendering "
                                      "(GRANCLOCK_WITH_RENDER=OFF); remove the table");
    }
    return {};
}

} // namespace granclock::cli
