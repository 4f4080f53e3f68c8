// The motion scripts of the video stand-in reach each task's goal in the pose sense (no
// physics): the script's object poses satisfy the geometric part of the task's success
// check, start at the object's pose in the twin, are smooth and deterministic per seed.

#include "sim/videogen/motion_script.hpp"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>

#include "core/common/error.hpp"
#include "sim/model/mujoco_state.hpp"
#include "sim/tasks/delivery_task.hpp"
#include "sim/tasks/lifting_task.hpp"
#include "sim/tasks/pouring_task.hpp"
#include "sim/tasks/sweeping_task.hpp"
#include "sim/twin/twin.hpp"
#include "tests/sim/twin_fixture.hpp"

namespace gv2r::sim {
namespace {

constexpr int kFrames = 48;

core::Config test_config() {
  core::Config config;
  config.set("sim.image_width=160");
  config.set("sim.image_height=120");
  config.set("videogen.frames=" + std::to_string(kFrames));
  return config;
}

double yaw_of(const core::Pose& T) { return std::atan2(T.linear()(1, 0), T.linear()(0, 0)); }

/// Angle between two undirected horizontal lines given by their yaws, in [0, pi/2].
double line_angle(double a, double b) {
  const double d = std::fabs(std::remainder(a - b, M_PI));
  return std::min(d, M_PI - d);
}

TEST(MotionScript, StartsAtTheObjectIsSmoothAndDeterministic) {
  const core::Config config = test_config();
  for (const std::string task : {"pouring", "lifting", "delivery", "sweeping"}) {
    Twin twin(TwinOptions::from_config(config, task, LayoutLevel::kMild, 3));
    const MotionScriptOptions options = MotionScriptOptions::from_config(config);
    const MotionScript a = make_motion_script(twin, options, 5);
    const MotionScript b = make_motion_script(twin, options, 5);
    const MotionScript c = make_motion_script(twin, options, 6);
    ASSERT_EQ(a.T_base_object.size(), static_cast<size_t>(kFrames)) << task;
    EXPECT_EQ(a.object, twin.task().scene().manipulated_object);
    EXPECT_LT((a.T_base_object[0].matrix() - twin.object_pose(a.object).matrix()).norm(), 1e-12);
    for (size_t t = 0; t < a.T_base_object.size(); ++t)
      EXPECT_EQ(a.T_base_object[t].matrix(), b.T_base_object[t].matrix()) << task << " " << t;
    EXPECT_GT((a.T_base_object.back().matrix() - c.T_base_object.back().matrix()).norm(), 1e-3)
        << task << ": another seed must vary the motion";
    // No frame-to-frame jump larger than 3.5 cm (pouring's carry peaks at 3.0 cm per frame
    // here) or 20 degrees, all above the table.
    for (size_t t = 1; t < a.T_base_object.size(); ++t) {
      EXPECT_LT(core::translation_distance(a.T_base_object[t], a.T_base_object[t - 1]), 0.035);
      EXPECT_LT(core::rotation_distance(a.T_base_object[t], a.T_base_object[t - 1]), 0.35);
      EXPECT_GT(a.T_base_object[t].translation().z(), -1e-3) << task << " " << t;
    }
    // dT_base maps the start pose onto every frame's pose.
    const auto dT = a.dT_base();
    for (size_t t = 0; t < dT.size(); t += 7)
      EXPECT_LT(((dT[t] * a.T_base_object[0]).matrix() - a.T_base_object[t].matrix()).norm(), 1e-9);
  }
}

TEST(MotionScript, BadOptionsAreInputErrors) {
  core::Config config = test_config();
  config.set("videogen.frames=3");
  EXPECT_THROW(MotionScriptOptions::from_config(config), core::InputError);
  config.set("videogen.frames=48");
  config.set("videogen.script.pouring_tilt_deg=[120, 100]");
  EXPECT_THROW(MotionScriptOptions::from_config(config), core::InputError);
}

class ScriptReachesTheGoal : public ::testing::TestWithParam<std::string> {};

TEST_P(ScriptReachesTheGoal, ForSeveralLayoutsAndSeeds) {
  const std::string task = GetParam();
  const core::Config config = test_config();
  const MotionScriptOptions options = MotionScriptOptions::from_config(config);
  for (const std::uint64_t scene_seed : {1u, 2u}) {
    Twin twin(TwinOptions::from_config(config, task, LayoutLevel::kModerate, scene_seed));
    const auto& success = twin.task().params().success;
    for (const std::uint64_t seed : {0u, 7u, 13u}) {
      const MotionScript script = make_motion_script(twin, options, seed);
      const std::vector<core::Pose>& T = script.T_base_object;
      const std::string where =
          task + " scene " + std::to_string(scene_seed) + " seed " + std::to_string(seed);
      if (task == "pouring") {
        using G = PouringGeometry;
        const Eigen::Vector3d bowl = twin.object_pose("bowl").translation();
        // The last frames: tilted past 90 deg, the mouth (top centre) over the bowl's opening
        // and above its rim.
        for (int t = kFrames - 4; t < kFrames; ++t) {
          const double tilt = std::acos(std::clamp(T[t].linear()(2, 2), -1.0, 1.0));
          EXPECT_GT(tilt, M_PI / 2 + 0.1) << where << " t " << t;
          const Eigen::Vector3d mouth = T[t] * Eigen::Vector3d(0, 0, G::kCupHeight);
          EXPECT_LT((mouth - bowl).head<2>().norm(), G::kBowlInnerRadius - 0.02) << where;
          EXPECT_GT(mouth.z(), G::kBowlHeight + 0.03) << where;
        }
        // Before the tilt, the cup is carried upright at height (no pouring on the way).
        const int upright_until = kFrames / 3;
        for (int t = 0; t < upright_until; ++t)
          EXPECT_GT(T[t].linear()(2, 2), 0.95) << where << " t " << t;
      } else if (task == "lifting") {
        using G = LiftingGeometry;
        const double rim = twin.object_pose("pot").translation().z() + G::kPotHeight;
        // Held above the success height for at least the last 15% of the video.
        for (int t = kFrames - kFrames * 15 / 100; t < kFrames; ++t)
          EXPECT_GT(T[t].translation().z() - rim, success.lifting_height_m + 0.02)
              << where << " t " << t;
        EXPECT_LT(line_angle(yaw_of(T.back()), yaw_of(T.front())), 0.05) << where;
        EXPECT_GT(T.back().linear()(2, 2), 0.999) << where;  // the lid stays level
      } else if (task == "delivery") {
        using G = DeliveryGeometry;
        const core::Pose T_tray = twin.object_pose("tray");
        const Eigen::Vector3d head =
            T_tray.inverse() * (T.back() * Eigen::Vector3d(G::kHeadCentreX, 0, 0));
        EXPECT_LT(std::hypot(head.x(), head.y()), 0.5 * success.delivery_distance_m) << where;
        const double height = head.z() - G::kTrayThickness;
        EXPECT_GT(height, 0.0) << where;
        EXPECT_LT(height, 0.5 * success.delivery_height_m) << where;
        EXPECT_LT(line_angle(yaw_of(T.back()), yaw_of(T_tray)), 0.5 * success.delivery_angle_rad)
            << where;
        EXPECT_GT(T.back().linear()(2, 2), 0.999) << where;  // laid flat
        // Carried above the tray's top on the way (it does not slide through the tray).
        const int mid = kFrames / 2;
        EXPECT_GT(T[mid].translation().z(), G::kTrayThickness + 0.03) << where;
      } else {
        using G = SweepingGeometry;
        const Eigen::Vector3d block = twin.object_pose("block").translation();
        const int zone_id = mj_name2id(twin.model(), mjOBJ_GEOM, "zone");
        const core::Pose T_zone = geom_pose(twin.data(), zone_id);
        Eigen::Vector3d direction = T_zone.translation() - block;
        direction.z() = 0;
        direction.normalize();
        // Where a block pushed by the head's front face would end: the farthest the front face
        // gets along the push while the head is low enough to touch the block and the block is
        // within the head's width; the block must have been behind the front face at first.
        const double front_x = G::kHeadCentreX + G::kHeadHalfDepth;
        const double block_along = direction.dot(block);
        double farthest = -1e9;
        bool behind_first = false, started = false, lifted = false;
        for (int t = 0; t < kFrames; ++t) {
          // Only after the brush has left its place on the table.
          lifted |= T[t].translation().z() > 2 * G::kBlockHalfSize;
          if (!lifted) continue;
          const Eigen::Vector3d front = T[t] * Eigen::Vector3d(front_x, 0, 0);
          const Eigen::Vector3d head_axis = T[t].linear().col(1);
          const double lateral = std::fabs(head_axis.dot(block - front));
          const bool low = T[t].translation().z() < G::kBlockHalfSize;
          const bool across = lateral < G::kHeadHalfWidth - G::kBlockHalfSize;
          const double along = direction.dot(front);
          if (low && across) {
            if (!started) behind_first = along < block_along - G::kBlockHalfSize - 0.005;
            started = true;
            farthest = std::max(farthest, along);
          }
        }
        ASSERT_TRUE(started) << where << ": the head never sweeps low across the block";
        EXPECT_TRUE(behind_first) << where << ": the head comes down on the block";
        const Eigen::Vector3d pushed =
            block + direction * (farthest + G::kBlockHalfSize - block_along);
        const Eigen::Vector3d in_zone = T_zone.inverse() * pushed;
        EXPECT_LT(std::max(std::fabs(in_zone.x()), std::fabs(in_zone.y())),
                  G::kZoneHalfSize - G::kBlockHalfSize)
            << where << ": pushed block at " << in_zone.transpose() << " in the zone frame";
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Tasks, ScriptReachesTheGoal,
                         ::testing::Values("pouring", "lifting", "delivery", "sweeping"));

}  // namespace
}  // namespace gv2r::sim
