// The engine part of a floor drive: where the floor is, when a falling sphere meets it,
// and what the hit does to the sphere. Times are local (from the engine's time origin).
#pragma once

#include "geometry.hpp"
#include "granclock/system.hpp"

#include <memory>

#include <random>

namespace granclock::detail {

// Where and when a sphere hits the floor: local time, its centre's z, radius and mass.
struct FloorHit {
    double now;
    double z;
    double radius;
    double mass;
};

class FloorDrive {
  public:
    virtual ~FloorDrive() = default;

    // Reach: the highest z the floor's surface gets to. Cells within a sphere radius of
    // it look for floor contacts.
    virtual double stroke() const { return 0.0; }
    // The time origin moved to `origin` (absolute): a drive with a phase keeps it exact.
    virtual void set_origin(double /*origin*/) {}
    virtual double height_at(double /*now*/) const { return 0.0; }
    // Prediction: the first tau in [0, horizon] (from local time `now`) at which a sphere
    // of radius r in flight m touches the floor; kNever if none.
    virtual double contact(const Motion& m, double r, double /*now*/, double /*horizon*/) const {
        return time_to_fall_to(m.p[2], m.v[2], m.g, r);
    }
    // How far ahead contact() must look for its answer to hold for the whole flight m:
    // the time after which the flight cannot meet the floor. A fixed floor lies at z = 0,
    // so a falling sphere has met it by the time its centre is one radius above that. A
    // moving floor's search costs more the longer it looks (measured: over a whole hop,
    // the sinusoidal floor ran 1.4 times slower), so it answers kNever: it is searched to
    // the cell's exit, and again after each crossing near it.
    virtual double met_by(const Motion& m, double r) const {
        return time_to_fall_to(m.p[2], m.v[2], m.g, r);
    }
    // Rule: the velocity after the hit, for the restitution `e` the TC model allows;
    // returns the coefficient it applied (1 where none applies).
    virtual double collide(Vec3& v, double e, const FloorHit& hit, std::mt19937_64& rng) const = 0;
};

// The rule of a floor moving up at speed u when hit: v' = (1 + e) u - e v.
inline double moving_floor_bounce(Vec3& v, double e, double u) {
    if (v[2] < u) v[2] = (1 + e) * u - e * v[2];
    return e;
}

// The engine part of each drive, made from the System; one factory each, defined in its
// own file under drives/, and found by kind in drives/floor_factory.cpp.
using FloorFactory = std::unique_ptr<FloorDrive> (*)(const System& system);
std::unique_ptr<FloorDrive> make_zero_amplitude_floor(const System& system);
std::unique_ptr<FloorDrive> make_saw_tooth_floor(const System& system);
std::unique_ptr<FloorDrive> make_thermal_floor(const System& system);
std::unique_ptr<FloorDrive> make_sinusoidal_floor(const System& system);
std::unique_ptr<FloorDrive> make_triangle_floor(const System& system);

// The engine part of the system's drive.
std::unique_ptr<FloorDrive> make_floor_drive(const System& system);

} // namespace granclock::detail
