#include "core/verify/p3p.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

namespace gv2r::core {
namespace {

// Value of the polynomial c[0..degree] at x (Horner).
double evaluate(const double* c, int degree, double x) {
  double value = c[degree];
  for (int i = degree - 1; i >= 0; --i) value = value * x + c[i];
  return value;
}

// Root of c in [lo, hi] where c(lo) and c(hi) differ in sign: Newton steps safeguarded by
// bisection.
double bracketed_root(const double* c, int degree, double lo, double hi) {
  double f_lo = evaluate(c, degree, lo);
  double x = 0.5 * (lo + hi);
  for (int it = 0; it < 100; ++it) {
    double f = c[degree], df = 0.0;
    for (int i = degree - 1; i >= 0; --i) {
      df = df * x + f;
      f = f * x + c[i];
    }
    if (f == 0.0) return x;
    if ((f < 0) == (f_lo < 0)) {
      lo = x;
      f_lo = f;
    } else {
      hi = x;
    }
    double next = df != 0.0 ? x - f / df : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::abs(next - x) <= 1e-15 * (1.0 + std::abs(x)) || hi - lo <= 1e-15 * (1.0 + std::abs(x)))
      return next;
    x = next;
  }
  return x;
}

// Real roots of c[0..degree] (c[degree] != 0), ascending: the roots of the derivative split the
// line into monotonic pieces, each holding at most one root.
int real_roots(const double* c, int degree, double* roots) {
  if (degree == 1) {
    roots[0] = -c[0] / c[1];
    return 1;
  }
  if (degree == 2) {
    const double disc = c[1] * c[1] - 4.0 * c[2] * c[0];
    if (disc < 0) return 0;
    if (disc == 0) {
      roots[0] = -c[1] / (2.0 * c[2]);
      return 1;
    }
    const double q = -0.5 * (c[1] + std::copysign(std::sqrt(disc), c[1]));
    double r0 = q / c[2], r1 = q != 0.0 ? c[0] / q : -r0;
    if (r0 > r1) std::swap(r0, r1);
    roots[0] = r0;
    roots[1] = r1;
    return 2;
  }
  double derivative[4] = {};
  for (int i = 1; i <= degree; ++i) derivative[i - 1] = i * c[i];
  double critical[3] = {};
  const int n_critical = real_roots(derivative, degree - 1, critical);
  double bound = 0.0;  // Cauchy: every root has |x| <= 1 + max |c_i / c_n|
  for (int i = 0; i < degree; ++i) bound = std::max(bound, std::abs(c[i] / c[degree]));
  bound += 1.0;
  double edges[5];
  int n_edges = 0;
  edges[n_edges++] = -bound;
  for (int i = 0; i < n_critical; ++i)
    if (critical[i] > -bound && critical[i] < bound) edges[n_edges++] = critical[i];
  edges[n_edges++] = bound;
  double values[5];
  for (int i = 0; i < n_edges; ++i) values[i] = evaluate(c, degree, edges[i]);
  double scale = 0.0;
  for (int i = 0; i <= degree; ++i) scale = std::max(scale, std::abs(c[i]));
  auto sign = [](double v) { return (v > 0.0) - (v < 0.0); };
  int count = 0;
  for (int i = 0; i < n_edges; ++i) {
    // A critical point is a root when the polynomial vanishes there, or touches zero there
    // (within rounding) without changing sign on either side: a double root.
    if (count < degree && i > 0 && i + 1 < n_edges &&
        (values[i] == 0.0 ||
         (std::abs(values[i]) <= 1e-12 * scale && sign(values[i - 1]) == sign(values[i]) &&
          sign(values[i + 1]) == sign(values[i]))))
      roots[count++] = edges[i];
    // Each monotonic piece holds a root where its end values differ in sign.
    if (count < degree && i + 1 < n_edges && values[i] != 0.0 && values[i + 1] != 0.0 &&
        sign(values[i]) != sign(values[i + 1]))
      roots[count++] = bracketed_root(c, degree, edges[i], edges[i + 1]);
  }
  return count;
}

// Orthonormal frame (columns) of a non-degenerate triangle: first edge, in-plane normal, normal.
bool triangle_frame(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                    Eigen::Matrix3d& frame) {
  const Eigen::Vector3d e1 = b - a;
  const Eigen::Vector3d n = e1.cross(c - a);
  const double e1_norm = e1.norm(), n_norm = n.norm();
  if (e1_norm < 1e-12 || n_norm < 1e-12 * e1_norm * (c - a).norm() || n_norm == 0.0) return false;
  frame.col(0) = e1 / e1_norm;
  frame.col(2) = n / n_norm;
  frame.col(1) = frame.col(2).cross(frame.col(0));
  return true;
}

// Gauss-Newton on the three distance equations |s_i f_i - s_j f_j|^2 = d_ij^2 in the depths:
// roots of the quartic near a double root carry a rounding error of the square root of the
// precision, which a few steps remove.
// Returns the largest remaining residual relative to a2 + b2 + c2 (a spurious root, e.g. a
// critical point that only nearly touches zero, keeps a large one).
double polish_depths(double a2, double b2, double c2, double ca, double cb, double cg,
                     Eigen::Vector3d& s) {
  auto residual = [&] {
    return Eigen::Vector3d(s(0) * s(0) + s(1) * s(1) - 2.0 * cg * s(0) * s(1) - c2,
                           s(0) * s(0) + s(2) * s(2) - 2.0 * cb * s(0) * s(2) - b2,
                           s(1) * s(1) + s(2) * s(2) - 2.0 * ca * s(1) * s(2) - a2);
  };
  const double scale = a2 + b2 + c2;
  for (int it = 0; it < 5; ++it) {
    const Eigen::Vector3d F = residual();
    if (F.cwiseAbs().maxCoeff() <= 1e-15 * scale) break;
    Eigen::Matrix3d J;
    J << 2.0 * (s(0) - cg * s(1)), 2.0 * (s(1) - cg * s(0)), 0.0,  //
        2.0 * (s(0) - cb * s(2)), 0.0, 2.0 * (s(2) - cb * s(0)),   //
        0.0, 2.0 * (s(1) - ca * s(2)), 2.0 * (s(2) - ca * s(1));
    const double det = J.determinant();
    if (!(std::abs(det) > 1e-14 * std::pow(J.cwiseAbs().maxCoeff(), 3))) break;
    const Eigen::Vector3d step = J.inverse() * F;
    if (!step.allFinite()) break;
    s -= step;
  }
  return residual().cwiseAbs().maxCoeff() / scale;
}

}  // namespace

