// Each artifact kind of the generated-video stand-in changes the video in its own way: a
// clean and a corrupted candidate of the same scene and seed (same motion) are decoded and
// compared frame by frame. (ctest runs each test in its own process: the fixture's output
// directories carry the process id.)

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <iostream>
#include <map>
#include <opencv2/imgproc.hpp>

#include "sim/twin/twin.hpp"
#include "sim/videogen/artifacts.hpp"
#include "sim/videogen/video_generator.hpp"
#include "tests/sim/twin_fixture.hpp"
#include "tests/sim/videogen_test_support.hpp"

namespace gv2r::sim {
namespace {

constexpr int kFrames = 12;

class VideoGenArtifacts : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    core::Config config;
    config.set("sim.image_width=160");
    config.set("sim.image_height=120");
    config.set("videogen.frames=" + std::to_string(kFrames));
    twin_ = std::make_shared<Twin>(
        TwinOptions::from_config(config, "delivery", LayoutLevel::kFixed, 2));
    const VideoGenOptions base = VideoGenOptions::from_config(config);
    auto render = [&](const std::string& label, std::vector<Artifact> artifacts) {
      VideoGenOptions options = base;
      options.forced_artifacts = std::move(artifacts);
      SimVideoGenerator generator(
          twin_, options,
          testing::fresh_output_dir("videogen_art_" + label + "_" + std::to_string(getpid())));
      const auto video = generator.draw(1).front();
      frames_[label] = testing::decode(video.video);
      gt_[label] = read_ground_truth(generator.ground_truth_dir(), video.name);
    };
    const int last = kFrames - 1;
    render("clean", {});
    render("drift", {testing::artifact(ArtifactKind::kDrift, 1.0, 1, last)});
    render("nonrigid", {testing::artifact(ArtifactKind::kNonRigid, 1.0, 1, last)});
    render("occlusion", {testing::artifact(ArtifactKind::kOcclusion, 1.0, 4, 8)});
    render("grow", {testing::artifact(ArtifactKind::kScale, 1.0, 1, last, "grow")});
    render("shrink", {testing::artifact(ArtifactKind::kScale, 1.0, 1, last, "shrink")});
    render("shake", {testing::artifact(ArtifactKind::kShake, 1.0, 1, last)});
    render("reversed",
           {testing::artifact(ArtifactKind::kWrongSemantics, 1.0, 1, last, "reversed")});
    render("teleport", {testing::artifact(ArtifactKind::kTeleport, 1.0, 6, last)});
    render("through_table", {testing::artifact(ArtifactKind::kThroughTable, 1.0, 1, last)});
    render("vanish", {testing::artifact(ArtifactKind::kVanish, 1.0, 4, 8)});
    render("duplicate", {testing::artifact(ArtifactKind::kDuplicate, 1.0, 1, last)});
    render("identity", {testing::artifact(ArtifactKind::kIdentity, 1.0, 6, last)});
    // The object's mask in the clean video, frame by frame (rendered at the gt pose).
    const auto poses = testing::gt_poses(gt_["clean"]);
    for (const auto& T : poses)
      masks_.push_back(
          testing::object_mask(*twin_, testing::render_at(*twin_, "spatula", T), "spatula"));
    background_ = testing::render_at(*twin_, "spatula", poses[0], true).rgb;
  }
  static void TearDownTestSuite() {
    twin_.reset();
    for (const auto& [label, frames] : frames_)
      std::filesystem::remove_all(std::filesystem::path(GV2R_TEST_OUTPUT_DIR) /
                                  ("videogen_art_" + label + "_" + std::to_string(getpid())));
  }

  static cv::Mat changed(const std::string& label, int t, int threshold = 40) {
    return testing::changed(frames_[label][t], frames_["clean"][t], threshold);
  }
  /// Changed pixels outside the object's box grown by `margin`.
  static int changed_outside(const cv::Mat& change, int t, int margin) {
    cv::Rect box = cv::boundingRect(masks_[t]);
    box = cv::Rect(box.x - margin, box.y - margin, box.width + 2 * margin, box.height + 2 * margin);
    cv::Mat outside = change.clone();
    outside(box & cv::Rect(0, 0, change.cols, change.rows)).setTo(0);
    return cv::countNonZero(outside);
  }

  static std::shared_ptr<Twin> twin_;
  static std::map<std::string, std::vector<cv::Mat>> frames_;
  static std::map<std::string, nlohmann::json> gt_;
  static std::vector<cv::Mat> masks_;
  static cv::Mat background_;
};
std::shared_ptr<Twin> VideoGenArtifacts::twin_;
std::map<std::string, std::vector<cv::Mat>> VideoGenArtifacts::frames_;
std::map<std::string, nlohmann::json> VideoGenArtifacts::gt_;
std::vector<cv::Mat> VideoGenArtifacts::masks_;
cv::Mat VideoGenArtifacts::background_;

