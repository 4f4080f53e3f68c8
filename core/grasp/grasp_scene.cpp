#include "core/grasp/grasp_scene.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <opencv2/imgproc.hpp>
#include <random>

#include "core/common/error.hpp"
#include "core/common/statistics.hpp"

namespace gv2r::core {
namespace {

// The mask's pixels with valid depth, row by row.
std::vector<cv::Point> object_pixels(const cv::Mat& mask, const cv::Mat& depth_m) {
  std::vector<cv::Point> pixels;
  for (int v = 0; v < mask.rows; ++v) {
    const uint8_t* mask_row = mask.ptr<uint8_t>(v);
    const float* depth_row = depth_m.ptr<float>(v);
    for (int u = 0; u < mask.cols; ++u)
      if (mask_row[u] && depth_row[u] > 0.0f) pixels.emplace_back(u, v);
  }
  return pixels;
}

// Mask pixels far behind the object's median depth show the background through an imprecise
// mask edge: they are not the object.
void drop_background(std::vector<cv::Point>& pixels, const cv::Mat& depth_m,
                     double object_max_depth_m) {
  std::vector<float> depths;
  depths.reserve(pixels.size());
  for (const auto& px : pixels) depths.push_back(depth_m.at<float>(px.y, px.x));
  const float limit = static_cast<float>(median(depths, EvenMedian::upper)) +
                      static_cast<float>(object_max_depth_m);
  std::erase_if(pixels, [&](const cv::Point& px) { return depth_m.at<float>(px.y, px.x) > limit; });
}

// A deterministic subsample (back in row order) when the object is large in the image.
void subsample(std::vector<cv::Point>& pixels, int max_points, uint64_t seed) {
  if (static_cast<int>(pixels.size()) <= max_points) return;
  std::mt19937_64 rng(seed);
  std::shuffle(pixels.begin(), pixels.end(), rng);
  pixels.resize(static_cast<size_t>(max_points));
  std::sort(pixels.begin(), pixels.end(), [](const cv::Point& a, const cv::Point& b) {
    return a.y != b.y ? a.y < b.y : a.x < b.x;
  });
}

// The surface point (and normal) of each object pixel: a depth normal from a local plane fit,
// or a silhouette normal where the surface is seen edge-on (near the mask edge, or nearer than
// a neighbour across a depth jump).
class SurfaceNormals {
 public:
  // `pixels`: the object pixels the points will be asked for (they bound the silhouette field).
  SurfaceNormals(const cv::Mat& depth_m, const cv::Mat& mask, const Intrinsics& intrinsics,
                 const GraspSceneOptions& options, const std::vector<cv::Point>& pixels);
  // The object's surface point at pixel px, in the base frame.
  SurfacePoint point_at(const cv::Point& px, const Pose& T_base_camera);

 private:
  float depth_at(int u, int v) const;
  bool fit_normal(int u, int v, float d0, Eigen::Vector3d& normal);
  bool silhouette_normal(const Eigen::Vector2d& outward, const Eigen::Vector3d& p_camera,
                         Eigen::Vector3d& normal) const;
  Eigen::Vector2d occluding_direction(int u, int v, float d0) const;

