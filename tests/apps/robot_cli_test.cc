// `robot fk` / `robot ik` through the real binary: output format, exit codes, one-line errors.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/io/text_file.hpp"
#include "core/kinematics/kinematic_chain.hpp"
#include "tests/fixtures/cli.hpp"
#include "tests/fixtures/vendor_urdf.hpp"

namespace {
namespace fs = std::filesystem;

using gv2r::fixtures::CliResult;
using gv2r::fixtures::run_cli;

// One line on stderr that names `what`.
void expect_one_line_error(const CliResult& r, const std::string& what) {
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find(what), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
}

TEST(RobotFkCli, PrintsTheRowMajorPoseOfTheTcpOrALink) {
  const CliResult tcp = run_cli("robot fk --joints 0,0,0,0,0,0,0");
  ASSERT_EQ(tcp.exit_code, 0) << tcp.err;
  const auto j = nlohmann::json::parse(tcp.out);
  ASSERT_EQ(j.size(), 1u);
  const auto T = j.at("T_base_link").get<std::vector<double>>();
  ASSERT_EQ(T.size(), 16u);
  const auto flange =
      nlohmann::json::parse(run_cli("robot fk --joints 0,0,0,0,0,0,0 --link link_7").out)
          .at("T_base_link")
          .get<std::vector<double>>();
  EXPECT_NEAR(flange[11], 0.8505, 1e-12);  // row-major: z translation is element 11
  EXPECT_GT(T[11], flange[11]);
  // Agrees with the library at a general configuration (negative values need no '=').
  const CliResult general = run_cli("robot fk --joints -0.3,0.5,0.2,1.1,-0.4,0.9,2.0");
  ASSERT_EQ(general.exit_code, 0) << general.err;
  const auto chain =
      gv2r::core::KinematicChain::from_urdf_file(gv2r::core::KinematicChain::default_urdf_path());
  Eigen::VectorXd q(7);
  q << -0.3, 0.5, 0.2, 1.1, -0.4, 0.9, 2.0;
  const auto expected = gv2r::core::pose_to_row_major(chain.fk(q));
  const auto printed =
      nlohmann::json::parse(general.out).at("T_base_link").get<std::vector<double>>();
  for (int i = 0; i < 16; ++i)
    EXPECT_NEAR(printed[static_cast<size_t>(i)], expected[static_cast<size_t>(i)], 1e-12);
}

TEST(RobotFkCli, ReadsAVendorStyleUrdfWithoutATcpLink) {
  const fs::path dir = fs::path(GV2R_TEST_OUTPUT_DIR) / ("vendor_urdf" + std::to_string(getpid()));
  fs::create_directories(dir);
  const fs::path urdf = dir / "rm_75.urdf";
  std::ofstream(urdf) << gv2r::fixtures::vendor_style_rm75_urdf();
  const std::string joints = " --joints -0.3,0.5,0.2,1.1,-0.4,0.9,2.0";
  const CliResult flange = run_cli("robot fk --urdf " + urdf.string() + " --link Link7" + joints);
  ASSERT_EQ(flange.exit_code, 0) << flange.err;
  EXPECT_NE(flange.err.find("warning: " + urdf.string() + ": 16 mesh files"), std::string::npos)
      << flange.err;
  const auto project =
      gv2r::core::KinematicChain::from_urdf_file(gv2r::core::KinematicChain::default_urdf_path());
  Eigen::VectorXd q(7);
  q << -0.3, 0.5, 0.2, 1.1, -0.4, 0.9, 2.0;
  // Link7 is link_7 turned half a turn about its z (tests/fixtures/vendor_urdf.hpp).
  const gv2r::core::Pose T_link7 =
      project.fk(q, "link_7") * gv2r::core::Pose(gv2r::fixtures::vendor_link_rotation(7));
  const auto printed =
      nlohmann::json::parse(flange.out).at("T_base_link").get<std::vector<double>>();
  const auto expected = gv2r::core::pose_to_row_major(T_link7);
  for (size_t i = 0; i < 16; ++i) EXPECT_NEAR(printed[i], expected[i], 1e-9) << i;
  // The TCP: robot.tcp_offset_m along the flange's z, which both frames share.
  const CliResult tcp = run_cli("robot fk --urdf " + urdf.string() + joints);
  ASSERT_EQ(tcp.exit_code, 0) << tcp.err;
  const auto tcp_row_major =
      nlohmann::json::parse(tcp.out).at("T_base_link").get<std::vector<double>>();
  const auto expected_tcp = gv2r::core::pose_to_row_major(project.fk(q));
  for (size_t i : {3u, 7u, 11u}) EXPECT_NEAR(tcp_row_major[i], expected_tcp[i], 1e-9) << i;
  // ... and --set moves it.
  const CliResult longer =
      run_cli("robot fk --urdf " + urdf.string() + joints + " --set robot.tcp_offset_m=[0,0,0]");
  ASSERT_EQ(longer.exit_code, 0) << longer.err;
  EXPECT_NEAR(nlohmann::json::parse(longer.out).at("T_base_link")[11].get<double>(), expected[11],
              1e-9);
  // IK on the vendor's chain: the TCP pointing straight down 35 cm in front of the base.
  const CliResult ik = run_cli("robot ik --urdf " + urdf.string() + " --pose 0.35,0,0.1,0,1,0,0");
  ASSERT_EQ(ik.exit_code, 0) << ik.output();
  const auto solved = nlohmann::json::parse(ik.out);
  EXPECT_TRUE(solved.at("feasible").get<bool>());
  EXPECT_LT(solved.at("position_error_m").get<double>(), 1e-5);
  EXPECT_EQ(solved.at("joint_names").at(6), "joint7");
  fs::remove_all(dir);
}

TEST(RobotFkCli, BadInputIsExitTwoWithOneLine) {
  expect_one_line_error(run_cli("robot fk --joints 0,0,0,0,0,0"), "expected 7");
  expect_one_line_error(run_cli("robot fk --joints 0,0,0,3.0,0,0,0"), "joint_4");
  expect_one_line_error(run_cli("robot fk --joints 0,0,zero,0,0,0,0"), "'zero' is not a number");
  expect_one_line_error(run_cli("robot fk --joints 0,0,0,0,0,0,0 --link hand"),
                        "unknown link 'hand'");
  // A broken URDF names the file and the joint.
  const fs::path bad = fs::path(GV2R_TEST_OUTPUT_DIR) / "swapped_limits.urdf";
  {
    std::string urdf =
        gv2r::core::read_file_text(gv2r::core::KinematicChain::default_urdf_path()).value_or("");
    const std::string from = "lower=\"-2.2689\" upper=\"2.2689\"";
    urdf.replace(urdf.find(from), from.size(), "lower=\"2.2689\" upper=\"-2.2689\"");
    std::ofstream(bad) << urdf;
  }
  const CliResult r = run_cli("robot fk --joints 0,0,0,0,0,0,0 --urdf " + bad.string());
  expect_one_line_error(r, "joint_2");
  EXPECT_NE(r.err.find(bad.string()), std::string::npos);
  expect_one_line_error(run_cli("robot fk --joints 0,0,0,0,0,0,0 --urdf /no/such.urdf"),
                        "/no/such.urdf");
}

TEST(RobotIkCli, SolvesReachablePosesAndReportsTheBackCheck) {
  // The TCP pointing straight down 35 cm in front of the base (180 degrees about x).
  const CliResult r = run_cli("robot ik --pose 0.35,0,0.1,0,1,0,0");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j.at("feasible").get<bool>());
  EXPECT_LT(j.at("position_error_m").get<double>(), 1e-5);
  EXPECT_LT(j.at("rotation_error_rad").get<double>(), 1e-4);
  const auto joints = j.at("joints").get<std::vector<double>>();
  ASSERT_EQ(joints.size(), 7u);
  // FK of the printed joints gives the requested pose.
  std::string list;
  for (double q : joints) {
    if (!list.empty()) list += ',';
    list += std::to_string(q);
  }
  const auto T = nlohmann::json::parse(run_cli("robot fk --joints " + list).out)
                     .at("T_base_link")
                     .get<std::vector<double>>();
  EXPECT_NEAR(T[3], 0.35, 1e-4);
  EXPECT_NEAR(T[11], 0.1, 1e-4);
  EXPECT_NEAR(T[10], -1.0, 1e-4);  // approach straight down
  // A seed is honoured.
  const CliResult seeded = run_cli("robot ik --pose 0.35,0,0.1,0,1,0,0 --seed-joints " + list);
  ASSERT_EQ(seeded.exit_code, 0) << seeded.err;
}

