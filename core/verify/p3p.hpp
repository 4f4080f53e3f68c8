#pragma once
// Minimal absolute pose from three 2D-3D correspondences (Grunert's P3P: the three depths from
// the law of cosines, eliminated into one quartic), solved on Eigen without allocations.

#include <Eigen/Core>
#include <array>

#include "core/geometry/pose.hpp"

namespace gv2r::core {

/// Up to four poses T (object -> camera) with bearing_i ~ T * point_i for i = 0..2, i.e. each
/// point lies on the ray of its bearing in front of the camera. `bearings` are unit vectors in
/// the camera frame (K^-1 [u v 1] normalised); `points` in the object frame (metres). Returns
/// the number of solutions written to `poses` (0 for a degenerate triple: coincident or
/// collinear points, parallel bearings). Noise-free input gives the true pose among them to
/// ~1e-9 relative precision. Never throws.
int solve_p3p(const std::array<Eigen::Vector3d, 3>& points,
              const std::array<Eigen::Vector3d, 3>& bearings, std::array<Pose, 4>& poses);

/// Real roots (ascending, multiple roots once) of c[0] + c[1] x + ... + c[4] x^4; leading
/// coefficients that vanish relative to the others lower the degree. Returns the count.
int real_roots_quartic(const std::array<double, 5>& c, std::array<double, 4>& roots);

}  // namespace gv2r::core
