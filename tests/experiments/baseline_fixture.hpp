#pragma once
// Test fixture for the reproduced-style baselines: the synthetic textured box
// (core/synthetic/textured_box_scene.hpp) moved by a known rigid motion, written as candidates
// the way a candidate source delivers them -- a folder of frame images and a mono_depth folder
// of 16-bit PNGs NNNN.png with value * png_scale = a d + b + noise for a known per-video a, b
// of the TRUE rendered depth d. A "nonrigid" candidate moves the box's parts against each
// other (the same distortion as core/synthetic/synthetic_candidates.cpp). Ground truth stays
// in the fixture: the estimators see only the files. (Header-only; not a test itself.)

#include <cmath>
#include <filesystem>
#include <iomanip>
#include <opencv2/imgcodecs.hpp>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "core/geometry/pose.hpp"
#include "core/io/scene_bundle.hpp"
#include "core/pipeline/candidate_source.hpp"
#include "core/synthetic/textured_box_scene.hpp"

namespace gv2r::exp::testing {

/// The candidate's estimated depth: value * png_scale = a * d + b + N(0, noise).
struct MonoDepthModel {
  double a = 1.8;
  double b = 0.12;
  double noise = 0.0005;      ///< standard deviation in estimated-depth units
  double png_scale = 0.0002;  ///< baselines.mono_depth_png_scale: the scale the estimators read
  uint64_t seed = 11;
};

struct BaselineCase {
  core::SceneBundle observation;
  std::vector<core::Pose> true_dT_camera;  ///< per frame, the rigid motion of the box
  Eigen::Vector3d box_centre_camera;       ///< frame-0 box centre, for the error metric
  std::filesystem::path dir;
};

inline core::Pose baseline_case_T_base_camera() {
  core::Pose T = core::Pose::Identity();
  T.linear() << 0, 0, -1, 1, 0, 0, 0, -1, 0;
  T.translation() = Eigen::Vector3d(0.9, 0.0, 0.4);
  return T;
}

/// The scene of every case: a 12 x 9 x 10 cm box at 0.62 m, 320 x 240, D435-like intrinsics.
inline core::TexturedBoxScene baseline_box_scene() {
  const core::Intrinsics K =
      core::Intrinsics{640, 480, 612.41, 610.65, 314.25, 237.78}.scaled_to(320, 240);
  const core::Pose T_camera_object = core::make_pose(
      {0.0, 0.02, 0.62}, Eigen::Quaterniond(Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitY()) *
                                            Eigen::AngleAxisd(0.45, Eigen::Vector3d::UnitX())));
  return core::TexturedBoxScene(K, {0.12, 0.09, 0.10}, T_camera_object, 1.1, 4);
}

/// Parts hinge and slide against each other, fully by mid-video (as synthetic_candidates).
inline core::Distortion nonrigid_distortion(int t, int frames) {
  core::Distortion d;
  const double s = frames > 1 ? static_cast<double>(t) / (frames - 1) : 0.0;
  const double ramp = std::min(1.0, 2.0 * s);
  const Eigen::Vector3d hinge(0.0, -0.045, -0.05);
  const core::Pose open_lid =
      core::make_pose(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX(), 1.1 * ramp);
  core::Pose about_hinge = core::Pose::Identity();
  about_hinge.linear() = open_lid.linear();
  about_hinge.translation() = hinge - open_lid.linear() * hinge;
  d.face_motion_object[2] = about_hinge;
  d.face_motion_object[4] =
      core::make_pose({0.0, 0.07 * ramp, 0.0}, Eigen::Quaterniond::Identity());
  d.face_motion_object[5] =
      core::make_pose({0.0, 0.07 * ramp, 0.0}, Eigen::Quaterniond::Identity());
  d.face_texture_scale[0] = 1.0 + 0.4 * ramp;
  return d;
}

inline std::string frame_file(int t) {
  std::ostringstream name;
  name << std::setw(4) << std::setfill('0') << t << ".png";
  return name.str();
}

