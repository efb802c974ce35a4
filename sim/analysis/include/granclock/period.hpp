// The oscillation period of a count series by autocorrelation, for strips of snapshots
// across one period. (summarize_populations counts crossings instead: cheap enough to
// run at every movie frame.)
#pragma once

#include <span>
#include <vector>

namespace granclock {

// The dominant period of x(t), t uniformly spaced: the highest autocorrelation in its
// second positive lobe (the first repeat), refined by a parabola through the
// three samples around it. Throws InputError when x does not oscillate.
double dominant_period(std::span<const double> t, std::span<const double> x);

// `count` equally spaced times across one period of x(t), starting at the last upward
// crossing of the mean that leaves a whole period before the series ends.
std::vector<double> one_period_times(std::span<const double> t, std::span<const double> x,
                                     int count);

} // namespace granclock
