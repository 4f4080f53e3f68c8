#pragma once
// Phase 1: semantic anchors sampled from the part masks of the real first RGB-D frame, and the
// two point-selection strategies of the paper's anchor ablation (Table "Anchor selection and
// PnP diagnostic").

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <string>

#include "core/anchors/anchor_set.hpp"
#include "core/config/config.hpp"
#include "core/io/scene_bundle.hpp"

namespace gv2r::core {

enum class AnchorStrategy {
  kSemantic,     ///< part-wise depth-aware KMeans (the paper's method)
  kRandom,       ///< uniform random over all valid-depth pixels of the image
  kUniformMask,  ///< uniform random inside the object mask (valid depth)
};

struct AnchorParams {
  AnchorStrategy strategy = AnchorStrategy::kSemantic;
  int clusters_per_part = 20;       ///< K_m (the paper: 5)
  double boundary_margin_px = 4.0;  ///< eps_b
  double depth_norm_m = 1.0;        ///< d_s
  int max_samples_per_part = 4000;  ///< thinning bound before KMeans
  double min_separation_px = 8.0;   ///< near-duplicate suppression radius
  /// Each centre's anchor moves to the most trackable pixel of its own cluster within this
  /// radius (px at 640 px image width, scaled with the width): the largest minimum eigenvalue
  /// of the 7x7 structure tensor (cv::cornerMinEigenVal), so that an anchor sits on texture a
  /// tracker can follow rather than inside a uniform patch. 0: the nearest pixel to the centre.
  double trackable_radius_px = 0.0;
  /// Side (odd, px) of the window whose valid depths give an anchor's depth (local_depth.hpp);
  /// 1: the depth at the anchor's pixel alone.
  int depth_window_px = 7;
  int kmeans_iterations = 50;
  int kmeans_attempts = 3;
  uint64_t seed = 0;

  /// Reads the `anchors` section. Throws InputError on an unknown strategy.
  static AnchorParams from_config(const Config& config);
  /// Member-wise (the defaults test compares from_config(defaults) with X{}).
  bool operator==(const AnchorParams&) const = default;
};

AnchorStrategy parse_anchor_strategy(const std::string& name);

/// Whether the tracker can follow an anchor at a pixel of I0 (tracker_anchor_usability in
/// core/tracking/lk_anchor_usability.hpp); empty: every pixel.
using AnchorUsability = std::function<bool(const Eigen::Vector2d&)>;

/// Samples anchors with `params.strategy`. The random and uniform-mask strategies draw as many
/// anchors as the semantic strategy yields on the same scene, so the ablation compares equal
/// counts. Anchor ids are 0..N-1 in the returned order; p_camera is metric in the camera frame,
/// its depth the local estimate of `params.depth_window_px` around the pixel (local_depth.hpp,
/// on the anchor's part mask eroded as the lk tracker erodes its templates' support); a pixel
/// without an estimate gets no anchor. `usable` applies to the semantic strategy only (the
/// ablation strategies draw blind on purpose).
/// Throws InputError when no part yields an anchor.
AnchorSet sample_anchors(const SceneBundle& scene, const AnchorParams& params,
                         const AnchorUsability& usable = {});

/// The semantic strategy alone (exposed for tests): per part, the valid region Omega_m (mask,
/// depth > 0, distance to the mask edge > eps_b), thinning, KMeans on [u/W, v/H, D/d_s], the
/// nearest valid pixel to each centre (or the most trackable one of its cluster near it),
/// suppression of near duplicates. A centre's pixel that `usable` rejects or that has no local
/// depth estimate gives way to the nearest pixel of its cluster, then of its part, that passes
/// both and keeps min_separation_px from the anchors already placed; when none does, the
/// cluster gives no anchor.
AnchorSet sample_semantic_anchors(const SceneBundle& scene, const AnchorParams& params,
                                  const AnchorUsability& usable = {});

}  // namespace gv2r::core
