// Reading scene files: every key that any part of granclock understands is read
// through a SceneReader, which remembers what was read so that finish() can refuse
// the keys nobody asked for. Errors name the file, the key and what is allowed.
#pragma once

#include "granclock/errors.hpp"

#include <memory>
#include <string>
#include <vector>

namespace granclock {

// A closed interval of allowed values; open ends are expressed with the flags.
struct Range {
    double min = -1e300;
    double max = 1e300;
    bool min_open = false; // true: min itself is not allowed
    bool max_open = false;
    std::string describe() const;
    bool contains(double v) const;
};

constexpr Range positive() {
    return {0.0, 1e300, true, false};
}
constexpr Range non_negative() {
    return {0.0, 1e300, false, false};
}
constexpr Range unit_interval() {
    return {0.0, 1.0, false, false};
}

// Words separated by commas, for the lists of what is allowed in error messages.
std::string comma_list(const std::vector<std::string>& words);

class SceneReader {
  public:
    // Parses the TOML text; `source` names it in errors (a path, or "<embedded>").
    // Each override is "dotted.key=value", value in TOML syntax (bare words are strings).
    SceneReader(const std::string& text, std::string source,
                const std::vector<std::string>& overrides = {});
    static SceneReader from_file(const std::string& path,
                                 const std::vector<std::string>& overrides = {});
    SceneReader(SceneReader&&) noexcept;
    SceneReader& operator=(SceneReader&&) noexcept;
    ~SceneReader();

    double number(const std::string& key, double fallback, const Range& allowed = {});
    long integer(const std::string& key, long fallback, long min, long max);
    bool boolean(const std::string& key, bool fallback);
    std::string text(const std::string& key, const std::string& fallback,
                     const std::vector<std::string>& allowed = {});
    std::vector<double> numbers(const std::string& key, const Range& allowed = {});
    bool has(const std::string& key) const;

    // Marks a whole table as someone else's, e.g. [camera] for a command that draws nothing.
    void skip(const std::string& table);
    // Why `key` is refused if nobody reads it, in place of "unknown key" (a key that
    // belongs to another choice, say).
    void explain_if_unread(const std::string& key, std::string reason);
    // Throws InputError naming the first key that nobody read.
    void finish() const;

    // An InputError for `key` of this scene: "<source>: <key>: <message>".
    InputError error(const std::string& key, const std::string& message) const;

    const std::string& source() const { return source_; }
    // The keys of the overrides that nothing has read so far: for a command that reads
    // only some tables of a stored scene, and so cannot finish() it.
    std::vector<std::string> unread_overrides() const;
    // The scene text of the given top-level tables, with the overrides applied, as TOML
    // (those the scene has; empty if none).
    std::string text_of_tables(const std::vector<std::string>& tables) const;

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
    std::string source_;
};

} // namespace granclock
