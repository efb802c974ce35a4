// A saw-tooth floor: it rises at v_b from z = 0 to the amplitude A, then drops back at
// once, with period A / v_b.
#include "piecewise_linear.hpp"

namespace granclock::detail {
namespace {

class SawToothFloor final : public PiecewiseLinearFloor {
  public:
    explicit SawToothFloor(const System& s)
        : PiecewiseLinearFloor({{0.0, s.drive.period(), 0.0, s.drive.floor_speed()}},
                               s.drive.period(), s.drive.amplitude()) {}
};

} // namespace

std::unique_ptr<FloorDrive> make_saw_tooth_floor(const System& system) {
    return std::make_unique<SawToothFloor>(system);
}

} // namespace granclock::detail
