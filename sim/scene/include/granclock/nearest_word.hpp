// "Did you mean": the known word nearest a mistyped one, for scene keys and subcommands.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace granclock {

// The candidate at the smallest edit distance (insertions, deletions, substitutions and
// swaps of neighbours) from `typed`, if that distance is small for the word's length (at
// most 1 for up to 4 characters, 2 up to 8, 3 beyond); ties go to the first candidate.
std::optional<std::string> nearest_word(const std::string& typed,
                                        const std::vector<std::string>& candidates);

} // namespace granclock
