#include "core/trajectory/joint_trajectory_file.hpp"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>

#include "core/common/error.hpp"
#include "core/io/json_file.hpp"
#include "core/trajectory/trajectory_export.hpp"

namespace gv2r::core {
namespace {

namespace fs = std::filesystem;

JointTrajectory two_joint_trajectory() {
  JointTrajectory trajectory;
  trajectory.time_s = {0.0, 0.5, 1.5};
  trajectory.q = {Eigen::Vector2d(0.0, 1.0), Eigen::Vector2d(0.5, 1.0), Eigen::Vector2d(1.5, 0.0)};
  return trajectory;
}

fs::path write(const std::string& name, const nlohmann::json& doc) {
  const fs::path dir = fs::path(GV2R_TEST_OUTPUT_DIR) / "joint_trajectory_file";
  fs::create_directories(dir);
  write_json_file(dir / name, doc);
  return dir / name;
}

std::string read_error(const fs::path& path) {
  try {
    read_joint_trajectory_file(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(JointTrajectoryFile, TheSchemaRoundTrips) {
  const nlohmann::json doc = joint_trajectory_to_json({"a", "b"}, two_joint_trajectory());
  EXPECT_EQ(doc["points"][1]["t"], 0.5);
  EXPECT_EQ(doc["points"][2]["q"], nlohmann::json({1.5, 0.0}));
  const auto read = read_joint_trajectory_file(write("schema.json", doc));
  EXPECT_EQ(read.joint_names, (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(read.trajectory.time_s, two_joint_trajectory().time_s);
  EXPECT_EQ(read.trajectory.q[2], Eigen::Vector2d(1.5, 0.0));
}

TEST(JointTrajectoryFile, APlanAndTheEarlierParallelArraysAreRead) {
  nlohmann::json plan = {{"feasible", true}, {"joint_names", {"a", "b"}}};
  plan["joint_trajectory"] = joint_trajectory_to_json({}, two_joint_trajectory());
  plan["joint_trajectory"].erase("joint_names");
  auto read = read_joint_trajectory_file(write("plan.json", plan));
  EXPECT_EQ(read.joint_names, (std::vector<std::string>{"a", "b"}));  // the plan's names
  EXPECT_EQ(read.trajectory.q.size(), 3u);

  const nlohmann::json old = {
      {"joint_trajectory", {{"time_s", {0.0, 0.5}}, {"q", {{0.0, 1.0}, {0.5, 1.0}}}}}};
  read = read_joint_trajectory_file(write("old.json", old));
  ASSERT_EQ(read.trajectory.q.size(), 2u);
  EXPECT_DOUBLE_EQ(read.trajectory.time_s[1], 0.5);
  EXPECT_EQ(read.trajectory.q[1], Eigen::Vector2d(0.5, 1.0));
}

TEST(JointTrajectoryFile, BadFilesNameTheFieldAndAnInfeasiblePlanIsRefused) {
  const nlohmann::json infeasible = {
      {"feasible", false}, {"failure", "workspace_limit"}, {"joint_trajectory", nlohmann::json{}}};
  EXPECT_NE(read_error(write("infeasible.json", infeasible))
                .find("the plan is not feasible (failure: workspace_limit)"),
            std::string::npos);
  EXPECT_NE(read_error(write("empty.json", {{"points", nlohmann::json::array()}}))
                .find("points: missing or empty array"),
            std::string::npos);
  const nlohmann::json backwards = {
      {"points", {{{"t", 1.0}, {"q", {0.0}}}, {{"t", 0.5}, {"q", {0.0}}}}}};
  EXPECT_NE(read_error(write("backwards.json", backwards))
                .find("points[1].t: must be >= 0 and greater than the previous point's t"),
            std::string::npos);
  const nlohmann::json ragged = {
      {"points", {{{"t", 0.0}, {"q", {0.0}}}, {{"t", 1.0}, {"q", {0.0, 1.0}}}}}};
  EXPECT_NE(read_error(write("ragged.json", ragged)).find("points[1].q: expected an array of 1"),
            std::string::npos);
  const nlohmann::json lengths = {{"time_s", {0.0, 1.0}}, {"q", {{0.0}}}};
  EXPECT_NE(read_error(write("lengths.json", lengths))
                .find("time_s and q must be arrays of the same length"),
            std::string::npos);
}

TEST(TrajectoryExport, CsvHasAHeaderAndOneRowPerPoint) {
  const std::string csv = joint_trajectory_csv(two_joint_trajectory());
  EXPECT_EQ(csv, "time_s,q1,q2\n0.0,0.0,1.0\n0.5,0.5,1.0\n1.5,1.5,0.0\n");
}

TEST(TrajectoryExport, VelocitiesAreFiniteDifferencesAndDurationsNanoseconds) {
  const auto v = finite_difference_velocities(two_joint_trajectory());
  ASSERT_EQ(v.size(), 3u);
  EXPECT_TRUE(v[0].isApprox(Eigen::Vector2d(1.0, 0.0)));         // forward
  EXPECT_TRUE(v[1].isApprox(Eigen::Vector2d(1.0, -2.0 / 3.0)));  // central
  EXPECT_TRUE(v[2].isApprox(Eigen::Vector2d(1.0, -1.0)));        // backward
  const RosDuration d = ros_duration(1.02);
  EXPECT_EQ(d.sec, 1);
  EXPECT_EQ(d.nanosec, 20000000u);
  EXPECT_EQ(ros_duration(2.9999999999).sec, 3);
  EXPECT_EQ(ros_duration(2.9999999999).nanosec, 0u);
}

TEST(TrajectoryExport, Ros2YamlHoldsTheJointTrajectoryMessageFields) {
  const YAML::Node msg =
      YAML::Load(ros2_joint_trajectory_yaml({"joint_1", "joint_2"}, two_joint_trajectory()));
  EXPECT_EQ(msg["header"]["frame_id"].as<std::string>(), "");
  EXPECT_EQ(msg["header"]["stamp"]["sec"].as<int>(), 0);
  ASSERT_EQ(msg["joint_names"].size(), 2u);
  EXPECT_EQ(msg["joint_names"][1].as<std::string>(), "joint_2");
  const YAML::Node points = msg["points"];
  ASSERT_EQ(points.size(), 3u);
  EXPECT_DOUBLE_EQ(points[1]["positions"][0].as<double>(), 0.5);
  EXPECT_NEAR(points[1]["velocities"][1].as<double>(), -2.0 / 3.0, 1e-9);
  EXPECT_EQ(points[2]["time_from_start"]["sec"].as<int>(), 1);
  EXPECT_EQ(points[2]["time_from_start"]["nanosec"].as<unsigned>(), 500000000u);
  EXPECT_EQ(points[0]["accelerations"].size(), 0u);
  EXPECT_TRUE(points[0]["effort"].IsSequence());
  // float64 fields are written as decimals (a YAML 1.1 reader loads "1" as an integer).
  EXPECT_EQ(points[0]["positions"][1].Scalar(), "1.0");
  EXPECT_EQ(points[0]["velocities"][1].Scalar(), "0.0");
}

}  // namespace
}  // namespace gv2r::core
