#pragma once
// Pouring: a cup (parts body, rim, handle) holding small spheres stands next to a bowl.
// Success: at least ceil(pouring_min_fraction * N) of the N spheres have their centre inside
// the bowl (within its inner radius, between its floor and kInBowlAboveRim above its rim, in
// the bowl's frame). Nominal layout (base frame, PouringGeometry): the cup with its handle
// pointing away from the bowl; the line from cup to bowl is perpendicular to the viewing
// direction of the pouring camera mount (sim.camera_mounts.pouring, low on the robot's right).
// The task also draws the table on beyond its far edges (drawn only), which that low camera
// sees behind the lifted cup.

#include <memory>

#include "sim/tasks/task.hpp"

namespace gv2r::sim {

/// Geometry of the pouring scene (metres), exposed for scripted solutions and tests.
struct PouringGeometry {
  static constexpr double kCupInnerRadius = 0.027;
  static constexpr double kCupWall = 0.004;
  static constexpr double kCupHeight = 0.085;
  static constexpr double kSphereRadius = 0.0075;
  static constexpr double kBowlInnerRadius = 0.075;
  static constexpr double kBowlWall = 0.005;
  static constexpr double kBowlHeight = 0.05;
  /// A sphere still counts as in the bowl this far above the bowl's rim.
  static constexpr double kInBowlAboveRim = 0.02;
  /// Nominal layout before the layout perturbation: cup centre and handle yaw (rad), bowl centre.
  static constexpr double kCupX = 0.576, kCupY = -0.092, kCupYaw = -0.885;
  static constexpr double kBowlX = 0.424, kBowlY = 0.093;
};

std::unique_ptr<Task> make_pouring_task(const TaskParams& params);

}  // namespace gv2r::sim
