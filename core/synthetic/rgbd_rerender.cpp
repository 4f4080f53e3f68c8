#include "core/synthetic/rgbd_rerender.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <opencv2/photo.hpp>

#include "core/common/error.hpp"
#include "core/common/statistics.hpp"

namespace gv2r::core {
namespace {

// Grows the valid depth into the invalid pixels of `region` from their valid 8-neighbours
// (the mean of those), one ring per pass, until nothing changes.
void fill_depth_holes(cv::Mat& depth, cv::Mat& valid, const cv::Mat& region) {
  for (int pass = 0; pass < 2000; ++pass) {
    cv::Mat weighted, count;
    cv::Mat valid_f;
    valid.convertTo(valid_f, CV_32F, 1.0 / 255.0);
    cv::boxFilter(depth.mul(valid_f), weighted, CV_32F, {3, 3}, {-1, -1}, false);
    cv::boxFilter(valid_f, count, CV_32F, {3, 3}, {-1, -1}, false);
    bool changed = false;
    for (int y = 0; y < depth.rows; ++y)
      for (int x = 0; x < depth.cols; ++x) {
        if (!region.at<uchar>(y, x) || valid.at<uchar>(y, x)) continue;
        const float n = count.at<float>(y, x);
        if (n < 0.5f) continue;
        depth.at<float>(y, x) = weighted.at<float>(y, x) / n;
        valid.at<uchar>(y, x) = 255;
        changed = true;
      }
    if (!changed) return;
  }
}

// Drops from `kept` the edge-band pixels whose depth leaves the surface that the interior's
// depth, grown into the band, continues (mixed pixels of object and background).
void drop_edge_outliers(const cv::Mat& depth, const cv::Mat& valid, const cv::Mat& inner,
                        const cv::Rect& roi, double step, cv::Mat& kept) {
  cv::Mat reference_valid = valid & inner;
  cv::Mat reference = depth.clone();
  reference.setTo(0, ~reference_valid);
  cv::Mat reference_roi = reference(roi), reference_valid_roi = reference_valid(roi);
  fill_depth_holes(reference_roi, reference_valid_roi, kept(roi));
  for (int y = roi.y; y < roi.br().y; ++y)
    for (int x = roi.x; x < roi.br().x; ++x) {
      if (!kept.at<uchar>(y, x) || inner.at<uchar>(y, x) || !valid.at<uchar>(y, x)) continue;
      const float z = depth.at<float>(y, x), z_ref = reference.at<float>(y, x);
      if (z_ref > 0 && std::abs(z - z_ref) > step * z_ref) kept.at<uchar>(y, x) = 0;
    }
}

// A 5x5 median of the object's depth inside `kept` (the depth first grown 3 px beyond it, so
// that the edge sees no zeros): removes the sensor's isolated spikes and the staircase of
// quantised or upsampled depth, which a rotation would turn into jagged edges, and keeps steps.
void smooth_object_depth(cv::Mat& depth, const cv::Mat& kept, const cv::Rect& roi) {
  cv::Mat region, grown = depth(roi).clone(), grown_valid = kept(roi).clone(), median;
  cv::dilate(kept(roi), region, cv::Mat(), {-1, -1}, 3);
  fill_depth_holes(grown, grown_valid, region);
  cv::medianBlur(grown, median, 5);
  median.copyTo(depth(roi), kept(roi));
}

// The object's depth: holes and flying pixels inside the mask filled from neighbours, those
// in the edge band dropped from the mask. Returns the kept mask; `depth` is filled in place.
cv::Mat clean_object_depth(cv::Mat& depth, const cv::Mat& mask, const RerenderParams& params) {
  std::vector<float> values;
  for (int y = 0; y < mask.rows; ++y)
    for (int x = 0; x < mask.cols; ++x)
      if (mask.at<uchar>(y, x) && depth.at<float>(y, x) > 0)
        values.push_back(depth.at<float>(y, x));
  require_input(values.size() >= 16, "rerender: the object mask holds too few depth pixels");
  const float median_depth = static_cast<float>(median(values, EvenMedian::upper));
  cv::Mat valid =
      (depth > 0) & mask &
      (cv::abs(depth - median_depth) <= static_cast<float>(params.max_depth_deviation_m));
  cv::Mat inner;
  cv::erode(mask, inner, cv::Mat(), {-1, -1}, params.edge_band_px);
  cv::Mat kept = mask.clone();
  kept.setTo(0, (mask & ~inner) & ~valid);  // flying or missing at the edge: not the object
  const cv::Rect roi = (cv::boundingRect(mask) + cv::Size(8, 8) - cv::Point(4, 4)) &
                       cv::Rect(0, 0, mask.cols, mask.rows);
  drop_edge_outliers(depth, valid, inner, roi, params.edge_depth_step, kept);
  depth.setTo(0, ~valid);
  cv::Mat depth_roi = depth(roi), valid_roi = valid(roi);
  fill_depth_holes(depth_roi, valid_roi, kept(roi));
  kept.setTo(0, ~valid);  // a hole no neighbour reaches
  depth.setTo(0, ~kept);
  smooth_object_depth(depth, kept, roi);
  return kept;
}

// The observation with the object's region inpainted at reduced resolution, upscaled and
// pasted back inside the region only.
cv::Mat remove_object(const cv::Mat& rgb, const cv::Mat& mask, const RerenderParams& params) {
  cv::Mat region;
  cv::dilate(mask, region, cv::Mat(), {-1, -1}, params.background_dilation_px);
  const cv::Size small(std::max(8, static_cast<int>(std::lround(rgb.cols * params.inpaint_scale))),
                       std::max(8, static_cast<int>(std::lround(rgb.rows * params.inpaint_scale))));
  cv::Mat rgb_small, region_small, filled_small, filled;
  cv::resize(rgb, rgb_small, small, 0, 0, cv::INTER_AREA);
  cv::resize(region, region_small, small, 0, 0, cv::INTER_AREA);
  region_small = region_small > 0;
  cv::dilate(region_small, region_small, cv::Mat());
  cv::inpaint(rgb_small, region_small, filled_small, 5, cv::INPAINT_TELEA);
  cv::resize(filled_small, filled, rgb.size(), 0, 0, cv::INTER_LINEAR);
  cv::Mat background = rgb.clone();
  filled.copyTo(background, region);
  return background;
}

// An object pixel in the output camera: pixel, depth (<= 0: behind the camera) and the source
// pixel it came from.
struct Projected {
  float x = 0, y = 0, z = 0;
  float sx = 0, sy = 0;
};

// The 2x3 map from output-camera pixels to source pixels of the same optical centre.
cv::Matx23d output_to_source(const Intrinsics& K_out, const Intrinsics& K_src) {
  const double sx = K_src.fx / K_out.fx, sy = K_src.fy / K_out.fy;
  return {sx, 0, K_src.cx - sx * K_out.cx, 0, sy, K_src.cy - sy * K_out.cy};
}

// Output-camera buffers written through a z-buffer: per pixel the nearest surface's depth and
// the source pixel it shows.
struct Raster {
  cv::Mat depth, map_x, map_y;

