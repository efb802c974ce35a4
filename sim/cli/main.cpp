// granclock: simulate the granular clock, compare it with the flux model, film it.
#include "commands.hpp"

#include "granclock/errors.hpp"
#include "granclock/nearest_word.hpp"

#include <algorithm>

#include <cstdio>
#include <exception>

namespace {

// "; did you mean run?" when the first word is a near miss of a subcommand.
std::string suggestion(const CLI::App& app, int argc, char** argv) {
    if (argc < 2 || argv[1][0] == '-') return "";
    std::vector<std::string> names;
    for (const CLI::App* sub : app.get_subcommands({}))
        names.push_back(sub->get_name());
    if (std::find(names.begin(), names.end(), argv[1]) != names.end()) return "";
    const auto nearest = granclock::nearest_word(argv[1], names);
    return nearest ? "; did you mean " + *nearest + "?" : "";
}

} // namespace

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
    cli::register_export(app, chosen);
    cli::register_flux(app, chosen);
    cli::register_assumptions(app, chosen);
    cli::register_sweep(app, chosen);
    cli::register_keys(app, chosen);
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
        // One line, as every other bad input gets.
        std::fprintf(stderr, "granclock: error: %s%s (see granclock --help)\n", e.what(),
                     suggestion(app, argc, argv).c_str());
        return 2;
    }
    if (!chosen && !app.remaining().empty()) {
        // "granclock -- run": what follows "--" is no subcommand, and the default scene
        // must not run in its place.
        std::fprintf(stderr, "granclock: error: \"--\" ends the flags, so what follows it is "
                             "no subcommand; give the subcommand first, e.g. granclock run "
                             "SCENE\n");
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
