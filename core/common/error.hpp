#pragma once
// Error kinds that map to the command line's exit codes (see docs/architecture.md):
//   InputError      -> exit 2: bad input or usage; the message names the file/field.
//   HardwareFault   -> exit 4: the robot or its controller failed during a run; the message
//                      says whether the arm was stopped.
//   anything else   -> exit 1: internal error.
// A valid run whose answer is "no executable trajectory" is not an error: commands return 3.

#include <stdexcept>
#include <string>

namespace gv2r::core {

/// Bad user input (file, field or option). The message is one line and names what is wrong.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

/// A fault of the robot hardware or its link (controller error, lost or garbled replies, an
/// exception while the arm was moving). The message says whether set_arm_stop was
/// acknowledged and, when it was not, tells the operator to use the emergency stop.
class HardwareFault : public std::runtime_error {
 public:
  explicit HardwareFault(const std::string& message) : std::runtime_error(message) {}
};

/// Throws InputError(message) when the condition does not hold.
inline void require_input(bool condition, const std::string& message) {
  if (!condition) throw InputError(message);
}

}  // namespace gv2r::core
