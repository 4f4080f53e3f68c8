#include "core/synthetic/wateringcan_scene_objects.hpp"

#include <algorithm>
#include <opencv2/imgproc.hpp>

#include "core/common/error.hpp"

namespace gv2r::core {
namespace {

cv::Rect fraction_rect(const cv::Size& size, double x0, double y0, double x1, double y1) {
  return cv::Rect(cv::Point(static_cast<int>(x0 * size.width), static_cast<int>(y0 * size.height)),
                  cv::Point(static_cast<int>(x1 * size.width), static_cast<int>(y1 * size.height)));
}

// The largest 8-connected component of a 0/255 mask.
cv::Mat largest_component(const cv::Mat& mask) {
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8);
  int best = 0, best_area = 0;
  for (int i = 1; i < n; ++i)
    if (stats.at<int>(i, cv::CC_STAT_AREA) > best_area) {
      best_area = stats.at<int>(i, cv::CC_STAT_AREA);
      best = i;
    }
  return best > 0 ? cv::Mat(labels == best) : cv::Mat::zeros(mask.size(), CV_8U);
}

cv::Mat plant_mask(const SceneBundle& scene) {
  const cv::Size size = scene.rgb.size();
  const cv::Rect plant_box = fraction_rect(size, 0.469, 0.34, 0.754, 0.924);
  const cv::Rect pot_box = fraction_rect(size, 0.553, 0.66, 0.685, 0.924);
  // The cloth behind: the far depth of the plant's box; the plant is well in front of it.
  std::vector<float> depths;
  for (int y = plant_box.y; y < plant_box.br().y; ++y)
    for (int x = plant_box.x; x < plant_box.br().x; ++x)
      if (scene.depth_m.at<float>(y, x) > 0) depths.push_back(scene.depth_m.at<float>(y, x));
  require_input(!depths.empty(), "plant mask: no depth in the plant's box");
  std::sort(depths.begin(), depths.end());
  const float near_limit = 0.75f * depths[depths.size() * 9 / 10];

  cv::Mat mask = cv::Mat::zeros(size, CV_8U);
  for (int y = plant_box.y; y < plant_box.br().y; ++y)
    for (int x = plant_box.x; x < plant_box.br().x; ++x) {
      const float z = scene.depth_m.at<float>(y, x);
      if (!(z > 0) || z > near_limit) continue;
      const cv::Vec3b bgr = scene.rgb.at<cv::Vec3b>(y, x);
      const int b = bgr[0], g = bgr[1], r = bgr[2];
      // Leaves are yellow-green (green about red, far above blue); the pot is a neutral
      // white, the tablecloth's light cells are bluish.
      const bool green = g > 60 && g > b + 40 && g + 15 >= r;
      const int lo = std::min({b, g, r}), hi = std::max({b, g, r});
      const bool pot = pot_box.contains({x, y}) && lo > 130 && hi - lo < 50 && r + 3 >= b;
      if (green || pot) mask.at<uchar>(y, x) = 255;
    }
  cv::morphologyEx(mask, mask, cv::MORPH_OPEN, cv::Mat());
  cv::morphologyEx(mask, mask, cv::MORPH_CLOSE, cv::Mat());
  return largest_component(mask);
}

cv::Mat cloth_patch_mask(const SceneBundle& scene) {
  const double w = scene.rgb.cols, h = scene.rgb.rows;
  const std::vector<cv::Point> quad = {{static_cast<int>(0.352 * w), static_cast<int>(0.854 * h)},
                                       {static_cast<int>(0.551 * w), static_cast<int>(0.854 * h)},
                                       {static_cast<int>(0.5625 * w), static_cast<int>(0.989 * h)},
                                       {static_cast<int>(0.336 * w), static_cast<int>(0.989 * h)}};
  cv::Mat mask = cv::Mat::zeros(scene.rgb.size(), CV_8U);
  cv::fillConvexPoly(mask, quad, cv::Scalar(255));
  return mask;
}

}  // namespace

std::vector<std::string> wateringcan_scene_object_names() {
  return {"can", "plant", "cloth_patch"};
}

cv::Mat wateringcan_scene_object_mask(const SceneBundle& scene, const std::string& name) {
  cv::Mat mask;
  if (name == "can") {
    for (const auto& part : scene.parts)
      if (part.name == "can") mask = part.mask > 0;
    if (mask.empty() && !scene.parts.empty()) mask = scene.object_mask();
  } else if (name == "plant") {
    mask = plant_mask(scene);
  } else if (name == "cloth_patch") {
    mask = cloth_patch_mask(scene);
  } else {
    throw InputError("scene object '" + name + "' is unknown (can, plant, cloth_patch)");
  }
  require_input(!mask.empty() && cv::countNonZero(mask) > 0,
                "scene object '" + name + "': the mask is empty in this observation");
  return mask;
}

}  // namespace gv2r::core
