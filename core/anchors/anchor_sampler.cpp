#include "core/anchors/anchor_sampler.hpp"

#include <algorithm>
#include <limits>
#include <numeric>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <random>

#include "core/anchors/kmeans.hpp"
#include "core/anchors/local_depth.hpp"
#include "core/common/error.hpp"
#include "core/tracking/template_support.hpp"

namespace gv2r::core {
namespace {

struct Pixel {
  int u, v;
  float depth_m;
};

// Pixels of `mask` with valid depth whose distance to the mask edge exceeds `margin_px`.
std::vector<Pixel> valid_region(const cv::Mat& mask, const cv::Mat& depth_m, double margin_px) {
  // Distance to the nearest pixel outside the mask; the image border counts as outside.
  cv::Mat padded;
  cv::copyMakeBorder(mask, padded, 1, 1, 1, 1, cv::BORDER_CONSTANT, 0);
  cv::Mat distance;
  cv::distanceTransform(padded, distance, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  std::vector<Pixel> pixels;
  for (int v = 0; v < mask.rows; ++v) {
    const uchar* m = mask.ptr<uchar>(v);
    const float* d = depth_m.ptr<float>(v);
    const float* dist = distance.ptr<float>(v + 1) + 1;
    for (int u = 0; u < mask.cols; ++u)
      if (m[u] && d[u] > 0.0f && dist[u] > margin_px) pixels.push_back({u, v, d[u]});
  }
  return pixels;
}

// Keeps at most `max_count` pixels by an even stride (deterministic thinning of dense samples).
std::vector<Pixel> thin(std::vector<Pixel> pixels, int max_count) {
  if (max_count <= 0 || static_cast<int>(pixels.size()) <= max_count) return pixels;
  std::vector<Pixel> kept;
  kept.reserve(static_cast<size_t>(max_count));
  const double stride = static_cast<double>(pixels.size()) / max_count;
  for (int i = 0; i < max_count; ++i) kept.push_back(pixels[static_cast<size_t>(i * stride)]);
  return kept;
}

bool far_from_all(const AnchorSet& anchors, const Eigen::Vector2d& uv, double min_separation) {
  return std::all_of(anchors.begin(), anchors.end(),
                     [&](const Anchor& a) { return (a.uv - uv).norm() >= min_separation; });
}

// The anchor at pixel (u, v) of `part`, its 3D point from the local depth estimate around the
// pixel (local_depth.hpp) on `depth_mask`; nullopt when too few depths there are valid.
std::optional<Anchor> make_anchor(const SceneBundle& scene, const std::string& part,
                                  const cv::Mat& depth_mask, int u, int v, int window_px) {
  const std::optional<double> depth = local_depth(scene.depth_m, depth_mask, u, v, window_px);
  if (!depth) return std::nullopt;
  Anchor a;
  a.part = part;
  a.uv = {static_cast<double>(u), static_cast<double>(v)};
  a.p_camera = scene.intrinsics.back_project(u, v, *depth);
  return a;
}

// The pixels whose depths may enter the estimate of an anchor on a part: the part's mask eroded
// as the lk tracker erodes its templates' support (the outline mixes object and background
// depths), or the mask itself for a pixel the erosion removes (anchors.boundary_margin_px
// under the erosion).
struct DepthSupport {
  cv::Mat mask, eroded;
  explicit DepthSupport(const cv::Mat& part_mask)
      : mask(part_mask), eroded(lk_template_support(part_mask)) {}
  const cv::Mat& at(int u, int v) const { return eroded.at<uchar>(v, u) ? eroded : mask; }
};

// The part whose mask holds (u, v), or nullptr (background).
const PartMask* part_at(const SceneBundle& scene, int u, int v) {
  for (const auto& part : scene.parts)
    if (part.mask.at<uchar>(v, u)) return &part;
  return nullptr;
}

// `count` distinct pixels drawn uniformly from the candidates (seeded); a candidate without a
// local depth estimate is passed over.
AnchorSet draw_uniform(const SceneBundle& scene, const cv::Mat& region, size_t count,
                       const AnchorParams& params) {
  std::vector<cv::Point> candidates;
  cv::findNonZero(region, candidates);
  std::mt19937_64 rng(params.seed);
  std::shuffle(candidates.begin(), candidates.end(), rng);
  std::vector<DepthSupport> supports;
  for (const auto& part : scene.parts) supports.emplace_back(part.mask);
  AnchorSet anchors;
  for (const auto& p : candidates) {
    if (anchors.size() >= count) break;
    const PartMask* part = part_at(scene, p.x, p.y);
    const cv::Mat mask =
        part ? supports[static_cast<size_t>(part - scene.parts.data())].at(p.x, p.y) : cv::Mat();
    const auto anchor = make_anchor(scene, part ? part->name : "background", mask, p.x, p.y,
                                    params.depth_window_px);
    if (anchor) anchors.push_back(*anchor);
  }
  return anchors;
}

// Minimum eigenvalue of the 7x7 structure tensor of the grey image (CV_32F).
cv::Mat min_eigenvalue_map(const cv::Mat& bgr) {
  cv::Mat gray, eigen;
  cv::cvtColor(bgr, gray, cv::COLOR_BGR2GRAY);
  cv::cornerMinEigenVal(gray, eigen, 7, 3);
  return eigen;
}

// Index of the pixel of cluster `label` within `radius` of region[start] whose trackability is
// the largest (region[start] itself when none is better).
size_t most_trackable(const std::vector<Pixel>& region, const std::vector<int>& labels, int label,
                      size_t start, const cv::Mat& trackability, double radius) {
  size_t best = start;
  float best_score = trackability.at<float>(region[start].v, region[start].u);
  const double r2 = radius * radius;
  for (size_t i = 0; i < region.size(); ++i) {
    if (labels[i] != label) continue;
    const double du = region[i].u - region[start].u, dv = region[i].v - region[start].v;
    if (du * du + dv * dv > r2) continue;
    const float score = trackability.at<float>(region[i].v, region[i].u);
    if (score > best_score) {
      best_score = score;
      best = i;
    }
  }
  return best;
}

// Index of the feature nearest to `centre`.
size_t nearest_feature(const std::vector<Eigen::Vector3d>& features,
                       const Eigen::Vector3d& centre) {
  size_t best = 0;
  double best_d = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < features.size(); ++i) {
    const double d = (features[i] - centre).squaredNorm();
    if (d < best_d) {
      best_d = d;
      best = i;
    }
  }
  return best;
}

// Places a part's anchors: a cluster's pixel becomes an anchor when the tracker can use it
// (`usable`, when given) and it has a local depth estimate; otherwise the nearest such pixel of
// its cluster, then of the rest of the part, that keeps min_separation_px from the anchors
// placed so far; none: the cluster gives no anchor. A pixel's verdict is computed once.
class PartPlacement {
 public:
  PartPlacement(const SceneBundle& scene, const PartMask& part, const std::vector<Pixel>& region,
                const std::vector<int>& labels, const AnchorParams& params,
                const AnchorUsability& usable)
      : scene_(scene),
        part_(part),
        support_(part.mask),
        region_(region),
        labels_(labels),
        params_(params),
        usable_(usable),
        tried_(region.size(), 0) {}

