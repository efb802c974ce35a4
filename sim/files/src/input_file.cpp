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

} // namespace granclock
