#include "core/verify/rigid_verifier.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <random>

#include "core/common/error.hpp"
#include "core/config/config.hpp"
#include "core/verify/candidate_statistics.hpp"
#include "core/verify/motion_smoothing.hpp"
#include "core/verify/verification_result.hpp"

namespace gv2r::core {
namespace {

Intrinsics camera() { return {640, 480, 612.41, 610.65, 314.25, 237.78}; }

// 18 anchors spread over a 12 cm object 0.8 m in front of the camera.
AnchorSet object_anchors(uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-0.06, 0.06);
  const auto K = camera();
  AnchorSet anchors;
  for (int i = 0; i < 18; ++i) {
    Anchor a;
    a.id = i;
    a.part = i < 6 ? "body" : (i < 12 ? "handle" : "rim");
    a.p_camera = {u(rng), u(rng), 0.8 + u(rng)};
    a.uv = K.project(a.p_camera);
    anchors.push_back(a);
  }
  return anchors;
}

// Rotation about the object centre up to `angle`, translation up to `shift`, eased.
std::vector<Pose> trajectory(int frames, double angle, const Eigen::Vector3d& shift) {
  const Eigen::Vector3d pivot(0, 0, 0.8);
  std::vector<Pose> poses;
  for (int t = 0; t < frames; ++t) {
    const double s = static_cast<double>(t) / (frames - 1);
    const Eigen::Matrix3d R =
        Eigen::AngleAxisd(s * angle, Eigen::Vector3d(0.2, 1.0, 0.3).normalized())
            .toRotationMatrix();
    Pose T = Pose::Identity();
    T.linear() = R;
    T.translation() = pivot + s * shift - R * pivot;
    poses.push_back(T);
  }
  return poses;
}

Tracks project(const AnchorSet& anchors, const std::vector<Pose>& poses) {
  const auto K = camera();
  Tracks tracks(static_cast<int>(poses.size()), static_cast<int>(anchors.size()));
  for (int t = 0; t < tracks.frames; ++t)
    for (int k = 0; k < tracks.anchors; ++k) {
      tracks.at(t, k) =
          K.project(poses[static_cast<size_t>(t)] * anchors[static_cast<size_t>(k)].p_camera);
      tracks.alpha(t, k) = 1.0;
    }
  return tracks;
}

VerifyParams defaults() { return VerifyParams::from_config(Config()); }

// The conditioning rule on (verify.pose_gate, the default) and off (the paper's rules alone).
VerifyParams gated() {
  VerifyParams p = defaults();
  p.pose_gate = true;
  return p;
}
VerifyParams ungated() {
  VerifyParams p = defaults();
  p.pose_gate = false;
  return p;
}

// The three parts (6 anchors each) follow three different rigid motions: parts moving
// relative to each other, so no single SE(3) explains the majority of the anchors.
Tracks three_part_tracks(const AnchorSet& anchors) {
  Tracks tracks = project(anchors, trajectory(40, 0.6, {0.05, 0, 0}));
  const Tracks second = project(anchors, trajectory(40, -0.3, {-0.04, 0.03, 0}));
  const Tracks third = project(anchors, trajectory(40, 0.2, {0.0, -0.05, 0.04}));
  for (int t = 0; t < tracks.frames; ++t)
    for (int k = 6; k < 18; ++k) tracks.at(t, k) = (k < 12 ? second : third).at(t, k);
  return tracks;
}

// Error of the recovered motion at the object: rotation, and displacement of the anchors'
// centroid (the translation of dT itself mixes in rotation error times the object's range).
double centroid_error_m(const AnchorSet& anchors, const Pose& estimate, const Pose& truth) {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const auto& a : anchors) c += a.p_camera / static_cast<double>(anchors.size());
  return (estimate * c - truth * c).norm();
}

TEST(RigidVerifier, RecoversLargeMotionWithoutNoise) {
  const auto anchors = object_anchors(7);
  const auto truth = trajectory(60, 90.0 * M_PI / 180.0, {0.15, -0.05, 0.25});  // 0.3 m
  const auto result =
      verify_candidate("clean", anchors, project(anchors, truth), camera(), defaults());
  ASSERT_TRUE(result.accepted) << *result.reject_reason;
  EXPECT_DOUBLE_EQ(result.r_valid, 1.0);
  EXPECT_EQ(result.L_invalid, 0);
  EXPECT_LT(result.e_max, 1e-3);
  for (size_t t = 0; t < truth.size(); ++t) {
    EXPECT_LT(rotation_distance(result.frames[t].dT_camera, truth[t]) * 180 / M_PI, 0.5) << t;
    EXPECT_LT(translation_distance(result.frames[t].dT_camera, truth[t]), 0.002) << t;
  }
}

