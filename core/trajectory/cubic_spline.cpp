#include "core/trajectory/cubic_spline.hpp"

#include <algorithm>
#include <cmath>

#include "core/common/error.hpp"

namespace gv2r::core {

CubicSpline::CubicSpline(std::vector<double> times, const std::vector<Eigen::VectorXd>& values,
                         Boundary boundary)
    : times_(std::move(times)) {
  require_input(times_.size() >= 2 && times_.size() == values.size(),
                "cubic spline: needs >= 2 knots with one value per time");
  for (size_t i = 1; i < times_.size(); ++i)
    require_input(std::isfinite(times_[i]) && times_[i] > times_[i - 1],
                  "cubic spline: knot times must strictly increase");
  const Eigen::Index dims = values.front().size();
  const int n = static_cast<int>(times_.size()) - 1;
  values_.resize(n + 1, dims);
  for (int i = 0; i <= n; ++i) {
    require_input(values[static_cast<size_t>(i)].size() == dims,
                  "cubic spline: knot values differ in size");
    values_.row(i) = values[static_cast<size_t>(i)].transpose();
  }
  auto h = [&](int i) {
    return times_[static_cast<size_t>(i) + 1] - times_[static_cast<size_t>(i)];
  };
  auto slope = [&](int i) -> Eigen::RowVectorXd {
    return (values_.row(i + 1) - values_.row(i)) / h(i);
  };
  // Tridiagonal system for the second derivatives M: sub a, diagonal b, super c, rhs d.
  std::vector<double> a(static_cast<size_t>(n) + 1, 0.0), b(static_cast<size_t>(n) + 1, 1.0),
      c(static_cast<size_t>(n) + 1, 0.0);
  Eigen::MatrixXd d = Eigen::MatrixXd::Zero(n + 1, dims);
  for (int i = 1; i < n; ++i) {
    a[static_cast<size_t>(i)] = h(i - 1);
    b[static_cast<size_t>(i)] = 2.0 * (h(i - 1) + h(i));
    c[static_cast<size_t>(i)] = h(i);
    d.row(i) = 6.0 * (slope(i) - slope(i - 1));
  }
  if (boundary == Boundary::kAtRest) {
    // y'(t_0) = 0 and y'(t_n) = 0.
    b[0] = 2.0 * h(0);
    c[0] = h(0);
    d.row(0) = 6.0 * slope(0);
    a[static_cast<size_t>(n)] = h(n - 1);
    b[static_cast<size_t>(n)] = 2.0 * h(n - 1);
    d.row(n) = -6.0 * slope(n - 1);
  }  // natural: M_0 = M_n = 0 (b = 1, d = 0 rows already)
  // Thomas algorithm.
  for (int i = 1; i <= n; ++i) {
    const double m = a[static_cast<size_t>(i)] / b[static_cast<size_t>(i) - 1];
    b[static_cast<size_t>(i)] -= m * c[static_cast<size_t>(i) - 1];
    d.row(i) -= m * d.row(i - 1);
  }
  second_.resize(n + 1, dims);
  second_.row(n) = d.row(n) / b[static_cast<size_t>(n)];
  for (int i = n - 1; i >= 0; --i)
    second_.row(i) =
        (d.row(i) - c[static_cast<size_t>(i)] * second_.row(i + 1)) / b[static_cast<size_t>(i)];
}

size_t CubicSpline::segment(double t) const {
  const auto it = std::upper_bound(times_.begin(), times_.end(), t);
  const size_t index = it == times_.begin() ? 0 : static_cast<size_t>(it - times_.begin()) - 1;
  return std::min(index, times_.size() - 2);
}

Eigen::VectorXd CubicSpline::value(double t) const {
  t = std::clamp(t, times_.front(), times_.back());
  const size_t i = segment(t);
  const double h = times_[i + 1] - times_[i];
  const double A = (times_[i + 1] - t) / h, B = (t - times_[i]) / h;
  const auto r = static_cast<Eigen::Index>(i);
  return (A * values_.row(r) + B * values_.row(r + 1) +
          ((A * A * A - A) * second_.row(r) + (B * B * B - B) * second_.row(r + 1)) * (h * h / 6.0))
      .transpose();
}

Eigen::VectorXd CubicSpline::derivative(double t) const {
  t = std::clamp(t, times_.front(), times_.back());
  const size_t i = segment(t);
  const double h = times_[i + 1] - times_[i];
  const double A = (times_[i + 1] - t) / h, B = (t - times_[i]) / h;
  const auto r = static_cast<Eigen::Index>(i);
  return ((values_.row(r + 1) - values_.row(r)) / h +
          ((1.0 - 3.0 * A * A) * second_.row(r) + (3.0 * B * B - 1.0) * second_.row(r + 1)) *
              (h / 6.0))
      .transpose();
}

}  // namespace gv2r::core
