#include "core/geometry/savitzky_golay.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <string>

#include "core/common/error.hpp"

namespace gv2r::core {

std::vector<double> savitzky_golay_weights(int window, int order, int position) {
  require_input(window >= 1,
                "savitzky_golay_weights: window " + std::to_string(window) + " must be >= 1");
  require_input(order >= 0 && order < window, "savitzky_golay_weights: order " +
                                                  std::to_string(order) + " must be in 0.." +
                                                  std::to_string(window - 1) + " (window - 1)");
  require_input(position >= 0 && position < window,
                "savitzky_golay_weights: position " + std::to_string(position) + " must be in 0.." +
                    std::to_string(window - 1) + " (window - 1)");
  // Vandermonde rows [1, x, x^2, ...] centred on the window for conditioning.
  const double centre = 0.5 * (window - 1);
  Eigen::MatrixXd V(window, order + 1);
  for (int i = 0; i < window; ++i)
    for (int p = 0; p <= order; ++p) V(i, p) = std::pow(i - centre, p);
  Eigen::VectorXd e(order + 1);
  for (int p = 0; p <= order; ++p) e(p) = std::pow(position - centre, p);
  // w = V (V^T V)^-1 e(x0): the fitted value at x0 is w^T y.
  const Eigen::VectorXd w = V * (V.transpose() * V).ldlt().solve(e);
  return {w.data(), w.data() + w.size()};
}

std::vector<Eigen::VectorXd> savitzky_golay(const std::vector<Eigen::VectorXd>& samples, int window,
                                            int order) {
  const int n = static_cast<int>(samples.size());
  require_input(window >= 1 && window % 2 == 1,
                "savitzky_golay: window " + std::to_string(window) + " must be odd and >= 1");
  require_input(order >= 0, "savitzky_golay: order " + std::to_string(order) + " must be >= 0");
  window = std::min(window, n % 2 == 1 ? n : n - 1);
  if (window <= 1) return samples;
  order = std::min(order, window - 1);
  const int half = window / 2;
  // Weights depend only on where the sample sits in its window: at most `window` sets.
  std::vector<std::vector<double>> weights(static_cast<size_t>(window));
  for (int pos = 0; pos < window; ++pos)
    weights[static_cast<size_t>(pos)] = savitzky_golay_weights(window, order, pos);
  std::vector<Eigen::VectorXd> out(samples.size());
  for (int i = 0; i < n; ++i) {
    const int start = std::clamp(i - half, 0, n - window);
    const auto& w = weights[static_cast<size_t>(i - start)];
    Eigen::VectorXd value = Eigen::VectorXd::Zero(samples[static_cast<size_t>(i)].size());
    for (int j = 0; j < window; ++j)
      value += w[static_cast<size_t>(j)] * samples[static_cast<size_t>(start + j)];
    out[static_cast<size_t>(i)] = value;
  }
  return out;
}

}  // namespace gv2r::core