TEST(RobotIkCli, UnreachablePoseIsExitThree) {
  const CliResult r = run_cli("robot ik --pose 1.5,0,0.1,0,1,0,0 --set ik.restarts=2");
  EXPECT_EQ(r.exit_code, 3) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_FALSE(j.at("feasible").get<bool>());
  EXPECT_GT(j.at("position_error_m").get<double>(), 0.01);
}

TEST(RobotIkCli, AnUnreachablePoseSaysHowFarFromTheShoulderAndHowFarTheArmReaches) {
  const CliResult r = run_cli("robot ik --pose 1.5,0,0.1,0,1,0,0 --set ik.restarts=2");
  EXPECT_EQ(r.exit_code, 3) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const auto& d = j.at("diagnosis");
  EXPECT_EQ(d.at("cause"), "out_of_reach") << r.out;
  const double distance = d.at("shoulder").at("distance_m").get<double>();
  const double reach = d.at("shoulder").at("reach_m").get<double>();
  EXPECT_GT(distance, reach) << r.out;
  EXPECT_GT(distance, 1.2);  // 1.5 m out, the shoulder about 0.25 m up
  EXPECT_LT(reach, 1.0);
  const std::string reason = j.at("reason").get<std::string>();
  EXPECT_NE(reason.find("m from the shoulder"), std::string::npos) << reason;
  EXPECT_EQ(reason, d.at("explanation").get<std::string>());
  // ... and says it on stderr, in one line.
  EXPECT_NE(r.err.find("ik: infeasible (out_of_reach): out of reach: the target is"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

TEST(RobotIkCli, AFeasiblePoseHasNoReasonAndAQuietStderr) {
  const CliResult r = run_cli("robot ik --pose 0.35,0,0.1,0,1,0,0");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j.at("reason").is_null());
  EXPECT_EQ(j.at("diagnosis").at("cause"), "feasible");
  EXPECT_EQ(r.err, "");
}

TEST(RobotIkCli, QuatOrderXyzwTakesRosOrder) {
  // 180 degrees about x: (qw,qx,qy,qz) = (0,1,0,0); ROS writes it (qx,qy,qz,qw) = (1,0,0,0).
  const CliResult wxyz = run_cli("robot ik --pose 0.35,0,0.1,0,1,0,0");
  const CliResult xyzw = run_cli("robot ik --pose 0.35,0,0.1,1,0,0,0 --quat-order xyzw");
  ASSERT_EQ(wxyz.exit_code, 0) << wxyz.err;
  ASSERT_EQ(xyzw.exit_code, 0) << xyzw.err;
  const auto a = nlohmann::json::parse(wxyz.out).at("T_base_link").get<std::vector<double>>();
  const auto b = nlohmann::json::parse(xyzw.out).at("T_base_link").get<std::vector<double>>();
  ASSERT_EQ(a.size(), 16u);
  for (size_t i = 0; i < 16; ++i) EXPECT_NEAR(a[i], b[i], 1e-4) << i;
  EXPECT_NEAR(b[10], -1.0, 1e-4);  // approach straight down in both orders
  expect_one_line_error(run_cli("robot ik --pose 0.35,0,0.1,1,0,0,0 --quat-order zyxw"),
                        "--quat-order zyxw: expected wxyz or xyzw");
  expect_one_line_error(run_cli("robot ik --pose 0.35,0,0.1,0,1,0,0.5 --quat-order xyzw"),
                        "(qx,qy,qz,qw, --quat-order xyzw) must have unit norm");
}

TEST(RobotIkCli, HelpStatesTheQuaternionOrder) {
  const CliResult robot = run_cli("robot --help");
  EXPECT_NE(robot.out.find("x,y,z,qw,qx,qy,qz (scalar first)"), std::string::npos) << robot.out;
  EXPECT_NE(robot.out.find("--quat-order xyzw"), std::string::npos) << robot.out;
  const CliResult ik = run_cli("robot ik --help");
  EXPECT_NE(ik.out.find("x,y,z,qw,qx,qy,qz"), std::string::npos) << ik.out;
  EXPECT_NE(ik.out.find("x,y,z,qx,qy,qz,qw"), std::string::npos) << ik.out;
  EXPECT_NE(ik.out.find("--quat-order"), std::string::npos) << ik.out;
  EXPECT_NE(ik.out.find("from the shoulder"), std::string::npos) << ik.out;
}

TEST(RobotIkCli, HugeTargetsAreInfeasibleWithAReason) {
  for (const std::string pose :
       {"1e155,0,0.2,0,1,0,0", "1e300,0,0.2,0,1,0,0", "0,1e200,0.2,0,1,0,0"}) {
    const CliResult r = run_cli("robot ik --pose " + pose);
    EXPECT_EQ(r.exit_code, 3) << pose << ": " << r.out << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_FALSE(j.at("feasible").get<bool>()) << r.out;
    EXPECT_FALSE(j.at("converged").get<bool>()) << r.out;
    EXPECT_GT(j.at("position_error_m").get<double>(), 1e100) << r.out;
    EXPECT_NE(j.at("reason").get<std::string>().find("beyond the arm's reach"), std::string::npos)
        << r.out;
  }
  // Non-finite numbers never reach the solver.
  expect_one_line_error(run_cli("robot ik --pose nan,0,0.2,0,1,0,0"), "'nan' is not a number");
  expect_one_line_error(run_cli("robot ik --pose 1e999,0,0.2,0,1,0,0"), "'1e999' is not a number");
}

TEST(RobotIkCli, BadInputIsExitTwoWithOneLine) {
  expect_one_line_error(run_cli("robot ik --pose 0.35,0,0.1,0,1,0,0.5"), "unit norm");
  expect_one_line_error(run_cli("robot ik --pose 0.35,0,0.1,1,0,0"), "expected 7");
  expect_one_line_error(run_cli("robot ik --pose 0.35,0,0.1,0,1,0,0 --seed-joints 0,0,0"),
                        "--seed-joints");
  expect_one_line_error(run_cli("robot ik --pose 0.35,0,0.1,0,1,0,0 --seed-joints 0,0,0,0,0,2.5,0"),
                        "joint_6");
  expect_one_line_error(run_cli("robot ik --pose 0.35,0,0.1,0,1,0,0 --set ik.no_such=1"),
                        "ik.no_such");
  EXPECT_EQ(run_cli("robot").exit_code, 2);
}

}  // namespace
