#include "granclock/sweep_results.hpp"

#include "granclock/atomic_file.hpp"
#include "granclock/errors.hpp"
#include "granclock/hdf5_wrap.hpp"
#include "granclock/population_json.hpp"

#include <nlohmann/json.hpp>

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>

namespace granclock {
namespace {

using nlohmann::json;

// An outcome file written before it held the summary as `granclock analyze --json`
// prints it: the species' keys without "_left" and the orbit's at the top, given their
// names of now so that the finished points of an older sweep need not run again.
json with_summary_keys_of_now(json j) {
    if (j.contains("orbit")) return j;
    for (const char* species : {"small", "large"}) {
        json& s = j.at(species);
        for (const std::string key : {"mean", "min", "max", "low", "high"})
            s[key + "_left"] = s.at(key);
    }
    j["orbit"] = {{"branch", j.at("branch")}, {"branch_share", j.at("branch_share")}};
    return j;
}

// One table column: its name and the text (CSV) and number (HDF5) of each row, or the
// text only for a column of words.
struct Column {
    std::string name;
    bool numeric = true;
    std::vector<double> numbers;
    std::vector<std::string> texts;
};

// The shortest text that reads back to the same double.
std::string csv_number(double v) {
    char text[32];
    return std::string(text, std::to_chars(text, text + sizeof text, v).ptr);
}

std::string csv_text(const std::string& v) {
    std::string out = "\"";
    for (char c : v)
        out += c == '"' ? std::string("\"\"") : std::string(1, c == '\n' ? ' ' : c);
    return out + "\"";
}

class Table {
  public:
    void number(const std::string& name, double v) { column(name, true).numbers.push_back(v); }
    void text(const std::string& name, const std::string& v) {
        column(name, false).texts.push_back(v);
    }

    void write_csv(const std::string& path) const {
        write_atomically(path, [&](const std::string& partial) {
            std::ofstream out(partial);
            for (std::size_t c = 0; c < columns_.size(); ++c)
                out << (c ? "," : "") << columns_[c].name;
            out << "\n";
            for (std::size_t r = 0; r < rows(); ++r) {
                for (std::size_t c = 0; c < columns_.size(); ++c) {
                    const Column& col = columns_[c];
                    out << (c ? "," : "")
                        << (col.numeric ? csv_number(col.numbers[r]) : csv_text(col.texts[r]));
                }
                out << "\n";
            }
            if (!out.flush()) throw RunError(path + ": cannot write the table");
        });
    }

    void write_h5(const h5::Group& group) const {
        std::string names;
        for (const Column& col : columns_) {
            names += (names.empty() ? "" : ",") + col.name;
            if (col.numeric)
                h5::Dataset::write_array(group, col.name, {col.numbers.size()}, col.numbers.data());
            else
                h5::Dataset::write_texts(group, col.name, col.texts);
        }
        group.set_text("columns", names);
    }

