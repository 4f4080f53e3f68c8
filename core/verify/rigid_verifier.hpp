#pragma once
// Phase 3: rigid-geometric consistency of one candidate's tracks against the first-frame 3D
// anchors (per-frame PnP/RANSAC, validity and degeneracy rules, statistics, acceptance).

#include <string>
#include <vector>

#include "core/anchors/anchor_set.hpp"
#include "core/geometry/camera.hpp"
#include "core/tracking/tracks.hpp"
#include "core/verify/verification_result.hpp"
#include "core/verify/verify_params.hpp"

namespace gv2r::core {

/// True when the points are too close to a line for a stable pose: the second principal
/// standard deviation (metres) is below `min_sigma_m`. Fewer than 3 points are degenerate.
bool nearly_collinear(const std::vector<Eigen::Vector3d>& points, double min_sigma_m);

/// Verifies one candidate. Per frame: anchors with alpha < min_confidence or outside the image
/// are dropped; PnP runs only with >= min_anchors remaining, not nearly collinear; a frame is
/// valid when RANSAC keeps >= min_inlier_ratio of them (and >= 4) and >= min_anchor_survival
/// of all anchors (so a consensus on a remnant cannot verify the object). Then statistics,
/// E_smooth, C_n and acceptance (with `params.filter == false` every candidate with a valid frame
/// is accepted: the paper's "w/o filter" ablation).
CandidateResult verify_candidate(const std::string& name, const AnchorSet& anchors,
                                 const Tracks& tracks, const Intrinsics& K,
                                 const VerifyParams& params);

/// Index of the selected candidate, or -1. With the filter on: the accepted candidate with
/// the lowest C_n. With the filter off: the first accepted candidate in the given order (the
/// ablation transfers whatever the semantic screening let through).
int select_candidate(const std::vector<CandidateResult>& candidates, const VerifyParams& params);

}  // namespace gv2r::core