  explicit Raster(const cv::Size& size)
      : depth(cv::Mat::zeros(size, CV_32F)),
        map_x(cv::Mat::zeros(size, CV_32F)),
        map_y(cv::Mat::zeros(size, CV_32F)) {}

  void write(int x, int y, float z, float source_x, float source_y) {
    float& nearest = depth.at<float>(y, x);
    if (nearest > 0 && nearest <= z) return;
    nearest = z;
    map_x.at<float>(y, x) = source_x;
    map_y.at<float>(y, x) = source_y;
  }

  // Every pixel centre inside triangle ABC (edges included), depth and source interpolated.
  void triangle(const Projected& A, const Projected& B, const Projected& C) {
    if (A.z <= 0 || B.z <= 0 || C.z <= 0) return;
    const float area = (B.x - A.x) * (C.y - A.y) - (B.y - A.y) * (C.x - A.x);
    if (std::abs(area) < 1e-12f) return;
    const int x0 = std::max(0, static_cast<int>(std::ceil(std::min({A.x, B.x, C.x}) - 1e-4f)));
    const int x1 =
        std::min(depth.cols - 1, static_cast<int>(std::floor(std::max({A.x, B.x, C.x}) + 1e-4f)));
    const int y0 = std::max(0, static_cast<int>(std::ceil(std::min({A.y, B.y, C.y}) - 1e-4f)));
    const int y1 =
        std::min(depth.rows - 1, static_cast<int>(std::floor(std::max({A.y, B.y, C.y}) + 1e-4f)));
    const float tolerance = -1e-4f;
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        const float wa = ((B.x - x) * (C.y - y) - (B.y - y) * (C.x - x)) / area;
        const float wb = ((C.x - x) * (A.y - y) - (C.y - y) * (A.x - x)) / area;
        const float wc = 1.0f - wa - wb;
        if (wa < tolerance || wb < tolerance || wc < tolerance) continue;
        write(x, y, wa * A.z + wb * B.z + wc * C.z, wa * A.sx + wb * B.sx + wc * C.sx,
              wa * A.sy + wb * B.sy + wc * C.sy);
      }
  }

