#include "granclock/atomic_file.hpp"

#include <string_view>

#include "granclock/errors.hpp"

#include <filesystem>

namespace granclock {
namespace fs = std::filesystem;

std::string partial_path(const std::string& final_path) {
    return final_path + ".partial";
}

std::string final_path_of(const std::string& path) {
    constexpr std::string_view kSuffix = ".partial";
    const bool partial = path.size() > kSuffix.size() && path.ends_with(kSuffix);
    return partial ? path.substr(0, path.size() - kSuffix.size()) : path;
}

void make_parent_folders(const std::string& final_path) {
    const fs::path parent = fs::path(final_path).parent_path();
    if (parent.empty()) return;
    std::error_code error;
    fs::create_directories(parent, error);
    if (error)
        throw RunError(final_path + ": cannot make the folder " + parent.string() + " (" +
                       error.message() + ")");
}

void commit_file(const std::string& partial, const std::string& final_path) {
    std::error_code error;
    fs::rename(partial, final_path, error);
    if (error)
        throw RunError(partial + ": cannot rename it to " + final_path + " (" + error.message() +
                       ")");
}

void discard_file(const std::string& partial) noexcept {
    std::error_code ignored;
    fs::remove(partial, ignored);
}

void write_atomically(const std::string& final_path,
                      const std::function<void(const std::string& partial)>& fill) {
    make_parent_folders(final_path);
    const std::string partial = partial_path(final_path);
    try {
        fill(partial);
        commit_file(partial, final_path);
    } catch (...) {
        discard_file(partial);
        throw;
    }
}

} // namespace granclock
