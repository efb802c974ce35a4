// The table of drives: adding one is a row here and its engine part (docs/drives.md).
#include "granclock/drives.hpp"

#include <array>
#include <cstdio>
#include <numbers>
#include <stdexcept>

namespace granclock {
namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;

DriveProblem no_system_check(const System&) {
    return {};
}

// The floor at the top of its stroke must leave room for the largest sphere below the
// ceiling; `key` names the scene key that sets the stroke.
DriveProblem check_stroke_below_ceiling(const System& s, double stroke, std::string_view key) {
    const double room = s.container.height - 2 * s.max_radius();
    if (stroke < room) return {};
    return {std::string(key), "the stroke " + std::to_string(stroke) +
                                  " leaves no room below the ceiling; it must be below " +
                                  std::to_string(room)};
}

// A floor whose stroke is its amplitude (the saw-tooth, the triangle).
DriveProblem check_amplitude_below_ceiling(const System& s) {
    return check_stroke_below_ceiling(s, s.drive.amplitude(), "drive.amplitude");
}

// The sinusoid moves between 0 and 2A.
DriveProblem check_sinusoid_below_ceiling(const System& s) {
    return check_stroke_below_ceiling(s, 2 * s.drive.amplitude(), "drive.amplitude");
}

// The sinusoid's frequency, when given, fixes V_b = A omega / 2; else V_b fixes it.
void derive_sinusoid_speed(Drive& d) {
    if (d.frequency() > 0)
        d.set(DriveValue::Vb, 0.5 * d.amplitude() * kTwoPi * d.frequency());
    else
        d.set(DriveValue::Frequency, d.floor_speed() / (kTwoPi * d.amplitude()));
}

constexpr DriveParameter kZeroAmplitudeKeys[] = {
    {"drive.vb", DriveValue::Vb,
     "V_b, the speed of the floor's kick (v_b = 2 V_b); 0: a fixed floor", kPaperVb, true, 0,
     kFastestFloor},
};
constexpr DriveParameter kSawToothKeys[] = {
    {"drive.vb", DriveValue::Vb, "V_b, the floor's rising speed", kPaperVb, false, 0,
     kFastestFloor},
    {"drive.amplitude", DriveValue::Amplitude,
     "A, the stroke, below the ceiling less a large diameter; period A / v_b", 0.1, false,
     kSmallestLinearStroke},
};
constexpr DriveParameter kThermalKeys[] = {
    {"drive.temperature", DriveValue::Temperature, "k_B T of the wall, in m1 g r1", 1.0, false},
};
constexpr DriveParameter kSinusoidalKeys[] = {
    {"drive.vb", DriveValue::Vb,
     "V_b, the peak speed A omega = 2 V_b; not together with drive.frequency", kPaperVb, false, 0,
     kFastestFloor},
    {"drive.amplitude", DriveValue::Amplitude,
     "A: the floor moves as A (1 - cos omega t), 2A below the ceiling less a large diameter", 0.1,
     false, kSmallestSinusoidStroke},
    {"drive.frequency", DriveValue::Frequency,
     "f = omega / 2 pi, cycles per sqrt(r1/g); given, it sets V_b = pi f A; 0: set by drive.vb",
     0.0, true, 0, 1e300, true},
};
constexpr DriveParameter kTriangleKeys[] = {
    {"drive.vb", DriveValue::Vb, "V_b, the floor's speed up and down", kPaperVb, false, 0,
     kFastestFloor},
    {"drive.amplitude", DriveValue::Amplitude,
     "A, the stroke, below the ceiling less a large diameter; period 2A / v_b; 0: the limit "
     "of vanishing amplitude",
     0.1, true, kSmallestLinearStroke},
};

constexpr DriveInfo kZeroAmplitude{DriveKind::ZeroAmplitude, "zero-amplitude", kZeroAmplitudeKeys,
                                   no_system_check, nullptr};
constexpr DriveInfo kSawTooth{DriveKind::SawTooth, "saw-tooth", kSawToothKeys,
                              check_amplitude_below_ceiling, nullptr};
constexpr DriveInfo kThermal{DriveKind::Thermal, "thermal", kThermalKeys, no_system_check, nullptr};
constexpr DriveInfo kSinusoidal{DriveKind::Sinusoidal, "sinusoidal", kSinusoidalKeys,
                                check_sinusoid_below_ceiling, derive_sinusoid_speed};
constexpr DriveInfo kTriangle{DriveKind::Triangle, "triangle", kTriangleKeys,
                              check_amplitude_below_ceiling, nullptr};

constexpr std::array<const DriveInfo*, 5> kDrives{&kZeroAmplitude, &kSawTooth, &kThermal,
                                                  &kSinusoidal, &kTriangle};

} // namespace

std::span<const DriveInfo* const> drive_catalog() {
    return kDrives;
}

const DriveInfo& drive_info(DriveKind kind) {
    for (const DriveInfo* drive : kDrives)
        if (drive->kind == kind) return *drive;
    throw std::logic_error("a DriveKind without a row in the drive table");
}

const DriveInfo* find_drive(std::string_view name) {
    for (const DriveInfo* drive : kDrives)
        if (drive->name == name) return drive;
    return nullptr;
}

std::string describe_drive(const Drive& drive, const char* number_format, TextStyle style) {
    char number[64];
    const bool markup = style == TextStyle::Markup;
    if (const auto vb = drive.speed_scale()) {
        std::snprintf(number, sizeof number, number_format, *vb);
        return (markup ? "<i>V</i><sub>b</sub> = " : "V_b = ") + std::string(number);
    }
    std::snprintf(number, sizeof number, number_format, drive.temperature());
    return std::string(drive_info(drive.kind()).name) + (markup ? ", <i>T</i> = " : ", T = ") +
           number;
}

Drive make_drive(DriveKind kind, std::initializer_list<std::pair<DriveValue, double>> values) {
    const DriveInfo& info = drive_info(kind);
    Drive drive(kind, {});
    for (const DriveParameter& p : info.parameters)
        drive.set(p.value, p.fallback);
    for (const auto& [which, value] : values) {
        if (!drive.has(which))
            throw std::logic_error(std::string(info.name) + " has no " + Drive::name(which));
        drive.set(which, value);
    }
    if (info.derive) info.derive(drive);
    return drive;
}

} // namespace granclock
