#include "core/kinematics/ik_solver.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <random>

#include "core/config/config.hpp"

namespace gv2r::core {
namespace {

/// The TCP at `p_base` with its approach axis pointing straight down.
Pose pointing_down_at(const Eigen::Vector3d& p_base) {
  return make_pose(p_base, Eigen::Quaterniond(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX())));
}

class IkSolver : public ::testing::Test {
 protected:
  const KinematicChain chain = KinematicChain::from_urdf_file(KinematicChain::default_urdf_path());
  const IkOptions options = IkOptions::from_config(Config());
  IkWorkspace workspace{chain};

  Eigen::VectorXd random_joints(std::mt19937_64& rng) const {
    Eigen::VectorXd q(7);
    for (int i = 0; i < 7; ++i)
      q[i] = std::uniform_real_distribution<double>(chain.lower_limits()[i],
                                                    chain.upper_limits()[i])(rng);
    return q;
  }
};

TEST_F(IkSolver, OptionsComeFromTheConfigWithThePapersThresholds) {
  EXPECT_DOUBLE_EQ(options.backcheck_position_m, 0.01);
  EXPECT_DOUBLE_EQ(options.backcheck_rotation_rad, 0.40);
}

TEST_F(IkSolver, RoundTripsOneThousandRandomReachablePosesFromANeighbouringSeed) {
  std::mt19937_64 rng(2024);
  std::uniform_real_distribution<double> nudge(-0.15, 0.15);
  int feasible = 0, converged = 0;
  double worst_feasible_position = 0.0;
  for (int trial = 0; trial < 1000; ++trial) {
    const Eigen::VectorXd q_true = random_joints(rng);
    const Pose target = chain.fk(q_true);
    Eigen::VectorXd seed = q_true;
    for (int i = 0; i < 7; ++i) seed[i] += nudge(rng);
    const IkResult result = solve_ik(chain, target, seed, options, workspace);
    ASSERT_TRUE(chain.within_limits(result.q));
    const BackCheck check = back_check(chain, result.q, target, options);
    EXPECT_EQ(check.feasible, result.feasible);
    EXPECT_NEAR(check.position_error_m, result.position_error_m, 1e-12);
    if (result.feasible) {
      ++feasible;
      worst_feasible_position = std::max(worst_feasible_position, result.position_error_m);
    }
    if (result.converged) ++converged;
  }
  EXPECT_GE(feasible, 990);
  EXPECT_GE(converged, 980);  // and almost always to 1e-6 m, not just within the back-check
  EXPECT_LE(worst_feasible_position, 0.01);
  std::cout << "IK round trip: " << feasible << "/1000 feasible, " << converged
            << "/1000 converged\n";
}

TEST_F(IkSolver, WarmStartFromTheSameSolutionConvergesImmediately) {
  Eigen::VectorXd q(7);
  q << 0.1, 0.5, -0.2, 1.3, 0.1, 1.0, 0.4;
  const IkResult result = solve_ik(chain, chain.fk(q), q, options, workspace);
  EXPECT_TRUE(result.converged);
  EXPECT_EQ(result.iterations, 0);
  EXPECT_LT((result.q - q).norm(), 1e-12);
}

TEST_F(IkSolver, NeverLeavesTheJointLimits) {
  // Targets that need joint_4 beyond its limit: the solver stays within limits and reports it.
  Eigen::VectorXd q = Eigen::VectorXd::Zero(7);
  q[1] = 0.4;
  q[3] = 2.356;
  Pose target = chain.fk(q);
  target.translation() += Eigen::Vector3d(-0.05, 0.0, -0.1);  // pull the hand in further
  Eigen::VectorXd seed = q;
  const IkResult result = solve_ik(chain, target, seed, options, workspace);
  EXPECT_TRUE(chain.within_limits(result.q));
}

TEST_F(IkSolver, NullSpacePullKeepsTheRedundantDofNearMidRange) {
  // Same targets and seeds with and without the pull: with it, solutions sit closer to
  // mid-range (limit-normalised) on average, and the task is still met exactly.
  IkOptions no_pull = options;
  no_pull.nullspace_gain = 0.0;
  const Eigen::ArrayXd half_range = 0.5 * (chain.upper_limits() - chain.lower_limits()).array();
  std::mt19937_64 rng(77);
  std::uniform_real_distribution<double> nudge(-0.4, 0.4);
  double with = 0.0, without = 0.0;
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::VectorXd q_true = random_joints(rng);
    Eigen::VectorXd seed = q_true;
    for (int i = 0; i < 7; ++i) seed[i] += nudge(rng);
    const IkResult a = solve_ik(chain, chain.fk(q_true), seed, options, workspace);
    const IkResult b = solve_ik(chain, chain.fk(q_true), seed, no_pull, workspace);
    if (!a.converged || !b.converged) continue;
    with += ((a.q - chain.mid_range()).array() / half_range).matrix().squaredNorm();
    without += ((b.q - chain.mid_range()).array() / half_range).matrix().squaredNorm();
  }
  EXPECT_LT(with, without);
}

