// in progress
#include "commands.hpp"
namespace granclock::cli {
void register_run(CLI::App& app, Command& chosen) {
    app.add_subcommand("run", "simulate a scene")->callback([&chosen] { chosen = [] { return 1; }; });
}
int run_default_scene() { return 1; }
} // namespace granclock::cli
