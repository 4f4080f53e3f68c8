#pragma once
// Where the TCP sits on the arm: a fixed offset from a flange link, from the configuration
// (`robot.flange_link`, `robot.tcp_offset_m`, `robot.tcp_rpy_rad` in assets/config/default.yaml,
// the single place the offset is written). A URDF needs no `tcp` link of its own, so RealMan's
// rm_75.urdf (Link1..Link7) loads as it is.

#include <string>

#include "core/config/config.hpp"
#include "core/geometry/pose.hpp"

namespace gv2r::core {

struct ToolFrame {
  /// Link the TCP is attached to; empty = the child link of the chain's last revolute joint.
  std::string flange_link;
  /// T_flange_tcp.
  Pose T_flange_tcp = Pose::Identity();

  /// The `robot.*` keys of a resolved configuration.
  static ToolFrame from_config(const Config& config);
  /// The same from the compiled-in defaults.
  static const ToolFrame& defaults();
};

}  // namespace gv2r::core
