#include "core/verify/motion_jump.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/common/statistics.hpp"
#include "core/geometry/pose.hpp"
#include "core/verify/pose_uncertainty.hpp"

namespace gv2r::core {
namespace {

/// Median of the steps' `value` within `window` steps of i, i excluded (NaN when none).
template <typename Value>
double neighbour_median(const std::vector<MotionStep>& steps, size_t i, int window, Value value) {
  std::vector<double> around;
  const size_t first = i >= static_cast<size_t>(window) ? i - window : 0;
  const size_t last = std::min(steps.size() - 1, i + static_cast<size_t>(window));
  for (size_t j = first; j <= last; ++j)
    if (j != i) around.push_back(value(steps[j]));
  return around.empty() ? std::nan("") : median(around, EvenMedian::mean);
}

}  // namespace

std::vector<MotionStep> motion_steps(const std::vector<FrameEstimate>& frames,
                                     const Eigen::Vector3d& centroid) {
  std::vector<MotionStep> steps;
  const FrameEstimate* previous = nullptr;
  for (const FrameEstimate& f : frames) {
    if (!f.valid) continue;
    if (previous) {
      const double gap = std::max(1, f.t - previous->t);
      const double mm = (f.dT_camera * centroid - previous->dT_camera * centroid).norm() * 1000.0;
      const double deg = rotation_distance(f.dT_camera, previous->dT_camera) * 180.0 / M_PI;
      steps.push_back({previous->t, f.t, mm / gap, deg / gap});
    }
    previous = &f;
  }
  return steps;
}

std::optional<std::string> motion_jump_failure(const std::vector<FrameEstimate>& frames,
                                               const std::vector<Eigen::Vector3d>& anchor_points,
                                               const VerifyParams& params) {
  if (!params.jump_check || anchor_points.empty()) return std::nullopt;
  const std::vector<MotionStep> steps = motion_steps(frames, centroid_of(anchor_points));
  if (steps.size() < 3) return std::nullopt;
  for (size_t i = 0; i < steps.size(); ++i) {
    const MotionStep& s = steps[i];
    const double mm = neighbour_median(steps, i, params.jump_window, [](const MotionStep& m) {
      return m.translation_mm_per_frame;
    });
    const double deg = neighbour_median(
        steps, i, params.jump_window, [](const MotionStep& m) { return m.rotation_deg_per_frame; });
    const bool jumps_mm =
        s.translation_mm_per_frame > params.max_jump_ratio * std::max(mm, params.jump_floor_mm);
    const bool jumps_deg =
        s.rotation_deg_per_frame > params.max_jump_ratio * std::max(deg, params.jump_floor_deg);
    if (!jumps_mm && !jumps_deg) continue;
    const bool by_mm = jumps_mm;
    const double step = by_mm ? s.translation_mm_per_frame : s.rotation_deg_per_frame;
    const double usual = by_mm ? mm : deg;
    char text[200];
    std::snprintf(text, sizeof(text),
                  "the motion jumps between frames %d and %d: %.*f %s per frame, %.0fx the median "
                  "step of its neighbours (%.*f)",
                  s.from_t, s.to_t, by_mm ? 0 : 1, step, by_mm ? "mm" : "deg",
                  step / std::max(usual, 1e-9), by_mm ? 1 : 2, usual);
    return std::string(text);
  }
  return std::nullopt;
}

}  // namespace gv2r::core