  private:
    Column& column(const std::string& name, bool numeric) {
        for (Column& col : columns_)
            if (col.name == name) return col;
        columns_.push_back({name, numeric, {}, {}});
        return columns_.back();
    }
    std::size_t rows() const {
        if (columns_.empty()) return 0;
        return columns_[0].numeric ? columns_[0].numbers.size() : columns_[0].texts.size();
    }
    std::vector<Column> columns_;
};

Table point_table(const Sweep& sweep, const std::vector<PointResult>& results) {
    Table table;
    for (const PointResult& r : results) {
        const SweepPoint& point = sweep.points[static_cast<std::size_t>(r.index)];
        table.number("point", r.index);
        table.number("cell", point.cell);
        table.text("name", point.name);
        for (const auto& [key, value] : point.parameters)
            table.number(key, value);
        const PopulationSummary& s = r.summary;
        table.text("state", r.ok ? s.state : "failed");
        table.text("looks_like", s.looks_like);
        table.number("period", s.period);
        table.number("period_error", s.period_error);
        table.number("oscillations", s.oscillations);
        for (int species = 0; species < 2; ++species) {
            const std::string n = species == kSmall ? "n1l" : "n2l";
            table.number(n + "_mean", s.species[species].mean);
            table.number(n + "_min", s.species[species].min);
            table.number(n + "_max", s.species[species].max);
        }
        table.number("large_branch_share", s.orbit.branch_share);
        table.number("simulated_time", r.simulated_time);
        table.number("wall_seconds", r.wall_seconds);
        table.number("events", static_cast<double>(r.events));
        table.number("exit_status", r.exit_status);
        table.text("message", r.message);
    }
    return table;
}

Table cell_table(const std::vector<CellResult>& cells) {
    Table table;
    for (const CellResult& c : cells) {
        table.number("cell", c.cell);
        for (const auto& [key, value] : c.parameters)
            table.number(key, value);
        table.text("state", c.state);
        table.text("looks_like", c.looks_like);
        table.number("agreement", c.agreement);
        table.number("replicas", c.replicas);
        table.number("failed", c.failed);
        table.number("period", c.period);
        table.number("period_error", c.period_error);
        table.text("votes", c.votes);
    }
    return table;
}

// The majority state of one grid point's replicas, and the mean period of those runs.
void vote(CellResult& cell, const std::vector<const PointResult*>& replicas) {
    std::map<std::string, int> votes;
    for (const PointResult* r : replicas)
        if (r->ok) ++votes[r->summary.state];
    int best = 0, ties = 0;
    for (const auto& [state, count] : votes) {
        if (count > best) {
            best = count, ties = 1, cell.state = state;
        } else if (count == best) {
            ++ties;
        }
        cell.votes += (cell.votes.empty() ? "" : ", ") + state + " " + std::to_string(count);
    }
    // A tie is not a majority: rather undetermined than a guess.
    if (best == 0 || ties > 1) cell.state = "undetermined";
    if (cell.state == "undetermined") { // what most replicas looked like, if they agree
        std::map<std::string, int> like;
        for (const PointResult* r : replicas)
            if (r->ok && !r->summary.looks_like.empty()) ++like[r->summary.looks_like];
        for (const auto& [state, count] : like)
            if (2 * count > static_cast<int>(replicas.size())) cell.looks_like = state;
    }
    cell.agreement = static_cast<double>(best) / static_cast<double>(replicas.size());
    std::vector<double> periods;
    for (const PointResult* r : replicas)
        if (r->ok && r->summary.state == cell.state && r->summary.period > 0)
            periods.push_back(r->summary.period);
    if (periods.empty()) return;
    double sum = 0, square = 0;
    for (double p : periods)
        sum += p;
    cell.period = sum / static_cast<double>(periods.size());
    for (double p : periods)
        square += (p - cell.period) * (p - cell.period);
    if (periods.size() > 1)
        cell.period_error = std::sqrt(square / static_cast<double>(periods.size() - 1) /
                                      static_cast<double>(periods.size()));
}

} // namespace

std::vector<PointResult> read_point_results(const Sweep& sweep) {
    std::vector<PointResult> results;
    for (const auto& point : sweep.points)
        if (auto result = read_point_result(point_result_path(sweep, point))) {
            result->index = point.index; // the point is its name, its number this file's
            results.push_back(std::move(*result));
        }
    return results;
}

PointResult failed_point(const SweepPoint& point, int exit_status, const std::string& message) {
    PointResult result;
    result.index = point.index;
    result.name = point.name;
    result.exit_status = exit_status;
    result.message = message;
    return result;
}

// The point's own keys beside its summary's (population_json.hpp).
void write_point_result(const std::string& path, const PointResult& r) {
    json j = r.summary;
    j.update({{"index", r.index},
              {"name", r.name},
              {"ok", r.ok},
              {"exit_status", r.exit_status},
              {"message", r.message},
              {"simulated_time", r.simulated_time},
              {"wall_seconds", r.wall_seconds},
              {"events", r.events}});
    write_atomically(path, [&](const std::string& partial) {
        std::ofstream out(partial);
        out << j.dump(1) << "\n";
        if (!out.flush()) throw RunError(path + ": cannot write the point's result");
    });
}

std::optional<PointResult> read_point_result(const std::string& path) {
    std::ifstream in(path);
    if (!in) return std::nullopt;
    try {
        const json j = json::parse(in);
        PointResult r;
        r.index = j.at("index");
        r.name = j.at("name");
        r.ok = j.at("ok");
        r.exit_status = j.at("exit_status");
        r.message = j.at("message");
        r.summary = with_summary_keys_of_now(j).get<PopulationSummary>();
        r.simulated_time = j.at("simulated_time");
        r.wall_seconds = j.at("wall_seconds");
        r.events = j.at("events");
        return r;
    } catch (const json::exception&) {
        return std::nullopt; // not a whole outcome: the point runs again
    }
}

std::vector<CellResult> combine_replicas(const Sweep& sweep,
                                         const std::vector<PointResult>& results) {
    std::vector<std::vector<const PointResult*>> by_cell(static_cast<std::size_t>(sweep.cells));
    for (const PointResult& r : results)
        by_cell[static_cast<std::size_t>(sweep.points[static_cast<std::size_t>(r.index)].cell)]
            .push_back(&r);
    std::vector<CellResult> cells;
    for (int c = 0; c < sweep.cells; ++c) {
        const auto& replicas = by_cell[static_cast<std::size_t>(c)];
        if (replicas.empty()) continue;
        CellResult cell;
        cell.cell = c;
        const SweepPoint& first = sweep.points[static_cast<std::size_t>(replicas[0]->index)];
        std::size_t grid_parameters = 0;
        for (const auto& axis : sweep.axes)
            grid_parameters += axis.values[0].parameters.size();
        cell.parameters.assign(first.parameters.begin(),
                               first.parameters.begin() + static_cast<long>(grid_parameters));
        cell.replicas = static_cast<int>(replicas.size());
        for (const PointResult* r : replicas)
            cell.failed += r->ok ? 0 : 1;
        vote(cell, replicas);
        cells.push_back(std::move(cell));
    }
    return cells;
}

void write_results_table(const Sweep& sweep, const std::vector<PointResult>& results) {
    const std::vector<CellResult> cells = combine_replicas(sweep, results);
    const Table points = point_table(sweep, results);
    const Table grid = cell_table(cells);
    points.write_csv(sweep.folder + "/results.csv");
    grid.write_csv(sweep.folder + "/cells.csv");
    h5::write_file_atomically(sweep.folder + "/results.h5", [&](const h5::Group& file) {
        file.set_text("sweep_file", sweep.file);
        file.set_text("scene", sweep.scene);
        points.write_h5(file.create_group("points"));
        grid.write_h5(file.create_group("cells"));
    });
}

namespace {

h5::Group open_results(const std::string& results_h5) {
    if (!std::filesystem::exists(results_h5))
        throw InputError(results_h5 + ": no such results file");
    h5::Group file = h5::Group::open_file(results_h5, false);
    if (!file.contains("cells") || !file.has_attribute("scene"))
        throw InputError(results_h5 + ": not a sweep's results file (granclock sweep writes them)");
    return file;
}

} // namespace

std::string results_scene(const std::string& results_h5) {
    return open_results(results_h5).text("scene");
}

std::vector<CellResult> read_cells(const std::string& results_h5) {
    const h5::Group group = open_results(results_h5).open_group("cells");
    const auto number_column = [&](const std::string& name) {
        return h5::Dataset::open(group, name).read_all<double>();
    };
    const auto cell = number_column("cell");
    const auto agreement = number_column("agreement"), replicas = number_column("replicas");
    const auto failed = number_column("failed"), period = number_column("period");
    const auto period_error = number_column("period_error");
    const auto states = h5::Dataset::read_texts(group, "state");
    const auto votes = h5::Dataset::read_texts(group, "votes");
    const auto looks_like = h5::Dataset::read_texts(group, "looks_like");
    std::vector<std::string> parameters;
    const std::string names = group.text("columns");
    for (std::size_t start = 0, end; start <= names.size(); start = end + 1) {
        end = names.find(',', start);
        if (end == std::string::npos) end = names.size();
        const std::string name = names.substr(start, end - start);
        if (name == "state") break; // the grid's parameters lie between cell and state
        if (name != "cell") parameters.push_back(name);
    }
    std::vector<std::vector<double>> values;
    for (const auto& name : parameters)
        values.push_back(number_column(name));
    std::vector<CellResult> cells(cell.size());
    for (std::size_t i = 0; i < cell.size(); ++i) {
        CellResult& c = cells[i];
        c.cell = static_cast<int>(cell[i]);
        for (std::size_t p = 0; p < parameters.size(); ++p)
            c.parameters.emplace_back(parameters[p], values[p][i]);
        c.state = states[i];
        c.agreement = agreement[i];
        c.replicas = static_cast<int>(replicas[i]);
        c.failed = static_cast<int>(failed[i]);
        c.period = period[i];
        c.period_error = period_error[i];
        c.votes = votes[i];
        c.looks_like = looks_like[i];
    }
    return cells;
}

} // namespace granclock
