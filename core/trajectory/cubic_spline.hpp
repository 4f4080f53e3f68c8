#pragma once
// Cubic spline through vector-valued knots (t_i, y_i), each dimension independently: C2,
// passing through every knot. Boundary: natural (zero second derivative) or at rest (zero first
// derivative at both ends, for trajectories that start and stop still).

#include <Eigen/Core>
#include <vector>

namespace gv2r::core {

class CubicSpline {
 public:
  enum class Boundary { kNatural, kAtRest };

  /// Throws InputError unless there are >= 2 knots, the times strictly increase and every
  /// value has the same size.
  CubicSpline(std::vector<double> times, const std::vector<Eigen::VectorXd>& values,
              Boundary boundary = Boundary::kAtRest);

  /// Value and first derivative at t; t outside [t_0, t_n] is clamped to the range.
  Eigen::VectorXd value(double t) const;
  Eigen::VectorXd derivative(double t) const;
  double start_time() const { return times_.front(); }
  double end_time() const { return times_.back(); }

 private:
  size_t segment(double t) const;
  std::vector<double> times_;
  Eigen::MatrixXd values_;  ///< (n+1) x D knot values
  Eigen::MatrixXd second_;  ///< (n+1) x D second derivatives at the knots
};

}  // namespace gv2r::core
