// Each subcommand registers itself on the application and, when chosen, leaves the
// work to do in `chosen`; main() runs it and maps errors to exit codes.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>

namespace granclock::cli {

using Command = std::function<int()>;

void register_run(CLI::App& app, Command& chosen);
void register_model(CLI::App& app, Command& chosen);
void register_analyze(CLI::App& app, Command& chosen);
void register_export(CLI::App& app, Command& chosen);
void register_flux(CLI::App& app, Command& chosen);
void register_assumptions(CLI::App& app, Command& chosen);
void register_sweep(CLI::App& app, Command& chosen);
void register_keys(CLI::App& app, Command& chosen);
#ifdef GRANCLOCK_WITH_RENDER
void register_render(CLI::App& app, Command& chosen); // render, check-frame
void register_plot(CLI::App& app, Command& chosen);
#endif

// The work `granclock` does with no arguments: run the embedded default scene.
int run_default_scene();

} // namespace granclock::cli
