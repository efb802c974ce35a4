// A saw-tooth floor: it rises at v_b from z = 0 to the amplitude A, then drops back at
// once, with period A / v_b.
#include "piecewise_linear.hpp"

namespace granclock::detail {
namespace {

class SawToothFloor final : public PiecewiseLinearFloor {
  public:
    explicit SawToothFloor(const System& s)
        : PiecewiseLinearFloor({{0.0, s.drive.period(), 0.0, s.drive.floor_speed()}},
                               s.drive.period(), s.drive.amplitude) {}
};

constexpr DriveParameter kParameters[] = {
    // V_b, the floor's rising speed in units of sqrt(4 g r1)
    {"drive.vb", &Drive::vb, 0.72, false, 0, kFastestFloor},
    // A, the stroke; the period is A / v_b
    {"drive.amplitude", &Drive::amplitude, 0.1, false, kSmallestLinearStroke},
};

} // namespace

const DriveInfo kSawToothDrive{
    DriveKind::SawTooth,       "saw-tooth", kParameters, check_amplitude_below_ceiling,
    make_floor<SawToothFloor>, nullptr,
};

} // namespace granclock::detail
