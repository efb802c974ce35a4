// The command lines of the benchmarks: --help prints the usage and runs nothing, and an
// argument the benchmark does not know is refused in one line (exit 2), as granclock does,
// rather than taken for a file name or ignored.
#pragma once

#include <CLI/CLI.hpp>

#include <cstdio>
#include <optional>

namespace granclock::bench {

// The exit code when main() should return at once (0 after --help, 2 on a bad argument);
// nothing when the benchmark should run.
inline std::optional<int> parse_arguments(CLI::App& app, int argc, char** argv) {
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        std::fprintf(stderr, "%s: error: %s (see %s --help)\n", app.get_name().c_str(), e.what(),
                     app.get_name().c_str());
        return 2;
    }
    return std::nullopt;
}

} // namespace granclock::bench