// Tracks of `anchors` under `truth` with Gaussian noise and 4 of 18 anchors (22 %) replaced
// by outliers 20-60 px off in every frame.
Tracks tracks_with_outliers(const AnchorSet& anchors, const std::vector<Pose>& truth,
                            double noise_px) {
  Tracks tracks = project(anchors, truth);
  std::mt19937_64 rng(5);
  std::normal_distribution<double> noise(0.0, noise_px);
  std::uniform_real_distribution<double> magnitude(20.0, 60.0), direction(0.0, 2 * M_PI);
  std::uniform_int_distribution<int> pick(0, 17);
  for (int t = 0; t < tracks.frames; ++t) {
    for (int k = 0; k < tracks.anchors; ++k)
      tracks.at(t, k) += Eigen::Vector2d(noise(rng), noise(rng));
    std::vector<int> chosen;
    while (chosen.size() < 4) {
      const int k = pick(rng);
      if (std::find(chosen.begin(), chosen.end(), k) == chosen.end()) chosen.push_back(k);
    }
    for (int k : chosen) {
      const double m = magnitude(rng), d = direction(rng);
      tracks.at(t, k) += Eigen::Vector2d(m * std::cos(d), m * std::sin(d));
    }
  }
  return tracks;
}

TEST(RigidVerifier, RecoversMotionUnderPixelNoiseAndOutliers) {
  // 0.3 px Gaussian noise on every track (LK on real texture) and 22 % outliers in every frame
  // on a 12 cm object at 0.8-1.05 m: the candidate is accepted, the outliers are excluded and
  // every valid frame is within the gate's 2 deg / 10 mm of the truth. The last frames, farthest
  // away, may be ill-conditioned at the 0.5 px noise floor.
  const auto anchors = object_anchors(11);
  const auto truth = trajectory(60, 90.0 * M_PI / 180.0, {0.1, 0.05, 0.2});
  const auto result = verify_candidate("noisy", anchors, tracks_with_outliers(anchors, truth, 0.3),
                                       camera(), gated());
  ASSERT_TRUE(result.accepted) << *result.reject_reason;
  double worst_rotation_deg = 0, worst_translation_m = 0;
  for (size_t t = 0; t < truth.size(); ++t) {
    if (!result.frames[t].valid) {
      EXPECT_EQ(result.frames[t].fault, FrameFault::ill_conditioned) << t;
      EXPECT_GT(t, 30u) << result.frames[t].invalid_reason;
      continue;
    }
    worst_rotation_deg = std::max(
        worst_rotation_deg, rotation_distance(result.frames[t].dT_camera, truth[t]) * 180 / M_PI);
    worst_translation_m = std::max(worst_translation_m,
                                   centroid_error_m(anchors, result.frames[t].dT_camera, truth[t]));
    EXPECT_GE(result.frames[t].inliers, 13);
    EXPECT_LE(result.frames[t].inliers, 15);  // the 4 outliers are excluded (at most 1 lucky)
  }
  EXPECT_LT(worst_rotation_deg, 2.0);
  EXPECT_LT(worst_translation_m, 0.010);
  EXPECT_LT(result.e_mean, 1.0);
  std::cout << "[noise 0.3 px + 22% outliers] worst rotation " << worst_rotation_deg
            << " deg, worst centroid error " << worst_translation_m * 1000 << " mm, e_mean "
            << result.e_mean << " px\n";
}

TEST(RigidVerifier, NoiseThatLeavesThePoseLooseIsNotVerified) {
  // The same object under 1 px noise: depth along the optical axis is then determined only to
  // about 10 mm (one sigma; errors up to 23.5 mm were measured), beyond the gate's tolerance.
  // The frames are named ill-conditioned and the candidate is not accepted, although every
  // frame reprojects at ~1 px.
  const auto anchors = object_anchors(11);
  const auto truth = trajectory(60, 90.0 * M_PI / 180.0, {0.1, 0.05, 0.2});
  const auto result = verify_candidate("noisy", anchors, tracks_with_outliers(anchors, truth, 1.0),
                                       camera(), gated());
  EXPECT_FALSE(result.accepted);
  int ill = 0;
  for (const auto& f : result.frames) {
    if (f.fault != FrameFault::ill_conditioned) continue;
    ++ill;
    EXPECT_GT(f.translation_std_mm, 5.0);
    EXPECT_LT(f.reprojection_error_px, 2.0);
  }
  EXPECT_GT(ill, 40);
}

