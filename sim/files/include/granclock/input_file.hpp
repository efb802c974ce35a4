// Inputs read from a path: a scene, a sweep file, a run file.
#pragma once

#include <string>
#include <string_view>

namespace granclock {

// Refuses, with an InputError naming the path and `expected` (e.g. "a scene file
// (TOML)"), a path that exists but is not a regular file: a FIFO would block the open
// until a writer came, and a device such as /dev/zero would be read without end. A
// missing path passes, for the reader to report in its own words.
void require_regular_file(const std::string& path, std::string_view expected);

} // namespace granclock
