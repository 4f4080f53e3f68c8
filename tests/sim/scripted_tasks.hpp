#pragma once
// Scripted ground-truth solutions of the four tasks, written for the tests from the twin's
// knowledge of the scene (object poses, task geometry). `drop` releases the manipulated
// object half-way, which must make the task fail.

#include <algorithm>
#include <cmath>
#include <string>

#include "sim/tasks/delivery_task.hpp"
#include "sim/tasks/lifting_task.hpp"
#include "sim/tasks/pouring_task.hpp"
#include "sim/tasks/sweeping_task.hpp"
#include "tests/sim/scripted_support.hpp"

namespace gv2r::sim::testing {

inline double yaw_of(const core::Pose& T) { return std::atan2(T.linear()(1, 0), T.linear()(0, 0)); }

inline double wrap_angle(double a) { return std::atan2(std::sin(a), std::cos(a)); }

/// Of the angles base + k * step, the one closest to `reference`.
inline double closest_angle(double base, double step, double reference) {
  double best = base, best_distance = 1e9;
  for (int k = -4; k <= 4; ++k) {
    const double candidate = base + k * step;
    const double distance = std::fabs(wrap_angle(candidate - reference));
    if (distance < best_distance) best = wrap_angle(candidate), best_distance = distance;
  }
  return best;
}

constexpr double kGripForceN = 15.0;

inline void solve_pouring(Twin& twin, bool drop) {
  using G = PouringGeometry;
  TwinIk ik(twin);
  CartesianStreamer arm(twin, ik);
  const Eigen::Vector3d cup = twin.object_pose("cup").translation();
  const Eigen::Vector3d bowl = twin.object_pose("bowl").translation();
  const double radial = std::atan2(cup.y(), cup.x());
  const double handle = yaw_of(twin.object_pose("cup"));
  // Approach towards the handle (it stays on the far side), kept 25-55 deg off radial so
  // that the wrist stays within reach; pitched down 20 deg so that the wrist clears the table.
  // Near the edge of the reach (the cup ~0.6 m out in perturbed layouts) the first approach
  // that the arm reaches at the grasp, above it and over the bowl is taken.
  const double preferred_yaw = std::clamp(wrap_angle(handle), radial - 0.96, radial - 0.44);
  const Eigen::Vector3d grasp(cup.x(), cup.y(), 0.055);
  // The cup's mouth tilts about the approach axis, towards the bowl (sign of the roll).
  auto tilt_direction = [](double yaw) {
    return Eigen::Vector3d(-std::sin(yaw), std::cos(yaw), 0.0);
  };
  auto tilt_sign = [&](double yaw) { return tilt_direction(yaw).dot(bowl - cup) > 0 ? 1.0 : -1.0; };
  auto pour_point = [&](double yaw) {
    Eigen::Vector3d pour = bowl - tilt_sign(yaw) * tilt_direction(yaw) * 0.045;
    pour.z() = 0.13;
    return pour;
  };
  double approach_yaw = preferred_yaw, pitch = 0.35;
  [&] {
    for (double p : {0.35, 0.2, 0.5})
      for (double offset : {0.0, -0.2, 0.2, -0.4, 0.4}) {
        const double yaw = preferred_yaw + offset;
        const Eigen::Vector3d a(std::cos(yaw), std::sin(yaw), 0.0);
        bool reachable = true;
        for (const Eigen::Vector3d& point :
             {grasp, Eigen::Vector3d(grasp - 0.01 * a + Eigen::Vector3d(0, 0, 0.11)),
              pour_point(yaw)})
          reachable = reachable && ik.solve(side_grasp(point, yaw, p), twin.arm_position());
        if (reachable) {
          approach_yaw = yaw, pitch = p;
          return;
        }
      }
  }();
  const Eigen::Vector3d approach(std::cos(approach_yaw), std::sin(approach_yaw), 0.0);
  arm.move_joints_to_pose(
      side_grasp(grasp - 0.01 * approach + Eigen::Vector3d(0, 0, 0.11), approach_yaw, pitch), 2.5);
  arm.move_to(side_grasp(grasp, approach_yaw, pitch), 1.5);
  arm.hold(0.2);
  twin.close_gripper(kGripForceN);
  arm.move_to(side_grasp(grasp + Eigen::Vector3d(0, 0, 0.10), approach_yaw, pitch), 1.5);
  if (drop) {
    twin.open_gripper();
    arm.hold(1.5);
    return;
  }
  // Over the bowl, the cup's mouth tilts towards the bowl centre (about the approach axis).
  const double sign = tilt_sign(approach_yaw);
  arm.move_to(side_grasp(pour_point(approach_yaw), approach_yaw, pitch), 2.0);
  Eigen::VectorXd q = arm.q();
  q(6) -= sign * 2.1;  // joint 7 turns the gripper about the approach axis
  arm.move_joints(q, 2.0);
  arm.hold(1.5);
  (void)G::kCupHeight;
}

inline void solve_lifting(Twin& twin, bool drop) {
  using G = LiftingGeometry;
  TwinIk ik(twin);
  CartesianStreamer arm(twin, ik);
  const core::Pose T_lid = twin.object_pose("lid");
  const double current_yaw = yaw_of(arm.tcp());
  const double closing_yaw = closest_angle(yaw_of(T_lid), M_PI / 2, current_yaw);
  const Eigen::Vector3d knob = T_lid.translation() + Eigen::Vector3d(0, 0, G::kLidThickness + 0.02);
  arm.move_joints_to_pose(top_down(knob + Eigen::Vector3d(0, 0, 0.08), closing_yaw), 2.0);
  arm.move_to(top_down(knob, closing_yaw), 1.2);
  arm.hold(0.2);
  twin.close_gripper(kGripForceN);
  if (drop) {
    // Let go half-way up: the lid never gets 8 cm above the rim.
    arm.move_to(top_down(knob + Eigen::Vector3d(0, 0, 0.05), closing_yaw), 1.0);
    twin.open_gripper();
  }
  arm.move_to(top_down(knob + Eigen::Vector3d(0, 0, 0.13), closing_yaw), 2.0);
  arm.hold(1.6);
}

inline void solve_delivery(Twin& twin, bool drop) {
  using G = DeliveryGeometry;
  TwinIk ik(twin);
  CartesianStreamer arm(twin, ik);
  const core::Pose T_tool = twin.object_pose("spatula");
  const core::Pose T_tray = twin.object_pose("tray");
  const double tool_yaw = yaw_of(T_tool);
  // Grasp the handle 3 cm from its centre towards the head, closing across it.
  const Eigen::Vector3d grasp =
      T_tool * Eigen::Vector3d(0.03, 0, 0) + Eigen::Vector3d(0, 0, G::kHandleHeight - 0.01);
  const double closing_yaw = closest_angle(tool_yaw + M_PI / 2, M_PI, yaw_of(arm.tcp()));
  arm.move_joints_to_pose(top_down(grasp + Eigen::Vector3d(0, 0, 0.08), closing_yaw), 2.0);
  arm.move_to(top_down(grasp, closing_yaw), 1.2);
  arm.hold(0.2);
  twin.close_gripper(kGripForceN);
  const core::Pose T_tcp_tool = arm.tcp().inverse() * twin.object_pose("spatula");
  arm.move_to(top_down(grasp + Eigen::Vector3d(0, 0, 0.10), closing_yaw), 1.5);
  if (drop) {
    twin.open_gripper();
    arm.hold(1.0);
    return;
  }
  // Target tool pose: head centre on the tray centre, axis along the tray's, handle towards
  // the robot (of the two directions, the one whose grasp point is nearer the base).
  const double tray_yaw = yaw_of(T_tray);
  double best_yaw = tray_yaw;
  double best_reach = 1e9;
  for (const double yaw : {tray_yaw, tray_yaw + M_PI}) {
    const Eigen::Vector3d axis(std::cos(yaw), std::sin(yaw), 0);
    const Eigen::Vector3d handle_point = T_tray.translation() - axis * (G::kHeadCentreX - 0.03);
    if (handle_point.head<2>().norm() < best_reach)
      best_reach = handle_point.head<2>().norm(), best_yaw = yaw;
  }
  const Eigen::Vector3d axis(std::cos(best_yaw), std::sin(best_yaw), 0);
  auto tool_at = [&](double height) {
    core::Pose T = core::Pose::Identity();
    T.linear() = Eigen::AngleAxisd(best_yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    T.translation() = T_tray.translation() - axis * G::kHeadCentreX +
                      Eigen::Vector3d(0, 0, G::kTrayThickness + height);
    return T;
  };
  auto tcp_for = [&](const core::Pose& T_tool_target) {
    // Keep the gripper pointing straight down: use only the measured grasp offset.
    const core::Pose T = T_tool_target * T_tcp_tool.inverse();
    return top_down(T.translation(), yaw_of(T));
  };
  arm.move_to(tcp_for(tool_at(0.10)), 2.5);
  arm.move_to(tcp_for(tool_at(0.006)), 1.2);
  twin.open_gripper();
  const core::Pose T_up = arm.tcp();
  arm.move_to(top_down(T_up.translation() + Eigen::Vector3d(0, 0, 0.08), yaw_of(T_up)), 1.0);
  arm.hold(0.5);
}

inline void solve_sweeping(Twin& twin, bool drop) {
  using G = SweepingGeometry;
  TwinIk ik(twin);
  CartesianStreamer arm(twin, ik);
  const core::Pose T_brush = twin.object_pose("brush");
  const Eigen::Vector3d block = twin.object_pose("block").translation();
  const Eigen::Vector3d zone =
      geom_pose(twin.data(), require_id(twin.model(), mjOBJ_GEOM, "zone")).translation();
  const double brush_yaw = yaw_of(T_brush);
  const double closing_yaw = closest_angle(brush_yaw + M_PI / 2, M_PI, yaw_of(arm.tcp()));
  const Eigen::Vector3d grasp =
      T_brush.translation() + Eigen::Vector3d(0, 0, G::kHandleHeight - 0.01);
  arm.move_joints_to_pose(top_down(grasp + Eigen::Vector3d(0, 0, 0.08), closing_yaw), 2.0);
  arm.move_to(top_down(grasp, closing_yaw), 1.2);
  arm.hold(0.2);
  twin.close_gripper(kGripForceN);
  const core::Pose T_tcp_brush = arm.tcp().inverse() * twin.object_pose("brush");
  arm.move_to(top_down(grasp + Eigen::Vector3d(0, 0, 0.05), closing_yaw), 1.0);
  if (drop) {
    twin.open_gripper();
    arm.hold(1.0);
    return;
  }
  // Put the head behind the block on the line block -> zone centre, then push along it.
  Eigen::Vector3d direction = zone - block;
  direction.z() = 0;
  const double distance = direction.norm();
  direction /= distance;
  const double push_yaw = std::atan2(direction.y(), direction.x());
  auto brush_at = [&](double along, double height) {
    core::Pose T = core::Pose::Identity();
    T.linear() = Eigen::AngleAxisd(push_yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    const double front = G::kHeadCentreX + G::kHeadHalfDepth;
    T.translation() = block - direction * (G::kBlockHalfSize + 0.03 + front) + direction * along;
    T.translation().z() = height;
    return T;
  };
  auto tcp_for = [&](const core::Pose& T_brush_target) {
    const core::Pose T = T_brush_target * T_tcp_brush.inverse();
    return top_down(T.translation(), yaw_of(T));
  };
  arm.move_to(tcp_for(brush_at(0.0, 0.05)), 2.0);
  arm.move_to(tcp_for(brush_at(0.0, 0.003)), 1.0);
  arm.move_to(tcp_for(brush_at(distance + 0.03, 0.003)), 3.0);
  arm.move_to(tcp_for(brush_at(distance, 0.05)), 1.0);
  arm.hold(0.5);
}

inline void solve_task(Twin& twin, bool drop = false) {
  const std::string task = twin.task().name();
  if (task == "pouring") return solve_pouring(twin, drop);
  if (task == "lifting") return solve_lifting(twin, drop);
  if (task == "delivery") return solve_delivery(twin, drop);
  if (task == "sweeping") return solve_sweeping(twin, drop);
  FAIL() << "no scripted solution for " << task;
}

}  // namespace gv2r::sim::testing
