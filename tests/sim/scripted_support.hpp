#pragma once
// Test support for the twin's scripted ground-truth solutions: a small damped-least-squares
// IK on MuJoCo's own Jacobians (mj_jacSite on a scratch mjData), Cartesian streaming, and
// grasp orientations. It uses the twin's knowledge of the scene, which only tests may do.

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <Eigen/Dense>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <vector>

#include "core/geometry/pose.hpp"
#include "sim/model/mujoco_handles.hpp"
#include "sim/model/mujoco_state.hpp"
#include "sim/twin/twin.hpp"

namespace gv2r::sim::testing {

/// Numeric IK for the twin's tcp site, on a private mjData of the twin's model.
class TwinIk {
 public:
  explicit TwinIk(const Twin& twin) : twin_(twin), data_(make_data(twin.model())) {
    const mjModel* m = twin.model();
    for (const auto& joint : twin.robot().arm_joints) {
      const int id = require_id(m, mjOBJ_JOINT, joint.name);
      qpos_.push_back(m->jnt_qposadr[id]);
      dof_.push_back(m->jnt_dofadr[id]);
      lower_.push_back(joint.lower_rad);
      upper_.push_back(joint.upper_rad);
    }
    site_ = require_id(m, mjOBJ_SITE, "tcp");
  }

  core::Pose fk(const Eigen::VectorXd& q) {
    set(q);
    return site_pose(data_.get(), site_);
  }

  /// Joint values reaching T_base_tcp (1e-4 m, 1e-3 rad): from `seed` first, then from
  /// seeded random restarts (the solution closest to `seed` wins); nullopt when none converges.
  std::optional<Eigen::VectorXd> solve(const core::Pose& T_base_tcp, const Eigen::VectorXd& seed) {
    if (auto q = solve_from(T_base_tcp, seed)) return q;
    core::Random random(12345);
    std::optional<Eigen::VectorXd> best;
    for (int restart = 0; restart < 30; ++restart) {
      Eigen::VectorXd start(7);
      for (int i = 0; i < 7; ++i)
        start(i) = random.uniform(std::max(lower_[i], -3.0), std::min(upper_[i], 3.0));
      auto q = solve_from(T_base_tcp, start);
      if (q && (!best || (*q - seed).norm() < (*best - seed).norm())) best = q;
      if (best && restart >= 8) break;
    }
    return best;
  }

  /// DLS iterations from one start.
  std::optional<Eigen::VectorXd> solve_from(const core::Pose& T_base_tcp,
                                            const Eigen::VectorXd& seed) {
    const mjModel* m = twin_.model();
    Eigen::VectorXd q = seed;
    std::vector<mjtNum> jacp(3 * m->nv), jacr(3 * m->nv);
    for (int iteration = 0; iteration < 300; ++iteration) {
      const core::Pose T = fk(q);
      Eigen::Matrix<double, 6, 1> error;
      error.head<3>() = T_base_tcp.translation() - T.translation();
      const Eigen::AngleAxisd rotation(T_base_tcp.linear() * T.linear().transpose());
      error.tail<3>() = rotation.angle() * rotation.axis();
      if (error.head<3>().norm() < 1e-4 && error.tail<3>().norm() < 1e-3) return q;
      mj_jacSite(m, data_.get(), jacp.data(), jacr.data(), site_);
      Eigen::Matrix<double, 6, 7> J;
      for (int i = 0; i < 7; ++i)
        for (int r = 0; r < 3; ++r) {
          J(r, i) = jacp[r * m->nv + dof_[i]];
          J(r + 3, i) = jacr[r * m->nv + dof_[i]];
        }
      const double lambda = 0.01;
      const Eigen::Matrix<double, 6, 6> A =
          J * J.transpose() + lambda * lambda * Eigen::Matrix<double, 6, 6>::Identity();
      Eigen::VectorXd dq = J.transpose() * A.ldlt().solve(error);
      const double max_step = dq.cwiseAbs().maxCoeff();
      if (max_step > 0.2) dq *= 0.2 / max_step;
      q += dq;
      for (int i = 0; i < 7; ++i) q(i) = std::clamp(q(i), lower_[i] + 1e-3, upper_[i] - 1e-3);
    }
    return std::nullopt;
  }

  Eigen::VectorXd solve_or_fail(const core::Pose& T_base_tcp, const Eigen::VectorXd& seed) {
    auto q = solve_from(T_base_tcp, seed);
    if (!q) q = solve(T_base_tcp, seed);
    if (!q) {
      ADD_FAILURE() << "IK failed for tcp at " << T_base_tcp.translation().transpose();
      return seed;
    }
    return *q;
  }

