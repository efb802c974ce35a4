// The table of drives: adding one is a file in this folder and a line here.
#include "../floor_drive.hpp"

#include <array>

namespace granclock {
namespace {

constexpr std::array<const DriveInfo*, 3> kDrives{
    &detail::kZeroAmplitudeDrive,
    &detail::kSawToothDrive,
    &detail::kThermalDrive,
};

} // namespace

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
