#pragma once
// A kinematic fake parallel gripper for tests: open() jumps to the full stroke, close() jumps
// to the width of the object between the fingers (set_object_width) or to 0 without one.
// Thread-safe.

#include <mutex>
#include <optional>

#include "hardware/gripper.hpp"

namespace gv2r::hw::fake {

class KinematicFakeGripper : public Gripper {
 public:
  explicit KinematicFakeGripper(double stroke_m = 0.08);

  void open() override;
  void close(double force_n) override;
  double width_m() override;
  bool holding_object() override;

  /// An object of this width between the fingers (nullopt: nothing to grasp).
  void set_object_width(std::optional<double> width_m);
  double last_force_n() const;
  int close_count() const;

 private:
  mutable std::mutex mutex_;
  double stroke_m_;
  double width_m_;
  bool holding_ = false;
  std::optional<double> object_width_m_;
  double last_force_n_ = 0.0;
  int close_count_ = 0;
};

}  // namespace gv2r::hw::fake
