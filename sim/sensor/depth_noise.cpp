#include "sim/sensor/depth_noise.hpp"

#include <cmath>
#include <opencv2/imgproc.hpp>

namespace gv2r::sim {

double depth_noise_rms_m(double z_m, const DepthNoiseOptions& options) {
  return z_m * z_m * options.subpixel_px / (options.focal_px * options.baseline_m);
}

cv::Mat apply_depth_noise(const cv::Mat& depth_m, const DepthNoiseOptions& options,
                          core::Random& random) {
  CV_Assert(depth_m.type() == CV_32F);
  cv::Mat out = depth_m.clone();
  cv::Mat silhouette;
  if (options.holes) {
    // Local depth range over 3x3; invalid pixels count as far so that the border of any
    // hole or of the background is a silhouette as well.
    cv::Mat filled = depth_m.clone();
    filled.setTo(static_cast<float>(options.max_range_m * 10.0), depth_m <= 0.0f);
    cv::Mat local_max, local_min;
    const cv::Mat kernel = cv::Mat::ones(3, 3, CV_8U);
    cv::dilate(filled, local_max, kernel);
    cv::erode(filled, local_min, kernel);
    silhouette = (local_max - local_min) > static_cast<float>(options.hole_jump_m);
  }
  for (int r = 0; r < out.rows; ++r) {
    float* row = out.ptr<float>(r);
    const unsigned char* edge = options.holes ? silhouette.ptr<unsigned char>(r) : nullptr;
    for (int c = 0; c < out.cols; ++c) {
      double z = row[c];
      if (z <= 0.0) continue;
      // Draw every random number for every pixel so that switching one effect off does not
      // change the others' samples.
      const double gaussian = random.normal();
      const double hole_draw = random.uniform();
      if (options.noise) z += gaussian * depth_noise_rms_m(z, options);
      if (options.quantisation_m > 0.0)
        z = std::round(z / options.quantisation_m) * options.quantisation_m;
      const bool hole = edge != nullptr && edge[c] && hole_draw < options.hole_probability;
      const bool out_of_range = z < options.min_range_m || z > options.max_range_m;
      row[c] = hole || out_of_range ? 0.0f : static_cast<float>(z);
    }
  }
  return out;
}

}  // namespace gv2r::sim
