// One source of truth for every parameter: reading the default configuration
// (assets/config/default.yaml) gives exactly the defaults the parameter structs are declared
// with, so a struct built in code behaves as a run on the defaults.

#include <gtest/gtest.h>

#include "core/anchors/anchor_sampler.hpp"
#include "core/config/config.hpp"
#include "core/grasp/antipodal_sampler.hpp"
#include "core/grasp/grasp_scene.hpp"
#include "core/grasp/grasp_selection.hpp"
#include "core/kinematics/ik_solver.hpp"
#include "core/tracking/tracking_params.hpp"
#include "core/trajectory/depth_compensation.hpp"
#include "core/trajectory/trajectory_planner.hpp"
#include "core/verify/verify_params.hpp"

namespace gv2r::core {
namespace {

TEST(DefaultsAgree, TheCoreParameterStructsAreTheDefaultConfiguration) {
  const Config defaults;
  EXPECT_TRUE(AnchorParams::from_config(defaults) == AnchorParams{}) << "anchors";
  EXPECT_TRUE(TrackingParams::from_config(defaults) == TrackingParams{}) << "tracking";
  EXPECT_TRUE(DepthCompensationParams::from_config(defaults) == DepthCompensationParams{})
      << "depth_compensation";
  EXPECT_TRUE(IkOptions::from_config(defaults) == IkOptions{}) << "ik";
  EXPECT_TRUE(TrajectoryOptions::from_config(defaults) == TrajectoryOptions{}) << "trajectory";
  EXPECT_TRUE(AntipodalOptions::from_config(defaults) == AntipodalOptions{}) << "grasp (sampler)";
  EXPECT_TRUE(GraspSceneOptions::from_config(defaults) == GraspSceneOptions{}) << "grasp (scene)";
  // The IK seed has no default in the struct: it is the configuration's ik.home_joints_rad.
  const GraspSelectionOptions selection = GraspSelectionOptions::from_config(defaults);
  GraspSelectionOptions selection_defaults;
  selection_defaults.home_joints = selection.home_joints;
  EXPECT_EQ(selection.home_joints.size(), 7);
  EXPECT_TRUE(selection == selection_defaults) << "grasp (selection)";
  EXPECT_TRUE(VerifyParams::from_config(defaults) == VerifyParams{}) << "verify";
}

}  // namespace
}  // namespace gv2r::core
