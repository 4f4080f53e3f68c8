#include "sim/videogen/motion_script.hpp"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>

#include "core/common/error.hpp"
#include "core/common/random.hpp"
#include "sim/model/mujoco_state.hpp"
#include "sim/tasks/delivery_task.hpp"
#include "sim/tasks/lifting_task.hpp"
#include "sim/tasks/pouring_task.hpp"
#include "sim/tasks/sweeping_task.hpp"
#include "sim/twin/twin.hpp"

namespace gv2r::sim {
namespace {

double yaw_of(const core::Pose& T) { return std::atan2(T.linear()(1, 0), T.linear()(0, 0)); }

core::Pose yaw_pose(const Eigen::Vector3d& p_base, double yaw_rad) {
  core::Pose T = core::Pose::Identity();
  T.linear() = Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = p_base;
  return T;
}

core::Pose translated(const core::Pose& T, const Eigen::Vector3d& p_base) {
  core::Pose out = T;
  out.translation() = p_base;
  return out;
}

/// Way points of a control frame (rigidly attached to the object) with duration weights;
/// segments are interpolated geodesically with a quintic ease (rest at every way point).
class KeyframePath {
 public:
  KeyframePath(const core::Pose& T_base_object0, const core::Pose& T_object_control, double jitter,
               core::Random& random)
      : T_object_control_(T_object_control), jitter_(jitter), random_(random) {
    points_.push_back(T_base_object0 * T_object_control);
  }
  const core::Pose& start() const { return points_.front(); }
  /// Moves (from the last way point) to `T_base_control` over a duration of `weight`.
  void to(const core::Pose& T_base_control, double weight) {
    points_.push_back(T_base_control);
    weights_.push_back(weight * (1.0 + random_.uniform(-jitter_, jitter_)));
  }
  void hold(double weight) { to(points_.back(), weight); }

  std::vector<core::Pose> sample(int frames, const core::Pose& T_base_object0) const {
    double total = 0;
    for (double w : weights_) total += w;
    std::vector<core::Pose> out;
    out.reserve(frames);
    out.push_back(T_base_object0);
    const core::Pose T_control_object = T_object_control_.inverse();
    for (int t = 1; t < frames; ++t) {
      double u = total * t / (frames - 1);
      size_t segment = 0;
      while (segment + 1 < weights_.size() && u > weights_[segment]) u -= weights_[segment++];
      const double tau = std::clamp(u / weights_[segment], 0.0, 1.0);
      const double s = tau * tau * tau * (10.0 - 15.0 * tau + 6.0 * tau * tau);
      out.push_back(core::interpolate(points_[segment], points_[segment + 1], s) *
                    T_control_object);
    }
    return out;
  }