TEST_F(VideoGenArtifacts, SameMotionAndAnUnchangedFirstFrame) {
  for (const auto& [label, frames] : frames_) {
    ASSERT_EQ(frames.size(), static_cast<size_t>(kFrames)) << label;
    EXPECT_LT(testing::mean_abs_difference(frames[0], frames_["clean"][0]), 0.5) << label;
    if (label != "reversed" && label != "teleport" && label != "through_table") {
      EXPECT_EQ(gt_[label].at("motion"), gt_["clean"].at("motion")) << label;
    }
    EXPECT_EQ(gt_[label].at("clean").get<bool>(), label == "clean");
    EXPECT_EQ(gt_[label].at("wrong_semantics").get<bool>(),
              label == "reversed" || label == "identity")
        << label;
  }
}

TEST_F(VideoGenArtifacts, DriftAndNonRigidChangeOnlyTheObjectRegion) {
  for (const std::string label : {"drift", "nonrigid"}) {
    const int t = kFrames - 1;
    const cv::Mat change = changed(label, t, 20);
    const int inside = cv::countNonZero(change & masks_[t]);
    std::cout << "[" << label << "] frame " << t << ": " << inside << " of "
              << cv::countNonZero(masks_[t]) << " object pixels changed, "
              << changed_outside(changed(label, t), t, 8) << " pixels outside the object's box\n";
    EXPECT_GT(inside, 0.15 * cv::countNonZero(masks_[t])) << label;
    EXPECT_LE(changed_outside(changed(label, t), t, 8), 5) << label;
  }
  // Drift moves the texture of one part: the other part's pixels stay (almost) as they were.
  const int t = kFrames - 1;
  const RenderedFrame truth =
      testing::render_at(*twin_, "spatula", testing::gt_poses(gt_["clean"])[t]);
  const auto parts = twin_->part_masks(truth, "spatula");
  ASSERT_EQ(parts.size(), 2u);
  const cv::Mat change = changed("drift", t);
  std::vector<double> fraction;
  for (const auto& p : parts) {
    cv::Mat core;
    cv::erode(p.mask, core, cv::Mat(), cv::Point(-1, -1), 2);
    fraction.push_back(static_cast<double>(cv::countNonZero(change & core)) /
                       std::max(1, cv::countNonZero(core)));
  }
  EXPECT_LT(std::min(fraction[0], fraction[1]), 0.05);
}

TEST_F(VideoGenArtifacts, OcclusionCoversTheObjectOnlyInItsFrames) {
  for (int t = 1; t < kFrames; ++t) {
    const cv::Mat change = changed("occlusion", t);
    const double covered =
        static_cast<double>(cv::countNonZero(change & masks_[t])) / cv::countNonZero(masks_[t]);
    if (t >= 4 && t <= 8) {
      EXPECT_GT(covered, 0.6) << "frame " << t;
      // Skin coloured where it covers: red > green > blue (BGR order).
      const cv::Scalar mean = cv::mean(frames_["occlusion"][t], change);
      EXPECT_GT(mean[2], mean[1]);
      EXPECT_GT(mean[1], mean[0]);
    } else {
      EXPECT_LT(covered, 0.02) << "frame " << t;  // mp4 residue only
    }
  }
}

TEST_F(VideoGenArtifacts, ScaleGrowsOrShrinksTheObjectsImage) {
  const int t = kFrames - 1;
  const auto area = [&](const std::string& label) {
    return cv::countNonZero(testing::changed(frames_[label][t], background_, 40));
  };
  const double grow = static_cast<double>(area("grow")) / area("clean");
  const double shrink = static_cast<double>(area("shrink")) / area("clean");
  std::cout << "[scale] object image area x" << grow << " (grow), x" << shrink << " (shrink); "
            << "scale 1 +- 0.35 at severity 1\n";
  EXPECT_NEAR(grow, 1.35 * 1.35, 0.3);
  EXPECT_NEAR(shrink, 0.65 * 0.65, 0.15);
}

TEST_F(VideoGenArtifacts, ShakeMovesTheWholeImage) {
  double largest = 0;
  for (int t = 1; t < kFrames; ++t) {
    cv::Mat a, b;
    cv::cvtColor(frames_["clean"][t], a, cv::COLOR_BGR2GRAY);
    cv::cvtColor(frames_["shake"][t], b, cv::COLOR_BGR2GRAY);
    a.convertTo(a, CV_64F);
    b.convertTo(b, CV_64F);
    const cv::Point2d shift = cv::phaseCorrelate(a, b);
    largest = std::max(largest, cv::norm(shift));
    EXPECT_LT(cv::norm(shift), 8.0 * 160 / 640 * 1.5) << "frame " << t;
    // Away from the object too.
    EXPECT_GT(changed_outside(changed("shake", t, 20), t, 8), 0) << "frame " << t;
  }
  std::cout << "[shake] largest global shift " << largest << " px (at most 2 px at 160 px)\n";
  EXPECT_GT(largest, 0.8);
}

