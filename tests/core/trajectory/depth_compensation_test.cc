#include "core/trajectory/depth_compensation.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/common/error.hpp"

namespace gv2r::core {
namespace {

// The real scene's extrinsics: the camera looks along base +x from 0.9 m behind the base.
Pose camera_looking_along_base_x() {
  const std::vector<double> values = {0, 0, 1, -0.9, -1, 0, 0, 0, 0, -1, 0, 0.35, 0, 0, 0, 1};
  return pose_from_row_major(values, "test");
}

// The paper's literal law (s = +1); the held-object sign is tested below.
const DepthCompensationParams kParams{0.4, 0.008, false};

TEST(DepthCompensation, CorrectsAlongTheCameraDepthAxisWithTheGain) {
  const Pose T_base_camera = camera_looking_along_base_x();
  const Pose nominal =
      make_pose(Eigen::Vector3d(0.3, 0.1, 0.2),
                Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized())));
  // d_exp of the nominal TCP: its camera z is base x + 0.9.
  const double d_exp = expected_depth(T_base_camera, nominal.translation());
  EXPECT_NEAR(d_exp, 1.2, 1e-12);
  // e_d = +0.01 m: 0.4 * 0.01 = 4 mm along r_base = base +x.
  const DepthCorrection c = compensate_depth(nominal, d_exp + 0.01, d_exp, T_base_camera, kParams);
  EXPECT_TRUE(c.applied);
  EXPECT_NEAR(c.depth_error_m, 0.01, 1e-12);
  EXPECT_NEAR(c.correction_m, 0.004, 1e-12);
  EXPECT_LT((c.T_base_cmd.translation() - Eigen::Vector3d(0.304, 0.1, 0.2)).norm(), 1e-12);
  EXPECT_LT((c.T_base_cmd.linear() - nominal.linear()).norm(), 1e-15);  // orientation unchanged
}

TEST(DepthCompensation, HonoursTheClipBounds) {
  const Pose T_base_camera = camera_looking_along_base_x();
  const Pose nominal = make_pose(Eigen::Vector3d(0.3, 0.0, 0.2), Eigen::Quaterniond::Identity());
  for (double e : {0.05, -0.05, 0.02, -0.0201}) {
    const DepthCorrection c = compensate_depth(nominal, 1.2 + e, 1.2, T_base_camera, kParams);
    EXPECT_NEAR(std::abs(c.correction_m), 0.008, 1e-12) << e;
    EXPECT_EQ(c.correction_m > 0, e > 0);
    EXPECT_NEAR(c.T_base_cmd.translation().x(), 0.3 + c.correction_m, 1e-12);
  }
  // Exactly at the bound: lambda e = d_max.
  EXPECT_NEAR(compensate_depth(nominal, 1.22, 1.2, T_base_camera, kParams).correction_m, 0.008,
              1e-12);
  // d_max = 0 disables the correction.
  EXPECT_EQ(compensate_depth(nominal, 1.3, 1.2, T_base_camera, {0.4, 0.0, false}).correction_m,
            0.0);
}

TEST(DepthCompensation, NoValidDepthMeansNoCorrection) {
  const Pose T_base_camera = camera_looking_along_base_x();
  const Pose nominal = make_pose(Eigen::Vector3d(0.3, 0.0, 0.2), Eigen::Quaterniond::Identity());
  for (std::optional<double> d :
       {std::optional<double>(), std::optional<double>(0.0), std::optional<double>(-1.0),
        std::optional<double>(std::nan(""))}) {
    const DepthCorrection c = compensate_depth(nominal, d, 1.2, T_base_camera, kParams);
    EXPECT_FALSE(c.applied);
    EXPECT_EQ(c.correction_m, 0.0);
    EXPECT_EQ(c.T_base_cmd.matrix(), nominal.matrix());
  }
}