TEST(RigidVerifier, NonRigidPartMotionIsRejected) {
  // Two parts follow different rigid motions: no single SE(3) explains the tracks.
  const auto anchors = object_anchors(3);
  const Tracks tracks = three_part_tracks(anchors);
  const auto result = verify_candidate("nonrigid", anchors, tracks, camera(), defaults());
  EXPECT_FALSE(result.accepted);
  EXPECT_LT(result.r_valid, 0.8);
}

// A smooth bend: the anchors on either side of the object's middle turn apart by up to
// `bend_deg` (about the vertical axis through the object centre) on top of a rigid motion. Every
// anchor stays within the RANSAC threshold, so one pose fits all of them with small residuals
// and, on a large object, a small pose spread: only the split rule sees that it bends.
Tracks bent_tracks(const AnchorSet& anchors, const std::vector<Pose>& rigid, double bend_deg) {
  const auto K = camera();
  const Eigen::Vector3d pivot(0, 0, 0.8);
  Tracks tracks(static_cast<int>(rigid.size()), static_cast<int>(anchors.size()));
  for (int t = 0; t < tracks.frames; ++t) {
    const double s = static_cast<double>(t) / (tracks.frames - 1);
    for (int k = 0; k < tracks.anchors; ++k) {
      const Eigen::Vector3d& p = anchors[static_cast<size_t>(k)].p_camera;
      const double side = p.x() < 0 ? -1.0 : 1.0;
      const Eigen::Matrix3d R =
          Eigen::AngleAxisd(side * s * bend_deg * M_PI / 180.0, Eigen::Vector3d::UnitY())
              .toRotationMatrix();
      tracks.at(t, k) = K.project(rigid[static_cast<size_t>(t)] * (pivot + R * (p - pivot)));
      tracks.alpha(t, k) = 1.0;
    }
  }
  return tracks;
}

// 60 anchors over a 20 cm object 0.8 m away: a pose well determined even with small residuals.
AnchorSet large_object_anchors(uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-0.1, 0.1);
  AnchorSet anchors;
  for (int i = 0; i < 60; ++i) {
    Anchor a;
    a.id = i;
    a.part = "body";
    a.p_camera = {u(rng), u(rng), 0.8 + 0.5 * u(rng)};
    a.uv = camera().project(a.p_camera);
    anchors.push_back(a);
  }
  return anchors;
}

TEST(RigidVerifier, ASmoothBendThatOnePoseFitsIsNonRigidToTheSplitRule) {
  const auto anchors = large_object_anchors(11);
  const auto truth = trajectory(40, 0.3, {0.04, 0.0, 0.02});
  const Tracks tracks = bent_tracks(anchors, truth, 5.0);
  VerifyParams without = gated();
  without.split_check = false;
  const auto loose = verify_candidate("bent", anchors, tracks, camera(), without);
  const auto& last = loose.frames.back();
  std::cout << "[bend] without the split rule: " << (loose.accepted ? "accepted" : "rejected")
            << ", e_mean " << loose.e_mean << " px, last frame "
            << rotation_distance(last.dT_camera, truth.back()) * 180 / M_PI << " deg / "
            << centroid_error_m(anchors, last.dT_camera, truth.back()) * 1000 << " mm off\n";
  ASSERT_TRUE(loose.accepted) << loose.reject_reason.value_or("");
  const auto result = verify_candidate("bent", anchors, tracks, camera(), gated());
  EXPECT_FALSE(result.accepted);
  EXPECT_NE(invalid_frame_summary(result.frames).find("nonrigid"), std::string::npos)
      << invalid_frame_summary(result.frames);
  // The same rigid motion without the bend passes the split rule.
  const auto rigid = verify_candidate("rigid", anchors, project(anchors, truth), camera(), gated());
  EXPECT_TRUE(rigid.accepted) << rigid.reject_reason.value_or("");
}

TEST(RigidVerifier, LongOcclusionIsRejectedByLInvalid) {
  const auto anchors = object_anchors(5);
  Tracks tracks = project(anchors, trajectory(60, 0.5, {0.05, 0, 0}));
  for (int t = 20; t < 35; ++t)  // 15 frames with only 3 visible anchors
    for (int k = 3; k < 18; ++k) tracks.alpha(t, k) = 0.0;
  auto params = defaults();
  params.eta_valid = 0.5;  // so that only L_invalid can reject
  const auto result = verify_candidate("occluded", anchors, tracks, camera(), params);
  EXPECT_EQ(result.L_invalid, 15);
  EXPECT_FALSE(result.accepted);
  ASSERT_TRUE(result.reject_reason.has_value());
  EXPECT_NE(result.reject_reason->find("L_invalid 15 >= L_max 10"), std::string::npos);
  EXPECT_EQ(result.frames[25].invalid_reason, "too few visible anchors");
  // A short occlusion is tolerated and filled by interpolation, marked non-verified.
  Tracks short_gap = project(anchors, trajectory(60, 0.5, {0.05, 0, 0}));
  for (int t = 20; t < 24; ++t)
    for (int k = 3; k < 18; ++k) short_gap.alpha(t, k) = 0.0;
  const auto tolerated = verify_candidate("short", anchors, short_gap, camera(), defaults());
  ASSERT_TRUE(tolerated.accepted);
  const auto motion = selected_motion(tolerated, Pose::Identity(), 9, 2);
  EXPECT_FALSE(motion[21].verified);
  EXPECT_TRUE(motion[30].verified);
}

