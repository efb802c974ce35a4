// The zero-amplitude limit of the saw-tooth (the default): the floor stays at z = 0, and
// every hit gives the kick of a floor rising at v_b.
#include "../floor_drive.hpp"

namespace granclock::detail {
namespace {

class ZeroAmplitudeFloor final : public FloorDrive {
  public:
    explicit ZeroAmplitudeFloor(const System& s) : speed_(s.drive.floor_speed()) {}
    double collide(Vec3& v, double e, const FloorHit&, std::mt19937_64&) const override {
        return moving_floor_bounce(v, e, speed_);
    }

  private:
    double speed_;
};

} // namespace

std::unique_ptr<FloorDrive> make_zero_amplitude_floor(const System& system) {
    return std::make_unique<ZeroAmplitudeFloor>(system);
}

} // namespace granclock::detail
