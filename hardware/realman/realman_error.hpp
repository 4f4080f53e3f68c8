#pragma once
// Errors of the RealMan client. Both derive from RealmanError (a std::runtime_error), so a
// caller can catch one type; the message always names the command concerned.

#include <stdexcept>
#include <string>

namespace gv2r::hw::realman {

class RealmanError : public std::runtime_error {
 public:
  explicit RealmanError(const std::string& message) : std::runtime_error(message) {}
};

/// The controller link failed or the controller reported an error: reply timeout, lost
/// connection, malformed reply, arm_err/sys_err, a refused command. The client has attempted
/// set_arm_stop and will send no further motion command (the fault is latched).
class RealmanFault : public RealmanError {
 public:
  explicit RealmanFault(const std::string& message) : RealmanError(message) {}
};

/// A motion or plan the client-side safety limits refuse (joint limit, speed cap, per-period
/// step cap, workspace box). Nothing of the refused motion was sent.
class SafetyViolation : public RealmanError {
 public:
  explicit SafetyViolation(const std::string& message) : RealmanError(message) {}
};

}  // namespace gv2r::hw::realman