TEST(RigidVerifier, AFrameWithTooFewOfAllAnchorsVisibleLostThemAndIsNotAReprojectionFault) {
  const auto anchors = object_anchors(5);
  Tracks tracks = project(anchors, trajectory(30, 0.3, {0.03, 0, 0}));
  const int K = static_cast<int>(anchors.size());
  for (int k = 6; k < K; ++k) tracks.alpha(12, k) = 0.0;  // 6 of 18 seen: under half of them
  const auto result = verify_candidate("partly_lost", anchors, tracks, camera(), defaults());
  EXPECT_FALSE(result.frames[12].valid);
  EXPECT_EQ(result.frames[12].visible, 6);
  EXPECT_EQ(result.frames[12].fault, FrameFault::lost_anchors);
  EXPECT_EQ(result.frames[12].invalid_reason, "too few visible anchors among all anchors");
  EXPECT_TRUE(result.frames[11].valid);
}

TEST(RigidVerifier, AnchorSurvivalIsTheVisibleFractionAveragedOverFrames) {
  // 60 frames of 18 anchors: 15 hidden (alpha 0) in frames 20..34 and one projected outside
  // the image in frames 40..59 -> (60*18 - 15*15 - 20) / (60*18) survive.
  const auto anchors = object_anchors(5);
  Tracks tracks = project(anchors, trajectory(60, 0.5, {0.05, 0, 0}));
  for (int t = 20; t < 35; ++t)
    for (int k = 3; k < 18; ++k) tracks.alpha(t, k) = 0.0;
  for (int t = 40; t < 60; ++t) tracks.at(t, 0) = {-30.0, 100.0};
  const auto result = verify_candidate("partly hidden", anchors, tracks, camera(), defaults());
  EXPECT_NEAR(result.anchor_survival, (60.0 * 18 - 15 * 15 - 20) / (60.0 * 18), 1e-12);
  EXPECT_EQ(result.frames[0].visible, 18);
  EXPECT_EQ(result.frames[25].visible, 3);
  EXPECT_EQ(result.frames[50].visible, 17);
  // result.json keeps it (and a file without it reads as not measured).
  VerificationResult whole;
  whole.candidates.push_back(result);
  nlohmann::json j = to_json(whole);
  EXPECT_DOUBLE_EQ(verification_result_from_json(j, "test").candidates[0].anchor_survival,
                   result.anchor_survival);
  EXPECT_EQ(verification_result_from_json(j, "test").candidates[0].frames[25].visible, 3);
  j["candidates"][0].erase("anchor_survival");
  EXPECT_TRUE(std::isnan(verification_result_from_json(j, "test").candidates[0].anchor_survival));
}

TEST(RigidVerifier, FilterOffAcceptsWhatTheFilterRejects) {
  const auto anchors = object_anchors(3);
  const Tracks tracks = three_part_tracks(anchors);
  auto params = defaults();
  params.filter = false;
  const auto corrupted = verify_candidate("corrupted", anchors, tracks, camera(), params);
  const auto clean = verify_candidate(
      "clean", anchors, project(anchors, trajectory(40, 0.6, {0.05, 0, 0})), camera(), params);
  EXPECT_TRUE(corrupted.accepted);
  EXPECT_EQ(select_candidate({corrupted, clean}, params), 0);
  params.filter = true;
  const auto filtered = verify_candidate("corrupted", anchors, tracks, camera(), params);
  const auto clean_on = verify_candidate(
      "clean", anchors, project(anchors, trajectory(40, 0.6, {0.05, 0, 0})), camera(), params);
  EXPECT_FALSE(filtered.accepted);
  EXPECT_TRUE(clean_on.accepted);
  EXPECT_EQ(select_candidate({filtered, clean_on}, params), 1);
}

