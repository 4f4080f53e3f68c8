#include "core/kinematics/ik_solver.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "core/common/error.hpp"

namespace gv2r::core {
namespace {

// A joint this close to a limit is at it (for freezing joints the step pushes out).
constexpr double kAtLimit = 1e-9;

// Position error and rotation-vector error (both in the base frame) of T against the target.
void pose_error(const Pose& T_target, const Pose& T, Eigen::Matrix<double, 6, 1>& error) {
  error.head<3>() = T_target.translation() - T.translation();
  const Eigen::AngleAxisd rotation(T_target.linear() * T.linear().transpose());
  error.tail<3>() = rotation.angle() * rotation.axis();
}

double cost(const IkResult& r, const IkOptions& options) {
  return r.position_error_m + options.rotation_weight_m * r.rotation_error_rad;
}

std::string format(const char* pattern, double a, double b) {
  char text[160];
  std::snprintf(text, sizeof(text), pattern, a, b);
  return text;
}

// Why no joint vector can reach the target, when that is clear before any iteration.
std::optional<std::string> unreachable(const KinematicChain& chain, const Pose& T_target,
                                       const IkOptions& options) {
  if (!T_target.matrix().allFinite()) return std::string("the target pose is not finite");
  const double distance = T_target.translation().stableNorm();  // no overflow for 1e200
  if (distance > chain.reach_m() + options.backcheck_position_m)
    return format("the target is %.4g m from the base, beyond the arm's reach of %.3f m", distance,
                  chain.reach_m());
  return std::nullopt;
}

// The infeasible result, without iterating, for a target no joint vector reaches; its errors
// are the seed's (stableNorm: no overflow for huge targets).
std::optional<IkResult> out_of_reach(const KinematicChain& chain, const Pose& T_target,
                                     const Eigen::VectorXd& q_seed, const IkOptions& options) {
  auto reason = unreachable(chain, T_target, options);
  if (!reason) return std::nullopt;
  IkResult result;
  result.q = q_seed;
  result.infeasible_reason = std::move(*reason);
  result.target_in_reach = false;
  const Pose T_seed = chain.fk(q_seed);
  result.position_error_m = (T_target.translation() - T_seed.translation()).stableNorm();
  result.rotation_error_rad = T_target.matrix().allFinite()
                                  ? rotation_distance(T_seed, T_target)
                                  : std::numeric_limits<double>::infinity();
  return result;
}

std::string back_check_failure(const KinematicChain& chain, const IkResult& r,
                               const IkOptions& options) {
  std::vector<std::string> failed;
  if (!(r.position_error_m <= options.backcheck_position_m))
    failed.push_back(
        format("position error %.4g m > %.4g m", r.position_error_m, options.backcheck_position_m));
  if (!(r.rotation_error_rad <= options.backcheck_rotation_rad))
    failed.push_back(format("rotation error %.4g rad > %.4g rad", r.rotation_error_rad,
                            options.backcheck_rotation_rad));
  if (!chain.within_limits(r.q)) failed.push_back("a joint outside its limits");
  std::string reason = "back-check failed:";
  for (size_t i = 0; i < failed.size(); ++i) reason += (i ? ", " : " ") + failed[i];
  return reason;
}

}  // namespace

IkOptions IkOptions::from_config(const Config& config) {
  IkOptions o;
  o.max_iterations = config.get<int>("ik.max_iterations");
  o.damping = config.get<double>("ik.damping");
  o.convergence_position_m = config.get<double>("ik.convergence_position_m");
  o.convergence_rotation_rad = config.get<double>("ik.convergence_rotation_rad");
  o.max_step_rad = config.get<double>("ik.max_step_rad");
  o.nullspace_gain = config.get<double>("ik.nullspace_gain");
  o.rotation_weight_m = config.get<double>("ik.rotation_weight_m");
  o.backcheck_position_m = config.get<double>("ik.backcheck_position_m");
  o.backcheck_rotation_rad = config.get<double>("ik.backcheck_rotation_rad");
  require_input(o.max_iterations >= 1, "config: ik.max_iterations must be >= 1");
  require_input(o.damping >= 0.0, "config: ik.damping must be >= 0");
  require_input(o.max_step_rad > 0.0, "config: ik.max_step_rad must be > 0");
  require_input(o.rotation_weight_m > 0.0, "config: ik.rotation_weight_m must be > 0");
  require_input(o.backcheck_position_m > 0.0 && o.backcheck_rotation_rad > 0.0,
                "config: ik.backcheck_position_m and ik.backcheck_rotation_rad must be > 0");
  return o;
}

IkWorkspace::IkWorkspace(const KinematicChain& chain)
    : frames(static_cast<size_t>(chain.dof())),
      frozen(static_cast<size_t>(chain.dof())),
      J(6, chain.dof()),
      q(chain.dof()),
      dq(chain.dof()),
      null_step(chain.dof()),
      lower(chain.lower_limits()),
      upper(chain.upper_limits()),
      mid(chain.mid_range()),
      J_pinv(chain.dof(), 6),
      N(chain.dof(), chain.dof()) {}

void IkWorkspace::limit_aware_step(double lambda2, double pull, double max_step_rad) {
  const int n = static_cast<int>(q.size());
  std::fill(frozen.begin(), frozen.end(), false);
  // Up to three passes: joints at a limit that the step pushes further out are frozen and
  // re-solved.
  for (int pass = 0; pass < 3; ++pass) {
    damped_step(lambda2, pull);
    if (!freeze_joints_pushed_out()) break;
  }
  for (int i = 0; i < n; ++i)
    if (frozen[static_cast<size_t>(i)]) dq[i] = 0.0;
  const double largest = dq.cwiseAbs().maxCoeff();
  if (largest > max_step_rad) dq *= max_step_rad / largest;
}

void IkWorkspace::damped_step(double lambda2, double pull) {
  const int n = static_cast<int>(q.size());
  JJt.noalias() = J * J.transpose();
  JJt.diagonal().array() += lambda2;
  const Eigen::LDLT<Eigen::Matrix<double, 6, 6>> ldlt(JJt);
  y = ldlt.solve(error);
  dq.noalias() = J.transpose() * y;
  // Null-space pull to mid-range. The projector uses an (almost) undamped pseudo-inverse:
  // with the DLS damping it would leak into the task and stall convergence.
  JJt.diagonal().array() += 1e-9 - lambda2;
  const Eigen::LDLT<Eigen::Matrix<double, 6, 6>> exact(JJt);
  J_pinv.noalias() = exact.solve(J).transpose();
  N.setIdentity();
  N.noalias() -= J_pinv * J;
  for (int i = 0; i < n; ++i)
    null_step[i] = frozen[static_cast<size_t>(i)] ? 0.0 : pull * (mid[i] - q[i]);
  dq.noalias() += N * null_step;
}

bool IkWorkspace::freeze_joints_pushed_out() {
  const int n = static_cast<int>(q.size());
  bool newly_frozen = false;
  for (int i = 0; i < n; ++i) {
    if (frozen[static_cast<size_t>(i)]) continue;
    const bool pushes_out = (q[i] <= lower[i] + kAtLimit && dq[i] < 0.0) ||
                            (q[i] >= upper[i] - kAtLimit && dq[i] > 0.0);
    if (pushes_out) {
      frozen[static_cast<size_t>(i)] = true;
      J.col(i).setZero();
      newly_frozen = true;
    }
  }
  return newly_frozen;
}

IkResult solve_ik(const KinematicChain& chain, const Pose& T_base_tip_target,
                  const Eigen::VectorXd& q_seed, const IkOptions& options, IkWorkspace& ws) {
  const int n = chain.dof();
  assert(q_seed.size() == n);
  ws.q = q_seed.cwiseMax(ws.lower).cwiseMin(ws.upper);
  if (auto result = out_of_reach(chain, T_base_tip_target, ws.q, options)) return *result;
  IkResult best;
  best.q = ws.q;
  // Errors that were never measured are not zero.
  best.position_error_m = best.rotation_error_rad = std::numeric_limits<double>::infinity();
  double best_cost = std::numeric_limits<double>::infinity();
  const double w = options.rotation_weight_m;
  const double lambda2_max = options.damping * options.damping;
  constexpr int kStallIterations = 20;
  int last_progress = 0;
  Pose T_tip;
  for (int iteration = 0; iteration <= options.max_iterations; ++iteration) {
    chain.fk_all(ws.q, ws.frames, T_tip);
    pose_error(T_base_tip_target, T_tip, ws.error);
    const double position_error = ws.error.head<3>().norm();
    const double rotation_error = ws.error.tail<3>().norm();
    const double c = position_error + w * rotation_error;
    if (c < best_cost * (1.0 - 1e-3)) last_progress = iteration;
    if (c < best_cost) {
      best_cost = c;
      best.q = ws.q;
      best.position_error_m = position_error;
      best.rotation_error_rad = rotation_error;
      best.iterations = iteration;
    }
    if (position_error < options.convergence_position_m &&
        rotation_error < options.convergence_rotation_rad) {
      best.converged = true;
      break;
    }
    // Stalled (a limit or a local minimum): more iterations of the same descent will not help.
    if (iteration == options.max_iterations || iteration - last_progress > kStallIterations) break;

    chain.jacobian_from_frames(ws.frames, T_tip, n - 1, ws.J);
    ws.J.bottomRows<3>() *= w;
    ws.error.tail<3>() *= w;
    // Damping shrinks with the error (Sugihara-style): robust far away and near singularities,
    // Gauss-Newton convergence close to the solution.
    const double lambda2 = std::min(lambda2_max, ws.error.squaredNorm()) + 1e-12;
    // The null-space pull fades with the error: a full pull would keep disturbing the task at
    // second order and prevent convergence to the tight tolerances.
    const double pull = options.nullspace_gain * std::min(1.0, ws.error.norm() / 0.01);
    ws.limit_aware_step(lambda2, pull, options.max_step_rad);
    ws.q = (ws.q + ws.dq).cwiseMax(ws.lower).cwiseMin(ws.upper);
  }
  best.feasible = best.position_error_m <= options.backcheck_position_m &&
                  best.rotation_error_rad <= options.backcheck_rotation_rad &&
                  chain.within_limits(best.q);
  if (!best.feasible) best.infeasible_reason = back_check_failure(chain, best, options);
  return best;
}

IkResult solve_ik_multistart(const KinematicChain& chain, const Pose& T_base_tip_target,
                             const Eigen::VectorXd& q_seed, int restarts, uint64_t rng_seed,
                             const IkOptions& options, IkWorkspace& workspace,
                             const IkAcceptance& accept) {
  const auto accepted = [&](const IkResult& r) { return r.converged && (!accept || accept(r.q)); };
  IkResult best = solve_ik(chain, T_base_tip_target, q_seed, options, workspace);
  if (accepted(best)) return best;
  std::optional<IkResult> first_converged;
  if (best.converged) first_converged = best;
  std::mt19937_64 rng(rng_seed);
  const Eigen::VectorXd lower = chain.lower_limits(), upper = chain.upper_limits();
  Eigen::VectorXd seed(chain.dof());
  for (int attempt = 0; attempt < restarts; ++attempt) {
    for (int i = 0; i < chain.dof(); ++i)
      seed[i] = std::uniform_real_distribution<double>(lower[i], upper[i])(rng);
    IkResult result = solve_ik(chain, T_base_tip_target, seed, options, workspace);
    if (accepted(result)) return result;
    if (result.converged) {
      if (!first_converged) first_converged = result;
      continue;
    }
    const bool better =
        (result.feasible && !best.feasible) ||
        (result.feasible == best.feasible && cost(result, options) < cost(best, options));
    if (better) best = std::move(result);
  }
  return first_converged ? *first_converged : best;
}

BackCheck back_check(const KinematicChain& chain, const Eigen::VectorXd& q,
                     const Pose& T_base_tip_target, const IkOptions& options) {
  BackCheck check;
  const Pose T = chain.fk(q);
  check.position_error_m = translation_distance(T, T_base_tip_target);
  check.rotation_error_rad = rotation_distance(T, T_base_tip_target);
  check.within_limits = chain.within_limits(q);
  check.feasible = check.within_limits && check.position_error_m <= options.backcheck_position_m &&
                   check.rotation_error_rad <= options.backcheck_rotation_rad;
  return check;
}

}  // namespace gv2r::core
