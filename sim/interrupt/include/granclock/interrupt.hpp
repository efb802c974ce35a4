#pragma once

namespace granclock {

// Ctrl-C: while an InterruptGuard lives, SIGINT and SIGTERM only set a flag that the
// simulation loop polls with interrupted(), so that the run stops and the movie is
// finished properly. A second signal ends the process as usual.
class InterruptGuard {
  public:
    InterruptGuard();
    ~InterruptGuard();
    InterruptGuard(const InterruptGuard&) = delete;
    InterruptGuard& operator=(const InterruptGuard&) = delete;
};
bool interrupted();

} // namespace granclock
