#include "core/verify/verify_params.hpp"

#include "core/common/error.hpp"

namespace gv2r::core {
namespace {

// Every key of the `verify` section, in the order they are read; only the RANSAC seed is
// checked here (it must not be negative before it becomes unsigned).
VerifyParams read_verify_section(const Config& config) {
  VerifyParams p;
  p.filter = config.get<bool>("verify.filter");
  p.ransac_threshold_px = config.get<double>("verify.ransac_threshold_px");
  p.ransac_iterations = config.get<int>("verify.ransac_iterations");
  p.ransac_confidence = config.get<double>("verify.ransac_confidence");
  p.ransac_solver = parse_ransac_solver(config.get<std::string>("verify.ransac_solver"));
  {
    const int seed = config.get<int>("verify.ransac_seed");
    require_input(seed >= 0, "verify.ransac_seed: must not be negative");
    p.ransac_seed = static_cast<uint64_t>(seed);
  }
  p.ransac_early_exit = config.get<bool>("verify.ransac_early_exit");
  p.warm_start = config.get<bool>("verify.warm_start");
  p.warm_start_min_inlier_ratio = config.get<double>("verify.warm_start_min_inlier_ratio");
  p.min_anchors = config.get<int>("verify.min_anchors");
  p.min_confidence = config.get<double>("verify.min_confidence");
  p.degeneracy_min_sigma_m = config.get<double>("verify.degeneracy_min_sigma_m");
  p.min_inlier_ratio = config.get<double>("verify.min_inlier_ratio");
  p.min_anchor_survival = config.get<double>("verify.min_anchor_survival");
  p.eps_mean_px = config.get<double>("verify.eps_mean_px");
  p.eps_max_px = config.get<double>("verify.eps_max_px");
  p.eta_valid = config.get<double>("verify.eta_valid");
  p.max_invalid_run = config.get<int>("verify.max_invalid_run");
  p.lambda_max = config.get<double>("verify.lambda_max");
  p.lambda_valid = config.get<double>("verify.lambda_valid");
  p.lambda_smooth = config.get<double>("verify.lambda_smooth");
  p.reference_width_px = config.get<double>("verify.reference_width_px");
  p.pose_noise_floor_px = config.get<double>("verify.pose_noise_floor_px");
  p.pose_gate = config.get<bool>("verify.pose_gate");
  p.max_rotation_std_deg = config.get<double>("verify.max_rotation_std_deg");
  p.max_translation_std_mm = config.get<double>("verify.max_translation_std_mm");
  p.split_check = config.get<bool>("verify.split_check");
  p.split_sigma = config.get<double>("verify.split_sigma");
  p.ambiguity_chi2 = config.get<double>("verify.ambiguity_chi2");
  p.motion_tolerance_deg = config.get<double>("verify.motion_tolerance_deg");
  p.motion_tolerance_mm = config.get<double>("verify.motion_tolerance_mm");
  p.support_check = config.get<bool>("verify.support_check");
  p.max_support_penetration_mm = config.get<double>("verify.max_support_penetration_mm");
  p.jump_check = config.get<bool>("verify.jump_check");
  p.max_jump_ratio = config.get<double>("verify.max_jump_ratio");
  p.jump_window = config.get<int>("verify.jump_window");
  p.jump_floor_mm = config.get<double>("verify.jump_floor_mm");
  p.jump_floor_deg = config.get<double>("verify.jump_floor_deg");
  p.overlay_scale = config.get<double>("verify.overlay_scale");
  p.continuity_ratio = config.get<double>("verify.continuity_ratio");
  p.smooth_window = config.get<int>("verify.smooth_window");
  p.smooth_order = config.get<int>("verify.smooth_order");
  p.early_reject = config.get<bool>("verify.early_reject");
  return p;
}

// Throws InputError naming the first key whose value is out of its range.
void require_valid(const VerifyParams& p) {
  require_input(p.ransac_threshold_px > 0, "verify.ransac_threshold_px: must be positive");
  require_input(p.ransac_iterations > 0, "verify.ransac_iterations: must be positive");
  require_input(p.ransac_confidence > 0 && p.ransac_confidence < 1,
                "verify.ransac_confidence: must be in (0, 1)");
  require_input(p.warm_start_min_inlier_ratio >= 0 && p.warm_start_min_inlier_ratio <= 1,
                "verify.warm_start_min_inlier_ratio: must be in [0, 1]");
  require_input(p.min_confidence >= 0 && p.min_confidence <= 1,
                "verify.min_confidence: must be in [0, 1]");
  require_input(p.degeneracy_min_sigma_m >= 0,
                "verify.degeneracy_min_sigma_m: must not be negative");
  require_input(p.min_inlier_ratio >= 0 && p.min_inlier_ratio <= 1,
                "verify.min_inlier_ratio: must be in [0, 1]");
  require_input(p.min_anchor_survival >= 0 && p.min_anchor_survival <= 1,
                "verify.min_anchor_survival: must be in [0, 1]");
  require_input(p.eps_mean_px > 0, "verify.eps_mean_px: must be positive");
  require_input(p.eps_max_px > 0, "verify.eps_max_px: must be positive");
  require_input(p.eta_valid > 0 && p.eta_valid < 1, "verify.eta_valid: must be in (0, 1)");
  require_input(p.max_invalid_run >= 1, "verify.max_invalid_run: must be at least 1");
  require_input(p.lambda_max >= 0, "verify.lambda_max: must not be negative");
  require_input(p.lambda_valid >= 0, "verify.lambda_valid: must not be negative");
  require_input(p.lambda_smooth >= 0, "verify.lambda_smooth: must not be negative");
  require_input(p.min_anchors >= 4, "verify.min_anchors: PnP needs at least 4");
  require_input(p.reference_width_px > 0, "verify.reference_width_px: must be positive");
  require_input(p.pose_noise_floor_px > 0, "verify.pose_noise_floor_px: must be positive");
  require_input(p.max_rotation_std_deg > 0, "verify.max_rotation_std_deg: must be positive");
  require_input(p.max_translation_std_mm > 0, "verify.max_translation_std_mm: must be positive");
  require_input(p.ambiguity_chi2 >= 0, "verify.ambiguity_chi2: must not be negative");
  require_input(p.max_jump_ratio > 1, "verify.max_jump_ratio: must be > 1");
  require_input(p.split_sigma > 0, "verify.split_sigma: must be positive");
  require_input(p.jump_window >= 1, "verify.jump_window: must be >= 1");
  require_input(p.jump_floor_mm > 0 && p.jump_floor_deg > 0,
                "verify.jump_floor_mm/_deg: must be positive");
  require_input(p.motion_tolerance_deg > 0 && p.motion_tolerance_mm > 0,
                "verify.motion_tolerance_deg/_mm: must be positive");
  require_input(p.max_support_penetration_mm > 0,
                "verify.max_support_penetration_mm: must be positive");
  require_input(p.overlay_scale > 0 && p.overlay_scale <= 1,
                "verify.overlay_scale: must be in (0, 1]");
  require_input(p.continuity_ratio > 0 && p.continuity_ratio < 1,
                "verify.continuity_ratio: must be in (0, 1)");
  require_input(p.smooth_window >= 1 && p.smooth_window % 2 == 1,
                "verify.smooth_window: must be a positive odd number of frames");
  require_input(p.smooth_order >= 0 && p.smooth_order < p.smooth_window,
                "verify.smooth_order: must be below verify.smooth_window");
}

}  // namespace

RansacSolver parse_ransac_solver(const std::string& text) {
  if (text == "p3p") return RansacSolver::p3p;
  if (text == "opencv_epnp") return RansacSolver::opencv_epnp;
  throw InputError("verify.ransac_solver: '" + text + "' is not a solver (p3p | opencv_epnp)");
}

VerifyParams VerifyParams::at_image_width(int width) const {
  VerifyParams scaled = *this;
  const double s = static_cast<double>(width) / reference_width_px;
  scaled.ransac_threshold_px *= s;
  scaled.eps_mean_px *= s;
  scaled.eps_max_px *= s;
  scaled.pose_noise_floor_px *= s;
  scaled.reference_width_px = static_cast<double>(width);
  return scaled;
}

VerifyParams VerifyParams::from_config(const Config& config) {
  VerifyParams p = read_verify_section(config);
  require_valid(p);
  return p;
}

}  // namespace gv2r::core