  const cv::Mat& depth_m_;
  const Intrinsics& intrinsics_;
  const GraspSceneOptions& options_;
  // Silhouette field over a padded ROI around the pixels: distance to the mask edge and the
  // gradient of the blurred mask (its negative points out of the mask).
  cv::Rect roi_;
  cv::Mat distance_, grad_u_, grad_v_;
  std::vector<Eigen::Vector3d> patch_;  // fit_normal's working buffer
};

SurfaceNormals::SurfaceNormals(const cv::Mat& depth_m, const cv::Mat& mask,
                               const Intrinsics& intrinsics, const GraspSceneOptions& options,
                               const std::vector<cv::Point>& pixels)
    : depth_m_(depth_m), intrinsics_(intrinsics), options_(options) {
  const int pad = 8 + options.silhouette_band_px;
  roi_ = cv::boundingRect(pixels);
  roi_.x -= pad;
  roi_.y -= pad;
  roi_.width += 2 * pad;
  roi_.height += 2 * pad;
  roi_ &= cv::Rect(0, 0, mask.cols, mask.rows);
  cv::Mat inside = mask(roi_) != 0;
  cv::Mat padded;
  // Pixels outside the image count as outside the mask.
  cv::copyMakeBorder(inside, padded, 1, 1, 1, 1, cv::BORDER_CONSTANT, 0);
  cv::distanceTransform(padded, distance_, cv::DIST_L2, 3);
  distance_ = distance_(cv::Rect(1, 1, roi_.width, roi_.height));
  cv::Mat soft;
  inside.convertTo(soft, CV_32F, 1.0 / 255.0);
  cv::GaussianBlur(soft, soft, cv::Size(7, 7), 1.5);
  cv::Sobel(soft, grad_u_, CV_32F, 1, 0, 3);
  cv::Sobel(soft, grad_v_, CV_32F, 0, 1, 3);
}

SurfacePoint SurfaceNormals::point_at(const cv::Point& px, const Pose& T_base_camera) {
  const int u = px.x, v = px.y;
  const float d = depth_m_.at<float>(v, u);
  const Eigen::Vector3d p_camera = intrinsics_.back_project(u, v, d);
  SurfacePoint point;
  point.u = u;
  point.v = v;
  point.p_base = T_base_camera * p_camera;
  Eigen::Vector3d n_camera = Eigen::Vector3d::Zero();
  const int ru = u - roi_.x, rv = v - roi_.y;
  if (distance_.at<float>(rv, ru) <= options_.silhouette_band_px) {
    const Eigen::Vector2d outward(-grad_u_.at<float>(rv, ru), -grad_v_.at<float>(rv, ru));
    if (outward.norm() > 1e-6) point.silhouette = silhouette_normal(outward, p_camera, n_camera);
  }
  // An occluding contour inside the mask (a knob in front of its lid, a handle in front of
  // its body) is a silhouette too: the surface nearer than a neighbour across a depth jump
  // turns away there, and the outward direction points at the farther neighbours.
  if (!point.silhouette) {
    const Eigen::Vector2d outward = occluding_direction(u, v, d);
    if (outward.norm() > 1e-6) point.silhouette = silhouette_normal(outward, p_camera, n_camera);
  }
  if (!point.silhouette && fit_normal(u, v, d, n_camera) && n_camera.dot(p_camera) > 0.0)
    n_camera = -n_camera;  // face the camera
  if (n_camera.squaredNorm() > 0.5) {
    point.has_normal = true;
    point.n_base = T_base_camera.linear() * n_camera;
  } else {
    point.n_base.setZero();
  }
  return point;
}

float SurfaceNormals::depth_at(int u, int v) const {
  if (u < 0 || v < 0 || u >= depth_m_.cols || v >= depth_m_.rows) return 0.0f;
  return depth_m_.at<float>(v, u);
}

// Normal of the local surface: a least-squares plane through the same-surface neighbours
// within normal_radius_m (a pixel window sized from the depth), which averages out the
// depth quantisation of real sensors.
bool SurfaceNormals::fit_normal(int u, int v, float d0, Eigen::Vector3d& normal) {
  const int k = std::clamp(
      static_cast<int>(std::lround(options_.normal_radius_m * intrinsics_.fx / d0)), 2, 12);
  const int stride = std::max(1, k / 3);
  patch_.clear();
  for (int dv = -k; dv <= k; dv += stride)
    for (int du = -k; du <= k; du += stride) {
      const float d = depth_at(u + du, v + dv);
      if (d > 0.0f && std::abs(d - d0) < options_.max_depth_jump_m)
        patch_.push_back(intrinsics_.back_project(u + du, v + dv, d));
    }
  if (patch_.size() < 6) return false;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const auto& p : patch_) centroid += p;
  centroid /= static_cast<double>(patch_.size());
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (const auto& p : patch_) scatter += (p - centroid) * (p - centroid).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(scatter);
  // A degenerate patch (a line of points) has no plane.
  if (eigen.eigenvalues()(1) < 1e-12) return false;
  normal = eigen.eigenvectors().col(0);
  return true;
}

// Seen edge-on: the normal is perpendicular to the viewing ray and points out of the
// silhouette along the image direction `outward`.
bool SurfaceNormals::silhouette_normal(const Eigen::Vector2d& outward,
                                       const Eigen::Vector3d& p_camera,
                                       Eigen::Vector3d& normal) const {
  const Eigen::Vector3d ray = p_camera.normalized();
  Eigen::Vector3d direction(outward.x() / intrinsics_.fx, outward.y() / intrinsics_.fy, 0.0);
  direction -= direction.dot(ray) * ray;
  if (direction.norm() < 1e-12) return false;
  normal = direction.normalized();
  return true;
}

// Image direction towards the neighbours (within the silhouette band) that lie more than
// max_depth_jump_m farther away; zero when there are none.
Eigen::Vector2d SurfaceNormals::occluding_direction(int u, int v, float d0) const {
  const int band = options_.silhouette_band_px;
  Eigen::Vector2d outward = Eigen::Vector2d::Zero();
  for (int dv = -band; dv <= band; ++dv)
    for (int du = -band; du <= band; ++du) {
      if (du * du + dv * dv > band * band || (du == 0 && dv == 0)) continue;
      const float d = depth_at(u + du, v + dv);
      if (d > 0.0f && d - d0 > options_.max_depth_jump_m)
        outward += Eigen::Vector2d(du, dv).normalized();
    }
  return outward;
}

}  // namespace

