#include "granclock/scene_reader.hpp"

#include "granclock/input_file.hpp"
#include "granclock/nearest_word.hpp"

#include <toml++/toml.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

namespace granclock {

std::string Range::describe() const {
    std::ostringstream out;
    const bool has_min = min > -1e299;
    const bool has_max = max < 1e299;
    if (has_min && has_max) {
        out << (min_open ? "(" : "[") << min << ", " << max << (max_open ? ")" : "]");
    } else if (has_min) {
        out << (min_open ? "> " : ">= ") << min;
    } else if (has_max) {
        out << (max_open ? "< " : "<= ") << max;
    } else {
        out << "any finite number";
    }
    return out.str();
}

bool Range::contains(double v) const {
    if (!std::isfinite(v)) return false;
    if (min_open ? v <= min : v < min) return false;
    if (max_open ? v >= max : v > max) return false;
    return true;
}

struct SceneReader::Impl {
    toml::table table;
    std::set<std::string> read_keys;
    std::set<std::string> skipped_tables;
    std::map<std::string, std::string> unread_reasons;
    std::vector<std::string> override_keys; // of the --set assignments, in order
};

namespace {

std::string type_name(const toml::node& node) {
    switch (node.type()) {
    case toml::node_type::string:
        return "a string";
    case toml::node_type::integer:
        return "an integer";
    case toml::node_type::floating_point:
        return "a number";
    case toml::node_type::boolean:
        return "a boolean";
    case toml::node_type::array:
        return "an array";
    case toml::node_type::table:
        return "a table";
    default:
        return "a date or time";
    }
}

// Parses the right-hand side of --set as a TOML value; a bare word becomes a string.
toml::table parse_override_value(const std::string& value) {
    try {
        return toml::parse("v = " + value);
    } catch (const toml::parse_error&) {
        toml::table fallback;
        fallback.insert("v", value);
        return fallback;
    }
}

void apply_override(toml::table& root, const std::string& assignment) {
    const auto eq = assignment.find('=');
    if (eq == std::string::npos || eq == 0)
        throw InputError("--set " + assignment + ": expected key=value, e.g. drive.vb=0.8");
    const std::string key = assignment.substr(0, eq);
    toml::table parsed = parse_override_value(assignment.substr(eq + 1));
    if (parsed.get("v")->is_table())
        throw InputError("--set " + assignment + ": a table would replace the whole [" + key +
                         "] of the scene; set its keys one at a time, e.g. --set " + key +
                         ".radius=1");

    toml::table* table = &root;
    std::size_t start = 0;
    for (std::size_t dot; (dot = key.find('.', start)) != std::string::npos; start = dot + 1) {
        const std::string part = key.substr(start, dot - start);
        if (!table->contains(part)) table->insert(part, toml::table{});
        table = table->get(part)->as_table();
        if (table == nullptr)
            throw InputError("--set " + key + ": '" + part + "' is a value, not a table");
    }
    table->insert_or_assign(key.substr(start), std::move(*parsed.get("v")));
}

void collect_leaf_keys(const toml::table& table, const std::string& prefix,
                       std::vector<std::string>& out) {
    for (const auto& [key, node] : table) {
        const std::string path =
            prefix.empty() ? std::string(key.str()) : prefix + "." + std::string(key.str());
        if (const auto* sub = node.as_table())
            collect_leaf_keys(*sub, path, out);
        else
            out.push_back(path);
    }
}

} // namespace

SceneReader::SceneReader(const std::string& text, std::string source,
                         const std::vector<std::string>& overrides)
    : impl_(std::make_unique<Impl>()), source_(std::move(source)) {
    try {
        impl_->table = toml::parse(text, source_);
    } catch (const toml::parse_error& e) {
        const auto& where = e.source().begin;
        throw InputError(source_ + ":" + std::to_string(where.line) + ":" +
                         std::to_string(where.column) +
                         ": not valid TOML: " + std::string(e.description()));
    }
    for (const auto& assignment : overrides) {
        apply_override(impl_->table, assignment);
        impl_->override_keys.push_back(assignment.substr(0, assignment.find('=')));
    }
}

std::vector<std::string> SceneReader::unread_overrides() const {
    std::vector<std::string> unread;
    for (const std::string& key : impl_->override_keys)
        if (impl_->read_keys.count(key) == 0) unread.push_back(key);
    return unread;
}

SceneReader SceneReader::from_file(const std::string& path,
                                   const std::vector<std::string>& overrides) {
    if (std::filesystem::is_directory(path))
        throw InputError(path + ": is a folder; give a scene file (TOML)");
    require_regular_file(path, "a scene file (TOML)");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path + ": cannot open the scene file");
    std::ostringstream text;
    text << in.rdbuf();
    return SceneReader(text.str(), path, overrides);
}