 private:
  core::Pose T_object_control_;
  double jitter_;
  core::Random& random_;
  std::vector<core::Pose> points_;
  std::vector<double> weights_;
};

core::Pose offset_z(double z) {
  core::Pose T = core::Pose::Identity();
  T.translation().z() = z;
  return T;
}

Eigen::Vector3d planar_jitter(core::Random& random, double half_width_m) {
  return {random.uniform(-half_width_m, half_width_m), random.uniform(-half_width_m, half_width_m),
          0.0};
}

MotionScript pouring(const Twin& twin, const MotionScriptOptions& o, core::Random& random) {
  using G = PouringGeometry;
  MotionScript script{"pouring", "cup", {}, {}};
  const core::Pose T_cup = twin.object_pose("cup");
  const Eigen::Vector3d bowl = twin.object_pose("bowl").translation();
  // Control frame: the cup's centre at mid-height, so that the tilt turns about it.
  KeyframePath path(T_cup, offset_z(G::kCupHeight / 2), o.timing_jitter, random);
  const core::Pose C0 = path.start();
  Eigen::Vector3d towards_bowl = bowl - C0.translation();
  towards_bowl.z() = 0;
  towards_bowl.normalize();
  const Eigen::Vector3d tilt_axis = Eigen::Vector3d::UnitZ().cross(towards_bowl);
  const double lift = random.uniform(o.pouring_lift_min_m, o.pouring_lift_max_m);
  const double tilt = random.uniform(o.pouring_tilt_min_rad, o.pouring_tilt_max_rad);
  // The tilted mouth lies about sin(tilt) * h / 2 beyond the centre towards the bowl.
  const double set_back = random.uniform(0.02, 0.035);
  const double carry_height = C0.translation().z() + lift;
  const Eigen::Vector3d lifted =
      C0.translation() + Eigen::Vector3d(0, 0, lift) + planar_jitter(random, 0.5 * o.path_jitter_m);
  Eigen::Vector3d over_bowl =
      bowl - set_back * towards_bowl + planar_jitter(random, o.path_jitter_m);
  over_bowl.z() = carry_height + random.uniform(-0.5, 0.5) * o.path_jitter_m;
  core::Pose tilted = translated(C0, over_bowl);
  tilted.linear() = Eigen::AngleAxisd(tilt, tilt_axis).toRotationMatrix() * C0.linear();
  path.hold(0.3);
  path.to(translated(C0, lifted), 1.0);
  path.to(translated(C0, over_bowl), 1.5);
  path.to(tilted, 1.3);
  path.hold(1.0);
  script.T_base_object = path.sample(o.frames, T_cup);
  script.parameters = {{"lift_m", lift},
                       {"tilt_rad", tilt},
                       {"set_back_m", set_back},
                       {"tilt_axis_base", {tilt_axis.x(), tilt_axis.y(), tilt_axis.z()}}};
  return script;
}

MotionScript lifting(const Twin& twin, const MotionScriptOptions& o, core::Random& random) {
  MotionScript script{"lifting", "lid", {}, {}};
  const core::Pose T_lid = twin.object_pose("lid");
  KeyframePath path(T_lid, core::Pose::Identity(), o.timing_jitter, random);
  const double margin = random.uniform(o.lifting_margin_min_m, o.lifting_margin_max_m);
  const double lift = twin.task().params().success.lifting_height_m + margin;
  const Eigen::Vector3d up =
      T_lid.translation() + Eigen::Vector3d(0, 0, lift) + planar_jitter(random, o.path_jitter_m);
  // Style: a straight lift, or first clearing the pot's lip and then drifting sideways.
  const bool two_stage = random.uniform() < 0.5;
  path.hold(0.3);
  if (two_stage) {
    const Eigen::Vector3d clear = T_lid.translation() + Eigen::Vector3d(0, 0, 0.3 * lift);
    path.to(translated(T_lid, clear), 0.8);
    path.to(translated(T_lid, up), 1.4);
  } else {
    path.to(translated(T_lid, up), 2.0);
  }
  path.hold(1.5);
  script.T_base_object = path.sample(o.frames, T_lid);
  script.parameters = {{"lift_m", lift}, {"margin_m", margin}, {"two_stage", two_stage}};
  return script;
}

MotionScript delivery(const Twin& twin, const MotionScriptOptions& o, core::Random& random) {
  using G = DeliveryGeometry;
  MotionScript script{"delivery", "spatula", {}, {}};
  const core::Pose T_tool = twin.object_pose("spatula");
  const core::Pose T_tray = twin.object_pose("tray");
  KeyframePath path(T_tool, core::Pose::Identity(), o.timing_jitter, random);
  // Of the two directions along the tray's axis, the one that leaves the handle nearer the
  // robot base (the natural way to put a tool down in front of oneself).
  const double tray_yaw = yaw_of(T_tray);
  double target_yaw = tray_yaw, best_reach = 1e9;
  for (const double yaw : {tray_yaw, tray_yaw + M_PI}) {
    const Eigen::Vector3d axis(std::cos(yaw), std::sin(yaw), 0);
    const double reach = (T_tray.translation() - axis * G::kHeadCentreX).head<2>().norm();
    if (reach < best_reach) best_reach = reach, target_yaw = yaw;
  }
  target_yaw += random.uniform(-0.1, 0.1);
  const Eigen::Vector3d axis(std::cos(target_yaw), std::sin(target_yaw), 0);
  const double lift = random.uniform(o.delivery_lift_min_m, o.delivery_lift_max_m);
  const double place_height = random.uniform(0.003, 0.007);
  const Eigen::Vector3d place = T_tray.translation() - axis * G::kHeadCentreX +
                                planar_jitter(random, o.path_jitter_m) +
                                Eigen::Vector3d(0, 0, G::kTrayThickness + place_height);
  const Eigen::Vector3d lifted = T_tool.translation() + Eigen::Vector3d(0, 0, lift);
  const Eigen::Vector3d above = place + Eigen::Vector3d(0, 0, lift - G::kTrayThickness);
  path.hold(0.3);
  path.to(translated(T_tool, lifted), 1.0);
  path.to(yaw_pose(above, target_yaw), 2.0);
  path.to(yaw_pose(place, target_yaw), 1.0);
  path.hold(0.6);
  script.T_base_object = path.sample(o.frames, T_tool);
  script.parameters = {
      {"lift_m", lift}, {"place_height_m", place_height}, {"target_yaw_rad", target_yaw}};
  return script;
}

MotionScript sweeping(const Twin& twin, const MotionScriptOptions& o, core::Random& random) {
  using G = SweepingGeometry;
  MotionScript script{"sweeping", "brush", {}, {}};
  const core::Pose T_brush = twin.object_pose("brush");
  const Eigen::Vector3d block = twin.object_pose("block").translation();
  const int zone_id = mj_name2id(twin.model(), mjOBJ_GEOM, "zone");
  const Eigen::Vector3d zone = geom_pose(twin.data(), zone_id).translation();
  KeyframePath path(T_brush, core::Pose::Identity(), o.timing_jitter, random);
  Eigen::Vector3d direction = zone - block;
  direction.z() = 0;
  const double distance = direction.norm();
  direction /= distance;
  const double push_yaw = std::atan2(direction.y(), direction.x());
  const Eigen::Vector3d lateral(-direction.y(), direction.x(), 0);
  const double lateral_offset = random.uniform(-0.3, 0.3) * o.path_jitter_m;
  const double overshoot = random.uniform(o.sweeping_overshoot_min_m, o.sweeping_overshoot_max_m);
  const double hover = random.uniform(0.04, 0.06);
  const double sweep_height = 0.003;
  const double front = G::kHeadCentreX + G::kHeadHalfDepth;
  auto brush_at = [&](double along, double height) {
    Eigen::Vector3d p = block - direction * (G::kBlockHalfSize + 0.03 + front) + direction * along +
                        lateral * lateral_offset;
    p.z() = height;
    return yaw_pose(p, push_yaw);
  };
  path.hold(0.2);
  path.to(translated(T_brush, T_brush.translation() + Eigen::Vector3d(0, 0, hover)), 0.7);
  path.to(brush_at(0.0, hover), 1.5);
  path.to(brush_at(0.0, sweep_height), 0.7);
  path.to(brush_at(distance + overshoot, sweep_height), 2.5);
  path.to(brush_at(distance + overshoot - 0.01, hover), 0.7);
  script.T_base_object = path.sample(o.frames, T_brush);
  script.parameters = {{"push_yaw_rad", push_yaw},
                       {"distance_m", distance},
                       {"overshoot_m", overshoot},
                       {"hover_m", hover}};
  return script;
}

}  // namespace

MotionScriptOptions MotionScriptOptions::from_config(const core::Config& config) {
  MotionScriptOptions o;
  const std::string s = "videogen.script.";
  o.frames = config.get<int>("videogen.frames");
  o.timing_jitter = config.get<double>(s + "timing_jitter");
  o.path_jitter_m = config.get<double>(s + "path_jitter_m");
  auto range = [&](const std::string& key, double& low, double& high, double scale = 1.0) {
    const auto values = config.get<std::vector<double>>(s + key);
    core::require_input(values.size() == 2 && values[0] <= values[1],
                        "config " + s + key + ": expected [min, max] with min <= max");
    low = values[0] * scale, high = values[1] * scale;
  };
  range("pouring_lift_m", o.pouring_lift_min_m, o.pouring_lift_max_m);
  range("pouring_tilt_deg", o.pouring_tilt_min_rad, o.pouring_tilt_max_rad, kRadiansPerDegree);
  range("lifting_margin_m", o.lifting_margin_min_m, o.lifting_margin_max_m);
  range("delivery_lift_m", o.delivery_lift_min_m, o.delivery_lift_max_m);
  range("sweeping_overshoot_m", o.sweeping_overshoot_min_m, o.sweeping_overshoot_max_m);
  core::require_input(o.frames >= 8, "config videogen.frames: must be at least 8");
  core::require_input(o.timing_jitter >= 0 && o.timing_jitter < 0.9,
                      "config videogen.script.timing_jitter: must be in [0, 0.9)");
  core::require_input(o.path_jitter_m >= 0 && o.path_jitter_m <= 0.03,
                      "config videogen.script.path_jitter_m: must be in [0, 0.03]");
  return o;
}

std::vector<core::Pose> MotionScript::dT_base() const {
  std::vector<core::Pose> out;
  out.reserve(T_base_object.size());
  const core::Pose T0_inverse = T_base_object.front().inverse();
  for (const auto& T : T_base_object) out.push_back(T * T0_inverse);
  return out;
}

MotionScript make_motion_script(const Twin& twin, const MotionScriptOptions& options,
                                std::uint64_t seed) {
  core::require_input(options.frames >= 8, "videogen frames: must be at least 8");
  core::Random random(core::Random::derive(seed, 0x5c41));
  const std::string task = twin.task().name();
  MotionScript script;
  if (task == "pouring")
    script = pouring(twin, options, random);
  else if (task == "lifting")
    script = lifting(twin, options, random);
  else if (task == "delivery")
    script = delivery(twin, options, random);
  else if (task == "sweeping")
    script = sweeping(twin, options, random);
  else
    throw core::InputError("videogen: no motion script for task '" + task + "'");
  script.parameters["seed"] = seed;
  script.parameters["frames"] = options.frames;
  return script;
}

}  // namespace gv2r::sim
