#pragma once
// Parameters of Phase 3 (config section `verify`), with the paper's values as defaults.

#include "core/config/config.hpp"

namespace gv2r::core {

struct VerifyParams {
  bool filter = true;                ///< false: "w/o filter" ablation, no rigid rejection
  double ransac_threshold_px = 8.0;  ///< RANSAC inlier threshold
  int ransac_iterations = 100;
  double ransac_confidence = 0.99;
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
  int smooth_window = 9;             ///< Savitzky-Golay window (odd) for the selected motion
  int smooth_order = 2;

  /// Reads and checks the `verify` section; throws InputError naming the key.
  static VerifyParams from_config(const Config& config);
};

}  // namespace gv2r::core
