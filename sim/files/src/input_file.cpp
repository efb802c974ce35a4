#include "granclock/input_file.hpp"

#include "granclock/errors.hpp"

#include <filesystem>

namespace granclock {

void require_regular_file(const std::string& path, std::string_view expected) {
    namespace fs = std::filesystem;
    std::error_code error;
    const fs::file_status status = fs::status(path, error);
    if (error || !fs::exists(status) || fs::is_regular_file(status)) return;
    throw InputError(path + ": not a regular file; give " + std::string(expected));
}

namespace {

namespace fs = std::filesystem;

// Whether two given paths name one file: by identity when both exist, else by their
// normal form (outputs not written yet).
bool same_file(const std::string& a, const std::string& b) {
    std::error_code error;
    if (fs::exists(a, error) && fs::exists(b, error)) return fs::equivalent(a, b, error);
    // Absolute first: a relative path with no existing part stays as it is spelled.
    return fs::weakly_canonical(fs::absolute(a), error) ==
           fs::weakly_canonical(fs::absolute(b), error);
}

} // namespace

void require_separate_outputs(const std::vector<NamedPath>& inputs,
                              const std::vector<NamedPath>& outputs) {
    for (std::size_t k = 0; k < outputs.size(); ++k) {
        const NamedPath& out = outputs[k];
        if (out.path.empty()) continue;
        for (const NamedPath& in : inputs)
            if (!in.path.empty() && same_file(out.path, in.path))
                throw InputError(out.path + ": " + out.name + " would overwrite the " + in.name +
                                 " it reads (" + in.path + "); write it elsewhere");
        for (std::size_t j = 0; j < k; ++j)
            if (!outputs[j].path.empty() && same_file(out.path, outputs[j].path))
                throw InputError(out.path + ": " + out.name + " and " + outputs[j].name +
                                 " name the same file; give each its own");
    }
}

} // namespace granclock
