#include "core/synthetic/rerender_motions.hpp"

#include <algorithm>
#include <cmath>

#include "core/common/error.hpp"

namespace gv2r::core {
namespace {

constexpr double kDeg = M_PI / 180.0;

double ease(double s) {
  s = std::clamp(s, 0.0, 1.0);
  return s * s * (3.0 - 2.0 * s);
}

// Progress through the phase [begin, end] of the video, eased.
double phase(double s, double begin, double end) { return ease((s - begin) / (end - begin)); }

// Rotation by `angle` about the line through `pivot` along `axis`, then a translation.
Pose turn_about(const Eigen::Vector3d& pivot, const Eigen::Vector3d& axis, double angle,
                const Eigen::Vector3d& translation) {
  Pose T = Pose::Identity();
  T.linear() = Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
  T.translation() = pivot - T.linear() * pivot + translation;
  return T;
}

// +1 when the image centre lies to the right of the object, else -1.
double towards_centre(const MotionFrame& f) {
  return f.K.project(f.centroid).x() < f.K.cx ? 1.0 : -1.0;
}

Pose rigid_pose(const std::string& name, const MotionFrame& f, double s) {
  const Eigen::Vector3d& c = f.centroid;
  if (name == "lift") return turn_about(c, f.forward, 6 * kDeg * ease(s), 0.09 * ease(s) * f.up);
  if (name == "tilt") {
    const double a = phase(s, 0.0, 0.4), b = phase(s, 0.4, 1.0);
    return turn_about(c, f.right, 42 * kDeg * b, 0.08 * a * f.up);
  }
  if (name == "pour") {
    const double a = phase(s, 0.0, 0.35), b = phase(s, 0.35, 1.0);
    return turn_about(c, f.forward, 115 * kDeg * b,
                      a * (0.08 * f.up + 0.08 * towards_centre(f) * f.right));
  }
  if (name == "turn") {
    const double e = ease(s);
    return turn_about(c, -c, 65 * kDeg * e, e * (0.06 * f.up + 0.05 * towards_centre(f) * f.right));
  }
  if (name == "approach") {
    const Eigen::Vector3d target = f.K.back_project(f.K.cx, f.K.cy, 0.5 * c.z());
    return turn_about(c, f.up, 0.0, ease(s) * (target - c));
  }
  throw InputError("rigid motion '" + name + "' is unknown (lift, tilt, pour, turn, approach)");
}

}  // namespace

MotionFrame make_motion_frame(const Eigen::Vector3d& centroid, const Intrinsics& K,
                              const std::optional<Plane>& support) {
  MotionFrame f;
  f.centroid = centroid;
  f.K = K;
  if (support) f.up = support->normal.normalized();
  const auto in_plane = [&f](const Eigen::Vector3d& v) {
    return (v - v.dot(f.up) * f.up).normalized();
  };
  f.right = in_plane(Eigen::Vector3d::UnitX());
  f.forward = in_plane(Eigen::Vector3d::UnitZ());
  return f;
}

std::vector<std::string> rigid_motion_names() {
  return {"lift", "tilt", "pour", "turn", "approach"};
}

std::vector<std::string> nonrigid_motion_names() { return {"bend", "stretch"}; }

std::vector<Pose> rigid_motion(const std::string& name, const MotionFrame& frame, int frames) {
  std::vector<Pose> motion;
  for (int t = 0; t < frames; ++t)
    motion.push_back(
        rigid_pose(name, frame, frames > 1 ? static_cast<double>(t) / (frames - 1) : 0.0));
  return motion;
}

PointWarp nonrigid_warp(const std::string& name, const MotionFrame& frame, const Pose& base,
                        double s) {
  const Eigen::Vector3d c = frame.centroid, right = frame.right;
  if (name == "bend") {
    const Pose hinge = turn_about(c, frame.forward, 35 * kDeg * ease(s), Eigen::Vector3d::Zero());
    return [=](const Eigen::Vector3d& p) -> Eigen::Vector3d {
      return (p - c).dot(right) > 0 ? base * (hinge * p) : base * p;
    };
  }
  if (name == "stretch") {
    const double k = 1.0 + 0.4 * ease(s);
    return [=](const Eigen::Vector3d& p) -> Eigen::Vector3d {
      return base * (p + (k - 1.0) * (p - c).dot(right) * right);
    };
  }
  throw InputError("non-rigid motion '" + name + "' is unknown (bend, stretch)");
}

}  // namespace gv2r::core