TEST_F(IkSolver, UnreachablePosesAreInfeasible) {
  const Pose far = make_pose(Eigen::Vector3d(1.5, 0.0, 0.3), Eigen::Quaterniond::Identity());
  Eigen::VectorXd home = Eigen::VectorXd::Zero(7);
  const IkResult result = solve_ik_multistart(chain, far, home, 4, 1, options, workspace);
  EXPECT_FALSE(result.feasible);
  EXPECT_GT(result.position_error_m, 0.5);
}

TEST_F(IkSolver, HugeOrNonFiniteTargetsAreInfeasibleWithAReason) {
  const Eigen::VectorXd home = Eigen::VectorXd::Zero(7);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  // Their squared distance overflows a double: no error may be reported as 0.
  for (const Eigen::Vector3d& p : {Eigen::Vector3d(1e155, 0, 0.2), Eigen::Vector3d(1e300, 0, 0.2),
                                   Eigen::Vector3d(0, 1e200, 0.2), Eigen::Vector3d(5.0, 0, 0.2)}) {
    const IkResult result =
        solve_ik_multistart(chain, pointing_down_at(p), home, 4, 1, options, workspace);
    EXPECT_FALSE(result.feasible) << p.transpose();
    EXPECT_FALSE(result.converged);
    EXPECT_FALSE(result.target_in_reach);
    EXPECT_GT(result.position_error_m, 4.0) << p.transpose();
    EXPECT_NE(result.infeasible_reason.find("beyond the arm's reach"), std::string::npos)
        << result.infeasible_reason;
  }
  for (const Eigen::Vector3d& p : {Eigen::Vector3d(nan, 0, 0.2), Eigen::Vector3d(0, inf, 0.2)}) {
    const IkResult result = solve_ik(chain, pointing_down_at(p), home, options, workspace);
    EXPECT_FALSE(result.feasible);
    EXPECT_FALSE(result.target_in_reach);
    EXPECT_EQ(result.infeasible_reason, "the target pose is not finite");
  }
  // A reachable pose the back-check refuses says why too.
  const IkResult far = solve_ik(chain, pointing_down_at({0.9, 0, 0.3}), home, options, workspace);
  EXPECT_FALSE(far.feasible);
  EXPECT_TRUE(far.target_in_reach);
  EXPECT_NE(far.infeasible_reason.find("back-check failed: position error"), std::string::npos)
      << far.infeasible_reason;
}

TEST_F(IkSolver, ReachBoundsEveryConfiguration) {
  std::mt19937_64 rng(5);
  double farthest = 0.0;
  for (int i = 0; i < 2000; ++i)
    farthest = std::max(farthest, chain.fk(random_joints(rng)).translation().norm());
  EXPECT_LE(farthest, chain.reach_m());
  EXPECT_LT(chain.reach_m(), 1.5 * farthest);  // a bound, but not a loose one
}

TEST_F(IkSolver, MultistartFindsPosesFarFromTheSeed) {
  std::mt19937_64 rng(5);
  const Eigen::VectorXd home = Eigen::VectorXd::Zero(7);
  int converged = 0;
  for (int trial = 0; trial < 50; ++trial) {
    const Pose target = chain.fk(random_joints(rng));
    const IkResult result = solve_ik_multistart(chain, target, home, 8, 99, options, workspace);
    if (result.converged) ++converged;
  }
  EXPECT_GE(converged, 48);
}

TEST_F(IkSolver, MultistartIsDeterministicForASeed) {
  const Pose target = pointing_down_at(Eigen::Vector3d(0.3, -0.2, 0.2));
  const Eigen::VectorXd home = Eigen::VectorXd::Zero(7);
  const IkResult a = solve_ik_multistart(chain, target, home, 8, 3, options, workspace);
  const IkResult b = solve_ik_multistart(chain, target, home, 8, 3, options, workspace);
  EXPECT_EQ(a.q, b.q);
}

TEST_F(IkSolver, MultistartWithAnAcceptanceTestSkipsTheSolutionsItRejects) {
  const Pose target = pointing_down_at(Eigen::Vector3d(0.35, -0.15, 0.15));
  const Eigen::VectorXd home = Eigen::VectorXd::Zero(7);
  const IkResult plain = solve_ik_multistart(chain, target, home, 8, 3, options, workspace);
  ASSERT_TRUE(plain.converged);
  // Reject that solution (and its neighbourhood): another converged one is returned.
  const auto far_from_plain = [&](const Eigen::VectorXd& q) { return (q - plain.q).norm() > 0.5; };
  const IkResult other =
      solve_ik_multistart(chain, target, home, 8, 3, options, workspace, far_from_plain);
  ASSERT_TRUE(other.converged);
  EXPECT_GT((other.q - plain.q).norm(), 0.5);
  EXPECT_LT(translation_distance(chain.fk(other.q), target), 1e-4);
  // Nothing acceptable: the first converged solution, which the caller can test again.
  const IkResult none = solve_ik_multistart(chain, target, home, 8, 3, options, workspace,
                                            [](const Eigen::VectorXd&) { return false; });
  EXPECT_TRUE(none.converged);
  EXPECT_EQ(none.q, plain.q);
}

}  // namespace
}  // namespace gv2r::core