/// Writes the estimated-depth PNG of a true metric depth image.
inline void write_mono_depth_frame(const std::filesystem::path& file, const cv::Mat& depth_m,
                                   const MonoDepthModel& model, std::mt19937_64& rng) {
  std::normal_distribution<double> noise(0.0, model.noise);
  cv::Mat png(depth_m.size(), CV_16U, cv::Scalar(0));
  for (int v = 0; v < depth_m.rows; ++v)
    for (int u = 0; u < depth_m.cols; ++u) {
      const double d = depth_m.at<float>(v, u);
      if (d <= 0.0) continue;
      const double value = (model.a * d + model.b + noise(rng)) / model.png_scale;
      png.at<uint16_t>(v, u) = static_cast<uint16_t>(std::clamp(std::lround(value), 1L, 65535L));
    }
  cv::imwrite(file.string(), png);
}

/// Writes candidate `name` ("rigid" or "nonrigid") of `frames` frames under `dir`:
/// dir/<name>/NNNN.png (BGR frames) and dir/<name>.mono_depth/NNNN.png. Returns the
/// CandidateVideo a candidate source would hand over (with_depth = false: no mono_depth).
inline core::CandidateVideo write_baseline_candidate(
    const std::filesystem::path& dir, const std::string& name, const core::TexturedBoxScene& scene,
    const std::vector<core::Pose>& motion, const MonoDepthModel& model, bool with_depth = true) {
  core::CandidateVideo candidate;
  candidate.name = name;
  candidate.video = dir / name;
  std::filesystem::create_directories(candidate.video);
  if (with_depth) {
    candidate.mono_depth = dir / (name + ".mono_depth");
    std::filesystem::create_directories(candidate.mono_depth);
  }
  std::mt19937_64 rng(model.seed);
  const int frames = static_cast<int>(motion.size());
  for (int t = 0; t < frames; ++t) {
    const core::Distortion distortion =
        name == "nonrigid" ? nonrigid_distortion(t, frames) : core::Distortion{};
    const core::RenderedFrame frame = scene.render(motion[static_cast<size_t>(t)], distortion);
    cv::imwrite((candidate.video / frame_file(t)).string(), frame.rgb);
    if (with_depth)
      write_mono_depth_frame(candidate.mono_depth / frame_file(t), frame.depth_m, model, rng);
  }
  return candidate;
}

/// The observation and the true motion (40 deg about a mostly in-plane axis through the box
/// plus 8 cm of translation, eased, `frames` frames).
inline BaselineCase make_baseline_case(const std::filesystem::path& dir, int frames) {
  const core::TexturedBoxScene scene = baseline_box_scene();
  BaselineCase c;
  c.dir = dir;
  c.observation = scene.observation(baseline_case_T_base_camera());
  c.box_centre_camera = scene.T_camera_object().translation();
  c.true_dT_camera =
      core::eased_motion(frames, c.box_centre_camera, Eigen::Vector3d(0.25, 0.35, 1.0).normalized(),
                         40.0 * M_PI / 180.0, Eigen::Vector3d(0.06, -0.04, 0.05));
  std::filesystem::create_directories(dir);
  return c;
}

/// Worst rotation (deg) and box-centre (mm) error of a base-frame motion against the truth,
/// over the frames `frames_to_check` (all when empty).
struct MotionError {
  double worst_deg = 0.0;
  double worst_mm = 0.0;
};

inline MotionError motion_error(const std::vector<core::MotionSample>& motion,
                                const BaselineCase& c,
                                const std::vector<int>& frames_to_check = {}) {
  MotionError error;
  const core::Pose T_base_camera = c.observation.T_base_camera;
  const core::Pose T_camera_base = T_base_camera.inverse();
  std::vector<int> frames = frames_to_check;
  if (frames.empty())
    for (int t = 0; t < static_cast<int>(motion.size()); ++t) frames.push_back(t);
  for (const int t : frames) {
    const core::Pose dT = T_camera_base * motion[static_cast<size_t>(t)].dT_base * T_base_camera;
    const core::Pose& truth = c.true_dT_camera[static_cast<size_t>(t)];
    error.worst_deg = std::max(error.worst_deg, core::rotation_distance(dT, truth) * 180.0 / M_PI);
    error.worst_mm = std::max(
        error.worst_mm, 1000.0 * (dT * c.box_centre_camera - truth * c.box_centre_camera).norm());
  }
  return error;
}

}  // namespace gv2r::exp::testing
