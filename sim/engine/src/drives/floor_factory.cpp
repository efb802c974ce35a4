// The engine part of each drive of the drive table (granclock/drives.hpp), by kind:
// adding a drive is a file in this folder and a line here.
#include "../floor_drive.hpp"

#include <array>
#include <stdexcept>
#include <utility>

namespace granclock::detail {
namespace {

constexpr std::array<std::pair<DriveKind, FloorFactory>, 5> kFloors{{
    {DriveKind::ZeroAmplitude, make_zero_amplitude_floor},
    {DriveKind::SawTooth, make_saw_tooth_floor},
    {DriveKind::Thermal, make_thermal_floor},
    {DriveKind::Sinusoidal, make_sinusoidal_floor},
    {DriveKind::Triangle, make_triangle_floor},
}};

} // namespace

std::unique_ptr<FloorDrive> make_floor_drive(const System& system) {
    for (const auto& [kind, make] : kFloors)
        if (kind == system.drive.kind()) return make(system);
    throw std::logic_error("a DriveKind without an engine part");
}

} // namespace granclock::detail
