#include "granclock/sweep_continuation.hpp"

#include "granclock/errors.hpp"

#include <algorithm>
#include <cstdio>
#include <set>

namespace granclock {
namespace {

std::set<int> undetermined_cells(const Sweep& sweep, const std::vector<PointResult>& results) {
    std::set<int> cells;
    for (const CellResult& cell : combine_replicas(sweep, results))
        if (cell.state == "undetermined") cells.insert(cell.cell);
    return cells;
}

int cell_of(const Sweep& sweep, const PointResult& result) {
    return sweep.points[static_cast<std::size_t>(result.index)].cell;
}

std::string describe_parameters(const std::vector<std::pair<std::string, double>>& parameters) {
    std::string text;
    for (const auto& [key, value] : parameters) {
        char item[96];
        std::snprintf(item, sizeof item, "%s%s = %g", text.empty() ? "" : ", ", key.c_str(), value);
        text += item;
    }
    return text;
}

} // namespace

void check_continuable(const Sweep& sweep) {
    for (const auto* axes : {&sweep.axes, &sweep.replicas})
        for (const Axis& axis : *axes)
            for (const auto& [key, value] : axis.values.front().parameters)
                if (key == "output.duration")
                    throw InputError(sweep.file +
                                     ": output.duration is an axis of the sweep, so "
                                     "a continued run would be longer than its point says; "
                                     "set the duration in the base scene to continue its runs");
}

std::vector<Continuation> plan_continuations(const Sweep& sweep,
                                             const std::vector<PointResult>& results, double cap) {
    const std::set<int> cells = undetermined_cells(sweep, results);
    std::vector<Continuation> steps;
    for (const PointResult& r : results) {
        const bool wanted = r.ok && r.summary.state == "undetermined" &&
                            cells.count(cell_of(sweep, r)) > 0 && r.simulated_time < cap;
        if (wanted) steps.push_back({r.index, std::min(cap, 2 * r.simulated_time)});
    }
    return steps;
}

std::vector<std::string> undetermined_report(const Sweep& sweep,
                                             const std::vector<PointResult>& results) {
    std::vector<std::string> lines;
    for (const CellResult& cell : combine_replicas(sweep, results)) {
        if (cell.state != "undetermined") continue;
        std::string line = describe_parameters(cell.parameters) + ": " + cell.votes;
        for (const PointResult& r : results) {
            if (cell_of(sweep, r) != cell.cell) continue;
            char length[64];
            std::snprintf(length, sizeof length, " after %.0f", r.simulated_time);
            line += "; " + r.name + (r.ok ? std::string(length) : std::string()) + ": " +
                    (r.ok ? r.summary.state : "failed") +
                    (r.message.empty() ? "" : " (" + r.message + ")");
        }
        lines.push_back(line);
    }
    return lines;
}

} // namespace granclock