TEST(DepthCompensation, CorrectionAxisFollowsATiltedCamera) {
  // A camera looking down at 45 degrees: r_base = (cos45, 0, -sin45).
  const double h = std::sqrt(0.5);
  Pose T_base_camera = Pose::Identity();
  T_base_camera.linear().col(0) = Eigen::Vector3d(0, -1, 0);
  T_base_camera.linear().col(1) = Eigen::Vector3d(-h, 0, -h);
  T_base_camera.linear().col(2) = Eigen::Vector3d(h, 0, -h);
  T_base_camera.translation() = Eigen::Vector3d(0.0, 0.0, 0.5);
  const Eigen::Vector3d r = T_base_camera.linear().col(2);
  ASSERT_NEAR(r.z(), -std::sqrt(0.5), 1e-12);
  const Pose nominal = make_pose(Eigen::Vector3d(0.4, 0.0, 0.1), Eigen::Quaterniond::Identity());
  const DepthCorrection c = compensate_depth(nominal, 0.505, 0.5, T_base_camera, kParams);
  EXPECT_LT((c.T_base_cmd.translation() - (nominal.translation() + 0.002 * r)).norm(), 1e-12);
}

TEST(DepthCompensation, MedianOfTheValidDepthsInTheRegion) {
  cv::Mat depth = (cv::Mat_<float>(2, 4) << 0.5f, 0.0f, 0.7f, 0.6f, 2.0f, 0.55f, NAN, 0.65f);
  cv::Mat mask = (cv::Mat_<uint8_t>(2, 4) << 255, 255, 255, 0, 0, 255, 255, 255);
  // Valid in the mask: 0.5, 0.7, 0.55, 0.65 -> median 0.6.
  EXPECT_NEAR(median_valid_depth(depth, mask).value(), 0.6, 1e-6);
  // Whole image: 0.5, 0.55, 0.6, 0.65, 0.7, 2.0 -> (0.6 + 0.65) / 2.
  EXPECT_NEAR(median_valid_depth(depth, cv::Mat()).value(), 0.625, 1e-6);
  EXPECT_FALSE(median_valid_depth(depth, mask, 5).has_value());
  EXPECT_FALSE(median_valid_depth(depth, cv::Mat::zeros(2, 4, CV_8U)).has_value());
}

TEST(DepthCompensation, ParametersComeFromTheConfig) {
  const DepthCompensationParams p = DepthCompensationParams::from_config(Config());
  EXPECT_DOUBLE_EQ(p.gain, 0.4);
  EXPECT_DOUBLE_EQ(p.max_correction_m, 0.008);
  EXPECT_TRUE(p.oppose_measured_error);
  EXPECT_GE(p.gain, 0.3);
  EXPECT_LE(p.gain, 0.5);
  Config bad;
  bad.set("depth_compensation.gain=-1");
  EXPECT_THROW(DepthCompensationParams::from_config(bad), InputError);
}

// Closed loop on a held object: the measured depth moves with the commanded correction.
// With s = -1 a constant depth bias b settles at b / (1 + lambda); with the literal "+" it is
// amplified to b / (1 - lambda) (and, for lambda >= 1 or a large bias, only the clip d_max
// bounds it).
TEST(DepthCompensation, OpposingTheHeldObjectErrorReducesItAndTheLiteralSignAmplifiesIt) {
  const Pose T_base_camera = Pose::Identity();
  Pose nominal = Pose::Identity();
  nominal.translation() = Eigen::Vector3d(0.0, 0.0, 0.6);
  const double bias = 0.004;
  for (const bool oppose : {true, false}) {
    DepthCompensationParams params{0.4, 0.008, oppose};
    double correction = 0.0;
    for (int step = 0; step < 50; ++step) {
      const double measured = 0.6 + bias + correction;  // the object moves with the TCP
      correction = compensate_depth(nominal, measured, 0.6, T_base_camera, params).correction_m;
    }
    const double residual = bias + correction;
    if (oppose)
      EXPECT_NEAR(residual, bias / 1.4, 1e-9);
    else
      EXPECT_NEAR(residual, bias / 0.6, 1e-9);
  }
}

}  // namespace
}  // namespace gv2r::core
