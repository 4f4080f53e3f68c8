#include "sim/serve/twin_rm_server.hpp"

#include <cmath>

#include "core/common/error.hpp"
#include "sim/backend/sim_backend.hpp"

namespace gv2r::sim {
namespace {

using hw::netcam::OrderedJson;

// The twin's devices, each call under the shared lock (the emulator and the frame server
// run in different threads).
class LockedArm : public hw::Arm {
 public:
  LockedArm(std::shared_ptr<Twin> twin, std::shared_ptr<std::mutex> mutex)
      : arm_(std::move(twin)), mutex_(std::move(mutex)) {}
  int dof() const override { return arm_.dof(); }
  hw::JointState joint_state() override {
    std::lock_guard lock(*mutex_);
    return arm_.joint_state();
  }
  void move_to_joints(const Eigen::VectorXd& target_rad, double speed_fraction) override {
    std::lock_guard lock(*mutex_);
    arm_.move_to_joints(target_rad, speed_fraction);
  }
  double stream_period_s() const override { return arm_.stream_period_s(); }
  void stream_joint_target(const Eigen::VectorXd& target_rad) override {
    std::lock_guard lock(*mutex_);
    arm_.stream_joint_target(target_rad);
  }
  void stop() noexcept override {
    std::lock_guard lock(*mutex_);
    arm_.stop();
  }

 private:
  SimArm arm_;
  std::shared_ptr<std::mutex> mutex_;
};

class LockedGripper : public hw::Gripper {
 public:
  LockedGripper(std::shared_ptr<Twin> twin, std::shared_ptr<std::mutex> mutex)
      : gripper_(std::move(twin)), mutex_(std::move(mutex)) {}
  void open() override {
    std::lock_guard lock(*mutex_);
    gripper_.open();
  }
  void close(double force_n) override {
    std::lock_guard lock(*mutex_);
    gripper_.close(force_n);
  }
  double width_m() override {
    std::lock_guard lock(*mutex_);
    return gripper_.width_m();
  }
  bool holding_object() override {
    std::lock_guard lock(*mutex_);
    return gripper_.holding_object();
  }

 private:
  SimGripper gripper_;
  std::shared_ptr<std::mutex> mutex_;
};

class LockedCamera : public hw::RgbdCamera {
 public:
  LockedCamera(std::shared_ptr<Twin> twin, std::shared_ptr<std::mutex> mutex)
      : camera_(std::move(twin)), mutex_(std::move(mutex)) {}
  hw::RgbdFrame capture() override {
    std::lock_guard lock(*mutex_);
    return camera_.capture();
  }
  core::Intrinsics intrinsics() const override {
    std::lock_guard lock(*mutex_);
    return camera_.intrinsics();
  }
  core::Pose T_base_camera() const override {
    std::lock_guard lock(*mutex_);
    return camera_.T_base_camera();
  }

 private:
  SimCamera camera_;
  std::shared_ptr<std::mutex> mutex_;
};

}  // namespace

struct TwinRmServer::Devices {
  LockedArm arm;
  LockedGripper gripper;
  LockedCamera camera;
};

OrderedJson task_outcome_reply(Twin& twin, double settle_s) {
  core::require_input(std::isfinite(settle_s) && settle_s >= 0.0 && settle_s <= 60.0,
                      "get_task_outcome: settle_s must be in [0, 60] seconds");
  if (settle_s > 0.0) twin.advance(settle_s);
  const TaskOutcome outcome = twin.task_outcome();
  OrderedJson reply;
  reply["command"] = kGetTaskOutcome;
  reply["success"] = outcome.success;
  reply["summary"] = outcome.summary;
  reply["metrics"] = outcome.metrics;
  reply["time_s"] = twin.time_s();
  return reply;
}

OrderedJson twin_state_reply(Twin& twin) {
  OrderedJson reply;
  reply["command"] = kGetTwinState;
  reply["time_s"] = twin.time_s();
  const Eigen::VectorXd q = twin.arm_position();
  reply["arm_joints_rad"] = std::vector<double>(q.data(), q.data() + q.size());
  reply["T_base_tcp"] = core::pose_to_row_major(twin.T_base_tcp());
  reply["gripper_width_m"] = twin.gripper_width_m();
  reply["gripper_holding"] = twin.gripper_holding();
  OrderedJson objects = OrderedJson::object();
  for (const auto& name : twin.object_names())
    objects[name] = core::pose_to_row_major(twin.object_pose(name));
  reply["objects"] = objects;
  return reply;
}

TwinRmServer::TwinRmServer(std::shared_ptr<Twin> twin, TwinRmServerOptions options)
    : twin_(std::move(twin)), mutex_(std::make_shared<std::mutex>()) {
  core::require_input(twin_ != nullptr, "serve-rm: no twin");
  devices_.reset(new Devices{LockedArm(twin_, mutex_), LockedGripper(twin_, mutex_),
                             LockedCamera(twin_, mutex_)});
  hw::realman::RmEmulatorOptions emulator_options = options.emulator;
  if (!emulator_options.fk_base_tcp) {
    // get_current_arm_state reports the twin's TCP (the emulator asks right after reading
    // the joints, so it is the pose of those joints).
    emulator_options.fk_base_tcp = [twin = twin_, mutex = mutex_](const Eigen::VectorXd&) {
      std::lock_guard lock(*mutex);
      return twin->T_base_tcp();
    };
  }
  hw::netcam::NetcamServerOptions frame_options;
  frame_options.bind_address = emulator_options.bind_address;
  frame_options.queries[kGetTaskOutcome] = [this](const hw::netcam::Json& request) {
    const double settle_s = request.value("settle_s", 0.0);
    std::lock_guard lock(*mutex_);
    return task_outcome_reply(*twin_, settle_s);
  };
  frame_options.queries[kGetTwinState] = [this](const hw::netcam::Json&) {
    std::lock_guard lock(*mutex_);
    return twin_state_reply(*twin_);
  };

  // With a free RM port and a camera port relative to it, retry until both are free.
  const bool relative = options.camera_port < 0;
  const int attempts = relative && options.rm_port == 0 ? 20 : 1;
  for (int attempt = 1;; ++attempt) {
    emulator_options.port = options.rm_port;
    emulator_ = std::make_unique<hw::realman::RmEmulator>(devices_->arm, devices_->gripper,
                                                          emulator_options);
    frame_options.port =
        relative ? emulator_->port() + options.camera_port_offset : options.camera_port;
    try {
      frames_ = std::make_unique<hw::netcam::NetcamServer>(devices_->camera, frame_options);
      return;
    } catch (const hw::realman::ConnectionError&) {
      emulator_.reset();
      if (attempt >= attempts) throw;
    }
  }
}

TwinRmServer::~TwinRmServer() { shutdown(); }

void TwinRmServer::shutdown() {
  if (frames_) frames_->shutdown();
  if (emulator_) emulator_->shutdown();
}

}  // namespace gv2r::sim
