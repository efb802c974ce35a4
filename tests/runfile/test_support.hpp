// Shared helpers of the run file tests: the scratch folder (support/), a scene that sets every key,
// and engine states filled with awkward values.
#pragma once

#include "granclock/runfile.hpp"

#include "scratch_folder.hpp"

#include <functional>
#include <string>

namespace granclock::test {

// Every key the simulator reads, none at its default.
extern const char* const kAllKeysScene;

RunHeader make_header(const std::string& scene_text = kAllKeysScene);
// A state of `particles` spheres with random values, infinities among them, an RNG
// state taken from a real std::mt19937_64 and distinct event counts.
EngineState make_state(std::size_t particles, double time, unsigned seed);
Counts make_counts(double time);

// What `action` printed on stderr (file descriptor 2, so HDF5's C output is caught too).
std::string captured_stderr(const std::function<void()>& action);

bool same_bits(const std::vector<double>& a, const std::vector<double>& b);

} // namespace granclock::test
