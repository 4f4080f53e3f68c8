#include "sim/twin/twin.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/common/error.hpp"
#include "sim/model/collision_guard.hpp"
#include "sim/model/mujoco_state.hpp"
#include "sim/model/scene_mjcf.hpp"
#include "sim/render/procedural_texture.hpp"
#include "sim/sensor/camera_model.hpp"
#include "sim/sensor/depth_noise.hpp"

namespace gv2r::sim {
namespace {

Eigen::VectorXd to_vector(const std::vector<double>& values) {
  return Eigen::Map<const Eigen::VectorXd>(values.data(), static_cast<Eigen::Index>(values.size()));
}

std::string format_rad(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.4f", value);
  return buffer;
}

// Keeps qacc_warmstart untouched by extra forward passes, so that evaluating or rendering
// never changes the simulated trajectory.
class WarmstartGuard {
 public:
  WarmstartGuard(const mjModel* model, mjData* data)
      : data_(data), saved_(data->qacc_warmstart, data->qacc_warmstart + model->nv) {}
  ~WarmstartGuard() { std::copy(saved_.begin(), saved_.end(), data_->qacc_warmstart); }

 private:
  mjData* data_;
  std::vector<mjtNum> saved_;
};

}  // namespace

Twin::Twin(const TwinOptions& options)
    : options_(options),
      robot_(read_robot_description(options.urdf)),
      task_(make_task(options.task, options.task_params)),
      sensor_random_(core::Random::derive(options.task_params.seed, 1000 + options.sensor_seed)) {
  SceneMjcfOptions scene;
  scene.physics = options.physics;
  scene.camera = options.camera;
  scene.witness = options.witness;
  scene.image_width = options.image_width;
  scene.image_height = options.image_height;
  scene.robot.kp_nm_per_rad = options.arm.kp_nm_per_rad;
  scene.robot.damping_nm_s_per_rad = options.arm.damping_nm_s_per_rad;
  scene.robot.armature_kg_m2 = options.arm.armature_kg_m2;
  scene.robot.finger_damping_n_s_per_m = options.gripper.damping_n_s_per_m;
  scene.robot.finger_armature_kg = options.gripper.armature_kg;
  scene.urdf = options.urdf;
  scene.seed = options.task_params.seed;
  scene.texture_size_px = options.task_params.texture_size_px;
  install_box_box_guard();
  const SceneMjcf mjcf = build_scene_mjcf(scene, task_->scene());
  model_ = load_model_from_xml(mjcf.xml);
  install_procedural_textures(model_.get(), mjcf.textures);
  data_ = make_data(model_.get());
  task_->bind(model_.get());

  const mjModel* m = model_.get();
  for (const auto& joint : robot_.arm_joints) {
    const int id = require_id(m, mjOBJ_JOINT, joint.name);
    arm_qpos_.push_back(m->jnt_qposadr[id]);
    arm_dof_.push_back(m->jnt_dofadr[id]);
    arm_actuator_.push_back(require_id(m, mjOBJ_ACTUATOR, joint.name));
  }
  for (const auto& finger : {robot_.gripper.finger_joint, robot_.gripper.mimic_finger_joint}) {
    const int id = require_id(m, mjOBJ_JOINT, finger);
    finger_qpos_.push_back(m->jnt_qposadr[id]);
    finger_dof_.push_back(m->jnt_dofadr[id]);
    finger_actuator_.push_back(require_id(m, mjOBJ_ACTUATOR, finger));
  }
  tcp_site_ = require_id(m, mjOBJ_SITE, "tcp");
  camera_ = require_id(m, mjOBJ_CAMERA, kCameraName);

  // Start: arm at home, fingers open, objects where the task put them; then let them settle.
  const double open = robot_.gripper.max_opening_m;
  for (const int adr : finger_qpos_) data_->qpos[adr] = open / 2.0;
  gripper_target_width_ = gripper_goal_width_ = open;
  gripper_force_ = options.gripper.default_force_n;
  reset_arm(to_vector(options.arm.home_rad));
  advance(options.initial_settle_s);
  data_->time = 0.0;
  mj_forward(m, data_.get());
  task_->reset();
  T_base_camera_reported_ = reported_T_base_camera(
      T_base_camera_true(), options.calibration,
      core::Random::derive(options.task_params.seed, 2000 + options.sensor_seed));
}

Twin::~Twin() = default;

double Twin::time_s() const { return data_->time; }
double Twin::timestep_s() const { return model_->opt.timestep; }

void Twin::apply_controls() {
  mjData* d = data_.get();
  for (size_t i = 0; i < arm_actuator_.size(); ++i) {
    // The drive torque is tau = kp (q_ref - q) + c (qd_ref - qd) + g(q), clamped to the
    // joint's effort limit. MuJoCo produces it in three parts: the position actuator
    // (kp (ctrl - q), clamped by its forcerange), the joint damping -c qd (integrated
    // implicitly, which keeps stiff gains stable) and qfrc_applied, which carries the rest.
    const int dof = arm_dof_[i];
    const double kp = options_.arm.kp_nm_per_rad[i];
    const double c = options_.arm.damping_nm_s_per_rad[i];
    const double effort = robot_.arm_joints[i].effort_nm;
    const double q = d->qpos[arm_qpos_[i]], qd = d->qvel[dof];
    const double gravity = options_.arm.gravity_compensation ? d->qfrc_bias[dof] : 0.0;
    d->ctrl[arm_actuator_[i]] = arm_reference_(i);
    const double position_part = std::clamp(kp * (arm_reference_(i) - q), -effort, effort);
    const double tau =
        std::clamp(kp * (arm_reference_(i) - q) + c * (arm_reference_velocity_(i) - qd) + gravity,
                   -effort, effort);
    // Unsaturated this is c * qd_ref + g: the damping acts on the velocity error only.
    d->qfrc_applied[dof] = tau - position_part + c * qd;
  }
  // Gripper: the width target moves at the fingers' speed limit; force clamped per finger.
  const double max_change = 2.0 * robot_.gripper.max_speed_m_s * model_->opt.timestep;
  gripper_target_width_ +=
      std::clamp(gripper_goal_width_ - gripper_target_width_, -max_change, max_change);
  for (size_t j = 0; j < finger_actuator_.size(); ++j) {
    const double error = gripper_target_width_ / 2.0 - d->qpos[finger_qpos_[j]];
    d->ctrl[finger_actuator_[j]] =
        std::clamp(options_.gripper.kp_n_per_m * error, -gripper_force_, gripper_force_);
  }
}

void Twin::step() {
  mj_step1(model_.get(), data_.get());
  apply_controls();
  mj_step2(model_.get(), data_.get());
  task_->observe(model_.get(), data_.get());
}

void Twin::advance(double duration_s) {
  const long steps = std::lround(duration_s / model_->opt.timestep);
  for (long i = 0; i < steps; ++i) step();
}

Eigen::VectorXd Twin::arm_position() const {
  Eigen::VectorXd q(arm_qpos_.size());
  for (size_t i = 0; i < arm_qpos_.size(); ++i) q(i) = data_->qpos[arm_qpos_[i]];
  return q;
}

Eigen::VectorXd Twin::arm_velocity() const {
  Eigen::VectorXd qd(arm_dof_.size());
  for (size_t i = 0; i < arm_dof_.size(); ++i) qd(i) = data_->qvel[arm_dof_[i]];
  return qd;
}

void Twin::check_arm_target(const Eigen::VectorXd& q_rad, const std::string& what) const {
  if (q_rad.size() != static_cast<Eigen::Index>(robot_.arm_joints.size()))
    throw std::runtime_error(what + ": expected " + std::to_string(robot_.arm_joints.size()) +
                             " joint values, got " + std::to_string(q_rad.size()));
  for (size_t i = 0; i < robot_.arm_joints.size(); ++i) {
    const auto& joint = robot_.arm_joints[i];
    const double q = q_rad(static_cast<Eigen::Index>(i));
    if (!std::isfinite(q) || q < joint.lower_rad || q > joint.upper_rad)
      throw std::runtime_error(what + ": " + joint.name + " = " + format_rad(q) +
                               " rad is outside [" + format_rad(joint.lower_rad) + ", " +
                               format_rad(joint.upper_rad) + "]");
  }
}

void Twin::set_arm_reference(const Eigen::VectorXd& q_rad, const Eigen::VectorXd& qd_rad_s) {
  check_arm_target(q_rad, "arm reference");
  arm_reference_ = q_rad;
  arm_reference_velocity_ = qd_rad_s;
}

void Twin::stream_arm_target(const Eigen::VectorXd& q_rad) {
  check_arm_target(q_rad, "streamed joint target");
  const double jump = (q_rad - last_stream_target_).cwiseAbs().maxCoeff();
  if (jump > options_.arm.max_stream_step_rad)
    throw std::runtime_error("streamed joint target jumps " + format_rad(jump) +
                             " rad in one period (limit " +
                             format_rad(options_.arm.max_stream_step_rad) + ")");
  const double period = options_.arm.stream_period_s;
  const int steps = std::max(1, static_cast<int>(std::lround(period / model_->opt.timestep)));
  const Eigen::VectorXd start = last_stream_target_;
  const Eigen::VectorXd velocity = (q_rad - start) / period;
  for (int k = 1; k <= steps; ++k) {
    arm_reference_ = start + (q_rad - start) * (static_cast<double>(k) / steps);
    arm_reference_velocity_ = velocity;
    step();
  }
  arm_reference_velocity_.setZero();
  last_stream_target_ = q_rad;
}

void Twin::move_arm_to(const Eigen::VectorXd& q_rad, double speed_fraction) {
  check_arm_target(q_rad, "joint move target");
  if (!(speed_fraction > 0.0 && speed_fraction <= 1.0))
    throw std::runtime_error("joint move: speed fraction must be in (0, 1]");
  const Eigen::VectorXd start = arm_position();
  const Eigen::VectorXd delta = q_rad - start;
  // Quintic time scaling: peak speed 1.875 * |delta| / T per joint.
  double duration = options_.arm.stream_period_s;
  for (size_t i = 0; i < robot_.arm_joints.size(); ++i)
    duration = std::max(duration, 1.875 * std::fabs(delta(static_cast<Eigen::Index>(i))) /
                                      (speed_fraction * robot_.arm_joints[i].velocity_rad_s));
  const double dt = model_->opt.timestep;
  const long steps = std::lround(std::ceil(duration / dt));
  for (long k = 1; k <= steps; ++k) {
    const double tau = std::min(1.0, k * dt / duration);
    const double s = tau * tau * tau * (10.0 - 15.0 * tau + 6.0 * tau * tau);
    const double ds = 30.0 * tau * tau * (1.0 - tau) * (1.0 - tau) / duration;
    arm_reference_ = start + delta * s;
    arm_reference_velocity_ = delta * ds;
    step();
  }
  arm_reference_ = q_rad;
  arm_reference_velocity_.setZero();
  last_stream_target_ = q_rad;
  const double tolerance = options_.arm.move_tolerance_rad;
  const long settle_steps = std::lround(options_.arm.move_settle_s / dt);
  for (long k = 0; k < settle_steps; ++k) {
    if ((arm_position() - q_rad).cwiseAbs().maxCoeff() < 0.25 * tolerance &&
        arm_velocity().cwiseAbs().maxCoeff() < 0.01)
      break;
    step();
  }
  const double error = (arm_position() - q_rad).cwiseAbs().maxCoeff();
  if (error > tolerance) {
    stop_arm();
    throw std::runtime_error("joint move ended " + format_rad(error) +
                             " rad from its target (blocked?)");
  }
}

void Twin::stop_arm() {
  arm_reference_ = arm_position();
  arm_reference_velocity_ = Eigen::VectorXd::Zero(arm_reference_.size());
  last_stream_target_ = arm_reference_;
}

void Twin::reset_arm(const Eigen::VectorXd& q_rad) {
  check_arm_target(q_rad, "arm reset");
  for (size_t i = 0; i < arm_qpos_.size(); ++i) {
    data_->qpos[arm_qpos_[i]] = q_rad(static_cast<Eigen::Index>(i));
    data_->qvel[arm_dof_[i]] = 0.0;
  }
  arm_reference_ = q_rad;
  arm_reference_velocity_ = Eigen::VectorXd::Zero(q_rad.size());
  last_stream_target_ = q_rad;
  WarmstartGuard guard(model_.get(), data_.get());
  mj_forward(model_.get(), data_.get());
}

core::Pose Twin::T_base_tcp() const {
  // Positions in mjData lag qpos by one step after mj_step; recompute on a scratch copy of
  // the kinematics only when needed would cost more than it saves, so use mj_kinematics on
  // the live data (it does not change the dynamics).
  mj_kinematics(model_.get(), data_.get());
  return site_pose(data_.get(), tcp_site_);
}

void Twin::command_gripper(double width_m, double force_n) {
  if (!std::isfinite(width_m) || !std::isfinite(force_n) || force_n <= 0.0)
    throw std::runtime_error("gripper command: width and a positive force are required");
  gripper_goal_width_ = std::clamp(width_m, 0.0, robot_.gripper.max_opening_m);
  gripper_force_ = std::min(force_n, robot_.gripper.max_force_n);
}

namespace {

double finger_speed(const mjData* data, const std::vector<int>& dofs) {
  double speed = 0.0;
  for (const int dof : dofs) speed = std::max(speed, std::fabs(data->qvel[dof]));
  return speed;
}

}  // namespace

void Twin::open_gripper() {
  command_gripper(robot_.gripper.max_opening_m, options_.gripper.default_force_n);
  const long steps = std::lround(options_.gripper.timeout_s / model_->opt.timestep);
  int still = 0;
  for (long k = 0; k < steps && still < 20; ++k) {
    step();
    const bool at_target = gripper_target_width_ == gripper_goal_width_;
    still = at_target && finger_speed(data_.get(), finger_dof_) < 1e-3 ? still + 1 : 0;
  }
}

void Twin::close_gripper(double force_n) {
  command_gripper(0.0, force_n);
  const long steps = std::lround(options_.gripper.timeout_s / model_->opt.timestep);
  int still = 0;
  for (long k = 0; k < steps && still < 25; ++k) {
    step();
    const bool moving = finger_speed(data_.get(), finger_dof_) >= 1e-3;
    // Still for 25 steps in a row (50 ms): stopped on an object or fully closed.
    still = !moving && (gripper_target_width_ == 0.0 ||
                        gripper_width_m() > gripper_target_width_ + 0.002)
                ? still + 1
                : 0;
  }
}

double Twin::gripper_width_m() const {
  double width = 0.0;
  for (const int adr : finger_qpos_) width += data_->qpos[adr];
  return width;
}

bool Twin::gripper_holding() const {
  return gripper_goal_width_ <= options_.gripper.closed_width_m &&
         gripper_width_m() > options_.gripper.closed_width_m &&
         finger_speed(data_.get(), finger_dof_) < 0.01;
}

std::vector<std::string> Twin::object_names() const {
  std::vector<std::string> names;
  for (const auto& object : task_->scene().objects) names.push_back(object.name);
  return names;
}

int Twin::object_body(const std::string& object) const {
  for (const auto& o : task_->scene().objects)
    if (o.name == object) return require_id(model_.get(), mjOBJ_BODY, object);
  std::string known;
  for (const auto& o : task_->scene().objects) known += (known.empty() ? "" : ", ") + o.name;
  throw core::InputError("object '" + object + "': not in the " + task_->name() +
                         " scene (objects: " + known + ")");
}

core::Pose Twin::object_pose(const std::string& object) const {
  const int body = object_body(object);
  mj_kinematics(model_.get(), data_.get());
  return body_pose(data_.get(), body);
}

void Twin::set_object_pose(const std::string& object, const core::Pose& T_base_object) {
  const int body = object_body(object);
  const int joint = model_->body_jntadr[body];
  mjtNum* qpos = data_->qpos + model_->jnt_qposadr[joint];
  mjtNum* qvel = data_->qvel + model_->jnt_dofadr[joint];
  const Eigen::Quaterniond q(T_base_object.linear());
  const Eigen::Vector3d t = T_base_object.translation();
  qpos[0] = t.x(), qpos[1] = t.y(), qpos[2] = t.z();
  qpos[3] = q.w(), qpos[4] = q.x(), qpos[5] = q.y(), qpos[6] = q.z();
  std::fill(qvel, qvel + 6, 0.0);
  WarmstartGuard guard(model_.get(), data_.get());
  mj_forward(model_.get(), data_.get());
}

void Twin::set_object_mass(const std::string& object, double mass_kg) {
  const int body = object_body(object);
  core::require_input(std::isfinite(mass_kg) && mass_kg > 0.0,
                      "object '" + object + "': mass must be positive");
  mjModel* m = model_.get();
  const double scale = mass_kg / m->body_mass[body];
  const double added = mass_kg - m->body_mass[body];
  m->body_mass[body] = mass_kg;
  for (int k = 0; k < 3; ++k) m->body_inertia[3 * body + k] *= scale;
  // Objects are children of the world: their subtree and the world's change.
  m->body_subtreemass[body] += added;
  m->body_subtreemass[0] += added;
}

core::Intrinsics Twin::intrinsics() const {
  return mujoco_camera_intrinsics(model_->cam_fovy[camera_], options_.image_width,
                                  options_.image_height);
}

core::Pose Twin::T_base_camera_true() const {
  mj_kinematics(model_.get(), data_.get());
  mj_camlight(model_.get(), data_.get());
  return camera_pose_from_mujoco(data_.get(), camera_);
}

core::Pose Twin::T_base_camera_reported() const { return T_base_camera_reported_; }

RenderedFrame Twin::render(const RenderOptions& options) {
  if (!renderer_)
    renderer_ = std::make_unique<Renderer>(model_.get(), kCameraName, options_.image_width,
                                           options_.image_height);
  mj_kinematics(model_.get(), data_.get());
  mj_camlight(model_.get(), data_.get());
  return renderer_->render(data_.get(), options);
}

cv::Mat Twin::render_witness() {
  if (!witness_renderer_) {
    witness_renderer_ = std::make_unique<Renderer>(model_.get(), kWitnessCameraName,
                                                   options_.image_width, options_.image_height);
    witness_data_ = make_data(model_.get());
  }
  // On a copy of the state: looking must not change the simulation in any bit.
  mj_copyData(witness_data_.get(), model_.get(), data_.get());
  mj_kinematics(model_.get(), witness_data_.get());
  mj_camlight(model_.get(), witness_data_.get());
  RenderOptions options;
  options.depth = false;
  options.segmentation = false;
  return witness_renderer_->render(witness_data_.get(), options).rgb;
}

hw::RgbdFrame Twin::capture() {
  RenderOptions options;
  options.segmentation = false;
  RenderedFrame frame = render(options);
  hw::RgbdFrame out;
  out.stamp_s = time_s();
  out.rgb = frame.rgb;
  out.depth_m = apply_depth_noise(frame.depth_m, options_.depth_noise, sensor_random_);
  return out;
}

std::vector<core::PartMask> Twin::part_masks(const RenderedFrame& frame,
                                             const std::string& object) const {
  object_body(object);  // validates the name
  const SceneObject* scene_object = nullptr;
  for (const auto& o : task_->scene().objects)
    if (o.name == object) scene_object = &o;
  std::vector<int> part_of_geom(model_->ngeom, -1);
  for (size_t p = 0; p < scene_object->parts.size(); ++p)
    for (const auto& geom : scene_object->parts[p].geoms)
      part_of_geom[require_id(model_.get(), mjOBJ_GEOM, geom)] = static_cast<int>(p);
  std::vector<core::PartMask> masks;
  for (const auto& part : scene_object->parts)
    masks.push_back({part.part, cv::Mat::zeros(frame.geom_ids.size(), CV_8U)});
  for (int r = 0; r < frame.geom_ids.rows; ++r) {
    const int* ids = frame.geom_ids.ptr<int>(r);
    for (int c = 0; c < frame.geom_ids.cols; ++c) {
      const int part = ids[c] >= 0 ? part_of_geom[ids[c]] : -1;
      if (part >= 0) masks[part].mask.at<unsigned char>(r, c) = 255;
    }
  }
  return masks;
}

core::SceneBundle Twin::observation() {
  const RenderedFrame frame = render();
  core::SceneBundle bundle;
  bundle.rgb = frame.rgb;
  bundle.depth_m = apply_depth_noise(frame.depth_m, options_.depth_noise, sensor_random_);
  bundle.intrinsics = intrinsics();
  bundle.depth_scale = 0.001;
  bundle.T_base_camera = T_base_camera_reported_;
  bundle.task = task_->name();
  bundle.instruction = task_->scene().instruction;
  for (auto& part : part_masks(frame, task_->scene().manipulated_object)) {
    // The bundle reader rejects masks too small to sample anchors from or without valid
    // depth: such a part is (nearly) not visible in this observation and is left out.
    const cv::Mat valid = part.mask & (bundle.depth_m > 0.0f);
    if (cv::countNonZero(part.mask) >= core::kMinPartMaskPixels && cv::countNonZero(valid) > 0)
      bundle.parts.push_back(std::move(part));
  }
  return bundle;
}

TaskOutcome Twin::task_outcome() {
  WarmstartGuard guard(model_.get(), data_.get());
  mj_forward(model_.get(), data_.get());
  return task_->outcome(model_.get(), data_.get());
}

void Twin::reset_task_monitor() { task_->reset(); }

TwinState Twin::save_state() const {
  const mjModel* m = model_.get();
  const mjData* d = data_.get();
  TwinState state;
  state.time = d->time;
  state.qpos.assign(d->qpos, d->qpos + m->nq);
  state.qvel.assign(d->qvel, d->qvel + m->nv);
  state.act.assign(d->act, d->act + m->na);
  state.warmstart.assign(d->qacc_warmstart, d->qacc_warmstart + m->nv);
  state.arm_reference = arm_reference_;
  state.arm_reference_velocity = arm_reference_velocity_;
  state.last_stream_target = last_stream_target_;
  state.gripper_target_width = gripper_target_width_;
  state.gripper_goal_width = gripper_goal_width_;
  state.gripper_force = gripper_force_;
  return state;
}

void Twin::restore_state(const TwinState& state) {
  mjModel* m = model_.get();
  mjData* d = data_.get();
  if (state.qpos.size() != static_cast<size_t>(m->nq) ||
      state.qvel.size() != static_cast<size_t>(m->nv))
    throw std::runtime_error("twin state belongs to another model");
  d->time = state.time;
  std::copy(state.qpos.begin(), state.qpos.end(), d->qpos);
  std::copy(state.qvel.begin(), state.qvel.end(), d->qvel);
  std::copy(state.act.begin(), state.act.end(), d->act);
  arm_reference_ = state.arm_reference;
  arm_reference_velocity_ = state.arm_reference_velocity;
  last_stream_target_ = state.last_stream_target;
  gripper_target_width_ = state.gripper_target_width;
  gripper_goal_width_ = state.gripper_goal_width;
  gripper_force_ = state.gripper_force;
  mj_forward(m, d);
  std::copy(state.warmstart.begin(), state.warmstart.end(), d->qacc_warmstart);
}

}  // namespace gv2r::sim