TEST_F(VideoGenArtifacts, WrongSemanticsTurnsTheMotionAboutTheVertical) {
  const auto clean = testing::gt_poses(gt_["clean"]);
  const auto reversed = testing::gt_poses(gt_["reversed"]);
  EXPECT_TRUE(gt_["reversed"].at("wrong_semantics").get<bool>());
  const Eigen::Vector3d p0 = clean[0].translation();
  for (int t = 0; t < kFrames; ++t) {
    const Eigen::Vector3d d = clean[t].translation() - p0, r = reversed[t].translation() - p0;
    EXPECT_NEAR(r.x(), -d.x(), 1e-9);
    EXPECT_NEAR(r.y(), -d.y(), 1e-9);
    EXPECT_NEAR(r.z(), d.z(), 1e-9);
    // Rigid: the same rotation angle per frame.
    EXPECT_NEAR(core::rotation_distance(reversed[t], reversed[0]),
                core::rotation_distance(clean[t], clean[0]), 1e-9);
  }
  EXPECT_GT((clean.back().translation() - p0).head<2>().norm(), 0.05);
  EXPECT_GT(testing::mean_abs_difference(frames_["reversed"].back(), frames_["clean"].back()), 1.0);
}

TEST_F(VideoGenArtifacts, ATeleportDisplacesTheObjectAtOnceAndSinkingGrowsIntoTheTable) {
  const auto clean = testing::gt_poses(gt_["clean"]);
  const auto teleport = testing::gt_poses(gt_["teleport"]);
  const auto sinking = testing::gt_poses(gt_["through_table"]);
  for (int t = 0; t < kFrames; ++t) {
    const Eigen::Vector3d jump = teleport[t].translation() - clean[t].translation();
    if (t < 6) {
      EXPECT_LT(jump.norm(), 1e-12) << "frame " << t;
    } else {
      EXPECT_NEAR(jump.head<2>().norm(), 0.12, 1e-9) << "frame " << t;  // severity 1
      EXPECT_NEAR(jump.z(), 0.0, 1e-12);
    }
    EXPECT_NEAR(core::rotation_distance(teleport[t], clean[t]), 0.0, 1e-12);
    const Eigen::Vector3d sink = sinking[t].translation() - clean[t].translation();
    EXPECT_NEAR(sink.head<2>().norm(), 0.0, 1e-12);
    EXPECT_NEAR(sink.z(), t == 0 ? 0.0 : -0.10 * t / (kFrames - 1), 1e-9) << "frame " << t;
  }
  // The image shows the jump: the object's image is where the clean one is until frame 5 and
  // displaced from frame 6 on.
  const auto centroid = [&](const std::string& label, int t) {
    const cv::Moments m = cv::moments(testing::changed(frames_[label][t], background_, 40), true);
    return cv::Point2d(m.m10 / m.m00, m.m01 / m.m00);
  };
  EXPECT_LT(cv::norm(centroid("teleport", 5) - centroid("clean", 5)), 1.0);
  EXPECT_GT(cv::norm(centroid("teleport", 6) - centroid("clean", 6)), 10.0);
}

TEST_F(VideoGenArtifacts, VanishShowsTheBackgroundInItsFramesOnly) {
  for (int t = 1; t < kFrames; ++t) {
    // Of the object's pixels in the clean video, how many still differ from the empty scene.
    const cv::Mat shown = testing::changed(frames_["vanish"][t], background_, 40) & masks_[t];
    const double gone =
        1.0 - static_cast<double>(cv::countNonZero(shown)) / cv::countNonZero(masks_[t]);
    const cv::Mat change = changed("vanish", t);
    const double object_changed =
        static_cast<double>(cv::countNonZero(change & masks_[t])) / cv::countNonZero(masks_[t]);
    if (t >= 4 && t <= 8) {
      EXPECT_GT(gone, 0.95) << "frame " << t;  // the frame shows the empty scene there
    } else {
      EXPECT_LT(object_changed, 0.02) << "frame " << t;
    }
  }
}

TEST_F(VideoGenArtifacts, DuplicateAddsASecondObjectBesideIt) {
  const int t = kFrames - 1;
  const cv::Mat change = changed("duplicate", t);
  const int outside = changed_outside(change, t, 2);
  const int object = cv::countNonZero(masks_[t]);
  std::cout << "[duplicate] " << outside << " pixels changed outside the object (object " << object
            << ")\n";
  EXPECT_GT(outside, 0.5 * object);
  EXPECT_LT(outside, 1.5 * object);
  // The object itself is where it was.
  EXPECT_LT(static_cast<double>(cv::countNonZero(change & masks_[t])) / object, 0.3);
}

TEST_F(VideoGenArtifacts, IdentityTurnsTheObjectsColourFromItsFrameOn) {
  for (int t = 1; t < kFrames; ++t) {
    cv::Mat inner;
    cv::erode(masks_[t], inner, cv::Mat(), cv::Point(-1, -1), 1);
    const double diff =
        cv::norm(cv::mean(frames_["identity"][t], inner) - cv::mean(frames_["clean"][t], inner));
    if (t >= 6) {
      EXPECT_GT(diff, 30.0) << "frame " << t;
    } else {
      EXPECT_LT(diff, 3.0) << "frame " << t;
    }
    EXPECT_LE(changed_outside(changed("identity", t), t, 3), 5) << "frame " << t;
  }
}

}  // namespace
}  // namespace gv2r::sim
