// The physical system as every part of granclock sees it (docs/physics.md: units r1, m1,
// sqrt(r1/g)). Plain data only: the scene reader fills it, the simulator, the flux
// model and the renderer read it.
#pragma once

#include <array>
#include <cstdint>
#include <initializer_list>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

namespace granclock {

inline constexpr int kSmall = 0; // species index of the small spheres (paper's i = 1)
inline constexpr int kLarge = 1; // species index of the large spheres (paper's i = 2)

struct Species {
    double radius = 1.0;
    double mass = 1.0;
    int count = 0;
};

// Two compartments side by side along x, joined by a rectangular hole in a
// zero-thickness divider at x = compartment_width.
struct Container {
    double compartment_width = 50.0; // x extent of each compartment
    double depth = 50.0;             // y extent
    double height = 150.0;           // z of the closed ceiling
    double hole_width = 30.0;        // along y
    double hole_height = 30.0;       // along z
    double hole_center_y = 25.0;
    double hole_center_z = 50.0;

    double length() const { return 2.0 * compartment_width; }
    double divider_x() const { return compartment_width; }
    double hole_y_min() const { return hole_center_y - 0.5 * hole_width; }
    double hole_y_max() const { return hole_center_y + 0.5 * hole_width; }
    double hole_z_min() const { return hole_center_z - 0.5 * hole_height; }
    double hole_z_max() const { return hole_center_z + 0.5 * hole_height; }
    double floor_area() const { return compartment_width * depth; }
};

enum class DriveKind {
    ZeroAmplitude, // floor fixed at z = 0, every hit gives the saw-tooth kick (default)
    SawTooth,      // floor rises at v_b from 0 to A, then drops back at once
    Thermal,       // floor at z = 0 re-emits from a wall Maxwellian at temperature T
    Sinusoidal,    // floor at A (1 - cos omega t), peak speed A omega = v_b
    Triangle,      // floor rises at v_b from 0 to A, then falls back at v_b
};

// The parameters a drive may have. Each drive has some of them (its row in the drive
// table, granclock/drives.hpp, says which): a thermal floor has a temperature and no V_b.
enum class DriveValue { Vb, Amplitude, Temperature, Frequency };
inline constexpr int kDriveValueCount = 4;

// The paper's V_b, where it reports the clock (Fig. 2(a2)): the default of every drive
// that has a V_b.
inline constexpr double kPaperVb = 0.72;

// A drive and the values it has. Reading a value the drive does not have throws
// std::logic_error, so that no part of the program can take a default nobody set (the
// model, captions and titles ask speed_scale(), which says "none" for a thermal floor).
class Drive {
  public:
    // The paper's drive: the zero-amplitude floor at V_b = 0.72.
    Drive() : Drive(DriveKind::ZeroAmplitude, {{DriveValue::Vb, kPaperVb}}) {}
    // `values` must be the drive's own (make_drive in granclock/drives.hpp fills in the
    // defaults and checks them).
    Drive(DriveKind kind, std::initializer_list<std::pair<DriveValue, double>> values)
        : kind_(kind) {
        for (const auto& [which, value] : values)
            set(which, value);
    }

    DriveKind kind() const { return kind_; }
    bool has(DriveValue which) const { return values_[index(which)].has_value(); }
    double value(DriveValue which) const {
        const auto& v = values_[index(which)];
        if (!v) throw std::logic_error("this drive has no " + std::string(name(which)));
        return *v;
    }
    // Sets a value the drive has (the scene reader, a derived value such as the
    // sinusoid's frequency).
    void set(DriveValue which, double value) { values_[index(which)] = value; }

    double vb() const { return value(DriveValue::Vb); } // paper's V_b, units sqrt(4 g r1)
    double amplitude() const { return value(DriveValue::Amplitude); }
    double temperature() const { return value(DriveValue::Temperature); } // m1 g r1
    double frequency() const { return value(DriveValue::Frequency); }     // cycles per sqrt(r1/g)
    // The speed scale of the drive, V_b, or none for a floor that moves at no speed.
    std::optional<double> speed_scale() const { return values_[index(DriveValue::Vb)]; }

    double floor_speed() const { return 2.0 * vb(); }             // v_b in simulation units
    double period() const { return amplitude() / floor_speed(); } // of the SawTooth

    static const char* name(DriveValue which) {
        constexpr const char* kNames[kDriveValueCount] = {"V_b", "amplitude", "temperature",
                                                          "frequency"};
        return kNames[index(which)];
    }

  private:
    static int index(DriveValue which) { return static_cast<int>(which); }
    DriveKind kind_;
    std::array<std::optional<double>, kDriveValueCount> values_{};
};

struct Restitution {
    double particle = 0.9;          // particle-particle
    double wall = 0.9;              // particle-wall (floor, walls, divider, ceiling)
    double contact_duration = 1e-4; // t_c of the TC model; 0 switches it off
};

struct System {
    Container container;
    std::array<Species, 2> species{Species{1.0, 1.0, 380}, Species{2.0, 8.0, 20}};
    Restitution restitution;
    Drive drive;
    double gravity = 1.0;

    int particle_count() const { return species[0].count + species[1].count; }
    double max_radius() const;
};

inline double System::max_radius() const {
    return species[0].radius > species[1].radius ? species[0].radius : species[1].radius;
}

// How the first state is drawn (engine: initial placement).
struct InitialState {
    std::array<double, 2> left_fraction{0.5, 0.5}; // share of each species put on the left
    double temperature = 1.0;                      // Maxwellian k_B T of the first velocities
    double fill_height = 0.0;                      // top of the placement region; 0 = automatic
    std::uint64_t seed = 1;
};

} // namespace granclock