TEST(RigidVerifier, P3pAndOpenCvRansacGiveTheSameVerdicts) {
  // The same rules on a rigid candidate with noise and outliers, a non-rigid one and an
  // occluded one: p3p and opencv_epnp agree on every frame's validity and inlier count; the
  // candidates' e_mean agree within 0.01 px (stated tolerance: both refine the same inliers).
  const auto anchors = object_anchors(11);
  Tracks noisy = project(anchors, trajectory(40, 1.0, {0.1, 0.05, 0.2}));
  std::mt19937_64 rng(8);
  std::normal_distribution<double> noise(0.0, 1.0);
  for (int t = 0; t < noisy.frames; ++t) {
    for (int k = 0; k < noisy.anchors; ++k)
      noisy.at(t, k) += Eigen::Vector2d(noise(rng), noise(rng));
    for (int k : {2, 9, 15}) noisy.at(t, k) += Eigen::Vector2d(30.0 + t, -40.0);
  }
  Tracks occluded = project(anchors, trajectory(40, 0.5, {0.05, 0, 0}));
  for (int t = 10; t < 25; ++t)
    for (int k = 3; k < 18; ++k) occluded.alpha(t, k) = 0.0;
  auto p3p = defaults();
  auto epnp = defaults();
  epnp.ransac_solver = RansacSolver::opencv_epnp;
  for (const Tracks* tracks : {&noisy, &occluded}) {
    const auto a = verify_candidate("a", anchors, *tracks, camera(), p3p);
    const auto b = verify_candidate("b", anchors, *tracks, camera(), epnp);
    EXPECT_EQ(a.accepted, b.accepted);
    EXPECT_NEAR(a.e_mean, b.e_mean, 0.01);
    ASSERT_EQ(a.frames.size(), b.frames.size());
    for (size_t t = 0; t < a.frames.size(); ++t) {
      EXPECT_EQ(a.frames[t].valid, b.frames[t].valid) << t;
      EXPECT_EQ(a.frames[t].inliers, b.frames[t].inliers) << t;
    }
  }
  const auto nonrigid = three_part_tracks(object_anchors(3));
  const auto a = verify_candidate("a", object_anchors(3), nonrigid, camera(), p3p);
  const auto b = verify_candidate("b", object_anchors(3), nonrigid, camera(), epnp);
  EXPECT_FALSE(a.accepted);
  EXPECT_FALSE(b.accepted);
  EXPECT_NEAR(a.r_valid, b.r_valid, 0.051);  // at most 2 of 40 frames decided otherwise
}

TEST(RigidVerifier, EarlyRejectStopsAHopelessCandidateAndSaysSo) {
  const auto anchors = object_anchors(5);
  Tracks tracks = project(anchors, trajectory(60, 0.5, {0.05, 0, 0}));
  for (int t = 20; t < 35; ++t)
    for (int k = 3; k < 18; ++k) tracks.alpha(t, k) = 0.0;
  auto params = defaults();
  const auto full = verify_candidate("occluded", anchors, tracks, camera(), params);
  params.early_reject = true;
  const auto early = verify_candidate("occluded", anchors, tracks, camera(), params);
  EXPECT_FALSE(full.accepted);
  EXPECT_EQ(full.frames.size(), 60u);
  EXPECT_FALSE(early.accepted);
  // L_max = 10 invalid frames in a row from frame 20 on: stopped after frame 30.
  EXPECT_EQ(early.frames.size(), 30u);
  ASSERT_TRUE(early.reject_reason.has_value());
  EXPECT_EQ(early.reject_reason->rfind("stopped early after frame 30 of 60", 0), 0u)
      << *early.reject_reason;
  EXPECT_NE(early.reject_reason->find("L_invalid 10 >= L_max 10"), std::string::npos);
  EXPECT_NEAR(early.e_mean, full.e_mean, 1e-6);  // noise-free: both ~0 over their valid frames
  // An acceptable candidate runs to its end.
  const auto clean = verify_candidate(
      "clean", anchors, project(anchors, trajectory(60, 0.5, {0.05, 0, 0})), camera(), params);
  EXPECT_TRUE(clean.accepted);
  EXPECT_EQ(clean.frames.size(), 60u);
}

TEST(RigidVerifier, RansacSolverComesFromTheConfig) {
  Config config;
  EXPECT_EQ(VerifyParams::from_config(config).ransac_solver, RansacSolver::p3p);
  config.set("verify.ransac_solver=opencv_epnp");
  EXPECT_EQ(VerifyParams::from_config(config).ransac_solver, RansacSolver::opencv_epnp);
  config.set("verify.ransac_solver=lmeds");
  try {
    VerifyParams::from_config(config);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("verify.ransac_solver"), std::string::npos);
  }
}

