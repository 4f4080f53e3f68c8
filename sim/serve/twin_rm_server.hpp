#pragma once
// The RM controller emulator on the twin (`genvid2robot sim serve-rm`): the project's
// protocol-faithful RealMan emulator (hardware/realman/rm_emulator.hpp) serving the twin's
// arm and gripper on one loopback port, and the twin's RGB-D camera over the netcam protocol
// (hardware/netcam/) on a second loopback port, together with two emulator-only queries for
// tests and evaluation (never used by the pipeline):
//
//   -> {"command":"get_task_outcome","settle_s":0.5}      ("settle_s" optional, default 0:
//                                                          simulated seconds run first, arm
//                                                          holding, so that objects come to rest)
//   <- {"command":"get_task_outcome","success":true,"summary":"...","metrics":{...},
//       "time_s":12.3}
//   -> {"command":"get_twin_state"}
//   <- {"command":"get_twin_state","time_s":..,"arm_joints_rad":[7],"T_base_tcp":[16],
//       "gripper_width_m":..,"gripper_holding":false,"objects":{"cup":[16], ...}}
//
// Time: the twin's simulated time advances only while it executes a command, as fast as the
// CPU allows (not paced by the wall clock): a movej runs the twin's blocking quintic move to
// its end (Twin::move_arm_to) before the trajectory state is sent; each movej_canfd advances
// one twin stream period (Twin::stream_arm_target; serve-rm sets that period to the client's
// realman.stream_period_s so that one client period is one twin period); gripper commands run
// until the fingers stop (Twin::open_gripper / close_gripper); state queries and frames
// advance nothing. Between commands the twin is frozen.
//
// Threads: the emulator has a thread, the frame server one per client connection (the
// backend's camera and an evaluator's queries may be connected at once); every access to the
// twin goes through one mutex, so a frame is rendered between two commands, never during one.

#include <memory>
#include <mutex>

#include "hardware/netcam/netcam_server.hpp"
#include "hardware/realman/rm_emulator.hpp"
#include "sim/twin/twin.hpp"

namespace gv2r::sim {

inline constexpr const char* kGetTaskOutcome = "get_task_outcome";
inline constexpr const char* kGetTwinState = "get_twin_state";

struct TwinRmServerOptions {
  /// RealMan port; 0 picks a free one.
  int rm_port = 0;
  /// Frame server port; < 0: rm port + camera_port_offset (with rm_port 0: a free pair).
  int camera_port = -1;
  int camera_port_offset = 1;
  /// Emulator options (its port is set from rm_port; fk_base_tcp from the twin when empty).
  hw::realman::RmEmulatorOptions emulator;
};

class TwinRmServer {
 public:
  /// Starts both servers. Throws core::InputError for a non-loopback address,
  /// hw::realman::ConnectionError when a port cannot be bound.
  explicit TwinRmServer(std::shared_ptr<Twin> twin, TwinRmServerOptions options = {});
  ~TwinRmServer();
  TwinRmServer(const TwinRmServer&) = delete;
  TwinRmServer& operator=(const TwinRmServer&) = delete;

  int rm_port() const { return emulator_->port(); }
  int camera_port() const { return frames_->port(); }
  hw::realman::RmEmulator& emulator() { return *emulator_; }
  hw::netcam::NetcamServer& frames() { return *frames_; }

  /// Runs `f(Twin&)` under the twin's lock (for tests and evaluation).
  template <typename F>
  auto with_twin(F&& f) {
    std::lock_guard lock(*mutex_);
    return f(*twin_);
  }
  /// Stops both servers (also done by the destructor).
  void shutdown();

 private:
  struct Devices;
  std::shared_ptr<Twin> twin_;
  std::shared_ptr<std::mutex> mutex_;
  std::unique_ptr<Devices> devices_;
  std::unique_ptr<hw::realman::RmEmulator> emulator_;
  std::unique_ptr<hw::netcam::NetcamServer> frames_;
};

/// The get_task_outcome reply after running `settle_s` simulated seconds (>= 0).
hw::netcam::OrderedJson task_outcome_reply(Twin& twin, double settle_s);
/// The get_twin_state reply (ground truth).
hw::netcam::OrderedJson twin_state_reply(Twin& twin);

}  // namespace gv2r::sim
