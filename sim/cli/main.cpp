// granclock: simulate the granular clock, compare it with the flux model, film it.
#include "commands.hpp"

#include "granclock/errors.hpp"

#include <cstdio>
#include <exception>

int main(int argc, char** argv) {
    using namespace granclock;
    CLI::App app{"granclock: event-driven simulation of the granular clock (a shaken "
                 "bidisperse granular gas in two compartments), its flux model and its movies.\n"
                 "With no arguments it runs the embedded default scene (Psi = 19, V_b = 0.72)."};
    app.set_version_flag("--version", GRANCLOCK_VERSION);
    app.require_subcommand(0, 1);

    cli::Command chosen;
    cli::register_run(app, chosen);
    cli::register_model(app, chosen);
    cli::register_analyze(app, chosen);
    cli::register_sweep(app, chosen);
#ifdef GRANCLOCK_WITH_RENDER
    cli::register_render(app, chosen);
    cli::register_plot(app, chosen);
#endif
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        app.exit(e);
        return 2;
    }
    try {
        return chosen ? chosen() : cli::run_default_scene();
    } catch (const InputError& e) {
        std::fprintf(stderr, "granclock: error: %s\n", e.what());
        return 2;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "granclock: run failed: %s\n", e.what());
        return 1;
    }
}