GraspSceneOptions GraspSceneOptions::from_config(const Config& config) {
  GraspSceneOptions o;
  o.normal_radius_m = config.get<double>("grasp.normal_radius_m");
  o.max_depth_jump_m = config.get<double>("grasp.max_depth_jump_m");
  o.silhouette_band_px = config.get<int>("grasp.silhouette_band_px");
  o.surface_tolerance_m = config.get<double>("grasp.surface_tolerance_m");
  o.obstacle_thickness_m = config.get<double>("grasp.obstacle_thickness_m");
  o.object_max_depth_m = config.get<double>("grasp.object_max_depth_m");
  o.max_object_points = config.get<int>("grasp.max_object_points");
  o.table_inlier_m = config.get<double>("grasp.table_inlier_m");
  o.table_max_tilt_deg = config.get<double>("grasp.table_max_tilt_deg");
  o.seed = config.get<uint64_t>("grasp.seed");
  require_input(o.normal_radius_m > 0.0, "config: grasp.normal_radius_m must be > 0");
  require_input(o.max_object_points >= 10, "config: grasp.max_object_points must be >= 10");
  require_input(o.surface_tolerance_m > 0.0, "config: grasp.surface_tolerance_m must be > 0");
  return o;
}

GraspScene::GraspScene(const cv::Mat& depth_m, const Intrinsics& intrinsics,
                       const Pose& T_base_camera, const cv::Mat& object_mask,
                       const GraspSceneOptions& options)
    : intrinsics_(intrinsics),
      T_base_camera_(T_base_camera),
      T_camera_base_(T_base_camera.inverse()),
      options_(options) {
  require_input(depth_m.type() == CV_32F && object_mask.type() == CV_8U,
                "grasp scene: depth must be CV_32F metres and the mask CV_8U");
  require_input(depth_m.cols == intrinsics.width && depth_m.rows == intrinsics.height &&
                    object_mask.size() == depth_m.size(),
                "grasp scene: depth, mask and camera sizes differ");
  depth_m_ = depth_m;
  mask_ = object_mask;
  compute_object_points();
  fit_table();
}

GraspScene GraspScene::from_bundle(const SceneBundle& bundle, const GraspSceneOptions& options) {
  return GraspScene(bundle.depth_m, bundle.intrinsics, bundle.T_base_camera, bundle.object_mask(),
                    options);
}

void GraspScene::compute_object_points() {
  std::vector<cv::Point> pixels = object_pixels(mask_, depth_m_);
  if (pixels.empty()) return;
  drop_background(pixels, depth_m_, options_.object_max_depth_m);
  subsample(pixels, options_.max_object_points, options_.seed);
  SurfaceNormals normals(depth_m_, mask_, intrinsics_, options_, pixels);
  object_points_.reserve(pixels.size());
  for (const cv::Point& px : pixels) object_points_.push_back(normals.point_at(px, T_base_camera_));
}

