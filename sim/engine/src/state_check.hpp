// The check of a state loaded from a file (a checkpoint to resume from) before the
// simulator trusts it: a damaged state would fly through walls or stall the run instead
// of being refused.
#pragma once

#include "granclock/engine_types.hpp"
#include "granclock/system.hpp"

namespace granclock::detail {

// Throws InputError naming the first bad sphere: a value not finite, a sphere outside the
// box or across the divider outside the hole, two spheres overlapping beyond round-off,
// or species counts other than the system's. `floor_height` is the floor's z at the
// state's time.
void check_state(const System& system, const EngineState& state, double floor_height);

} // namespace granclock::detail
