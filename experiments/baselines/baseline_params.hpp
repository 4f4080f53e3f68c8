#pragma once
// Parameters of the reproduced-style baselines: the `baselines` section of the config
// (assets/config/default.yaml), one struct per baseline.

#include <string>

#include "core/config/config.hpp"

namespace gv2r::exp {

/// baselines.rigvid
struct RigvidParams {
  int align_window_px = 21;         ///< odd window side at the mask median; 0 = whole object mask
  int min_align_pixels = 20;        ///< valid depth pairs the affine fit needs
  int min_points = 4;               ///< lifted anchors per frame for the pose fit (>= 3)
  double min_valid_fraction = 0.5;  ///< frames with a pose a selected candidate needs, (0, 1]
  double png_scale = 0.0002;        ///< baselines.mono_depth_png_scale
  int smooth_window = 9;            ///< Savitzky-Golay window of the object trajectory (odd)
  int smooth_order = 2;

  /// Reads and checks baselines.rigvid; throws InputError naming the key.
  static RigvidParams from_config(const core::Config& config);
  bool operator==(const RigvidParams&) const = default;
};

/// baselines.novaflow
struct NovaflowParams {
  int grid_stride_px = 4;           ///< mask pixels tracked every this many pixels (>= 1)
  double boundary_margin_px = 4.0;  ///< distance to the mask edge a tracked pixel keeps
  std::string dis_preset =
      "medium";                     ///< DIS preset of the dense flow (replaces tracking.dis_preset)
  int min_points = 20;              ///< lifted flow points per frame for the Kabsch fit (>= 3)
  double min_valid_fraction = 0.5;  ///< frames with a pose a selected candidate needs, (0, 1]
  double png_scale = 0.0002;        ///< baselines.mono_depth_png_scale
  int smooth_window = 1;            ///< 1 = no smoothing
  int smooth_order = 0;

  static NovaflowParams from_config(const core::Config& config);
  bool operator==(const NovaflowParams&) const = default;
};

/// baselines.rekep
struct RekepParams {
  int intermediate_subgoals = 1;  ///< 0..2 subgoal frames between the start and the final frame
  int min_keypoints = 4;          ///< visible keypoints a subgoal frame needs (>= 4)

  static RekepParams from_config(const core::Config& config);
  bool operator==(const RekepParams&) const = default;
};

}  // namespace gv2r::exp
