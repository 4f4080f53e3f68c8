#pragma once
// The motion a generated video shows: per-task scripts of the manipulated object,
// T_base_object(t) for frames t = 0..T-1 (frame 0 = its pose in the twin now), with seeded
// variation in timing (phase durations), path (heights, offsets, overshoot) and style (tilt
// angle, easing). The scripts read the twin's scene (object and target poses): the video
// model "sees" the first image, and the script is the ground truth of the hypothesis.
//   pouring:  cup lifted, carried so that its mouth is over the bowl, tilted past 90 deg about
//             the horizontal axis perpendicular to cup -> bowl, held;
//   lifting:  lid raised straight up above rim + sim.success.lifting_height_m, held;
//   delivery: spatula lifted, carried and turned, lowered onto the tray (head on its centre,
//             axis along the tray's), held;
//   sweeping: brush lifted, set down behind the block, swept along the table through the
//             block towards the zone centre, lifted.
// Frames: base frame (z up, table top z = 0). Units: metres, radians.

#include <cstdint>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>
#include <vector>

#include "core/config/config.hpp"
#include "core/geometry/pose.hpp"

namespace gv2r::sim {

class Twin;

struct MotionScriptOptions {
  /// videogen.script.pouring_tilt_deg is in degrees; the tilt below is that times this.
  static constexpr double kRadiansPerDegree = std::numbers::pi / 180.0;
  int frames = 60;              ///< T, frames of the video
  double timing_jitter = 0.25;  ///< each phase's duration weight is scaled by 1 +- this
  double path_jitter_m = 0.01;  ///< uniform +- offsets of way points
  double pouring_lift_min_m = 0.10, pouring_lift_max_m = 0.15;  ///< cup lift above its start
  double pouring_tilt_min_rad = 100.0 * kRadiansPerDegree,
         pouring_tilt_max_rad = 125.0 * kRadiansPerDegree;          ///< cup tilt over the bowl
  double lifting_margin_min_m = 0.03, lifting_margin_max_m = 0.05;  ///< above the success height
  double delivery_lift_min_m = 0.08, delivery_lift_max_m = 0.12;
  double sweeping_overshoot_min_m = 0.02,
         sweeping_overshoot_max_m = 0.04;  ///< past the zone centre
  /// Reads section `videogen.script`. Throws core::InputError for bad values.
  static MotionScriptOptions from_config(const core::Config& config);
  bool operator==(const MotionScriptOptions&) const = default;
};

struct MotionScript {
  std::string task;
  std::string object;                     ///< the manipulated object (twin body name)
  std::vector<core::Pose> T_base_object;  ///< one pose per frame; [0] = pose in the twin now
  nlohmann::json parameters;              ///< the sampled variation (for ground truth)
  /// dT_base(t) = T_base_object(t) * T_base_object(0)^-1.
  std::vector<core::Pose> dT_base() const;
};

/// The script of the twin's task for `seed`. Reads the twin's current state only.
/// Throws core::InputError for options out of range (frames < 8, ...).
MotionScript make_motion_script(const Twin& twin, const MotionScriptOptions& options,
                                std::uint64_t seed);

}  // namespace gv2r::sim