  // A square of side 2 * half pixels centred on P, all showing P's source pixel.
  void square(const Projected& P, float half) {
    if (P.z <= 0) return;
    const int x0 = std::max(0, static_cast<int>(std::ceil(P.x - half)));
    const int x1 = std::min(depth.cols - 1, static_cast<int>(std::floor(P.x + half)));
    const int y0 = std::max(0, static_cast<int>(std::ceil(P.y - half)));
    const int y1 = std::min(depth.rows - 1, static_cast<int>(std::floor(P.y + half)));
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) write(x, y, P.z, P.sx, P.sy);
  }
};

}  // namespace

RgbdRerenderer::RgbdRerenderer(const SceneBundle& scene, const cv::Mat& object_mask,
                               const RerenderParams& params)
    : K_(scene.intrinsics), rgb_(scene.rgb) {
  require_input(object_mask.size() == scene.rgb.size() && object_mask.type() == CV_8U,
                "rerender: the object mask must be CV_8U of the observation's size");
  require_input(scene.depth_m.size() == scene.rgb.size(),
                "rerender: depth and colour sizes differ");
  const cv::Mat mask = object_mask > 0;
  depth_ = scene.depth_m.clone();
  mask_ = clean_object_depth(depth_, mask, params);
  background_ = remove_object(scene.rgb, mask, params);

  roi_ = cv::boundingRect(mask_);
  index_.assign(static_cast<size_t>(roi_.area()), -1);
  for (int y = roi_.y; y < roi_.br().y; ++y)
    for (int x = roi_.x; x < roi_.br().x; ++x) {
      if (!mask_.at<uchar>(y, x)) continue;
      index_[static_cast<size_t>((y - roi_.y) * roi_.width + (x - roi_.x))] =
          static_cast<int>(points_.size());
      points_.push_back(K_.back_project(x, y, depth_.at<float>(y, x)));
      pixels_.emplace_back(x, y);
    }
  require_input(points_.size() >= 16, "rerender: the object mask holds too few depth pixels");
  build_surface(params.max_quad_depth_step);
}

void RgbdRerenderer::build_surface(double max_quad_depth_step) {
  // Per point: 1 = corner of a surface quad, 2 = corner of a quad across a depth step.
  std::vector<uchar> role(points_.size(), 0);
  const auto point_at = [this](int x, int y) {
    return static_cast<size_t>(index_[static_cast<size_t>((y - roi_.y) * roi_.width + x - roi_.x)]);
  };
  for (int y = roi_.y; y + 1 < roi_.br().y; ++y)
    for (int x = roi_.x; x + 1 < roi_.br().x; ++x) {
      if (!mask_.at<uchar>(y, x) || !mask_.at<uchar>(y, x + 1) || !mask_.at<uchar>(y + 1, x) ||
          !mask_.at<uchar>(y + 1, x + 1))
        continue;
      const float z[4] = {depth_.at<float>(y, x), depth_.at<float>(y, x + 1),
                          depth_.at<float>(y + 1, x), depth_.at<float>(y + 1, x + 1)};
      const auto [lo, hi] = std::minmax_element(z, z + 4);
      const bool surface = *hi - *lo < max_quad_depth_step * *lo;
      if (surface) quads_.emplace_back(x - roi_.x, y - roi_.y);
      for (const auto& [cx, cy] : {std::pair{x, y}, {x + 1, y}, {x, y + 1}, {x + 1, y + 1}})
        role[point_at(cx, cy)] |= surface ? 1 : 2;
    }
  for (size_t i = 0; i < points_.size(); ++i)
    if (role[i] != 1) squares_.push_back(static_cast<int>(i));
}

