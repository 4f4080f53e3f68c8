#include "sim/model/mujoco_state.hpp"

#include <cmath>

namespace gv2r::sim {
namespace {

core::Pose pose_from(const mjtNum* position, const mjtNum* rotation_row_major) {
  core::Pose T = core::Pose::Identity();
  for (int r = 0; r < 3; ++r) {
    T.translation()(r) = position[r];
    for (int c = 0; c < 3; ++c) T.linear()(r, c) = rotation_row_major[3 * r + c];
  }
  return T;
}

}  // namespace

core::Pose body_pose(const mjData* data, int body_id) {
  return pose_from(data->xpos + 3 * body_id, data->xmat + 9 * body_id);
}

core::Pose geom_pose(const mjData* data, int geom_id) {
  return pose_from(data->geom_xpos + 3 * geom_id, data->geom_xmat + 9 * geom_id);
}

core::Pose site_pose(const mjData* data, int site_id) {
  return pose_from(data->site_xpos + 3 * site_id, data->site_xmat + 9 * site_id);
}

double free_body_speed(const mjModel* model, const mjData* data, int body_id) {
  const int joint = model->body_jntadr[body_id];
  if (joint < 0 || model->jnt_type[joint] != mjJNT_FREE) return 0.0;
  const mjtNum* v = data->qvel + model->jnt_dofadr[joint];
  return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
}

bool body_touches_group(const mjModel* model, const mjData* data, int body_id, int group) {
  for (int i = 0; i < data->ncon; ++i) {
    const mjContact& contact = data->contact[i];
    const int g1 = contact.geom1, g2 = contact.geom2;
    const bool first = model->geom_bodyid[g1] == body_id && model->geom_group[g2] == group;
    const bool second = model->geom_bodyid[g2] == body_id && model->geom_group[g1] == group;
    if (first || second) return true;
  }
  return false;
}

double body_yaw(const mjData* data, int body_id) {
  const mjtNum* R = data->xmat + 9 * body_id;
  return std::atan2(R[3], R[0]);
}

}  // namespace gv2r::sim
