// The engine part of a floor drive: where the floor is, when a falling sphere meets it,
// and what the hit does to the sphere. Times are local (from the engine's time origin).
#pragma once

#include "geometry.hpp"
#include "granclock/drives.hpp"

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

// For the rows of the drive table: a drive with no check beyond its own keys, and the
// factory of a FloorDrive class constructed from the System.
inline std::pair<std::string, std::string> no_system_check(const System&) {
    return {};
}
// The floor at the top of its stroke must leave room for the largest sphere below the
// ceiling; `key` names the scene key that sets the stroke.
std::pair<std::string, std::string> check_stroke_below_ceiling(const System& s, double stroke,
                                                               std::string_view key);
// The same for a floor whose stroke is its amplitude (the saw-tooth, the triangle).
std::pair<std::string, std::string> check_amplitude_below_ceiling(const System& s);
template <class Floor>
std::unique_ptr<FloorDrive> make_floor(const System& system) {
    return std::make_unique<Floor>(system);
}

// Each drive's row, defined in its own file under drives/.
extern const DriveInfo kZeroAmplitudeDrive;
extern const DriveInfo kSawToothDrive;
extern const DriveInfo kThermalDrive;
extern const DriveInfo kSinusoidalDrive;
extern const DriveInfo kTriangleDrive;

} // namespace granclock::detail
