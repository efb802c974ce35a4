#include "sweep_support.hpp"

#include "cli_support.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <fstream>
#include <sstream>

namespace granclock::test {

std::string write_sweep(const std::string& name, double duration, const std::string& axes,
                        const std::string& replicas) {
    const std::string scene = in_scratch(name + ".scene.toml");
    std::ofstream(scene) << read_file(ci_scene()) << "\n";
    // The CI scene's own duration and frames are overridden by the sweep's first axis.
    const std::string path = in_scratch(name);
    std::ofstream(path) << "scene = \"" << scene << "\"\n"
                        << "folder = \"" << in_scratch(name.substr(0, name.size() - 5)) << "\"\n"
                        << "[axes]\n\"output.duration\" = [" << duration << "]\n"
                        << axes << "\n[replicas]\n"
                        << replicas << "\n";
    return path;
}

std::vector<std::vector<std::string>> read_csv(const std::string& path) {
    std::vector<std::vector<std::string>> rows;
    std::istringstream lines(read_file(path));
    for (std::string line; std::getline(lines, line);) {
        std::vector<std::string> fields(1);
        bool quoted = false;
        for (std::size_t i = 0; i < line.size(); ++i) {
            const char c = line[i];
            if (c == '"' && quoted && i + 1 < line.size() && line[i + 1] == '"') {
                fields.back() += '"', ++i;
            } else if (c == '"') {
                quoted = !quoted;
            } else if (c == ',' && !quoted) {
                fields.emplace_back();
            } else {
                fields.back() += c;
            }
        }
        rows.push_back(std::move(fields));
    }
    return rows;
}

std::vector<std::vector<std::string>> results_without_wall_time(const std::string& folder) {
    auto rows = read_csv(folder + "/results.csv");
    REQUIRE(!rows.empty());
    const auto wall = std::find(rows[0].begin(), rows[0].end(), "wall_seconds");
    REQUIRE(wall != rows[0].end());
    const auto column = wall - rows[0].begin();
    const std::size_t columns = rows[0].size();
    for (auto& row : rows) {
        REQUIRE(row.size() == columns);
        row.erase(row.begin() + column);
    }
    return rows;
}

} // namespace granclock::test