SceneReader::SceneReader(SceneReader&&) noexcept = default;
SceneReader& SceneReader::operator=(SceneReader&&) noexcept = default;
SceneReader::~SceneReader() = default;

namespace {
// 1e+300, not the 300 digits std::to_string gives.
std::string shortest_text(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%.10g", value);
    return text;
}
} // namespace

InputError SceneReader::error(const std::string& key, const std::string& message) const {
    return InputError(source_ + ": " + key + ": " + message);
}

bool SceneReader::has(const std::string& key) const {
    return static_cast<bool>(impl_->table.at_path(key));
}

double SceneReader::number(const std::string& key, double fallback, const Range& allowed) {
    impl_->read_keys.insert(key);
    const auto node = impl_->table.at_path(key);
    if (!node) return fallback;
    if (!node.is_number())
        throw error(key,
                    "expected a number " + allowed.describe() + ", got " + type_name(*node.node()));
    const double value = node.value<double>().value();
    if (!allowed.contains(value))
        throw error(key, "value " + shortest_text(value) + " is outside the allowed range " +
                             allowed.describe());
    return value;
}

long SceneReader::integer(const std::string& key, long fallback, long min, long max) {
    impl_->read_keys.insert(key);
    const auto node = impl_->table.at_path(key);
    if (!node) return fallback;
    const std::string allowed =
        "an integer in [" + std::to_string(min) + ", " + std::to_string(max) + "]";
    if (!node.is_integer())
        throw error(key, "expected " + allowed + ", got " + type_name(*node.node()));
    const auto value = node.value<long>().value();
    if (value < min || value > max)
        throw error(key, "value " + std::to_string(value) + " is not " + allowed);
    return value;
}

bool SceneReader::boolean(const std::string& key, bool fallback) {
    impl_->read_keys.insert(key);
    const auto node = impl_->table.at_path(key);
    if (!node) return fallback;
    if (!node.is_boolean())
        throw error(key, "expected true or false, got " + type_name(*node.node()));
    return node.value<bool>().value();
}

std::string SceneReader::text(const std::string& key, const std::string& fallback,
                              const std::vector<std::string>& allowed) {
    impl_->read_keys.insert(key);
    const auto node = impl_->table.at_path(key);
    std::string value = fallback;
    if (node) {
        if (!node.is_string())
            throw error(key, "expected a string, got " + type_name(*node.node()));
        value = node.value<std::string>().value();
    }
    if (allowed.empty()) return value;
    for (const auto& option : allowed)
        if (option == value) return value;
    throw error(key, "'" + value + "' is not one of: " + comma_list(allowed));
}

std::vector<double> SceneReader::numbers(const std::string& key, const Range& allowed) {
    impl_->read_keys.insert(key);
    const auto node = impl_->table.at_path(key);
    std::vector<double> values;
    if (!node) return values;
    const auto* array = node.as_array();
    if (array == nullptr)
        throw error(key, "expected an array of numbers, got " + type_name(*node.node()));
    for (const auto& element : *array) {
        if (!element.is_number())
            throw error(key, "expected an array of numbers, found " + type_name(element));
        const double value = element.value<double>().value();
        if (!allowed.contains(value))
            throw error(key, "element " + shortest_text(value) + " is outside the allowed range " +
                                 allowed.describe());
        values.push_back(value);
    }
    return values;
}

std::string comma_list(const std::vector<std::string>& words) {
    std::string list;
    for (const std::string& word : words)
        list += (list.empty() ? "" : ", ") + word;
    return list;
}

void SceneReader::skip(const std::string& table) {
    impl_->skipped_tables.insert(table);
}

void SceneReader::explain_if_unread(const std::string& key, std::string reason) {
    impl_->unread_reasons[key] = std::move(reason);
}

void SceneReader::finish() const {
    std::vector<std::string> keys;
    collect_leaf_keys(impl_->table, "", keys);
    for (const auto& key : keys) {
        if (impl_->read_keys.count(key) != 0) continue;
        const std::string top = key.substr(0, key.find('.'));
        if (impl_->skipped_tables.count(top) != 0) continue;
        if (const auto reason = impl_->unread_reasons.find(key);
            reason != impl_->unread_reasons.end())
            throw error(key, reason->second);
        const std::vector<std::string> known(impl_->read_keys.begin(), impl_->read_keys.end());
        const auto nearest = nearest_word(key, known);
        throw error(key, "unknown key" + (nearest ? "; did you mean " + *nearest + "?" : "") +
                             " (see docs/scene-keys.md for the keys a scene may set)");
    }
}

std::string SceneReader::text_of_tables(const std::vector<std::string>& tables) const {
    toml::table chosen;
    for (const std::string& name : tables)
        if (const toml::node* node = impl_->table.get(name)) chosen.insert(name, *node);
    if (chosen.empty()) return {};
    std::ostringstream out;
    out << chosen;
    return out.str();
}

} // namespace granclock
