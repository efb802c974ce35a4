// Placeholder: the render and check-frame subcommands land with the renderer.
#include "commands.hpp"

namespace granclock::cli {
void register_render(CLI::App& app, Command& chosen) {
    app.add_subcommand("render", "draw frames of a run (in progress)")->callback([&chosen] {
        chosen = [] { return 1; };
    });
}
} // namespace granclock::cli