Eigen::Vector3d RgbdRerenderer::centroid() const {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const auto& p : points_) sum += p;
  return sum / static_cast<double>(points_.size());
}

cv::Mat RgbdRerenderer::background(const Intrinsics& K_out) const {
  cv::Mat out;
  cv::warpAffine(background_, out, output_to_source(K_out, K_), {K_out.width, K_out.height},
                 cv::INTER_LINEAR | cv::WARP_INVERSE_MAP, cv::BORDER_REPLICATE);
  return out;
}

RerenderedFrame RgbdRerenderer::render(const Pose& dT_camera, const Intrinsics& K_out) const {
  return render([&dT_camera](const Eigen::Vector3d& p) -> Eigen::Vector3d { return dT_camera * p; },
                K_out);
}

RerenderedFrame RgbdRerenderer::render(const PointWarp& warp, const Intrinsics& K_out) const {
  std::vector<Projected> projected(points_.size());
  for (size_t i = 0; i < points_.size(); ++i) {
    Projected& P = projected[i];
    P.sx = static_cast<float>(pixels_[i].x);
    P.sy = static_cast<float>(pixels_[i].y);
    const Eigen::Vector3d q = warp(points_[i]);
    if (q.z() <= 1e-3) continue;  // behind the camera: z stays 0
    const Eigen::Vector2d uv = K_out.project(q);
    P.x = static_cast<float>(uv.x());
    P.y = static_cast<float>(uv.y());
    P.z = static_cast<float>(q.z());
  }
  Raster raster({K_out.width, K_out.height});
  const auto at = [&](const cv::Point& roi_pixel) -> const Projected& {
    return projected[static_cast<size_t>(
        index_[static_cast<size_t>(roi_pixel.y * roi_.width + roi_pixel.x)])];
  };
  for (const cv::Point& q : quads_) {
    const Projected &a = at(q), &b = at(q + cv::Point(1, 0)), &c = at(q + cv::Point(0, 1)),
                    &d = at(q + cv::Point(1, 1));
    raster.triangle(a, b, c);
    raster.triangle(b, d, c);
  }
  // Pixels at a depth step or on no quad: a square of their magnified footprint.
  const double zoom = K_out.fx / K_.fx;
  for (const int i : squares_) {
    const Projected& P = projected[static_cast<size_t>(i)];
    if (P.z > 0)
      raster.square(P, static_cast<float>(
                           0.5 * std::max(1.0, zoom * points_[static_cast<size_t>(i)].z() / P.z)));
  }
  RerenderedFrame frame;
  frame.depth_m = raster.depth;
  frame.coverage = frame.depth_m > 0;
  cv::Mat object;
  cv::remap(rgb_, object, raster.map_x, raster.map_y, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
  frame.rgb = background(K_out);
  object.copyTo(frame.rgb, frame.coverage);
  return frame;
}

void paste_patch(cv::Mat& frame, const cv::Mat& patch, const Eigen::Vector2d& centre_px) {
  const cv::Rect target(static_cast<int>(std::lround(centre_px.x() - patch.cols / 2.0)),
                        static_cast<int>(std::lround(centre_px.y() - patch.rows / 2.0)), patch.cols,
                        patch.rows);
  const cv::Rect visible = target & cv::Rect(0, 0, frame.cols, frame.rows);
  if (visible.empty()) return;
  patch(visible - target.tl()).copyTo(frame(visible));
}

}  // namespace gv2r::core
