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

constexpr DriveParameter kParameters[] = {
    // V_b, the floor speed in units of sqrt(4 g r1)
    {"drive.vb", &Drive::vb, 0.72, true, 0, kFastestFloor},
};

} // namespace

const DriveInfo kZeroAmplitudeDrive{
    DriveKind::ZeroAmplitude,       "zero-amplitude", kParameters, no_system_check,
    make_floor<ZeroAmplitudeFloor>, nullptr,
};

} // namespace granclock::detail