void GraspScene::fit_table() {
  if (object_points_.empty()) return;
  // Non-object points around the object (its bounding box grown by its own size each side).
  int u_min = depth_m_.cols, u_max = 0, v_min = depth_m_.rows, v_max = 0;
  for (const auto& p : object_points_) {
    u_min = std::min(u_min, p.u);
    u_max = std::max(u_max, p.u);
    v_min = std::min(v_min, p.v);
    v_max = std::max(v_max, p.v);
  }
  const int grow_u = std::max(20, u_max - u_min), grow_v = std::max(20, v_max - v_min);
  const cv::Rect region = cv::Rect(cv::Point(u_min - grow_u, v_min - grow_v),
                                   cv::Point(u_max + grow_u, v_max + grow_v)) &
                          cv::Rect(0, 0, depth_m_.cols, depth_m_.rows);
  const int stride = std::max(1, static_cast<int>(std::sqrt(region.area() / 4000.0)));
  std::vector<Eigen::Vector3d> points;
  for (int v = region.y; v < region.y + region.height; v += stride)
    for (int u = region.x; u < region.x + region.width; u += stride) {
      const float d = depth_m_.at<float>(v, u);
      if (d > 0.0f && !mask_.at<uint8_t>(v, u))
        points.push_back(T_base_camera_ * intrinsics_.back_project(u, v, d));
    }
  if (points.size() < 50) return;
  std::mt19937_64 rng(options_.seed + 1);
  std::uniform_int_distribution<size_t> pick(0, points.size() - 1);
  const double min_up = std::cos(options_.table_max_tilt_deg * std::numbers::pi / 180.0);
  size_t best_count = 0;
  Plane best;
  for (int iteration = 0; iteration < 200; ++iteration) {
    const Eigen::Vector3d& a = points[pick(rng)];
    const Eigen::Vector3d& b = points[pick(rng)];
    const Eigen::Vector3d& c = points[pick(rng)];
    Eigen::Vector3d n = (b - a).cross(c - a);
    if (n.norm() < 1e-9) continue;
    n.normalize();
    if (n.z() < 0.0) n = -n;
    if (n.z() < min_up) continue;
    const double offset = n.dot(a);
    size_t count = 0;
    for (const auto& p : points)
      if (std::abs(n.dot(p) - offset) < options_.table_inlier_m) ++count;
    if (count > best_count) {
      best_count = count;
      best = {n, offset};
    }
  }
  if (best_count < std::max<size_t>(50, points.size() / 10)) return;
  // Least-squares refinement on the inliers.
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  std::vector<Eigen::Vector3d> inliers;
  for (const auto& p : points)
    if (std::abs(best.signed_distance(p)) < options_.table_inlier_m) inliers.push_back(p);
  for (const auto& p : inliers) centroid += p;
  centroid /= static_cast<double>(inliers.size());
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (const auto& p : inliers) scatter += (p - centroid) * (p - centroid).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(scatter);
  Eigen::Vector3d n = eigen.eigenvectors().col(0);
  if (n.z() < 0.0) n = -n;
  if (n.z() < min_up) return;
  table_ = Plane{n, n.dot(centroid)};
}

bool GraspScene::occupied(const Eigen::Vector3d& p_base) const {
  const Eigen::Vector3d p = T_camera_base_ * p_base;
  if (p.z() <= 1e-6) return false;
  const int u = static_cast<int>(std::lround(intrinsics_.fx * p.x() / p.z() + intrinsics_.cx));
  const int v = static_cast<int>(std::lround(intrinsics_.fy * p.y() / p.z() + intrinsics_.cy));
  if (u < 0 || v < 0 || u >= depth_m_.cols || v >= depth_m_.rows) return false;
  const float d = depth_m_.at<float>(v, u);
  if (!(d > 0.0f)) return false;
  const double behind = p.z() - d;
  if (behind < -options_.surface_tolerance_m) return false;
  const double solid =
      mask_.at<uint8_t>(v, u) ? options_.object_max_depth_m : options_.obstacle_thickness_m;
  return behind <= std::max(solid, options_.surface_tolerance_m);
}

cv::Rect GraspScene::project_box(const Pose& T_camera_box, const Eigen::Vector3d& size_m) const {
  double u_min = 1e18, u_max = -1e18, v_min = 1e18, v_max = -1e18;
  bool any = false;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d corner((i & 1) ? 0.5 : -0.5, (i & 2) ? 0.5 : -0.5, (i & 4) ? 0.5 : -0.5);
    const Eigen::Vector3d p = T_camera_box * corner.cwiseProduct(size_m);
    if (p.z() <= 0.01) return cv::Rect(0, 0, depth_m_.cols, depth_m_.rows);  // box at the camera
    const Eigen::Vector2d uv = intrinsics_.project(p);
    u_min = std::min(u_min, uv.x());
    u_max = std::max(u_max, uv.x());
    v_min = std::min(v_min, uv.y());
    v_max = std::max(v_max, uv.y());
    any = true;
  }
  if (!any) return {};
  const cv::Rect rect(
      cv::Point(static_cast<int>(std::floor(u_min)), static_cast<int>(std::floor(v_min))),
      cv::Point(static_cast<int>(std::ceil(u_max)) + 1, static_cast<int>(std::ceil(v_max)) + 1));
  return rect & cv::Rect(0, 0, depth_m_.cols, depth_m_.rows);
}

}  // namespace gv2r::core
