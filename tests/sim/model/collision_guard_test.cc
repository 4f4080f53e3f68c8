#include "sim/model/collision_guard.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/model/mujoco_handles.hpp"
#include "sim/tasks/object_builder.hpp"

namespace gv2r::sim {
namespace {

// A 16-sided wall ring at yaw 0 standing on a box: MuJoCo 2.2.2's box-box collision returns
// contacts about 1 m deep for one of the walls and launches the ring. With the guard it rests.
double highest_point_of_a_resting_ring() {
  XmlNode root("mujoco");
  root.add("option").set("timestep", 0.002);
  XmlNode& world = root.add("worldbody");
  world.add("geom").set("type", "box").set("size", "0.65 0.6 0.02").set("pos", "0.35 0 -0.02");
  ObjectBuilder ring("ring", {0.42, 0.14, 0.0}, 0.0, "");
  ring.wall_ring("wall", 16, 0.075, 0.005, 0.0, 0.05);
  world.add(ring.body());
  ModelPtr model = load_model_from_xml(root.to_string());
  DataPtr data = make_data(model.get());
  double highest = 0.0;
  for (int i = 0; i < 300; ++i) {
    mj_step(model.get(), data.get());
    highest = std::max(highest, data->qpos[2]);
  }
  return highest;
}

TEST(CollisionGuard, KeepsExactlyAlignedBoxesFromExploding) {
  install_box_box_guard();
  install_box_box_guard();  // idempotent
  EXPECT_LT(highest_point_of_a_resting_ring(), 0.01);
}

}  // namespace
}  // namespace gv2r::sim
