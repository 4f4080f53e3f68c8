#pragma once
// Sweeping: a brush (parts handle, head) lies on the table behind a small block (part block);
// a square target zone is painted on the table. Success, at rest: the block's centre lies
// inside the zone (in the zone's frame) and the block is on the table (centre below 3 cm).
// Nominal layout (base frame): brush handle centre at (0.32, -0.19) with its head towards +y,
// block at (0.32, -0.04), zone centre at (0.32, 0.13).

#include <memory>

#include "sim/tasks/task.hpp"

namespace gv2r::sim {

struct SweepingGeometry {
  // Brush frame: origin at the handle centre on the table, +x towards the head.
  static constexpr double kHandleHalfLength = 0.05;
  static constexpr double kHandleHalfWidth = 0.01;
  static constexpr double kHandleHeight = 0.03;
  static constexpr double kHeadHalfDepth = 0.015;  ///< along the brush x axis
  static constexpr double kHeadHalfWidth = 0.06;   ///< across it
  static constexpr double kHeadHeight = 0.03;
  static constexpr double kHeadCentreX = 0.05 + 0.015;
  static constexpr double kBlockHalfSize = 0.0175;
  static constexpr double kZoneHalfSize = 0.05;
};

std::unique_ptr<Task> make_sweeping_task(const TaskParams& params);

}  // namespace gv2r::sim
