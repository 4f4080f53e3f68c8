#include "core/verify/motion_smoothing.hpp"

#include <stdexcept>

#include "core/geometry/savitzky_golay.hpp"

namespace gv2r::core {

std::vector<std::pair<Pose, bool>> fill_invalid_frames(const std::vector<FrameEstimate>& frames) {
  std::vector<int> valid;
  for (size_t t = 0; t < frames.size(); ++t)
    if (frames[t].valid) valid.push_back(static_cast<int>(t));
  if (valid.empty()) throw std::invalid_argument("fill_invalid_frames: no valid frame");
  std::vector<std::pair<Pose, bool>> filled(frames.size());
  size_t next = 0;  // index into `valid` of the first valid frame at or after t
  for (size_t t = 0; t < frames.size(); ++t) {
    while (next < valid.size() && valid[next] < static_cast<int>(t)) ++next;
    if (frames[t].valid) {
      filled[t] = {frames[t].dT_camera, true};
    } else if (next == 0) {
      const int b = valid.front();
      filled[t] = {interpolate(Pose::Identity(), frames[static_cast<size_t>(b)].dT_camera,
                               static_cast<double>(t) / b),
                   false};
    } else if (next == valid.size()) {
      filled[t] = {frames[static_cast<size_t>(valid.back())].dT_camera, false};
    } else {
      const int a = valid[next - 1], b = valid[next];
      filled[t] = {interpolate(frames[static_cast<size_t>(a)].dT_camera,
                               frames[static_cast<size_t>(b)].dT_camera,
                               static_cast<double>(static_cast<int>(t) - a) / (b - a)),
                   false};
    }
  }
  return filled;
}

void align_quaternion_signs(std::vector<Eigen::Quaterniond>& rotations) {
  for (size_t i = 1; i < rotations.size(); ++i)
    if (rotations[i].dot(rotations[i - 1]) < 0.0) rotations[i].coeffs() *= -1.0;
}

std::vector<Pose> smooth_poses(const std::vector<Pose>& poses, int window, int order) {
  std::vector<Eigen::Quaterniond> rotations;
  for (const auto& T : poses) rotations.emplace_back(T.linear());
  align_quaternion_signs(rotations);
  std::vector<Eigen::VectorXd> translations, quaternions;
  for (size_t i = 0; i < poses.size(); ++i) {
    translations.push_back(poses[i].translation());
    quaternions.push_back(rotations[i].coeffs());
  }
  translations = savitzky_golay(translations, window, order);
  quaternions = savitzky_golay(quaternions, window, order);
  std::vector<Pose> out(poses.size(), Pose::Identity());
  for (size_t i = 0; i < poses.size(); ++i) {
    Eigen::Quaterniond q;
    q.coeffs() = quaternions[i];
    out[i].linear() = q.normalized().toRotationMatrix();
    out[i].translation() = translations[i];
  }
  return out;
}

std::vector<MotionSample> selected_motion(const CandidateResult& candidate,
                                          const Pose& T_base_camera, int smooth_window,
                                          int smooth_order) {
  const auto filled = fill_invalid_frames(candidate.frames);
  std::vector<Pose> poses;
  for (const auto& [pose, verified] : filled) poses.push_back(pose);
  const auto smoothed = smooth_poses(poses, smooth_window, smooth_order);
  const Pose T_camera_base = T_base_camera.inverse();
  std::vector<MotionSample> motion;
  for (size_t t = 0; t < smoothed.size(); ++t)
    motion.push_back(
        {static_cast<int>(t), T_base_camera * smoothed[t] * T_camera_base, filled[t].second});
  return motion;
}

}  // namespace gv2r::core
