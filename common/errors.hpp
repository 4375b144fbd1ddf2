#pragma once
// Error kinds that the program maps to exit codes: bad input is 2, an unstable simulation 3, anything else 1.
#include <stdexcept>
#include <string>

namespace tsesim {

// Bad input that is not a config file: a command-line value, an impossible geometry, an operating point that
// cannot exist. The message names the offending quantity and what was expected.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A simulation that left its stability limits. The message carries the diagnosis.
class UnstableRunError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

inline constexpr int kExitInputError = 2;
inline constexpr int kExitUnstable = 3;

}  // namespace tsesim
