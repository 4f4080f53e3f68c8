#include "core/grasp/gripper_collision.hpp"

#include <cmath>

#include "core/common/error.hpp"

namespace gv2r::core {

std::vector<Eigen::Vector3d> box_surface_probes(const Eigen::Vector3d& size_m, double spacing_m) {
  require_input(spacing_m > 0.0, "config: grasp.probe_spacing_m must be > 0");
  std::vector<Eigen::Vector3d> probes;
  const Eigen::Vector3d half = 0.5 * size_m;
  int steps[3];
  for (int axis = 0; axis < 3; ++axis)
    steps[axis] = std::max(1, static_cast<int>(std::ceil(size_m[axis] / spacing_m)));
  // For each face (fixed axis at -half or +half), a grid over the two other axes.
  for (int fixed = 0; fixed < 3; ++fixed) {
    const int a = (fixed + 1) % 3, b = (fixed + 2) % 3;
    for (double side : {-1.0, 1.0})
      for (int i = 0; i <= steps[a]; ++i)
        for (int j = 0; j <= steps[b]; ++j) {
          Eigen::Vector3d p;
          p[fixed] = side * half[fixed];
          p[a] = -half[a] + size_m[a] * i / steps[a];
          p[b] = -half[b] + size_m[b] * j / steps[b];
          probes.push_back(p);
        }
  }
  return probes;
}

GripperProbes::GripperProbes(const GripperModel& gripper, double spacing_m) : gripper_(&gripper) {
  for (int f = 0; f < 2; ++f)
    finger_probes_box_[f] =
        box_surface_probes(gripper.fingers_at_zero_tcp[static_cast<size_t>(f)].size_m, spacing_m);
  for (const auto& box : gripper.body_boxes_tcp)
    for (const auto& p : box_surface_probes(box.size_m, spacing_m))
      body_probes_tcp_.push_back(box.T_frame_box * p);
}

size_t GripperProbes::probe_count() const {
  return finger_probes_box_[0].size() + finger_probes_box_[1].size() + body_probes_tcp_.size();
}

GripperCollision GripperProbes::check(const GraspScene& scene, const Pose& T_base_tcp,
                                      double opening_m, double table_clearance_m,
                                      bool stop_at_first) const {
  GripperCollision result;
  const auto& table = scene.table();
  auto test = [&](const Eigen::Vector3d& p_base) {
    ++result.probes;
    const bool hit =
        scene.occupied(p_base) || (table && table->signed_distance(p_base) < table_clearance_m);
    if (hit) ++result.colliding;
    return hit;
  };
  const auto fingers = gripper_->finger_boxes_tcp(opening_m);
  for (int f = 0; f < 2; ++f) {
    const Pose T_base_box = T_base_tcp * fingers[static_cast<size_t>(f)].T_frame_box;
    for (const auto& p : finger_probes_box_[f])
      if (test(T_base_box * p) && stop_at_first) return result;
  }
  for (const auto& p : body_probes_tcp_)
    if (test(T_base_tcp * p) && stop_at_first) return result;
  return result;
}

}  // namespace gv2r::core
