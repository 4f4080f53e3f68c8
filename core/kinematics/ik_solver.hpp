#pragma once
// Damped least-squares inverse kinematics for a KinematicChain with joint limits: each step
// solves J dq = e with damping (J^T (J J^T + lambda^2 I)^-1 e), adds a null-space pull towards
// mid-range (the RM75's redundant 7th DoF), caps the step, and clamps to the limits; joints
// pinned at a limit and pushed outward are frozen for that step so the others take over.
// Warm-start by passing the previous frame's solution as the seed.
//
// Frames: targets are T_base_tip (the chain's tip, the TCP for the RM75 model).
// Units: metres, radians.

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/config/config.hpp"
#include "core/geometry/pose.hpp"
#include "core/kinematics/kinematic_chain.hpp"

namespace gv2r::core {

struct IkOptions {
  int max_iterations = 100;
  double damping = 0.02;                 ///< lambda (in metres / radians of task error)
  double convergence_position_m = 1e-6;  ///< stop when both errors are below these
  double convergence_rotation_rad = 1e-5;
  double max_step_rad = 0.3;       ///< largest joint change per iteration
  double nullspace_gain = 0.05;    ///< pull towards mid-range (fraction per step)
  double rotation_weight_m = 0.3;  ///< metres of error that equal one radian
  /// Feasibility back-check thresholds (the paper's 0.01 m / 0.40 rad).
  double backcheck_position_m = 0.01;
  double backcheck_rotation_rad = 0.40;

  /// Reads the `ik` section (see assets/config/default.yaml). Throws InputError.
  static IkOptions from_config(const Config& config);
  /// Member-wise (the defaults test compares from_config(defaults) with X{}).
  bool operator==(const IkOptions&) const = default;
};

struct IkResult {
  Eigen::VectorXd q;       ///< best joint vector found (always within the limits)
  bool converged = false;  ///< both convergence tolerances reached
  int iterations = 0;
  double position_error_m = 0.0;    ///< |p_target - p_fk(q)|
  double rotation_error_rad = 0.0;  ///< angle of R_target^T R_fk(q)
  /// The back-check: FK of q within backcheck_position_m / backcheck_rotation_rad of the target
  /// and every joint within its limits. Never true for a non-finite target or one beyond
  /// KinematicChain::reach_m().
  bool feasible = false;
  std::string infeasible_reason;  ///< why feasible is false, one line; empty when feasible
  /// false: the target is non-finite or beyond KinematicChain::reach_m(); no iteration ran and
  /// the errors are those of the seed.
  bool target_in_reach = true;
};

/// Mutable scratch space of the solver for one chain (one per thread). Construct once and
/// reuse: solving does not allocate.
class IkWorkspace {
 public:
  explicit IkWorkspace(const KinematicChain& chain);

 private:
  friend IkResult solve_ik(const KinematicChain&, const Pose&, const Eigen::VectorXd&,
                           const IkOptions&, IkWorkspace&);
  // dq for the task error in `error` with Jacobian J (rotation rows weighted): damped least
  // squares plus the null-space pull to mid-range, joints pushed out at a limit frozen, the
  // largest joint change capped at max_step_rad. Overwrites J's frozen columns.
  void limit_aware_step(double lambda2, double pull, double max_step_rad);
  // dq by damped least squares plus the null-space pull, with the frozen joints' columns of J
  // zeroed and no pull on them.
  void damped_step(double lambda2, double pull);
  // Freezes the joints at a limit that dq pushes further out (zeroing their columns of J);
  // true when it froze any.
  bool freeze_joints_pushed_out();
  std::vector<Pose> frames;
  std::vector<bool> frozen;
  Jacobian J;
  Eigen::VectorXd q, dq, null_step, lower, upper, mid;
  Eigen::Matrix<double, 6, 6> JJt;
  Eigen::Matrix<double, 6, 1> error, y;
  Eigen::MatrixXd J_pinv, N;
};

/// Solves for T_base_tip = target from `q_seed` (clamped to the limits first). The seed must
/// have chain.dof() entries (assertion). A non-finite or out-of-reach target returns at once,
/// infeasible, with the seed as q.
IkResult solve_ik(const KinematicChain& chain, const Pose& T_base_tip_target,
                  const Eigen::VectorXd& q_seed, const IkOptions& options, IkWorkspace& workspace);

/// Cold start: tries `q_seed` first, then up to `restarts` deterministic random seeds (uniform
/// within the limits, drawn from `rng_seed`). Returns the first converged result; when none
/// converges, the feasible result with the smallest error, else the best infeasible one.
/// With `accept` (e.g. "the arm clears the table"), a converged result it rejects does not end
/// the search: the first converged and accepted result is returned, else the first converged
/// one (the caller tests `accept` again to know), else the best as above.
using IkAcceptance = std::function<bool(const Eigen::VectorXd& q)>;
IkResult solve_ik_multistart(const KinematicChain& chain, const Pose& T_base_tip_target,
                             const Eigen::VectorXd& q_seed, int restarts, uint64_t rng_seed,
                             const IkOptions& options, IkWorkspace& workspace,
                             const IkAcceptance& accept = {});

/// Position and rotation error of FK(q) against a target, and the feasibility verdict.
struct BackCheck {
  double position_error_m = 0.0;
  double rotation_error_rad = 0.0;
  bool within_limits = true;
  bool feasible = false;
};
BackCheck back_check(const KinematicChain& chain, const Eigen::VectorXd& q,
                     const Pose& T_base_tip_target, const IkOptions& options);

}  // namespace gv2r::core
