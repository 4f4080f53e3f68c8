#pragma once
// Plausibility of consecutive joint reports: between two reports of the controller no joint
// can move farther than its speed limit (the arm model's URDF velocity) allows in the time
// between them. A larger jump is no motion the arm can make, so the report cannot be trusted
// (a corrupted reply, another client moving the arm, a controller fault).

#include <Eigen/Core>
#include <chrono>
#include <optional>
#include <string>
#include <vector>

namespace gv2r::hw::realman {

class JointJumpCheck {
 public:
  using Clock = std::chrono::steady_clock;

  /// `velocity_rad_s`: each joint's speed limit. A joint may move velocity * max(dt,
  /// min_interval_s) * factor + slack_rad between two reports (factor and slack absorb the
  /// timing jitter of the reports and encoder noise).
  explicit JointJumpCheck(Eigen::VectorXd velocity_rad_s, double factor = 1.5,
                          double slack_rad = 0.01);

  /// The problem when `joint_rad` (reported at `at`) jumps too far from the previous report,
  /// "" otherwise; `names` label the joints in the message. The report becomes the reference
  /// for the next one when it passes.
  std::string check(const Eigen::VectorXd& joint_rad, Clock::time_point at, double min_interval_s,
                    const std::vector<std::string>& names);
  /// Forgets the previous report (after a move whose duration the client does not time, e.g. a
  /// blocking movej, or a stop).
  void reset() { previous_.reset(); }

 private:
  struct Report {
    Eigen::VectorXd joint_rad;
    Clock::time_point at;
  };
  Eigen::VectorXd velocity_rad_s_;
  double factor_;
  double slack_rad_;
  std::optional<Report> previous_;
};

}  // namespace gv2r::hw::realman
