#pragma once
// Savitzky-Golay smoothing: a least-squares polynomial fit over a sliding window, evaluated at
// each sample. At the ends the window is shifted inwards (an asymmetric fit over the first or
// last `window` samples) instead of padding, so end values are not pulled towards copies.

#include <Eigen/Core>
#include <vector>

namespace gv2r::core {

/// Weights w such that sum_j w[j] * y[start + j] is the degree-`order` least-squares polynomial
/// fit over `window` consecutive samples, evaluated at sample index `position` (0..window-1).
/// Throws InputError naming the parameter unless 0 <= order < window and 0 <= position < window.
std::vector<double> savitzky_golay_weights(int window, int order, int position);

/// Smooths a sequence of equally spaced vectors (all of one size). `window` must be odd and
/// > order; when the sequence is shorter than the window, the window shrinks to the largest odd
/// length that fits and the order to at most window - 1. A window of 1 returns the input.
/// Throws InputError naming the parameter when window is even or < 1, or order < 0.
std::vector<Eigen::VectorXd> savitzky_golay(const std::vector<Eigen::VectorXd>& samples, int window,
                                            int order);

}  // namespace gv2r::core
