// The joint trajectory of `plan` through the real binary: `export` to CSV and ROS 2 YAML, and
// `sim replay` of plan.json itself.
#include <gtest/gtest.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/io/json_file.hpp"
#include "core/kinematics/kinematic_chain.hpp"
#include "tests/fixtures/cli.hpp"
#include "tests/fixtures/motions.hpp"
#include "tests/fixtures/synthetic_rgbd.hpp"

namespace {
namespace fs = std::filesystem;
using namespace gv2r;
using fixtures::CliResult;
using fixtures::run_cli;

// A verified lift-and-tilt of a box on the table, planned by `plan` once for the suite.
class ExportCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = fs::path(GV2R_TEST_OUTPUT_DIR) / ("export_cli" + std::to_string(getpid()));
    fs::remove_all(root_);
    core::write_scene_bundle(root_ / "scene",
                             fixtures::render_on_table(fixtures::Box{}, fixtures::default_camera(),
                                                       fixtures::vga_intrinsics()));
    core::write_json_file(root_ / "result.json",
                          core::to_json(fixtures::accepted_lift_and_tilt_result(30, 1.5)));
    plan_run_ = run_cli("plan --scene " + (root_ / "scene").string() + " --verification " +
                        (root_ / "result.json").string() + " --out " + (root_ / "plan").string());
  }
  static void TearDownTestSuite() { fs::remove_all(root_); }
  static fs::path plan_json() { return root_ / "plan" / "plan.json"; }
  static fs::path root_;
  static CliResult plan_run_;
};
fs::path ExportCli::root_;
CliResult ExportCli::plan_run_;

TEST_F(ExportCli, PlanWritesTheSharedTrajectorySchema) {
  ASSERT_EQ(plan_run_.exit_code, 0) << plan_run_.output();
  const auto trajectory = core::read_json_file(plan_json()).at("joint_trajectory");
  EXPECT_EQ(trajectory.at("joint_names").size(), 7u);
  ASSERT_GT(trajectory.at("points").size(), 30u);
  EXPECT_EQ(trajectory.at("points")[0].at("t"), 0.0);
  EXPECT_EQ(trajectory.at("points")[0].at("q").size(), 7u);
}

TEST_F(ExportCli, CsvHasTimeAndSevenJointsPerPoint) {
  ASSERT_EQ(plan_run_.exit_code, 0) << plan_run_.output();
  const fs::path csv = root_ / "plan.csv";
  const CliResult r =
      run_cli("export --plan " + plan_json().string() + " --format csv --out " + csv.string());
  ASSERT_EQ(r.exit_code, 0) << r.output();
  const auto points = core::read_json_file(plan_json())["joint_trajectory"]["points"];
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "time_s,q1,q2,q3,q4,q5,q6,q7");
  std::size_t rows = 0;
  while (std::getline(in, line)) {
    std::stringstream fields(line);
    std::string field;
    std::vector<double> values;
    while (std::getline(fields, field, ',')) values.push_back(std::stod(field));
    ASSERT_EQ(values.size(), 8u) << line;
    EXPECT_NEAR(values[0], points[rows]["t"].get<double>(), 1e-9);
    EXPECT_NEAR(values[4], points[rows]["q"][3].get<double>(), 1e-9);
    ++rows;
  }
  EXPECT_EQ(rows, points.size());
}

TEST_F(ExportCli, Ros2YamlIsAJointTrajectoryMessage) {
  ASSERT_EQ(plan_run_.exit_code, 0) << plan_run_.output();
  const fs::path yaml = root_ / "plan.yaml";
  const CliResult r =
      run_cli("export --plan " + plan_json().string() + " --format ros2 --out " + yaml.string());
  ASSERT_EQ(r.exit_code, 0) << r.output();
  const auto plan = core::read_json_file(plan_json())["joint_trajectory"]["points"];
  const YAML::Node msg = YAML::LoadFile(yaml.string());
  const auto urdf_names =
      core::KinematicChain::from_urdf_file(core::KinematicChain::default_urdf_path()).joint_names();
  EXPECT_EQ(msg["joint_names"].as<std::vector<std::string>>(), urdf_names);
  const YAML::Node points = msg["points"];
  ASSERT_EQ(points.size(), plan.size());
  for (std::size_t i = 0; i < points.size(); i += 7) {
    const YAML::Node p = points[i];
    ASSERT_EQ(p["positions"].size(), 7u);
    ASSERT_EQ(p["velocities"].size(), 7u);
    EXPECT_NEAR(p["positions"][2].as<double>(), plan[i]["q"][2].get<double>(), 1e-9);
    const double t = p["time_from_start"]["sec"].as<int>() +
                     p["time_from_start"]["nanosec"].as<unsigned>() * 1e-9;
    EXPECT_NEAR(t, plan[i]["t"].get<double>(), 1e-9);
    if (i == 0 || i + 1 >= points.size()) continue;
    const double dq = plan[i + 1]["q"][1].get<double>() - plan[i - 1]["q"][1].get<double>();
    const double dt = plan[i + 1]["t"].get<double>() - plan[i - 1]["t"].get<double>();
    EXPECT_NEAR(p["velocities"][1].as<double>(), dq / dt, 1e-6);
  }
}

TEST_F(ExportCli, SimReplayExecutesPlanJson) {
  ASSERT_EQ(plan_run_.exit_code, 0) << plan_run_.output();
  ::unsetenv("DISPLAY");
  const fs::path out = root_ / "replay";
  const CliResult r =
      run_cli("sim replay --task lifting --seed 1 --no-video --joints " + plan_json().string() +
              " --out " + out.string() + " --set sim.image_width=160 --set sim.image_height=120");
  EXPECT_TRUE(r.exit_code == 0 || r.exit_code == 3) << r.output();  // read and executed
  const auto result = core::read_json_file(out / "result.json");
  EXPECT_EQ(result["task"], "lifting");
}

TEST_F(ExportCli, BadInputIsExitTwoWithOneLine) {
  CliResult r = run_cli("export --plan " + plan_json().string() + " --format mcap --out x");
  EXPECT_EQ(r.exit_code, 2) << r.output();
  std::ofstream(root_ / "three.json") << R"({"points": [{"t": 0, "q": [0, 0, 0]}]})";
  r = run_cli("export --plan " + (root_ / "three.json").string() + " --format csv --out " +
              (root_ / "three.csv").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("three.json: points[].q has 3 values"), std::string::npos) << r.err;
}

}  // namespace
