#include "granclock/sweep.hpp"

#include "granclock/input_file.hpp"
#include "granclock/scene.hpp"
#include "granclock/scene_keys.hpp"

#include <toml++/toml.h>

#include <charconv>
#include <cmath>
#include <filesystem>
#include <set>

namespace granclock {
namespace {

namespace fs = std::filesystem;

// A number as the shortest text that reads back to it: "0.48", "1", "2.5e-05".
std::string shortest(double v) {
    char text[32];
    const auto end = std::to_chars(text, text + sizeof text, v).ptr;
    return std::string(text, end);
}

// Range steps accumulate round-off (0.1 * 3 = 0.30000000000000004); 12 digits are plenty
// for a parameter and make the names and the table read as one typed them.
double tidy(double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%.12g", v);
    return std::strtod(text, nullptr);
}

class SweepFile {
  public:
    explicit SweepFile(std::string path) : path_(std::move(path)) {}

    InputError error(const std::string& key, const std::string& message) const {
        return InputError(path_ + ": " + key + ": " + message);
    }

    double number(const toml::node& node, const std::string& key) const {
        if (const auto v = node.value<double>(); v && std::isfinite(*v)) return *v;
        throw error(key, "must be a number");
    }

    // An axis given as a list, or as a range {from, to, step} or {from, to, count}.
    std::vector<double> numbers(const toml::node& node, const std::string& key) const {
        if (const auto* list = node.as_array()) {
            std::vector<double> out;
            for (std::size_t i = 0; i < list->size(); ++i)
                out.push_back(number(*list->get(i), key + "[" + std::to_string(i) + "]"));
            return out;
        }
        const auto* range = node.as_table();
        if (range == nullptr)
            throw error(key, "must be a list of values or a range {from, to, step} or "
                             "{from, to, count}");
        return range_values(*range, key);
    }

    std::vector<double> range_values(const toml::table& range, const std::string& key) const {
        for (const auto& [name, value] : range)
            if (name != "from" && name != "to" && name != "step" && name != "count")
                throw error(key + "." + std::string(name.str()),
                            "unknown key; a range has from, to and step or count");
        if (!range.contains("from") || !range.contains("to"))
            throw error(key, "a range needs from and to");
        const double from = number(*range.get("from"), key + ".from");
        const double to = number(*range.get("to"), key + ".to");
        if (to < from) throw error(key + ".to", "must be >= from (" + shortest(from) + ")");
        if (range.contains("step") == range.contains("count"))
            throw error(key, "a range needs either step or count");
        if (range.contains("step")) {
            const double step = number(*range.get("step"), key + ".step");
            if (step <= 0) throw error(key + ".step", "must be > 0");
            if ((to - from) / step > 1e5)
                throw error(key + ".step", "gives more than 100000 values");
            std::vector<double> out;
            for (int i = 0; from + i * step <= to + 1e-9 * step; ++i)
                out.push_back(tidy(from + i * step));
            return out;
        }
        const auto count = range.get("count")->value<std::int64_t>();
        if (!count || *count < 1 || *count > 100000)
            throw error(key + ".count", "must be an integer from 1 to 100000");
        if (*count == 1) return {from};
        std::vector<double> out;
        for (std::int64_t i = 0; i < *count; ++i)
            out.push_back(tidy(from + static_cast<double>(i) * (to - from) / (*count - 1)));
        return out;
    }

    const std::string& path() const { return path_; }