int real_roots_quartic(const std::array<double, 5>& c, std::array<double, 4>& roots) {
  double scale = 0.0;
  for (double v : c) scale = std::max(scale, std::abs(v));
  if (scale == 0.0 || !std::isfinite(scale)) return 0;
  int degree = 4;
  while (degree > 0 && std::abs(c[static_cast<size_t>(degree)]) <= 1e-14 * scale) --degree;
  if (degree == 0) return 0;
  return real_roots(c.data(), degree, roots.data());
}

int solve_p3p(const std::array<Eigen::Vector3d, 3>& points,
              const std::array<Eigen::Vector3d, 3>& bearings, std::array<Pose, 4>& poses) {
  // Depths s_i along the bearings f_i with |s_i f_i - s_j f_j| = |P_i - P_j|. With
  // u = s_2 / s_1 and v = s_3 / s_1 (Grunert; here 1, 2, 3 = indices 0, 1, 2):
  //   1 + v^2 - 2 v cb = b^2 / s_1^2            (b = |P1 P3|, cb = f1.f3)
  //   1 + u^2 - 2 u cg = c^2 / s_1^2            (c = |P1 P2|, cg = f1.f2)
  //   u^2 + v^2 - 2 u v ca = a^2 / s_1^2        (a = |P2 P3|, ca = f2.f3)
  // The difference of the last two is linear in u: u = N(v) / M(v); substituting it into the
  // second gives a quartic in v.
  Eigen::Matrix3d frame_object;
  if (!triangle_frame(points[0], points[1], points[2], frame_object)) return 0;
  const double a2 = (points[1] - points[2]).squaredNorm();
  const double b2 = (points[0] - points[2]).squaredNorm();
  const double c2 = (points[0] - points[1]).squaredNorm();
  const double ca = bearings[1].dot(bearings[2]);
  const double cb = bearings[0].dot(bearings[2]);
  const double cg = bearings[0].dot(bearings[1]);
  const double k = (a2 - c2) / b2, kc = c2 / b2;
  // Polynomials in v, coefficient i = power i.
  const double D[3] = {1.0, -2.0 * cb, 1.0};
  const double N[3] = {1.0 + k, -2.0 * k * cb, k - 1.0};
  const double M[2] = {2.0 * cg, -2.0 * ca};
  // Q = (1 - kc D) M^2 + N^2 - 2 cg N M.
  const double one_minus[3] = {1.0 - kc * D[0], -kc * D[1], -kc * D[2]};
  const double M2[3] = {M[0] * M[0], 2.0 * M[0] * M[1], M[1] * M[1]};
  std::array<double, 5> Q{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) Q[static_cast<size_t>(i + j)] += one_minus[i] * M2[j] + N[i] * N[j];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 2; ++j) Q[static_cast<size_t>(i + j)] -= 2.0 * cg * N[i] * M[j];

  std::array<double, 4> roots{};
  const int n_roots = real_roots_quartic(Q, roots);
  int count = 0;
  for (int r = 0; r < n_roots; ++r) {
    const double v = roots[static_cast<size_t>(r)];
    const double d = D[0] + v * (D[1] + v * D[2]);
    const double m = M[0] + v * M[1];
    if (d <= 0.0 || std::abs(m) < 1e-12) continue;
    const double u = (N[0] + v * (N[1] + v * N[2])) / m;
    const double s1 = std::sqrt(b2 / d);
    const double s2 = u * s1, s3 = v * s1;
    if (u <= 0.0 || v <= 0.0) continue;
    Eigen::Vector3d depth(s1, s2, s3);
    if (polish_depths(a2, b2, c2, ca, cb, cg, depth) > 1e-9 || depth.minCoeff() <= 0.0) continue;
    const Eigen::Vector3d x1 = depth(0) * bearings[0], x2 = depth(1) * bearings[1],
                          x3 = depth(2) * bearings[2];
    Eigen::Matrix3d frame_camera;
    if (!triangle_frame(x1, x2, x3, frame_camera)) continue;
    Pose& T = poses[static_cast<size_t>(count)];
    T = Pose::Identity();
    T.linear() = frame_camera * frame_object.transpose();
    // Centroids: the triangle's small in-plane misfit averages out instead of piling on P1.
    T.translation() = (x1 + x2 + x3) / 3.0 - T.linear() * (points[0] + points[1] + points[2]) / 3.0;
    ++count;
  }
  return count;
}

}  // namespace gv2r::core