// A box top seen from the camera: `n` anchors on a `width` x 0.75 `width` face tilted 20 deg
// towards the camera, 1 mm out of plane (depth noise), `distance` ahead.
AnchorSet box_top_anchors(int n, double width, double distance, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  const Eigen::Matrix3d tilt = Eigen::AngleAxisd(0.35, Eigen::Vector3d::UnitX()).toRotationMatrix();
  AnchorSet anchors;
  for (int i = 0; i < n; ++i) {
    Anchor a;
    a.id = i;
    a.part = "top";
    a.p_camera = Eigen::Vector3d(0.02, 0.03, distance) +
                 tilt * Eigen::Vector3d(width * u(rng), 0.75 * width * u(rng), 0.002 * u(rng));
    a.uv = camera().project(a.p_camera);
    anchors.push_back(a);
  }
  return anchors;
}

// Lift by 6 cm (up in the image) and tilt by `tilt_deg` about an axis in the face, eased.
std::vector<Pose> lift_and_tilt(const AnchorSet& anchors, int frames, double tilt_deg) {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const auto& a : anchors) c += a.p_camera / static_cast<double>(anchors.size());
  const Eigen::Vector3d axis =
      Eigen::AngleAxisd(0.35, Eigen::Vector3d::UnitX()) * Eigen::Vector3d(1, 0.3, 0).normalized();
  std::vector<Pose> poses;
  for (int t = 0; t < frames; ++t) {
    double s = static_cast<double>(t) / (frames - 1);
    s = 3 * s * s - 2 * s * s * s;
    Pose T = Pose::Identity();
    T.linear() = Eigen::AngleAxisd(s * tilt_deg * M_PI / 180.0, axis).toRotationMatrix();
    T.translation() = c - T.linear() * c + s * Eigen::Vector3d(0.0, -0.06, -0.02);
    poses.push_back(T);
  }
  return poses;
}

// Projected tracks with `noise_px` Gaussian noise; anchors 0-2 lost from frame 46 on.
Tracks noisy_box_top_tracks(const AnchorSet& anchors, const std::vector<Pose>& truth,
                            double noise_px, uint64_t seed) {
  Tracks tracks = project(anchors, truth);
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, noise_px);
  for (int t = 0; t < tracks.frames; ++t)
    for (int k = 0; k < tracks.anchors; ++k) {
      tracks.at(t, k) += Eigen::Vector2d(noise(rng), noise(rng));
      if (t > 45 && k < 3) tracks.alpha(t, k) = 0.0;
    }
  return tracks;
}

// Worst rotation (deg) and centroid (mm) error of the candidate's valid frames and of its
// smoothed motion at the last frame.
struct MotionErrors {
  double frame_deg = 0.0, frame_mm = 0.0, final_deg = 0.0, final_mm = 0.0;
};
MotionErrors motion_errors(const AnchorSet& anchors, const CandidateResult& result,
                           const std::vector<Pose>& truth) {
  MotionErrors e;
  for (const auto& f : result.frames) {
    if (!f.valid) continue;
    const Pose& T = truth[static_cast<size_t>(f.t)];
    e.frame_deg = std::max(e.frame_deg, rotation_distance(f.dT_camera, T) * 180.0 / M_PI);
    e.frame_mm = std::max(e.frame_mm, centroid_error_m(anchors, f.dT_camera, T) * 1000.0);
  }
  if (result.accepted) {
    const auto motion = selected_motion(result, Pose::Identity(), 9, 2);
    e.final_deg = rotation_distance(motion.back().dT_base, truth.back()) * 180.0 / M_PI;
    e.final_mm = centroid_error_m(anchors, motion.back().dT_base, truth.back()) * 1000.0;
  }
  return e;
}

TEST(RigidVerifier, FewNearlyCoplanarAnchorsNeverVerifyAWrongMotion) {
  // The box-top case: 10 anchors on a 12 x 9 cm face 0.9 m away, lifted and tilted 43 deg
  // over 60 frames, 3 anchors lost for the last 14 frames, 0.3 px tracking noise. Every frame
  // reprojects at ~0.3 px, yet the pose is determined only to degrees: without the
  // conditioning rule the candidate was accepted with frames 3.4 deg / 9.6 mm off. Now each
  // such frame is invalid and named ill-conditioned, and the candidate is not accepted.
  const auto anchors = box_top_anchors(10, 0.12, 0.9, 1);
  const auto truth = lift_and_tilt(anchors, 60, 43.0);
  const auto result = verify_candidate(
      "box top", anchors, noisy_box_top_tracks(anchors, truth, 0.3, 1), camera(), gated());
  const MotionErrors e = motion_errors(anchors, result, truth);
  if (result.accepted) {
    EXPECT_LT(e.frame_deg, 2.0);
    EXPECT_LT(e.frame_mm, 10.0);
    EXPECT_LT(e.final_deg, 2.0);
    EXPECT_LT(e.final_mm, 10.0);
  }
  EXPECT_FALSE(result.accepted);
  EXPECT_LT(result.e_mean, 0.5);  // the residual alone would have passed
  const auto ill = std::count_if(result.frames.begin(), result.frames.end(), [](const auto& f) {
    return f.fault == FrameFault::ill_conditioned;
  });
  EXPECT_GT(ill, 10);
  // Without the rule the spread is still measured: the same frames report it.
  const auto paper_rules = verify_candidate(
      "box top", anchors, noisy_box_top_tracks(anchors, truth, 0.3, 1), camera(), ungated());
  int loose = 0;
  for (const auto& f : paper_rules.frames) loose += f.valid && f.rotation_std_deg > 1.0 ? 1 : 0;
  EXPECT_GT(loose, 10);
  for (const auto& f : result.frames)
    if (f.fault == FrameFault::ill_conditioned) {
      EXPECT_GT(std::max(f.rotation_std_deg / 1.0, f.translation_std_mm / 5.0), 1.0) << f.t;
      EXPECT_NE(f.invalid_reason.find("ill-conditioned"), std::string::npos);
    }
}

