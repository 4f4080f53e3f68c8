#pragma once
// Tool delivery: a spatula (parts handle, head) lies on the table; it must be placed onto a
// tray (part tray). Success, once the tool is released (no robot contact) and at rest: the
// head centre is within delivery_distance_m of the tray centre horizontally, the head's
// underside is at most delivery_height_m above the tray's top surface, and the tool axis is
// within delivery_angle_rad of the tray's long axis (either direction).
// Nominal layout (base frame): spatula handle centre at (0.34, -0.14), axis along +x (head
// away from the robot); tray at (0.42, 0.14), long axis along x.

#include <memory>

#include "sim/tasks/task.hpp"

namespace gv2r::sim {

struct DeliveryGeometry {
  // Spatula frame: origin at the handle centre on the table, +x towards the head.
  static constexpr double kHandleHalfLength = 0.06;
  static constexpr double kHandleHalfWidth = 0.01;
  static constexpr double kHandleHeight = 0.03;
  static constexpr double kHeadHalfLength = 0.035;
  static constexpr double kHeadHalfWidth = 0.03;
  static constexpr double kHeadThickness = 0.006;
  static constexpr double kHeadCentreX = 0.06 + 0.035;  ///< head centre in the spatula frame
  static constexpr double kTrayHalfLength = 0.09;
  static constexpr double kTrayHalfWidth = 0.065;
  static constexpr double kTrayThickness = 0.012;
};

std::unique_ptr<Task> make_delivery_task(const TaskParams& params);

}  // namespace gv2r::sim
