// Running the granclock executable from tests, in a fresh folder per test process.
#pragma once

#include <filesystem>
#include <string>

namespace granclock::test {

struct Result {
    int exit_code = -1;
    std::string out; // stdout
    std::string err; // stderr
};

// Runs `granclock ARGS` through the shell (ARGS already quoted where needed), after the
// shell commands of `shell_prefix` (e.g. "ulimit -f 100; ").
Result run_granclock(const std::string& args, const std::string& shell_prefix = "");

// Runs `granclock ARGS` as a user at a terminal `columns` wide does: stdin, stdout and
// stderr on one pseudo-terminal, whose output comes back in `out` (with "\n" as written:
// no "\r\n" added). COLUMNS is unset, so that only the terminal's own width counts.
Result run_on_terminal(const std::string& args, unsigned short columns);

// A folder of this test process, removed at exit.
std::filesystem::path scratch();
std::string in_scratch(const std::string& name);

// The CI scene (scenes/ci-small.toml) of the source tree.
std::string ci_scene();

// The CI scene's run file, made once per process (granclock run ... --out).
const std::string& ci_run();

std::string read_file(const std::string& path);

} // namespace granclock::test
