// Placeholder: the flux-model subcommand lands with the flux library.
#include "commands.hpp"

namespace granclock::cli {
void register_model(CLI::App& app, Command& chosen) {
    app.add_subcommand("model", "the paper's flux model (in progress)")->callback([&chosen] {
        chosen = [] { return 1; };
    });
}
} // namespace granclock::cli