TEST(RigidVerifier, ALargerBoxTopNearbyIsVerifiedWithinTheTolerance) {
  // The same motion of a 24 x 18 cm face at 0.6 m: determined well enough to verify, and every
  // valid frame and the smoothed final pose are within 2 deg / 10 mm.
  const auto anchors = box_top_anchors(10, 0.24, 0.6, 1);
  const auto truth = lift_and_tilt(anchors, 60, 43.0);
  const auto result = verify_candidate(
      "box top", anchors, noisy_box_top_tracks(anchors, truth, 0.3, 1), camera(), gated());
  ASSERT_TRUE(result.accepted) << *result.reject_reason;
  const MotionErrors e = motion_errors(anchors, result, truth);
  EXPECT_LT(e.frame_deg, 2.0);
  EXPECT_LT(e.frame_mm, 10.0);
  EXPECT_LT(e.final_deg, 1.0);
  EXPECT_LT(e.final_mm, 5.0);
  for (const auto& f : result.frames)
    if (f.valid) {
      EXPECT_LE(f.rotation_std_deg, 1.0);
      EXPECT_LE(f.translation_std_mm, 5.0);
    }
}

TEST(RigidVerifier, PixelThresholdsScaleWithTheImageWidth) {
  // The same scene seen at 1280x960: pixel residuals double, and so do the thresholds, so the
  // verdicts and the poses are the same; at 320x240 a residual that passes at 640 fails.
  const auto anchors = object_anchors(7);
  const auto truth = trajectory(40, 0.8, {0.05, 0.02, 0.05});
  Tracks tracks = project(anchors, truth);
  std::mt19937_64 rng(2);
  std::normal_distribution<double> noise(0.0, 0.5);
  for (int t = 0; t < tracks.frames; ++t)
    for (int k = 0; k < tracks.anchors; ++k) tracks.at(t, k) += Eigen::Vector2d(noise(rng), 0.0);
  const Intrinsics big = camera().scaled_to(1280, 960);
  Tracks doubled = tracks;
  for (int t = 0; t < tracks.frames; ++t)
    for (int k = 0; k < tracks.anchors; ++k)
      doubled.at(t, k) = 2.0 * (tracks.at(t, k) + Eigen::Vector2d(0.5, 0.5)) -
                         Eigen::Vector2d(0.5, 0.5);  // pixel centres at integers
  const auto at640 = verify_candidate("640", anchors, tracks, camera(), defaults());
  const auto at1280 = verify_candidate("1280", anchors, doubled, big, defaults());
  ASSERT_TRUE(at640.accepted) << *at640.reject_reason;
  ASSERT_TRUE(at1280.accepted) << *at1280.reject_reason;
  EXPECT_NEAR(at1280.e_mean, 2.0 * at640.e_mean, 1e-6);
  for (size_t t = 0; t < at640.frames.size(); ++t) {
    EXPECT_EQ(at640.frames[t].valid, at1280.frames[t].valid);
    EXPECT_LT(rotation_distance(at640.frames[t].dT_camera, at1280.frames[t].dT_camera), 1e-6);
  }
  const VerifyParams scaled = defaults().at_image_width(320);
  EXPECT_DOUBLE_EQ(scaled.eps_mean_px, 2.5);
  EXPECT_DOUBLE_EQ(scaled.eps_max_px, 6.0);
  EXPECT_DOUBLE_EQ(scaled.ransac_threshold_px, 4.0);
  EXPECT_DOUBLE_EQ(scaled.pose_noise_floor_px, 0.05);
}

