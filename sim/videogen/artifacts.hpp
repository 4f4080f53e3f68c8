#pragma once
// Artifacts of the generated-video stand-in, the failure kinds the paper names, each with a
// severity in [0, 1] and a frame range (pixel sizes below are for a 640 px wide video and
// scale with its width):
//   drift            the largest visible part's texture slides against the rest of the object
//                    (up to 24 px at severity 1, growing linearly over the range);
//   nonrigid         an elastic image-space warp over the object region, growing over time
//                    (amplitude up to 30 px, wavelength half the region);
//   occlusion        a floating skin-coloured "hand" covers the object for the frame range
//                    (its length grows with the severity, 20%..70% of the video);
//   scale            the object's image is scaled about its centroid inconsistently with its
//                    motion (up to +-35%), the uncovered background is filled in;
//   shake            global image jitter (up to 8 px and 0.6 deg), frames 1..T-1;
//   wrong_semantics  applied to the script: the object moves the wrong way ("reversed": the
//                    motion turned by 180 deg about the vertical through the object's start,
//                    "mirrored": by 90 deg); it stays rigid, so only a semantic screen can
//                    catch it;
//   teleport         applied to the script: from a frame in the middle third on, the object is
//                    displaced by up to 12 cm horizontally at once (a physically impossible jump);
//   through_table    applied to the script: the object sinks into the table, up to 10 cm by the
//                    end of the range;
//   vanish           the object is not in the video for the frame range (background shown;
//                    20%..70% of the video);
//   duplicate        a second copy of the object appears beside it (offset 0.6..1.0 of its size);
//   identity         from a frame in the middle third on, the object changes colour (hue turned
//                    by 60..120 deg): another object, so a semantic screen should catch it.
// wrong_semantics and identity are semantic failures (is_semantic_failure).
// Image-space artifacts work on BGR frames (CV_8UC3); frame 0 is never changed.

#include <cstdint>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "core/common/random.hpp"
#include "core/geometry/pose.hpp"
#include "core/io/scene_bundle.hpp"

namespace gv2r::sim {

/// The video width the artifacts' and imperfections' pixel sizes are given for; they scale with
/// the width of the video.
inline constexpr double kArtifactReferenceWidthPx = 640.0;

enum class ArtifactKind {
  kDrift,
  kNonRigid,
  kOcclusion,
  kScale,
  kShake,
  kWrongSemantics,
  kTeleport,
  kThroughTable,
  kVanish,
  kDuplicate,
  kIdentity
};

/// Every kind, in the order above.
const std::vector<ArtifactKind>& artifact_kinds();
/// "drift", "nonrigid", "occlusion", "scale", "shake", "wrong_semantics", "teleport",
/// "through_table", "vanish", "duplicate", "identity".
std::string artifact_kind_name(ArtifactKind kind);
/// Inverse of artifact_kind_name; throws core::InputError naming `what` otherwise.
ArtifactKind parse_artifact_kind(const std::string& text, const std::string& what);
/// Whether a candidate with this artifact shows the wrong task or the wrong object (what a
/// semantic screen is for): wrong_semantics and identity.
bool is_semantic_failure(ArtifactKind kind);

struct Artifact {
  ArtifactKind kind = ArtifactKind::kDrift;
  double severity = 0.5;  ///< [0, 1]
  int first_frame = -1;   ///< inclusive; -1 = choose from the seed (make_artifact)
  int last_frame = -1;    ///< inclusive
  std::uint64_t seed = 0;
  std::string variant;  ///< wrong_semantics: "reversed" | "mirrored"; scale: "grow" | "shrink"
  bool operator==(const Artifact&) const = default;
};

nlohmann::json to_json(const Artifact& artifact);

/// How corrupted candidates are drawn (config videogen.*).
struct ArtifactSampling {
  double clean_fraction = 0.3;
  int max_artifacts = 2;
  double severity_min = 0.2, severity_max = 1.0;
  /// Per kind, artifact_kinds() order: the first six 1, the failure modes added after them 0.
  std::vector<double> weights = {1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  bool operator==(const ArtifactSampling&) const = default;
};

/// Completes a requested artifact (kind, severity; frames < 0 are chosen from `random`) for a
/// video of `frames` frames. Throws core::InputError for a severity outside [0, 1] or a frame
/// range outside the video.
Artifact make_artifact(Artifact request, int frames, core::Random& random);

/// None (a clean candidate, with probability clean_fraction) or 1..max_artifacts artifacts of
/// distinct kinds.
std::vector<Artifact> sample_artifacts(const ArtifactSampling& sampling, int frames,
                                       core::Random& random);

/// Script-space artifacts: wrong semantics turns the rigid motion about the vertical axis
/// through the object's start position (base frame); teleport and through_table displace the
/// poses of their frames. Other kinds return the poses unchanged.
std::vector<core::Pose> apply_script_artifact(const Artifact& artifact,
                                              const std::vector<core::Pose>& T_base_object);

/// The object's image region in one frame (from the renderer's segmentation).
struct ObjectRegion {
  cv::Mat mask;                       ///< CV_8U 0/255, union of the parts
  std::vector<core::PartMask> parts;  ///< per part
  cv::Rect box;                       ///< bounding box of mask (empty when not visible)
  cv::Point2d centroid;
};
ObjectRegion object_region(const std::vector<core::PartMask>& parts);

/// `box` grown by `margin` px on every side, clipped to an image of `size`.
cv::Rect grown_box(const cv::Rect& box, int margin, const cv::Size& size);

/// Applies an image-space artifact to frame `t` of `frames` in place. `background` is the
/// frame rendered without the object (needed by `scale`; may be empty for the others).
void apply_image_artifact(const Artifact& artifact, int t, int frames, const ObjectRegion& region,
                          const cv::Mat& background, cv::Mat& bgr);

/// Whether the artifact needs a background render (scale, vanish) at frame t.
bool needs_background(const Artifact& artifact, int t);

}  // namespace gv2r::sim
