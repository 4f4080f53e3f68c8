#pragma once
// Lifting: a pot (parts body, rim, handles) closed by a lid (parts lid, knob: a round knob,
// as on most pot lids; a hidden lip under the lid keeps it centred). Success: the lid's underside
// stays at least lifting_height_m above the pot rim for lifting_hold_s without interruption.
// Nominal layout (base frame): pot at (0.34, 0.03).

#include <memory>

#include "sim/tasks/task.hpp"

namespace gv2r::sim {

struct LiftingGeometry {
  static constexpr double kPotInnerRadius = 0.065;
  static constexpr double kPotWall = 0.005;
  static constexpr double kPotHeight = 0.075;  ///< rim top above the table
  static constexpr double kLidRadius = 0.074;
  static constexpr double kLidThickness = 0.008;
  static constexpr double kKnobRadius = 0.014;  ///< round knob (a cylinder on the lid axis)
  static constexpr double kKnobHeight = 0.03;
  /// Radial play of the lid's lip inside the pot opening: larger than the pipeline's grasp
  /// position error (calibration residual, single view), so that fingers closing a few mm off
  /// the knob axis slide the lid on the rim instead of pressing the lip against the pot wall
  /// (which, with the grip force, drags the pot up with the lid).
  static constexpr double kLipPlay = 0.007;
};

std::unique_ptr<Task> make_lifting_task(const TaskParams& params);

}  // namespace gv2r::sim