  private:
    std::string path_;
};

std::string last_part(const std::string& key) {
    const auto dot = key.rfind('.');
    return dot == std::string::npos ? key : key.substr(dot + 1);
}

AxisValue key_value(const std::string& key, double v) {
    return {{key + "=" + shortest(v)}, {{key, v}}, last_part(key) + shortest(v)};
}

// phi2, the number fraction of large spheres, at the base scene's total N.
AxisValue phi2_value(const SweepFile& file, const std::string& key, double phi2, long total) {
    if (!(phi2 >= 0 && phi2 <= 1)) throw file.error(key, "phi2 must lie in [0, 1]");
    const long large = std::lround(phi2 * static_cast<double>(total));
    return {
        {"large.count=" + std::to_string(large), "small.count=" + std::to_string(total - large)},
        {{"phi2", phi2}},
        "phi2-" + shortest(phi2)};
}

// A list of tables sets several keys together: initial = [{small_left_fraction = 0.9,
// large_left_fraction = 0.1}, ...] sets initial.small_left_fraction and
// initial.large_left_fraction; its label is the table name and the entry's number.
std::vector<AxisValue> table_values(const SweepFile& file, const toml::array& list,
                                    const std::string& name) {
    std::vector<AxisValue> out;
    for (std::size_t i = 0; i < list.size(); ++i) {
        const std::string key = name + "[" + std::to_string(i) + "]";
        const auto* entry = list.get(i)->as_table();
        if (entry == nullptr || entry->empty())
            throw file.error(key, "a list of tables must hold only non-empty tables");
        AxisValue value;
        for (const auto& [sub, node] : *entry) {
            const std::string scene_key = name + "." + std::string(sub.str());
            const double v = file.number(node, key + "." + std::string(sub.str()));
            value.assignments.push_back(scene_key + "=" + shortest(v));
            value.parameters.emplace_back(scene_key, v);
        }
        value.label = last_part(name) + std::to_string(i);
        out.push_back(std::move(value));
    }
    return out;
}

Axis read_axis(const SweepFile& file, const std::string& table, const std::string& name,
               const toml::node& node, long total) {
    const std::string key = table + "." + name;
    Axis axis{name, {}};
    const auto* list = node.as_array();
    if (list != nullptr && !list->empty() && list->get(0)->is_table()) {
        axis.values = table_values(file, *list, name);
    } else {
        for (double v : file.numbers(node, key))
            axis.values.push_back(name == "phi2" ? phi2_value(file, key, v, total)
                                                 : key_value(name, v));
    }
    if (axis.values.empty()) throw file.error(key, "has no values");
    return axis;
}

std::vector<Axis> read_axes(const SweepFile& file, const toml::table& root,
                            const std::string& table, long total) {
    std::vector<Axis> axes;
    const toml::node* node = root.get(table);
    if (node == nullptr) return axes;
    const auto* axes_table = node->as_table();
    if (axes_table == nullptr)
        throw file.error(table, "must be a table of axes, e.g. \"drive.vb\" = [0.4, 0.5]");
    for (const auto& [name, value] : *axes_table) {
        if (value.is_table() && !value.as_table()->contains("from"))
            throw file.error(table + "." + std::string(name.str()),
                             "is a table; quote a scene key with dots, e.g. \"drive.vb\" = [...]");
        axes.push_back(read_axis(file, table, std::string(name.str()), value, total));
    }
    return axes;
}

SweepAnalysis read_analysis(const SweepFile& file, const toml::table& root) {
    SweepAnalysis analysis;
    const toml::node* node = root.get("analysis");
    if (node == nullptr) return analysis;
    const auto* table = node->as_table();
    if (table == nullptr) throw file.error("analysis", "must be a table");
    for (const auto& [name, value] : *table) {
        const std::string key = "analysis." + std::string(name.str());
        if (name == "transient") {
            analysis.transient = file.number(value, key);
            if (analysis.transient < 0 || analysis.transient > 0.95)
                throw file.error(key, "must lie in [0, 0.95]");
        } else if (name == "min_periods") {
            const auto v = value.value<std::int64_t>();
            if (!v || *v < 1 || *v > 1000)
                throw file.error(key, "must be an integer from 1 to 1000");
            analysis.min_periods = static_cast<int>(*v);
        } else {
            throw file.error(key, "unknown key; allowed: transient, min_periods");
        }
    }
    return analysis;
}

std::string text_key(const SweepFile& file, const toml::table& root, const std::string& key,
                     const std::string& fallback) {
    const toml::node* node = root.get(key);
    if (node == nullptr) {
        if (fallback.empty()) throw file.error(key, "missing; name the base scene file");
        return fallback;
    }
    const auto v = node->value<std::string>();
    if (!v || v->empty()) throw file.error(key, "must be a non-empty string");
    return *v;
}

// The base scene with a point's assignments, read as `granclock run` would read it
// (the pictures' and the model's tables are left to other commands: a sweep only computes).
void check_point_scene(const Sweep& sweep, const SweepPoint& point) {
    try {
        SceneReader reader = SceneReader::from_file(sweep.scene, point.assignments);
        read_scene(reader);
        skip_other_tables(reader);
        reader.finish();
    } catch (const InputError& e) {
        throw InputError(sweep.file + ": point " + point.name + ": " + e.what());
    }
}

void expand_points(Sweep& sweep) {
    std::vector<const Axis*> all;
    for (const auto& axis : sweep.axes)
        all.push_back(&axis);
    for (const auto& axis : sweep.replicas)
        all.push_back(&axis);
    int replicas = 1;
    for (const auto& axis : sweep.replicas)
        replicas *= static_cast<int>(axis.values.size());
    int total = 1;
    for (const Axis* axis : all)
        total *= static_cast<int>(axis->values.size());
    if (total > 100000) throw InputError(sweep.file + ": the axes give more than 100000 points");
    std::set<std::string> names;
    for (int index = 0; index < total; ++index) {
        SweepPoint point;
        point.index = index;
        point.cell = index / replicas;
        int rest = index;
        std::vector<std::string> labels(all.size());
        for (std::size_t a = all.size(); a-- > 0;) {
            const int n = static_cast<int>(all[a]->values.size());
            const AxisValue& value = all[a]->values[static_cast<std::size_t>(rest % n)];
            rest /= n;
            labels[a] = value.label;
            point.assignments.insert(point.assignments.begin(), value.assignments.begin(),
                                     value.assignments.end());
            point.parameters.insert(point.parameters.begin(), value.parameters.begin(),
                                    value.parameters.end());
        }
        for (const auto& label : labels)
            point.name += (point.name.empty() ? "" : "_") + label;
        if (!names.insert(point.name).second)
            throw InputError(sweep.file + ": two points are both named " + point.name +
                             "; an axis repeats a value");
        sweep.points.push_back(std::move(point));
    }
    sweep.cells = total / replicas;
}

long total_spheres(const std::string& scene_path) {
    SceneReader reader = SceneReader::from_file(scene_path);
    const Scene scene = read_scene(reader);
    return scene.system.particle_count();
}

} // namespace

Sweep read_sweep(const std::string& path) {
    require_regular_file(path, "a sweep file (TOML)");
    const SweepFile file(path);
    toml::table root;
    try {
        root = toml::parse_file(path);
    } catch (const toml::parse_error& e) {
        const auto& where = e.source().begin;
        if (!fs::exists(path)) throw InputError(path + ": cannot open the sweep file");
        throw InputError(path + ":" + std::to_string(where.line) + ":" +
                         std::to_string(where.column) +
                         ": not valid TOML: " + std::string(e.description()));
    }
    for (const auto& [name, value] : root)
        if (name != "scene" && name != "folder" && name != "axes" && name != "replicas" &&
            name != "analysis")
            throw file.error(std::string(name.str()),
                             "unknown key; allowed: scene, folder, axes, replicas, analysis");
    Sweep sweep;
    sweep.file = path;
    const fs::path scene = text_key(file, root, "scene", "");
    sweep.scene = (scene.is_absolute() ? scene : fs::path(path).parent_path() / scene).string();
    if (!fs::exists(sweep.scene)) throw file.error("scene", "no such file: " + sweep.scene);
    sweep.folder = text_key(file, root, "folder", "out/sweeps/" + fs::path(path).stem().string());
    const long total = total_spheres(sweep.scene);
    sweep.axes = read_axes(file, root, "axes", total);
    sweep.replicas = read_axes(file, root, "replicas", total);
    if (sweep.axes.empty() && sweep.replicas.empty())
        throw file.error("axes", "missing; give at least one axis, e.g. \"drive.vb\" = [0.4, 0.5]");
    sweep.analysis = read_analysis(file, root);
    expand_points(sweep);
    for (const auto& point : sweep.points)
        check_point_scene(sweep, point);
    return sweep;
}

std::string point_run_path(const Sweep& sweep, const SweepPoint& point) {
    return sweep.folder + "/runs/" + point.name + ".h5";
}
std::string point_result_path(const Sweep& sweep, const SweepPoint& point) {
    return sweep.folder + "/points/" + point.name + ".json";
}
std::string point_log_path(const Sweep& sweep, const SweepPoint& point) {
    return sweep.folder + "/logs/" + point.name + ".log";
}

} // namespace granclock
