#pragma once
// hw::Gripper for the parallel gripper driven through the RealMan arm controller (the
// Inspire EG2-4C2 protocol of the controller). Opening and force are unitless 1..1000 on the
// wire; this client maps them linearly to metres and newtons with the configured stroke and
// force full scale. All moves are blocking: the {"command":"set_gripper","state":true} ack,
// then a trajectory state with "device":1.

#include <memory>

#include "hardware/gripper.hpp"
#include "hardware/realman/rm_session.hpp"

namespace gv2r::hw::realman {

struct RealManGripperOptions {
  double stroke_m = 0.08;            ///< opening at position/actpos 1000
  double force_full_scale_n = 19.6;  ///< force 1000 (about 2 kg)
  int speed = 500;                   ///< 1..1000
  bool continuous_pick = true;       ///< close with set_gripper_pick_on (keeps the force)
  double motion_timeout_s = 5.0;     ///< longest wait for the gripper's trajectory state
};

class RealManGripper : public Gripper {
 public:
  /// Throws RealmanError when the options are out of range.
  RealManGripper(std::shared_ptr<RmSession> session, RealManGripperOptions options = {});

  /// set_gripper_release (blocking).
  void open() override;
  /// set_gripper_pick_on / set_gripper_pick with force_units(force_n) (blocking).
  void close(double force_n) override;
  /// get_gripper_state: actpos mapped to metres (also in a dry run: the measured opening).
  double width_m() override;
  /// get_gripper_state: mode 6, "stopped during closing due to force control". In a dry run:
  /// true after a close (the rehearsal assumes the grasp holds, so the whole plan is checked).
  bool holding_object() override;
  /// set_gripper_position with position_units(width_m) (blocking).
  void set_opening(double width_m);
  GripperState state();

  /// Newtons -> force 50..1000 (clamped).
  int force_units(double force_n) const;
  /// Metres -> position 1..1000 (clamped).
  int position_units(double width_m) const;

 private:
  void move(const OrderedJson& command);
  std::shared_ptr<RmSession> session_;
  RealManGripperOptions options_;
  bool dry_run_closed_ = false;  ///< dry run: the last command was a close
};

}  // namespace gv2r::hw::realman
