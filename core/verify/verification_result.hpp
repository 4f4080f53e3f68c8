#pragma once
// Phase 3 output (result.json in docs/architecture.md): per-candidate statistics, the accepted
// selection and the smoothed relative motion of the anchor set in the robot base frame.

#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/anchors/anchor_set.hpp"
#include "core/geometry/pose.hpp"

namespace gv2r::core {

/// Why a frame is not valid (none for a valid frame). The verify summary counts them.
enum class FrameFault {
  none,
  lost_anchors,     ///< fewer visible anchors than PnP needs
  degenerate,       ///< the visible anchors are nearly collinear
  reprojection,     ///< no pose explains enough anchors within the RANSAC threshold
  ambiguous,        ///< a second pose explains the anchors as well and continuity cannot choose
  ill_conditioned,  ///< the pose is determined too loosely by the anchors (PoseUncertainty)
  nonrigid,         ///< the two halves of the anchors move apart (SplitConsistency)
};
const char* to_string(FrameFault fault);
/// Inverse of to_string; throws InputError naming `what` for an unknown name.
FrameFault frame_fault_from_string(const std::string& name, const std::string& what);

struct FrameEstimate {
  int t = 0;
  bool valid = false;
  FrameFault fault = FrameFault::none;
  int inliers = 0;
  /// Anchors that survived the visibility handling before PnP (tracking confidence >=
  /// verify.min_confidence and inside the image); -1 = not recorded (e.g. a baseline's frame).
  int visible = -1;
  double reprojection_error_px = 0.0;  ///< e_{n,t}: mean residual over RANSAC inliers
  Pose dT_camera = Pose::Identity();   ///< p_camera(t) = dT_camera * p_camera(0)
  std::string invalid_reason;          ///< empty when valid
  /// One standard deviation of the pose along its least determined rotation axis (deg) and of
  /// the anchors' centroid (mm), from pose_uncertainty; NaN where no pose was estimated.
  double rotation_std_deg = std::numeric_limits<double>::quiet_NaN();
  double translation_std_mm = std::numeric_limits<double>::quiet_NaN();
  /// chi^2 gap of the best alternative pose (pose_ambiguity.hpp); infinity when none was found.
  double ambiguity_chi2 = std::numeric_limits<double>::infinity();
  /// True when an ambiguous frame was resolved by continuity with the last verified pose.
  bool resolved_by_continuity = false;
};

struct CandidateResult {
  std::string name;
  bool accepted = false;
  std::optional<std::string> reject_reason;
  double e_mean = 0.0;      ///< px, over valid frames
  double e_max = 0.0;       ///< px
  double r_valid = 0.0;     ///< |T_valid| / T
  int L_invalid = 0;        ///< longest run of invalid frames
  double smoothness = 0.0;  ///< E_smooth
  double score = 0.0;       ///< C_n (lower is better)
  /// Anchor survival: the fraction of the anchor set surviving the visibility handling
  /// (FrameEstimate::visible / anchors), averaged over the candidate's verified frames, 0..1;
  /// NaN when not measured (written as null).
  double anchor_survival = std::numeric_limits<double>::quiet_NaN();
  std::vector<FrameEstimate> frames;
};

struct MotionSample {
  int t = 0;
  Pose dT_base = Pose::Identity();  ///< dT_base(t) = T_base_camera dT_camera(t) T_base_camera^-1
  bool verified = true;             ///< false for frames filled by SE(3) interpolation
};

struct VerificationResult {
  AnchorSet anchors;
  std::vector<CandidateResult> candidates;
  std::optional<std::string> selected;
  std::vector<MotionSample> motion;  ///< empty when nothing was selected
};

nlohmann::json to_json(const VerificationResult& result);
/// Parses result.json content; throws InputError naming `what` on a malformed document.
VerificationResult verification_result_from_json(const nlohmann::json& j, const std::string& what);

}  // namespace gv2r::core
