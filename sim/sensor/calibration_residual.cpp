#include "sim/sensor/calibration_residual.hpp"

#include "core/common/random.hpp"

namespace gv2r::sim {
namespace {

Eigen::Vector3d random_unit_vector(core::Random& random) {
  Eigen::Vector3d v;
  do {
    v = Eigen::Vector3d(random.normal(), random.normal(), random.normal());
  } while (v.norm() < 1e-9);
  return v.normalized();
}

}  // namespace

core::Pose reported_T_base_camera(const core::Pose& T_base_camera_true,
                                  const CalibrationResidualOptions& options, std::uint64_t seed) {
  if (!options.enabled) return T_base_camera_true;
  core::Random random(core::Random::derive(seed, 5));
  const Eigen::Vector3d translation = options.translation_m * random_unit_vector(random);
  const Eigen::Vector3d axis = random_unit_vector(random);
  core::Pose delta = core::Pose::Identity();
  delta.linear() = Eigen::AngleAxisd(options.rotation_rad, axis).toRotationMatrix();
  delta.translation() = translation;
  return T_base_camera_true * delta;
}

}  // namespace gv2r::sim