TEST(RigidVerifier, FrameFaultsAndPoseSpreadRoundTripThroughResultJson) {
  const auto anchors = box_top_anchors(10, 0.12, 0.9, 1);
  const auto truth = lift_and_tilt(anchors, 60, 43.0);
  VerificationResult whole;
  whole.candidates.push_back(verify_candidate(
      "box top", anchors, noisy_box_top_tracks(anchors, truth, 0.3, 1), camera(), gated()));
  const nlohmann::json j = to_json(whole);
  const auto& frames = whole.candidates[0].frames;
  const auto back = verification_result_from_json(j, "test").candidates[0].frames;
  ASSERT_EQ(back.size(), frames.size());
  for (size_t t = 0; t < frames.size(); ++t) {
    EXPECT_EQ(back[t].fault, frames[t].fault) << t;
    EXPECT_EQ(back[t].invalid_reason, frames[t].invalid_reason);
    if (std::isfinite(frames[t].rotation_std_deg)) {
      EXPECT_DOUBLE_EQ(back[t].rotation_std_deg, frames[t].rotation_std_deg);
    }
    // An invalid frame has no reprojection error (null), never a perfect-looking 0.
    if (!frames[t].valid) {
      EXPECT_TRUE(j["candidates"][0]["frames"][t]["e"].is_null());
    }
  }
  EXPECT_NE(invalid_frame_summary(frames).find("ill_conditioned"), std::string::npos);
  EXPECT_EQ(j["candidates"][0]["frames"][50]["fault"], to_string(frames[50].fault));
}

TEST(RigidVerifier, AVideoThatDoesNotStartAtTheObservationIsRejected) {
  // Every frame of the video shows the object 8 cm lower than the observation does (a video
  // framed differently from the camera): a rigid motion, but one that starts with a jump.
  const auto anchors = object_anchors(7);
  auto truth = trajectory(40, 0.5, {0.05, 0.0, 0.0});
  const auto clean =
      verify_candidate("clean", anchors, project(anchors, truth), camera(), defaults());
  ASSERT_TRUE(clean.accepted) << *clean.reject_reason;
  const Pose offset = make_pose({0.0, 0.08, 0.0}, Eigen::Quaterniond::Identity());
  for (auto& T : truth) T = offset * T;
  const auto shifted =
      verify_candidate("shifted", anchors, project(anchors, truth), camera(), defaults());
  EXPECT_TRUE(shifted.frames[0].valid);
  EXPECT_FALSE(shifted.accepted);
  ASSERT_TRUE(shifted.reject_reason.has_value());
  EXPECT_NE(shifted.reject_reason->find("does not start at O0"), std::string::npos)
      << *shifted.reject_reason;
  EXPECT_NE(shifted.reject_reason->find("80 mm"), std::string::npos) << *shifted.reject_reason;
}

TEST(RigidVerifier, AVideoWhoseFrameZeroCannotBeVerifiedIsRejected) {
  // The same jump, hidden: every anchor is lost in frame 0 (e.g. tracking from the observation
  // into a video framed differently fails there), and from frame 1 on the shifted motion fits.
  // Only frame 0 ties the motion to the observation, so without it the jump goes unseen.
  const auto anchors = object_anchors(7);
  auto truth = trajectory(40, 0.5, {0.05, 0.0, 0.0});
  const Pose offset = make_pose({0.0, 0.08, 0.0}, Eigen::Quaterniond::Identity());
  for (auto& T : truth) T = offset * T;
  Tracks tracks = project(anchors, truth);
  for (int k = 0; k < tracks.anchors; ++k) tracks.alpha(0, k) = 0.0;
  const auto hidden = verify_candidate("hidden", anchors, tracks, camera(), defaults());
  EXPECT_FALSE(hidden.frames[0].valid);
  EXPECT_TRUE(hidden.frames[1].valid);
  EXPECT_GE(hidden.r_valid, 0.95) << "every other gate rule is met";
  EXPECT_FALSE(hidden.accepted);
  ASSERT_TRUE(hidden.reject_reason.has_value());
  EXPECT_NE(hidden.reject_reason->find("frame 0 is invalid"), std::string::npos)
      << *hidden.reject_reason;
}

TEST(RigidVerifier, CollinearAnchorsAreDegenerate) {
  std::vector<Eigen::Vector3d> line;
  for (int i = 0; i < 8; ++i) line.emplace_back(0.01 * i, 0.002 * i, 0.8);
  EXPECT_TRUE(nearly_collinear(line, 0.005));
  line.emplace_back(0.0, 0.05, 0.8);
  line.emplace_back(0.03, -0.05, 0.82);
  EXPECT_FALSE(nearly_collinear(line, 0.005));
  EXPECT_TRUE(nearly_collinear({{0, 0, 1}, {1, 0, 1}}, 0.005));
}

}  // namespace
}  // namespace gv2r::core
