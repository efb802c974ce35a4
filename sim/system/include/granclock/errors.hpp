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

} // namespace granclock
