// The chain loads a vendor-style RM75 URDF (tests/fixtures/vendor_urdf.hpp: Link1..Link7, no
// tcp link, package:// meshes, rotated joint frames) and, with the configured TCP offset, gives
// the same TCP as the project's model.
#include <gtest/gtest.h>

#include <random>

#include "core/common/error.hpp"
#include "core/config/config.hpp"
#include "core/kinematics/kinematic_chain.hpp"
#include "tests/fixtures/vendor_urdf.hpp"

namespace gv2r::core {
namespace {

const std::string kVendor = fixtures::vendor_style_rm75_urdf();

TEST(VendorUrdf, HasTheVendorShape) {
  EXPECT_NE(kVendor.find("<axis xyz=\"0 -1 0\"/>"), std::string::npos) << kVendor;
  EXPECT_NE(kVendor.find("package://rm_description/meshes/rm_75/Link7.STL"), std::string::npos);
  EXPECT_EQ(kVendor.find("tcp"), std::string::npos);
}

TEST(VendorUrdf, FlangeIsTheLastLinkAndMeshesOnlyWarn) {
  const auto chain = KinematicChain::from_urdf_string(kVendor, "rm_75.urdf");
  EXPECT_EQ(chain.dof(), 7);
  EXPECT_EQ(chain.flange_link(), "Link7");
  EXPECT_EQ(chain.tip_link(), "tcp");
  EXPECT_TRUE(chain.has_link("tcp"));
  ASSERT_EQ(chain.warnings().size(), 1u);
  EXPECT_NE(chain.warnings()[0].find("16 mesh files"), std::string::npos) << chain.warnings()[0];
  EXPECT_EQ(KinematicChain::from_urdf_file(KinematicChain::default_urdf_path()).flange_link(),
            "link_7");
}

TEST(VendorUrdf, TcpMatchesTheProjectModelAtRandomJoints) {
  const auto project = KinematicChain::from_urdf_file(KinematicChain::default_urdf_path());
  // The vendor's Link7 is the project's link_7 turned by C_7: the same TCP is C_7^-1 T_flange_tcp.
  ToolFrame tool = ToolFrame::defaults();
  tool.T_flange_tcp = Pose(fixtures::vendor_link_rotation(7).transpose()) * tool.T_flange_tcp;
  const auto vendor = KinematicChain::from_urdf_string(kVendor, "rm_75.urdf", tool);
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    Eigen::VectorXd q(7);
    for (int i = 0; i < 7; ++i)
      q[i] = std::uniform_real_distribution<double>(project.lower_limits()[i],
                                                    project.upper_limits()[i])(rng);
    const Pose expected = project.fk(q), got = vendor.fk(q);
    ASSERT_LT(translation_distance(expected, got), 1e-6) << q.transpose();
    ASSERT_LT(rotation_distance(expected, got), 1e-6) << q.transpose();
    for (int i = 1; i <= 7; ++i) {
      const Pose link = project.fk(q, "link_" + std::to_string(i));
      ASSERT_LT(translation_distance(link, vendor.fk(q, "Link" + std::to_string(i))), 1e-6);
    }
    ASSERT_LT((project.jacobian(q) - vendor.jacobian(q)).norm(), 1e-6);
  }
}

TEST(VendorUrdf, TheOffsetComesFromTheConfig) {
  Config config;
  config.set("robot.tcp_offset_m=[0, 0, 0.2]");
  const auto chain =
      KinematicChain::from_urdf_string(kVendor, "rm_75.urdf", ToolFrame::from_config(config));
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(7);
  EXPECT_NEAR(chain.fk(zero).translation().z(), 0.8505 + 0.2, 1e-9);
  config.set("robot.flange_link=Link6");
  EXPECT_EQ(
      KinematicChain::from_urdf_string(kVendor, "v.urdf", ToolFrame::from_config(config)).dof(), 6);
}

TEST(VendorUrdf, AProjectTcpLinkThatDisagreesWithTheConfigIsRefused) {
  Config config;
  config.set("robot.tcp_offset_m=[0, 0, 0.15]");
  try {
    KinematicChain::from_urdf_file(KinematicChain::default_urdf_path(),
                                   ToolFrame::from_config(config));
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("link 'tcp' is 0.02 m"), std::string::npos) << message;
    EXPECT_NE(message.find("robot.tcp_offset_m"), std::string::npos) << message;
  }
}

}  // namespace
}  // namespace gv2r::core
