// Inputs read from a path: a scene, a sweep file, a run file; and the outputs a command
// writes, kept apart from them.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace granclock {

// Refuses, with an InputError naming the path and `expected` (e.g. "a scene file
// (TOML)"), a path that exists but is not a regular file: a FIFO would block the open
// until a writer came, and a device such as /dev/zero would be read without end. A
// missing path passes, for the reader to report in its own words.
void require_regular_file(const std::string& path, std::string_view expected);

// A path a command was given, with the flag (or argument name) that gave it.
struct NamedPath {
    std::string name; // "--out", "run", ...
    std::string path; // empty: not given, skipped
};

// Refuses, with an InputError naming both, an output that is one of the inputs or another
// output: the same file by identity (a link or another spelling of the path included),
// so that no command overwrites what it reads or writes one file twice.
void require_separate_outputs(const std::vector<NamedPath>& inputs,
                              const std::vector<NamedPath>& outputs);

} // namespace granclock
