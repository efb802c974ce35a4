// What the sweep tests share: sweep files over the CI scene in the scratch folder, and
// results tables compared without the one column that may differ, the wall time.
#pragma once

#include <string>
#include <vector>

namespace granclock::test {

// A sweep file `name` in the scratch folder over a copy of the CI scene run for
// `duration`, with these [axes] and [replicas] lines; its folder is `name` without .toml.
std::string write_sweep(const std::string& name, double duration, const std::string& axes,
                        const std::string& replicas);

// The rows of a CSV table, each a list of fields (quotes removed).
std::vector<std::vector<std::string>> read_csv(const std::string& path);

// results.csv of the sweep folder without its wall_seconds column.
std::vector<std::vector<std::string>> results_without_wall_time(const std::string& folder);

} // namespace granclock::test
