// The two kinds of failure the command line tells apart (exit codes 2 and 1).
#pragma once

#include <stdexcept>

namespace granclock {

// Bad input from the user (scene, flag, file): exit code 2.
class InputError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

// A run that started but could not go on (e.g. inelastic collapse): exit code 1.
class RunError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

// A file whose stored bytes are not what was written (a checksum that does not match, a
// chunk its index lost): what is damaged cannot be continued or trusted.
class DamagedFile : public RunError {
  public:
    using RunError::RunError;
};

// A run given up between two rebase boundaries, on request (a stop that could not wait
// for the next boundary): its last checkpoint is what it resumes from.
class RunAbandoned : public RunError {
  public:
    using RunError::RunError;
};

} // namespace granclock
