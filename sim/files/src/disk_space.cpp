#include "granclock/disk_space.hpp"

#include "granclock/errors.hpp"

#include <sys/resource.h>
#include <sys/statvfs.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>

namespace granclock {
namespace fs = std::filesystem;

std::string folder_of(const std::string& file) {
    const fs::path folder = fs::path(file).parent_path();
    return folder.empty() ? "." : folder.string();
}

std::string Room::shortage(const std::string& file) const {
    return size_limited ? file + ": the file size limit of this process is reached"
                        : folder_of(file) + ": the disk is full";
}

Room room_for(const std::string& file) {
    const fs::path folder = folder_of(file);
    struct statvfs disk {};
    if (statvfs(folder.c_str(), &disk) != 0)
        throw RunError(folder.string() + ": cannot read how much space the disk has left");
    Room room{static_cast<std::uint64_t>(disk.f_bavail) * disk.f_frsize, false};
    struct rlimit limit {};
    if (getrlimit(RLIMIT_FSIZE, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY) {
        std::error_code missing;
        const std::uint64_t size = fs::exists(file) ? fs::file_size(file, missing) : 0;
        const std::uint64_t allowed = static_cast<std::uint64_t>(limit.rlim_cur);
        const std::uint64_t left = allowed > size ? allowed - size : 0;
        if (left < room.bytes) room = {left, true};
    }
    return room;
}

std::string describe_bytes(std::uint64_t bytes) {
    static constexpr const char* kUnits[] = {"bytes", "KiB", "MiB", "GiB", "TiB", "PiB"};
    double value = static_cast<double>(bytes);
    std::size_t unit = 0;
    while (value >= 1024 && unit + 1 < std::size(kUnits)) {
        value /= 1024;
        ++unit;
    }
    char text[32];
    std::snprintf(text, sizeof text, unit == 0 ? "%.0f %s" : "%.1f %s", value, kUnits[unit]);
    return text;
}

} // namespace granclock
