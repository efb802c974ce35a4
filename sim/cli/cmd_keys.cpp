// granclock keys: every key a scene may set, from the scene schema (docs/scene-keys.md
// holds the same table).
#include "commands.hpp"

#include "granclock/scene_keys.hpp"

#include <cstdio>
#include <string>

namespace granclock::cli {

void register_keys(CLI::App& app, Command& chosen) {
    app.add_subcommand("keys", "Every key of a scene's simulator tables, with its default, what "
                               "is allowed and what it does, as a Markdown table; then the "
                               "tables of the other parts")
        ->callback([&chosen] {
            chosen = [] {
                std::printf("%s\n", scene_keys_markdown().c_str());
                for (const OtherTable& t : other_tables())
                    std::printf("[%s]: %s\n", std::string(t.table).c_str(),
                                std::string(t.doc).c_str());
                return 0;
            };
        });
}

} // namespace granclock::cli
