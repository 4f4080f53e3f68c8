#include "core/geometry/rigid_fit.hpp"

#include <Eigen/SVD>
#include <cmath>
#include <stdexcept>

namespace gv2r::core {

std::optional<RigidFit> fit_rigid_transform(const std::vector<Eigen::Vector3d>& from,
                                            const std::vector<Eigen::Vector3d>& to,
                                            const std::vector<double>& weights,
                                            double min_spread_m2) {
  if (from.size() != to.size() || (!weights.empty() && weights.size() != from.size()))
    throw std::invalid_argument("fit_rigid_transform: point and weight counts differ");
  auto weight = [&](size_t i) { return weights.empty() ? 1.0 : weights[i]; };
  double total = 0.0;
  int weighted_points = 0;
  Eigen::Vector3d mean_from = Eigen::Vector3d::Zero(), mean_to = Eigen::Vector3d::Zero();
  for (size_t i = 0; i < from.size(); ++i) {
    const double w = weight(i);
    if (!(w > 0.0)) continue;
    total += w;
    ++weighted_points;
    mean_from += w * from[i];
    mean_to += w * to[i];
  }
  if (weighted_points < 3) return std::nullopt;
  mean_from /= total;
  mean_to /= total;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();  // sum w (q - mq)(p - mp)^T / W
  Eigen::Matrix3d spread_from = Eigen::Matrix3d::Zero();
  for (size_t i = 0; i < from.size(); ++i) {
    const double w = weight(i);
    if (!(w > 0.0)) continue;
    const Eigen::Vector3d p = from[i] - mean_from;
    covariance += w * (to[i] - mean_to) * p.transpose();
    spread_from += w * p * p.transpose();
  }
  covariance /= total;
  spread_from /= total;
  // A rotation is determined only when the source points span at least a plane.
  const Eigen::JacobiSVD<Eigen::Matrix3d> spread_svd(spread_from);
  if (!(spread_svd.singularValues()(1) >= min_spread_m2)) return std::nullopt;

  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(covariance,
                                              Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d sign = Eigen::Matrix3d::Identity();
  // Excludes reflections: the closest proper rotation (Umeyama 1991, Eq. 39).
  if ((svd.matrixU() * svd.matrixV().transpose()).determinant() < 0.0) sign(2, 2) = -1.0;
  RigidFit fit;
  fit.T.linear() = svd.matrixU() * sign * svd.matrixV().transpose();
  fit.T.translation() = mean_to - fit.T.linear() * mean_from;
  double squared = 0.0;
  for (size_t i = 0; i < from.size(); ++i) {
    const double w = weight(i);
    if (w > 0.0) squared += w * (fit.T * from[i] - to[i]).squaredNorm();
  }
  fit.rms_error_m = std::sqrt(squared / total);
  return fit;
}

}  // namespace gv2r::core
