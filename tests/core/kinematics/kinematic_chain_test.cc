#include "core/kinematics/kinematic_chain.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <random>
#include <sstream>

#include "core/common/error.hpp"
#include "core/io/text_file.hpp"

namespace gv2r::core {
namespace {

std::string rm75_urdf_text() {
  return require_file_text(KinematicChain::default_urdf_path(), "cannot open URDF file");
}

// Replaces the first occurrence of `from` (which must exist) in `text`.
std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

std::string input_error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "<no InputError>";
}

// Independent modified-DH (Craig) implementation of the RM75-B table in
// The RM75 manual's modified DH convention: T_{i-1,i} = RotX(alpha_{i-1}) TransX(a_{i-1})
// RotZ(theta_i) TransZ(d_i).
Eigen::Matrix4d mdh_flange(const Eigen::VectorXd& q, int upto = 7) {
  const double deg = M_PI / 180.0;
  const double a_mm[7] = {0, 0, 0, 0, 0, 0, 0};
  const double alpha_deg[7] = {0, -90, 90, -90, 90, -90, 90};
  const double d_mm[7] = {240.5, 0, 256, 0, 210, 0, 144};
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  for (int i = 0; i < upto; ++i) {
    const double ca = std::cos(alpha_deg[i] * deg), sa = std::sin(alpha_deg[i] * deg);
    const double ct = std::cos(q[i]), st = std::sin(q[i]);
    const double a = a_mm[i] * 1e-3, d = d_mm[i] * 1e-3;
    Eigen::Matrix4d A;
    A << ct, -st, 0, a,                  //
        st * ca, ct * ca, -sa, -sa * d,  //
        st * sa, ct * sa, ca, ca * d,    //
        0, 0, 0, 1;
    T = T * A;
  }
  return T;
}

Eigen::VectorXd random_joints(const KinematicChain& chain, std::mt19937_64& rng) {
  Eigen::VectorXd q(chain.dof());
  for (int i = 0; i < chain.dof(); ++i)
    q[i] = std::uniform_real_distribution<double>(
        chain.joints()[static_cast<size_t>(i)].lower_rad,
        chain.joints()[static_cast<size_t>(i)].upper_rad)(rng);
  return q;
}

class Rm75Chain : public ::testing::Test {
 protected:
  const KinematicChain chain = KinematicChain::from_urdf_file(KinematicChain::default_urdf_path());
};

TEST_F(Rm75Chain, HasTheSevenRevoluteJointsWithTheirLimits) {
  ASSERT_EQ(chain.dof(), 7);
  const std::vector<std::string> names = {"joint_1", "joint_2", "joint_3", "joint_4",
                                          "joint_5", "joint_6", "joint_7"};
  EXPECT_EQ(chain.joint_names(), names);
  const double upper[7] = {3.106, 2.2689, 3.106, 2.356, 3.106, 2.234, 6.28};
  for (int i = 0; i < 7; ++i) {
    EXPECT_DOUBLE_EQ(chain.upper_limits()[i], upper[i]);
    EXPECT_DOUBLE_EQ(chain.lower_limits()[i], -upper[i]);
    EXPECT_DOUBLE_EQ(chain.velocity_limits()[i], 3.14);
  }
  EXPECT_EQ(chain.base_link(), "base_link");
  EXPECT_EQ(chain.tip_link(), "tcp");
}

TEST_F(Rm75Chain, ZeroPosePutsTheFlange08505MAboveTheBase) {
  const Pose T_base_flange = chain.fk(Eigen::VectorXd::Zero(7), "link_7");
  EXPECT_NEAR((T_base_flange.translation() - Eigen::Vector3d(0, 0, 0.8505)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((T_base_flange.linear() - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-12);
  // The TCP sits on the flange axis beyond it.
  const Pose T_base_tcp = chain.fk(Eigen::VectorXd::Zero(7));
  EXPECT_GT(T_base_tcp.translation().z(), 0.8505);
  EXPECT_NEAR(T_base_tcp.translation().head<2>().norm(), 0.0, 1e-12);
}

TEST_F(Rm75Chain, FkEqualsTheModifiedDhTableAt100RandomConfigurations) {
  std::mt19937_64 rng(7);
  double worst_position = 0.0, worst_rotation = 0.0;
  for (int trial = 0; trial < 100; ++trial) {
    const Eigen::VectorXd q = random_joints(chain, rng);
    const Eigen::Matrix4d expected = mdh_flange(q);
    const Pose actual = chain.fk(q, "link_7");
    worst_position =
        std::max(worst_position, (actual.translation() - expected.topRightCorner<3, 1>()).norm());
    worst_rotation =
        std::max(worst_rotation, (actual.linear() - expected.topLeftCorner<3, 3>()).norm());
    // Intermediate links follow the table too.
    for (int i = 1; i <= 6; ++i) {
      const Eigen::Matrix4d expected_i = mdh_flange(q, i);
      EXPECT_LT((chain.fk(q, "link_" + std::to_string(i)).translation() -
                 expected_i.topRightCorner<3, 1>())
                    .norm(),
                1e-9);
    }
  }
  EXPECT_LT(worst_position, 1e-9);
  EXPECT_LT(worst_rotation, 1e-9);
}

TEST_F(Rm75Chain, FkAllAgreesWithPerLinkFk) {
  std::mt19937_64 rng(3);
  const Eigen::VectorXd q = random_joints(chain, rng);
  std::vector<Pose> frames;
  Pose T_base_tip;
  chain.fk_all(q, frames, T_base_tip);
  ASSERT_EQ(frames.size(), 7u);
  for (int i = 0; i < 7; ++i)
    EXPECT_LT((frames[static_cast<size_t>(i)].matrix() -
               chain.fk(q, "link_" + std::to_string(i + 1)).matrix())
                  .norm(),
              1e-12);
  EXPECT_LT((T_base_tip.matrix() - chain.fk(q).matrix()).norm(), 1e-12);
}

TEST_F(Rm75Chain, JacobianMatchesFiniteDifferences) {
  std::mt19937_64 rng(11);
  const double h = 1e-6;
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd q = random_joints(chain, rng);
    for (const std::string link : {"tcp", "link_4"}) {
      const Jacobian J = chain.jacobian(q, link);
      for (int i = 0; i < 7; ++i) {
        Eigen::VectorXd qp = q, qm = q;
        qp[i] += h;
        qm[i] -= h;
        const Pose Tp = chain.fk(qp, link), Tm = chain.fk(qm, link);
        const Eigen::Vector3d linear = (Tp.translation() - Tm.translation()) / (2 * h);
        const Eigen::AngleAxisd delta(Tp.linear() * Tm.linear().transpose());
        const Eigen::Vector3d angular = delta.angle() * delta.axis() / (2 * h);
        EXPECT_LT((J.block<3, 1>(0, i) - linear).norm(), 1e-6) << link << " joint " << i;
        EXPECT_LT((J.block<3, 1>(3, i) - angular).norm(), 1e-6) << link << " joint " << i;
      }
    }
    EXPECT_LT((chain.jacobian(q) - chain.jacobian(q, "tcp")).norm(), 1e-12);
  }
  // Joints below link_4 do not move it.
  const Jacobian J4 = chain.jacobian(Eigen::VectorXd::Constant(7, 0.3), "link_4");
  EXPECT_EQ(J4.rightCols(3).norm(), 0.0);
}

TEST_F(Rm75Chain, ManipulabilityVanishesAtTheStretchedSingularity) {
  EXPECT_NEAR(chain.manipulability(Eigen::VectorXd::Zero(7)), 0.0, 1e-12);
  Eigen::VectorXd q(7);
  q << 0, 0.6, 0, 1.4, 0, 1.1, 0;
  EXPECT_GT(chain.manipulability(q), 1e-3);
}

TEST_F(Rm75Chain, ReachesFixedAndFingerLinks) {
  EXPECT_TRUE(chain.has_link("gripper_base"));
  EXPECT_TRUE(chain.has_link("finger_left"));
  EXPECT_FALSE(chain.has_link("world"));
  const Eigen::VectorXd q = Eigen::VectorXd::Constant(7, 0.2);
  // gripper_base is fixed to the flange; tcp is a fixed offset along the flange z axis.
  EXPECT_LT((chain.fk(q, "gripper_base").matrix() - chain.fk(q, "link_7").matrix()).norm(), 1e-12);
  const Pose T_flange_tcp = chain.fk(q, "link_7").inverse() * chain.fk(q);
  EXPECT_LT(T_flange_tcp.translation().head<2>().norm(), 1e-12);
  EXPECT_LT((T_flange_tcp.linear() - Eigen::Matrix3d::Identity()).norm(), 1e-12);
  EXPECT_EQ(chain.fk(Eigen::VectorXd::Zero(7), "base_link").matrix(), Eigen::Matrix4d::Identity());
}

TEST_F(Rm75Chain, ValidatesJointVectorsAndLimits) {
  EXPECT_THROW(chain.check_joint_vector(Eigen::VectorXd::Zero(6), "--joints"), InputError);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(7);
  q[2] = std::nan("");
  EXPECT_NE(input_error_of([&] { chain.check_joint_vector(q, "--joints"); }).find("joint_3"),
            std::string::npos);
  q[2] = 0.0;
  EXPECT_FALSE(chain.limit_violation(q));
  q[3] = 2.5;
  EXPECT_EQ(chain.limit_violation(q).value_or(""), "joint_4");
  EXPECT_DOUBLE_EQ(chain.clamp_to_limits(q)[3], 2.356);
  EXPECT_NE(input_error_of([&] { chain.fk(q, "no_such_link"); }).find("no_such_link"),
            std::string::npos);
}

TEST(KinematicChainUrdfErrors, NameTheFileAndTheJoint) {
  const std::string good = rm75_urdf_text();
  EXPECT_EQ(KinematicChain::from_urdf_string(good, "rm75.urdf").dof(), 7);

  std::string message =
      input_error_of([] { KinematicChain::from_urdf_file("/nonexistent/robot.urdf"); });
  EXPECT_NE(message.find("/nonexistent/robot.urdf"), std::string::npos) << message;

  message =
      input_error_of([] { KinematicChain::from_urdf_string("<robot name='x'>", "bad.urdf"); });
  EXPECT_NE(message.find("bad.urdf"), std::string::npos) << message;
  EXPECT_NE(message.find("not a valid URDF"), std::string::npos) << message;

  // Limits lower > upper.
  message = input_error_of([&] {
    KinematicChain::from_urdf_string(
        replaced(good, "lower=\"-2.356\" upper=\"2.356\"", "lower=\"2.356\" upper=\"-2.356\""),
        "swapped.urdf");
  });
  EXPECT_NE(message.find("swapped.urdf"), std::string::npos) << message;
  EXPECT_NE(message.find("joint_4"), std::string::npos) << message;
  EXPECT_NE(message.find("lower"), std::string::npos) << message;

  // A joint referring to a link that does not exist (a missing link_4 -> link_5 joint parent).
  message = input_error_of([&] {
    KinematicChain::from_urdf_string(
        replaced(good, "<parent link=\"link_4\"/>", "<parent link=\"link_4x\"/>"), "missing.urdf");
  });
  EXPECT_NE(message.find("missing.urdf"), std::string::npos) << message;
  EXPECT_NE(message.find("joint_5"), std::string::npos) << message;

  // A missing joint: the tcp link is no longer attached to the arm.
  const auto tcp_joint_at = good.find("<joint name=\"tcp_joint\"");
  const auto tcp_joint_end = good.find("</joint>", tcp_joint_at) + 8;
  std::string no_tcp_joint = good;
  no_tcp_joint.erase(tcp_joint_at, tcp_joint_end - tcp_joint_at);
  message = input_error_of([&] { KinematicChain::from_urdf_string(no_tcp_joint, "notcp.urdf"); });
  EXPECT_NE(message.find("notcp.urdf"), std::string::npos) << message;
  EXPECT_NE(message.find("tcp"), std::string::npos) << message;

  // Asking for a tip that is not there.
  message = input_error_of([&] {
    KinematicChain::from_urdf_string(good, "x.urdf", ToolFrame{"hand", Pose::Identity()});
  });
  EXPECT_NE(message.find("'hand'"), std::string::npos) << message;

  // A prismatic joint on the chain is not supported.
  message = input_error_of([&] {
    KinematicChain::from_urdf_string(good, "x.urdf", ToolFrame{"finger_left", Pose::Identity()});
  });
  EXPECT_NE(message.find("finger_left_joint"), std::string::npos) << message;
}

}  // namespace
}  // namespace gv2r::core