  std::optional<Anchor> place(size_t start, const AnchorSet& placed) {
    if (auto anchor = try_pixel(start)) return anchor;
    std::vector<std::pair<double, size_t>> order;  // (squared distance, index), own cluster first
    order.reserve(region_.size());
    for (size_t i = 0; i < region_.size(); ++i) {
      const double du = region_[i].u - region_[start].u, dv = region_[i].v - region_[start].v;
      const double other_cluster = labels_[i] == labels_[start] ? 0.0 : 1e12;
      order.emplace_back(du * du + dv * dv + other_cluster, i);
    }
    std::sort(order.begin(), order.end());
    for (const auto& [key, i] : order) {
      const Eigen::Vector2d uv(region_[i].u, region_[i].v);
      if (tried_[i] || !far_from_all(placed, uv, params_.min_separation_px)) continue;
      if (auto anchor = try_pixel(i)) return anchor;
    }
    return std::nullopt;
  }

 private:
  std::optional<Anchor> try_pixel(size_t i) {
    if (tried_[i]) return std::nullopt;
    tried_[i] = 1;
    const int u = region_[i].u, v = region_[i].v;
    if (usable_ && !usable_(Eigen::Vector2d(u, v))) return std::nullopt;
    return make_anchor(scene_, part_.name, support_.at(u, v), u, v, params_.depth_window_px);
  }

