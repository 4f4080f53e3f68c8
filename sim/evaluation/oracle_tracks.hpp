#pragma once
// The tracking ORACLE (evaluation only): where each anchor truly is in every frame of a
// candidate, from the stand-in's ground truth. It answers "what would the rest of the pipeline
// do with perfect tracks?" and so separates tracking failures from planning or execution ones.
//
// Anchor k, back-projected in O0's camera frame as p_k (anchors.json p_camera), moves with the
// candidate's true object motion dT_camera(t) (ground_truth/<name>.json "motion") and projects
// with the observation's intrinsics: uv_k(t) = pi(K, dT_camera(t) p_k). Visibility is 1 when
// the point is in front of the camera and inside the image, else 0: no self-occlusion, no
// occluding hand, and the true motion rather than the video's pixels -- drift, non-rigid warps
// and camera shake of a corrupted candidate are not in it (wrong semantics is: its ground
// truth is the wrong motion that was rendered). The pipeline reads these tracks only through
// the external-tracks interface (`tracking.tracker: external`), never the ground truth itself.

#include <nlohmann/json.hpp>

#include "core/anchors/anchor_set.hpp"
#include "core/geometry/camera.hpp"
#include "core/tracking/tracks.hpp"

namespace gv2r::sim {

/// Tracks of `anchors` through the frames of `ground_truth` (a parsed ground_truth/<name>.json:
/// "motion":[{"t", "dT_camera":[16]}...], t = 0..T-1), in camera pixels of `intrinsics`.
/// Throws core::InputError when the motion is missing, has no frame, or its frames are not
/// 0..T-1 in order.
core::Tracks oracle_tracks(const nlohmann::json& ground_truth, const core::AnchorSet& anchors,
                           const core::Intrinsics& intrinsics);

}  // namespace gv2r::sim
