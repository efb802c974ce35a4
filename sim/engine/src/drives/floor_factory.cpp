// The table of drives: adding one is a file in this folder and a line here.
#include "../floor_drive.hpp"

#include <array>

namespace granclock {
namespace {

constexpr std::array<const DriveInfo*, 5> kDrives{
    &detail::kZeroAmplitudeDrive, &detail::kSawToothDrive, &detail::kThermalDrive,
    &detail::kSinusoidalDrive,    &detail::kTriangleDrive,
};

} // namespace

namespace detail {
std::pair<std::string, std::string> check_stroke_below_ceiling(const System& s, double stroke,
                                                               std::string_view key) {
    const double room = s.container.height - 2 * s.max_radius();
    if (stroke < room) return {};
    return {std::string(key), "the stroke " + std::to_string(stroke) +
                                  " leaves no room below the ceiling; it must be below " +
                                  std::to_string(room)};
}
std::pair<std::string, std::string> check_amplitude_below_ceiling(const System& s) {
    return check_stroke_below_ceiling(s, s.drive.amplitude, "drive.amplitude");
}
} // namespace detail

std::span<const DriveInfo* const> drive_catalog() {
    return kDrives;
}

const DriveInfo& drive_info(DriveKind kind) {
    for (const DriveInfo* drive : kDrives)
        if (drive->kind == kind) return *drive;
    return *kDrives.front(); // unreachable: every DriveKind has a row
}

const DriveInfo* find_drive(std::string_view name) {
    for (const DriveInfo* drive : kDrives)
        if (drive->name == name) return drive;
    return nullptr;
}

} // namespace granclock
