// A private executable holding only `granclock model`, so that its command line can be
// tested while the full granclock program is being assembled. Mirrors sim/cli/main.cpp.
#include "commands.hpp"

#include "granclock/errors.hpp"

#include <cstdio>
#include <exception>

int main(int argc, char** argv) {
    CLI::App app{"granclock (model only)"};
    app.require_subcommand(1, 1);
    granclock::cli::Command chosen;
    granclock::cli::register_model(app, chosen);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e) == 0 ? 0 : 2;
    }
    try {
        return chosen();
    } catch (const granclock::InputError& e) {
        std::fprintf(stderr, "granclock: error: %s\n", e.what());
        return 2;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "granclock: run failed: %s\n", e.what());
        return 1;
    }
}
