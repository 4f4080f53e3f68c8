// Why IK is infeasible (core/kinematics/ik_diagnosis.hpp): out of reach measured from the
// shoulder (and that reach bounds every configuration), joints held at their limits, non-finite
// targets, and nothing to explain for a feasible pose.

#include "core/kinematics/ik_diagnosis.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <random>

#include "core/config/config.hpp"

namespace gv2r::core {
namespace {

Pose pointing_down_at(const Eigen::Vector3d& p_base) {
  return make_pose(p_base, Eigen::Quaterniond(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX())));
}

class IkDiagnosisTest : public ::testing::Test {
 protected:
  const KinematicChain chain = KinematicChain::from_urdf_file(KinematicChain::default_urdf_path());
  const IkOptions options = IkOptions::from_config(Config());
  IkWorkspace workspace{chain};
  const Eigen::VectorXd home = Eigen::VectorXd::Zero(7);
};

TEST_F(IkDiagnosisTest, TheReachFromTheShoulderBoundsEveryConfiguration) {
  std::mt19937_64 rng(3);
  double farthest = 0.0, reach = 0.0;
  for (int i = 0; i < 1000; ++i) {
    Eigen::VectorXd q(7);
    for (int j = 0; j < 7; ++j)
      q[j] = std::uniform_real_distribution<double>(chain.lower_limits()[j],
                                                    chain.upper_limits()[j])(rng);
    IkResult at_q;
    at_q.q = q;
    at_q.feasible = true;
    const IkDiagnosis d = diagnose_ik(chain, chain.fk(q), at_q);
    EXPECT_EQ(d.cause, "feasible");
    farthest = std::max(farthest, d.shoulder_distance_m);
    reach = d.reach_from_shoulder_m;
  }
  EXPECT_LE(farthest, reach + 1e-9);
  EXPECT_GT(farthest, 0.8 * reach);   // a bound, not a loose one
  EXPECT_LT(reach, chain.reach_m());  // tighter than the reach from the base origin
}

TEST_F(IkDiagnosisTest, OutOfReachSaysHowFarFromTheShoulderAndHowFarTheArmReaches) {
  const Pose far = pointing_down_at({1.2, 0.0, 0.3});
  const IkResult result = solve_ik_multistart(chain, far, home, 2, 1, options, workspace);
  ASSERT_FALSE(result.feasible);
  const IkDiagnosis d = diagnose_ik(chain, far, result);
  EXPECT_EQ(d.cause, "out_of_reach");
  EXPECT_EQ(d.shoulder_joint, chain.joints()[1].name);
  EXPECT_GT(d.shoulder_distance_m, d.reach_from_shoulder_m);
  EXPECT_NEAR(
      d.shoulder_distance_m,
      (far.translation() - chain.fk(result.q, chain.joints()[1].child_link).translation()).norm(),
      1e-9);
  EXPECT_NE(d.explanation.find("m from the shoulder (joint '" + d.shoulder_joint + "')"),
            std::string::npos)
      << d.explanation;
  EXPECT_NE(d.explanation.find("the arm reaches"), std::string::npos) << d.explanation;
  const nlohmann::json j = d.to_json();
  EXPECT_EQ(j.at("cause"), "out_of_reach");
  EXPECT_GT(j.at("shoulder").at("distance_m").get<double>(),
            j.at("shoulder").at("reach_m").get<double>());
}

TEST_F(IkDiagnosisTest, ASolutionHeldAtAJointLimitNamesTheJoint) {
  // A reachable target whose best solution the solver left with joint 4 at its upper limit.
  Eigen::VectorXd q = chain.mid_range();
  q[3] = chain.upper_limits()[3];
  IkResult result;
  result.q = q;
  result.feasible = false;
  result.infeasible_reason = "back-check failed: rotation error 0.9 rad > 0.4 rad";
  Eigen::VectorXd bent = chain.mid_range();  // elbow and shoulder bent: well within reach
  bent[1] = 0.6;
  bent[3] = 1.2;
  const Pose target = chain.fk(bent);
  const IkDiagnosis d = diagnose_ik(chain, target, result);
  EXPECT_EQ(d.cause, "joint_limit");
  ASSERT_EQ(d.at_limits.size(), 1u);
  EXPECT_EQ(d.at_limits[0].joint, chain.joints()[3].name);
  EXPECT_TRUE(d.at_limits[0].upper);
  EXPECT_NE(d.explanation.find("'" + chain.joints()[3].name + "' at its upper limit"),
            std::string::npos)
      << d.explanation;
  EXPECT_NE(d.explanation.find("rotation error"), std::string::npos) << d.explanation;
  EXPECT_EQ(d.to_json().at("joints_at_limits").at(0).at("limit"), "upper");
}

TEST_F(IkDiagnosisTest, NonFiniteTargetsAndFeasiblePoses) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const Pose bad = pointing_down_at({nan, 0.0, 0.2});
  const IkResult none = solve_ik(chain, bad, home, options, workspace);
  EXPECT_EQ(diagnose_ik(chain, bad, none).cause, "non_finite");

  const Pose reachable = chain.fk(chain.mid_range());
  const IkResult ok = solve_ik(chain, reachable, chain.mid_range(), options, workspace);
  ASSERT_TRUE(ok.feasible);
  const IkDiagnosis d = diagnose_ik(chain, reachable, ok);
  EXPECT_EQ(d.cause, "feasible");
  EXPECT_TRUE(d.explanation.empty());
  EXPECT_LE(d.shoulder_distance_m, d.reach_from_shoulder_m);
}

}  // namespace
}  // namespace gv2r::core
