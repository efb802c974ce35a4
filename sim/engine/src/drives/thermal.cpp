// A thermal wall at z = 0: each sphere that hits it is re-emitted from a wall Maxwellian
// at temperature T (for comparisons with other event-driven codes).
#include "../floor_drive.hpp"
#include "../placement.hpp"

#include <cmath>

namespace granclock::detail {
namespace {

class ThermalFloor final : public FloorDrive {
  public:
    explicit ThermalFloor(const System& s) : temperature_(s.drive.temperature()) {}
    // Flux-weighted normal speed, Gaussian tangential components.
    double collide(Vec3& v, double, const FloorHit& hit, std::mt19937_64& rng) const override {
        const double spread = std::sqrt(temperature_ / hit.mass);
        v[0] = spread * standard_normal(rng);
        v[1] = spread * standard_normal(rng);
        v[2] = spread * std::sqrt(-2.0 * std::log(1.0 - uniform01(rng)));
        return 1.0;
    }

  private:
    double temperature_;
};

} // namespace

std::unique_ptr<FloorDrive> make_thermal_floor(const System& system) {
    return std::make_unique<ThermalFloor>(system);
}

} // namespace granclock::detail
