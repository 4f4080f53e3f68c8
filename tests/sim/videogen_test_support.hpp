#pragma once
// Test support for the generated-video stand-in: decoding candidates, the ground truth's
// per-frame poses, and renders of the twin at a ground-truth pose (state restored).

#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <string>
#include <vector>

#include "core/geometry/pose.hpp"
#include "sim/twin/twin.hpp"
#include "sim/videogen/video_generator.hpp"

namespace gv2r::sim::testing {

/// A requested artifact (first_frame < 0: seeded range; empty variant: seeded variant).
inline Artifact artifact(ArtifactKind kind, double severity, int first_frame = -1,
                         int last_frame = -1, const std::string& variant = "") {
  Artifact a;
  a.kind = kind;
  a.severity = severity;
  a.first_frame = first_frame;
  a.last_frame = last_frame;
  a.variant = variant;
  return a;
}

inline std::vector<cv::Mat> decode(const std::filesystem::path& video) {
  cv::VideoCapture capture(video.string());
  std::vector<cv::Mat> frames;
  cv::Mat frame;
  while (capture.read(frame)) frames.push_back(frame.clone());
  return frames;
}

/// T_base_object of every frame of a ground-truth file.
inline std::vector<core::Pose> gt_poses(const nlohmann::json& gt) {
  std::vector<core::Pose> out;
  for (const auto& m : gt.at("motion"))
    out.push_back(core::pose_from_row_major(m.at("T_base_object").get<std::vector<double>>(),
                                            "gt T_base_object"));
  return out;
}

/// Renders the twin (robot hidden) with `object` at `T_base_object`, or hidden below the floor
/// when `hidden`; the twin's state is restored.
inline RenderedFrame render_at(Twin& twin, const std::string& object,
                               const core::Pose& T_base_object, bool hidden = false) {
  const TwinState saved = twin.save_state();
  core::Pose away = core::Pose::Identity();
  away.translation() = Eigen::Vector3d(0, 0, -5);
  twin.set_object_pose(object, hidden ? away : T_base_object);
  RenderOptions options;
  options.show_robot = false;
  RenderedFrame frame = twin.render(options);
  twin.restore_state(saved);
  return frame;
}

/// Union of the object's part masks in a frame.
inline cv::Mat object_mask(const Twin& twin, const RenderedFrame& frame,
                           const std::string& object) {
  cv::Mat mask = cv::Mat::zeros(frame.rgb.size(), CV_8U);
  for (const auto& part : twin.part_masks(frame, object)) mask |= part.mask;
  return mask;
}

/// Pixels where two BGR images differ by more than `threshold` in some channel (0/255).
inline cv::Mat changed(const cv::Mat& a, const cv::Mat& b, int threshold) {
  cv::Mat diff;
  cv::absdiff(a, b, diff);
  std::vector<cv::Mat> channels;
  cv::split(diff, channels);
  cv::Mat most = cv::max(cv::max(channels[0], channels[1]), channels[2]);
  return most > threshold;
}

inline cv::Point2d centroid(const cv::Mat& mask) {
  const cv::Moments m = cv::moments(mask, true);
  return m.m00 > 0 ? cv::Point2d(m.m10 / m.m00, m.m01 / m.m00) : cv::Point2d(-1, -1);
}

inline double mean_abs_difference(const cv::Mat& a, const cv::Mat& b) {
  cv::Mat diff;
  cv::absdiff(a, b, diff);
  const cv::Scalar mean = cv::mean(diff);
  return (mean[0] + mean[1] + mean[2]) / 3.0;
}

}  // namespace gv2r::sim::testing
