// Output names whose extension says the format: a file is written in the format its name
// says, or refused before any work is done.
#pragma once

#include "granclock/errors.hpp"

#include <algorithm>
#include <cctype>
#include <initializer_list>
#include <string>

namespace granclock::cli {

// Whether `path` ends in `extension` (".png"), in any case.
inline bool has_extension(const std::string& path, const std::string& extension) {
    if (path.size() < extension.size()) return false;
    return std::equal(extension.rbegin(), extension.rend(), path.rbegin(), [](char a, char b) {
        return std::tolower(static_cast<unsigned char>(a)) ==
               std::tolower(static_cast<unsigned char>(b));
    });
}

// Throws InputError unless `path` ends in one of `allowed`: "--out x.pdf: a still is
// written as .png".
inline void require_extension(const std::string& option, const std::string& path,
                              const std::string& what, std::initializer_list<const char*> allowed) {
    std::string list;
    for (const char* extension : allowed) {
        if (has_extension(path, extension)) return;
        list += (list.empty() ? "" : " or ") + std::string(extension);
    }
    throw InputError(option + " " + path + ": " + what + " is written as " + list +
                     "; name the file so");
}

} // namespace granclock::cli