 private:
  void set(const Eigen::VectorXd& q) {
    const mjModel* m = twin_.model();
    std::copy(twin_.data()->qpos, twin_.data()->qpos + m->nq, data_->qpos);
    for (int i = 0; i < 7; ++i) data_->qpos[qpos_[i]] = q(i);
    mj_kinematics(m, data_.get());
    mj_comPos(m, data_.get());
  }
  const Twin& twin_;
  DataPtr data_;
  std::vector<int> qpos_, dof_;
  std::vector<double> lower_, upper_;
  int site_ = -1;
};

/// Gripper pointing down (approach -z), closing along the base-frame direction `yaw_rad`.
inline core::Pose top_down(const Eigen::Vector3d& p_base, double yaw_rad) {
  core::Pose T = core::Pose::Identity();
  const Eigen::Vector3d x(std::cos(yaw_rad), std::sin(yaw_rad), 0.0);
  const Eigen::Vector3d z(0.0, 0.0, -1.0);
  T.linear().col(0) = x;
  T.linear().col(1) = z.cross(x);
  T.linear().col(2) = z;
  T.translation() = p_base;
  return T;
}

/// Gripper approaching along base yaw `approach_yaw_rad`, pitched down by `pitch_rad`, with
/// the fingers closing horizontally (perpendicular to the approach's vertical plane).
inline core::Pose side_grasp(const Eigen::Vector3d& p_base, double approach_yaw_rad,
                             double pitch_rad = 0.0) {
  core::Pose T = core::Pose::Identity();
  const Eigen::Vector3d z(std::cos(approach_yaw_rad) * std::cos(pitch_rad),
                          std::sin(approach_yaw_rad) * std::cos(pitch_rad), -std::sin(pitch_rad));
  const Eigen::Vector3d x(-std::sin(approach_yaw_rad), std::cos(approach_yaw_rad), 0.0);
  T.linear().col(0) = x;
  T.linear().col(1) = z.cross(x);
  T.linear().col(2) = z;
  T.translation() = p_base;
  return T;
}

/// Streams a smooth (quintic-timed) Cartesian path of the tcp from the pose of the twin's
/// last streamed target to `T_target` over `duration_s`, solving IK every stream period.
/// Returns the final joint target.
class CartesianStreamer {
 public:
  CartesianStreamer(Twin& twin, TwinIk& ik) : twin_(twin), ik_(ik), q_(twin.arm_position()) {}

  const Eigen::VectorXd& q() const { return q_; }
  core::Pose tcp() { return ik_.fk(q_); }

  /// Joint-space move (quintic) to an IK solution of `T_target`, e.g. to a pregrasp pose.
  void move_joints_to_pose(const core::Pose& T_target, double duration_s) {
    move_joints(ik_.solve_or_fail(T_target, q_), duration_s);
  }

  void move_to(const core::Pose& T_target, double duration_s) {
    const core::Pose T_start = ik_.fk(q_);
    const double period = twin_.options().arm.stream_period_s;
    const int steps = std::max(1, static_cast<int>(std::lround(duration_s / period)));
    for (int k = 1; k <= steps; ++k) {
      const double tau = static_cast<double>(k) / steps;
      const double s = tau * tau * tau * (10.0 - 15.0 * tau + 6.0 * tau * tau);
      q_ = ik_.solve_or_fail(core::interpolate(T_start, T_target, s), q_);
      twin_.stream_arm_target(q_);
    }
  }

  /// Joint-space streamed move (for rotations about the wrist, e.g. tilting a cup).
  void move_joints(const Eigen::VectorXd& q_target, double duration_s) {
    const Eigen::VectorXd q_start = q_;
    const double period = twin_.options().arm.stream_period_s;
    const int steps = std::max(1, static_cast<int>(std::lround(duration_s / period)));
    for (int k = 1; k <= steps; ++k) {
      const double tau = static_cast<double>(k) / steps;
      const double s = tau * tau * tau * (10.0 - 15.0 * tau + 6.0 * tau * tau);
      q_ = q_start + (q_target - q_start) * s;
      twin_.stream_arm_target(q_);
    }
  }

  void hold(double duration_s) {
    const double period = twin_.options().arm.stream_period_s;
    const int steps = static_cast<int>(std::lround(duration_s / period));
    for (int k = 0; k < steps; ++k) twin_.stream_arm_target(q_);
  }

 private:
  Twin& twin_;
  TwinIk& ik_;
  Eigen::VectorXd q_;
};

}  // namespace gv2r::sim::testing