  const SceneBundle& scene_;
  const PartMask& part_;
  const DepthSupport support_;
  const std::vector<Pixel>& region_;
  const std::vector<int>& labels_;
  const AnchorParams& params_;
  const AnchorUsability& usable_;
  std::vector<unsigned char> tried_;  // pixels found unusable (a usable one becomes an anchor)
};

}  // namespace

AnchorStrategy parse_anchor_strategy(const std::string& name) {
  if (name == "semantic") return AnchorStrategy::kSemantic;
  if (name == "random") return AnchorStrategy::kRandom;
  if (name == "uniform_mask") return AnchorStrategy::kUniformMask;
  throw InputError("anchors.strategy: unknown strategy '" + name +
                   "' (semantic, random, uniform_mask)");
}

AnchorParams AnchorParams::from_config(const Config& config) {
  AnchorParams p;
  p.strategy = parse_anchor_strategy(config.get<std::string>("anchors.strategy"));
  p.clusters_per_part = config.get<int>("anchors.clusters_per_part");
  p.boundary_margin_px = config.get<double>("anchors.boundary_margin_px");
  p.depth_norm_m = config.get<double>("anchors.depth_norm_m");
  p.max_samples_per_part = config.get<int>("anchors.max_samples_per_part");
  p.min_separation_px = config.get<double>("anchors.min_separation_px");
  p.kmeans_iterations = config.get<int>("anchors.kmeans_iterations");
  p.kmeans_attempts = config.get<int>("anchors.kmeans_attempts");
  p.seed = config.get<uint64_t>("anchors.seed");
  p.trackable_radius_px = config.get<double>("anchors.trackable_radius_px");
  p.depth_window_px = config.get<int>("anchors.depth_window_px");
  require_input(p.depth_window_px >= 1 && p.depth_window_px % 2 == 1,
                "anchors.depth_window_px: must be a positive odd number");
  require_input(p.trackable_radius_px >= 0, "anchors.trackable_radius_px: must not be negative");
  require_input(p.clusters_per_part > 0, "anchors.clusters_per_part: must be positive");
  require_input(p.depth_norm_m > 0, "anchors.depth_norm_m: must be positive");
  require_input(p.boundary_margin_px >= 0, "anchors.boundary_margin_px: must not be negative");
  require_input(p.max_samples_per_part >= p.clusters_per_part,
                "anchors.max_samples_per_part: must be at least anchors.clusters_per_part");
  require_input(p.min_separation_px >= 0, "anchors.min_separation_px: must not be negative");
  require_input(p.kmeans_iterations >= 1, "anchors.kmeans_iterations: must be at least 1");
  require_input(p.kmeans_attempts >= 1, "anchors.kmeans_attempts: must be at least 1");
  return p;
}

AnchorSet sample_semantic_anchors(const SceneBundle& scene, const AnchorParams& params,
                                  const AnchorUsability& usable) {
  const double W = scene.rgb.cols, H = scene.rgb.rows;
  const double radius = params.trackable_radius_px * W / 640.0;
  const cv::Mat trackability = radius > 0.0 ? min_eigenvalue_map(scene.rgb) : cv::Mat();
  AnchorSet anchors;
  for (size_t m = 0; m < scene.parts.size(); ++m) {
    const auto& part = scene.parts[m];
    const auto region = thin(valid_region(part.mask, scene.depth_m, params.boundary_margin_px),
                             params.max_samples_per_part);
    if (region.empty()) continue;
    std::vector<Eigen::Vector3d> features;
    features.reserve(region.size());
    for (const auto& p : region)
      features.emplace_back(p.u / W, p.v / H, p.depth_m / params.depth_norm_m);
    // A per-part seed keeps parts independent of each other's order.
    const auto clusters = kmeans(features, params.clusters_per_part, params.kmeans_iterations,
                                 params.kmeans_attempts, params.seed * 1000003ULL + m);
    PartPlacement placement(scene, part, region, clusters.labels, params, usable);
    for (size_t c = 0; c < clusters.centres.size(); ++c) {
      size_t best = nearest_feature(features, clusters.centres[c]);
      if (radius > 0.0)
        best = most_trackable(region, clusters.labels, static_cast<int>(c), best, trackability,
                              radius);
      const Eigen::Vector2d uv(region[best].u, region[best].v);
      if (!far_from_all(anchors, uv, params.min_separation_px)) continue;  // a near duplicate
      if (auto anchor = placement.place(best, anchors)) anchors.push_back(std::move(*anchor));
    }
  }
  return anchors;
}

AnchorSet sample_anchors(const SceneBundle& scene, const AnchorParams& params,
                         const AnchorUsability& usable) {
  AnchorSet anchors = sample_semantic_anchors(scene, params, usable);
  require_input(!anchors.empty(),
                "scene: no part mask has valid pixels farther than anchors.boundary_margin_px from "
                "its edge; no anchor can be sampled");
  const size_t count = anchors.size();
  if (params.strategy == AnchorStrategy::kRandom) {
    anchors = draw_uniform(scene, scene.depth_m > 0.0f, count, params);
  } else if (params.strategy == AnchorStrategy::kUniformMask) {
    anchors = draw_uniform(scene, (scene.depth_m > 0.0f) & scene.object_mask(), count, params);
  }
  for (size_t i = 0; i < anchors.size(); ++i) anchors[i].id = static_cast<int>(i);
  return anchors;
}

}  // namespace gv2r::core
