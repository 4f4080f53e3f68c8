#pragma once
// Parameters of Phase 3 (config section `verify`), with the paper's values as defaults.

#include <cstdint>
#include <string>

#include "core/config/config.hpp"
#include "core/verify/pnp_solver.hpp"

namespace gv2r::core {

/// "p3p" | "opencv_epnp"; throws InputError naming verify.ransac_solver otherwise.
RansacSolver parse_ransac_solver(const std::string& text);

struct VerifyParams {
  bool filter = true;                ///< false: "w/o filter" ablation, no rigid rejection
  double ransac_threshold_px = 8.0;  ///< RANSAC inlier threshold
  int ransac_iterations = 100;       ///< at most per frame (p3p adapts below it)
  double ransac_confidence = 0.99;
  RansacSolver ransac_solver = RansacSolver::p3p;
  uint64_t ransac_seed = 0;  ///< seed of the p3p sampling (each frame starts from it)
  /// p3p: stop a frame's RANSAC once a consensus large enough for the validity rules has been
  /// ruled out with ransac_confidence (false: adaptive RANSAC on the best consensus only).
  bool ransac_early_exit = true;
  bool warm_start = true;                    ///< try the previous frame's pose as first hypothesis
  double warm_start_min_inlier_ratio = 0.9;  ///< consensus a warm start must reach to skip RANSAC
  int min_anchors = 4;                       ///< PnP needs at least this many valid anchors
  double min_confidence = 0.5;               ///< anchors with alpha below are dropped
  double degeneracy_min_sigma_m = 0.005;     ///< 2nd principal std-dev below -> nearly collinear
  double min_inlier_ratio = 0.5;             ///< frames keeping fewer RANSAC inliers are invalid
  double min_anchor_survival = 0.5;  ///< ... or fewer inliers than this fraction of all anchors
  double eps_mean_px = 5.0;          ///< epsilon_mean
  double eps_max_px = 12.0;          ///< epsilon_max
  double eta_valid = 0.8;            ///< eta_v
  int max_invalid_run = 10;          ///< L_max
  double lambda_max = 0.2;           ///< C_n weight of e_max
  double lambda_valid = 1.0;         ///< C_n weight of r_valid
  double lambda_smooth = 1.0;        ///< C_n weight of E_smooth
  /// Pixel thresholds (ransac_threshold_px, eps_mean_px, eps_max_px, pose_noise_floor_px) are
  /// given for images of this width and scale with the width of the tracks' image.
  double reference_width_px = 640.0;
  double pose_noise_floor_px = 0.1;  ///< lower bound of the reprojection noise sigma
  /// Apply the conditioning rule below (false: the pose spread is measured and stored only).
  bool pose_gate = true;
  double max_rotation_std_deg = 1.0;    ///< frames whose pose is less determined are invalid
  double max_translation_std_mm = 5.0;  ///< ... (the anchors' centroid, one sigma)
  /// With pose_gate: a frame whose two halves of inliers (split_consistency.hpp) move apart by
  /// more than the motion tolerance and by more than split_sigma of their combined spread is
  /// non-rigid, hence invalid.
  bool split_check = true;
  double split_sigma = 3.0;
  double ambiguity_chi2 = 9.0;  ///< an alternative pose within this chi^2 gap is indistinguishable
  double motion_tolerance_deg = 2.0;  ///< poses closer than both tolerances are one motion
  double motion_tolerance_mm = 10.0;
  /// An ambiguous frame takes the pose whose motion distance from the last verified pose is at
  /// most this fraction of the other's; otherwise it is invalid.
  double continuity_ratio = 0.5;
  int smooth_window = 9;  ///< Savitzky-Golay window (odd) for the selected motion
  int smooth_order = 2;
  /// Stop a candidate's frames once it can no longer enter A (L_invalid >= L_max or too many
  /// invalid frames for eta_v); its statistics then cover the frames seen and reject_reason
  /// says so. Off by default: the paper reports e_mean of rejected candidates too.
  bool early_reject = false;
  /// Reject a candidate whose motion sinks the object into O0's support plane by more than
  /// max_support_penetration_mm (support_check.hpp; an addition to the paper).
  bool support_check = true;
  double max_support_penetration_mm = 20.0;
  /// Reject a candidate whose recovered motion jumps between two valid frames
  /// (motion_jump.hpp; an addition to the paper): a step more than max_jump_ratio times the
  /// median step of the jump_window steps on either side, or than that ratio times the floor.
  bool jump_check = true;
  double max_jump_ratio = 8.0;
  int jump_window = 4;
  double jump_floor_mm = 5.0;   ///< mm per frame
  double jump_floor_deg = 1.0;  ///< deg per frame
  /// Overlay videos (verify's overlays/<name>.mp4) are drawn at this fraction of the
  /// candidate's size, in (0, 1].
  double overlay_scale = 0.5;

  /// The same parameters with every pixel threshold scaled to an image `width` pixels wide.
  VerifyParams at_image_width(int width) const;

  /// Reads and checks the `verify` section; throws InputError naming the key.
  static VerifyParams from_config(const Config& config);
  /// Member-wise (the defaults test compares from_config(defaults) with X{}).
  bool operator==(const VerifyParams&) const = default;
};

}  // namespace gv2r::core
