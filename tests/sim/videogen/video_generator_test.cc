// The generated-video stand-in writes what the pipeline and the evaluation read, never
// changes the twin, and is deterministic per seed.

#include "sim/videogen/video_generator.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <iostream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "core/common/error.hpp"
#include "core/io/json_file.hpp"
#include "sim/twin/twin.hpp"
#include "tests/sim/twin_fixture.hpp"
#include "tests/sim/videogen_test_support.hpp"

namespace gv2r::sim {
namespace {
namespace fs = std::filesystem;

core::Config small_config(int frames = 16) {
  core::Config config;
  config.set("sim.image_width=160");
  config.set("sim.image_height=120");
  config.set("videogen.frames=" + std::to_string(frames));
  return config;
}

std::shared_ptr<Twin> make_twin(const core::Config& config, const std::string& task = "pouring") {
  return std::make_shared<Twin>(TwinOptions::from_config(config, task, LayoutLevel::kFixed, 1));
}

TEST(SimVideoGenerator, WritesVideosMonoDepthAndGroundTruthSeparately) {
  const core::Config config = small_config();
  auto twin = make_twin(config);
  const fs::path out = testing::fresh_output_dir("videogen_files");
  SimVideoGenerator generator(twin, VideoGenOptions::from_config(config), out);
  EXPECT_NE(generator.describe().find("stand-in"), std::string::npos);
  const auto first = generator.draw(2);
  const auto second = generator.draw(1);
  ASSERT_EQ(first.size(), 2u);
  ASSERT_EQ(second.size(), 1u);
  EXPECT_EQ(first[0].name, "c0");
  EXPECT_EQ(first[1].name, "c1");
  EXPECT_EQ(second[0].name, "c2");
  EXPECT_EQ(generator.drawn(), 3u);
  // candidates/ holds only the videos: the pipeline never sees ground truth.
  int files = 0;
  for (const auto& entry : fs::directory_iterator(out / "candidates")) {
    ++files;
    EXPECT_EQ(entry.path().extension(), ".mp4") << entry.path();
  }
  EXPECT_EQ(files, 3);
  for (const auto& c : first) {
    cv::VideoCapture capture(c.video.string());
    ASSERT_TRUE(capture.isOpened()) << c.video;
    EXPECT_EQ(static_cast<int>(capture.get(cv::CAP_PROP_FRAME_WIDTH)), 160);
    EXPECT_EQ(static_cast<int>(capture.get(cv::CAP_PROP_FRAME_HEIGHT)), 120);
    int frames = 0;
    cv::Mat frame;
    while (capture.read(frame)) ++frames;
    EXPECT_EQ(frames, 16);
    const cv::Mat depth = cv::imread((c.mono_depth / "0007.png").string(), cv::IMREAD_UNCHANGED);
    ASSERT_EQ(depth.type(), CV_16U);
    EXPECT_GT(cv::countNonZero(depth), 160 * 120 / 2);

    const nlohmann::json gt = read_ground_truth(out / "ground_truth", c.name);
    EXPECT_EQ(gt.at("task"), "pouring");
    EXPECT_EQ(gt.at("object"), "cup");
    ASSERT_EQ(gt.at("motion").size(), 16u);
    EXPECT_EQ(gt.at("motion")[5].at("dT_camera").size(), 16u);
    EXPECT_EQ(gt.at("motion")[5].at("T_base_object").size(), 16u);
    EXPECT_TRUE(gt.at("artifacts").is_array());
    EXPECT_EQ(gt.at("clean").get<bool>(), gt.at("artifacts").empty());
  }
}

TEST(SimVideoGenerator, GroundTruthPosesAreWhatTheVideoShows) {
  // A clean delivery candidate (the spatula travels across the image): in every decoded frame
  // the object's pixels (where the frame differs from the scene without the object) have the
  // centroid of the object's mask rendered independently at the ground-truth pose, and the
  // frame looks like that render.
  const core::Config config = small_config(12);
  auto twin = make_twin(config, "delivery");
  VideoGenOptions options = VideoGenOptions::from_config(config);
  options.forced_artifacts = std::vector<Artifact>{};
  SimVideoGenerator generator(twin, options, testing::fresh_output_dir("videogen_gt"));
  const auto video = generator.draw(1).front();
  const nlohmann::json gt = read_ground_truth(generator.ground_truth_dir(), video.name);
  EXPECT_TRUE(gt.at("clean").get<bool>());
  const auto poses = testing::gt_poses(gt);
  const auto frames = testing::decode(video.video);
  ASSERT_EQ(frames.size(), poses.size());
  const std::string object = gt.at("object");
  const cv::Mat background = testing::render_at(*twin, object, poses[0], true).rgb;
  // The object's pixels found by differencing miss where its colour matches the background,
  // which biases their centroid by a constant; its motion must match frame by frame.
  double worst_px = 0, travel_px = 0, worst_offset_px = 0;
  cv::Point2d seen0, expected0;
  for (size_t t = 0; t < frames.size(); ++t) {
    const RenderedFrame truth = testing::render_at(*twin, object, poses[t]);
    const cv::Point2d expected = testing::centroid(testing::object_mask(*twin, truth, object));
    const cv::Point2d seen = testing::centroid(testing::changed(frames[t], background, 40));
    if (t == 0) seen0 = seen, expected0 = expected;
    worst_offset_px = std::max(worst_offset_px, cv::norm(seen - expected));
    worst_px = std::max(worst_px, cv::norm((seen - seen0) - (expected - expected0)));
    travel_px = std::max(travel_px, cv::norm(expected - expected0));
  }
  std::cout << "[videogen gt] the object's image moves as its gt poses project: worst error "
            << worst_px << " px over a travel of " << travel_px
            << " px (centroid offset <= " << worst_offset_px << " px)\n";
  EXPECT_GT(travel_px, 20.0);  // the check means something
  EXPECT_LT(worst_px, 2.5);    // px at 160 x 120 (6 px of motion per frame)
  EXPECT_LT(worst_offset_px, 3.0);
}

TEST(SimVideoGenerator, MonoDepthIsAnAffineMapOfTheTrueDepthPlusNoise) {
  const core::Config config = small_config(8);
  auto twin = make_twin(config, "lifting");
  const VideoGenOptions options = VideoGenOptions::from_config(config);
  SimVideoGenerator generator(twin, options, testing::fresh_output_dir("videogen_mono"));
  for (const auto& video : generator.draw(2)) {
    const nlohmann::json gt = read_ground_truth(generator.ground_truth_dir(), video.name);
    const auto poses = testing::gt_poses(gt);
    const double a = gt.at("mono_depth").at("a"), b = gt.at("mono_depth").at("b_m");
    const double png_scale = gt.at("mono_depth").at("png_scale");
    for (const int t : {0, 7}) {
      const RenderedFrame truth = testing::render_at(*twin, gt.at("object"), poses[t]);
      char file[16];
      std::snprintf(file, sizeof(file), "%04d.png", t);
      const cv::Mat mono = cv::imread((video.mono_depth / file).string(), cv::IMREAD_UNCHANGED);
      ASSERT_EQ(mono.type(), CV_16U);
      ASSERT_EQ(mono.size(), truth.depth_m.size());
      // Least-squares fit of mono = a' d + b' over the valid pixels.
      double sd = 0, sm = 0, sdd = 0, sdm = 0;
      int n = 0;
      for (int v = 0; v < mono.rows; ++v)
        for (int u = 0; u < mono.cols; ++u) {
          const double d = truth.depth_m.at<float>(v, u);
          if (d <= 0) continue;
          EXPECT_GT(mono.at<uint16_t>(v, u), 0);
          const double m = mono.at<uint16_t>(v, u) * png_scale;
          sd += d, sm += m, sdd += d * d, sdm += d * m, ++n;
        }
      ASSERT_GT(n, mono.rows * mono.cols / 2);
      const double fit_a = (n * sdm - sd * sm) / (n * sdd - sd * sd);
      const double fit_b = (sm - fit_a * sd) / n;
      double relative_sq = 0;
      for (int v = 0; v < mono.rows; ++v)
        for (int u = 0; u < mono.cols; ++u) {
          const double d = truth.depth_m.at<float>(v, u);
          if (d <= 0) continue;
          const double r = mono.at<uint16_t>(v, u) * png_scale - (fit_a * d + fit_b);
          relative_sq += r * r / (d * d);
        }
      const double rms_rel = std::sqrt(relative_sq / n);
      std::cout << "[mono depth " << video.name << " t" << t << "] gt a " << a << " b " << b
                << ", fit a " << fit_a << " b " << fit_b << ", residual " << rms_rel
                << " of the depth (noise_rel " << options.mono_depth.noise_rel << ")\n";
      EXPECT_NEAR(fit_a, a, 0.03 * a);
      EXPECT_NEAR(fit_b, b, 0.03);
      EXPECT_NEAR(rms_rel, options.mono_depth.noise_rel, 0.25 * options.mono_depth.noise_rel);
    }
  }
}

TEST(SimVideoGenerator, LeavesTheTwinExactlyAsItWas) {
  const core::Config config = small_config(12);
  auto twin = make_twin(config);
  twin->advance(0.1);
  const double time = twin->time_s();
  const Eigen::VectorXd q = twin->arm_position();
  std::vector<core::Pose> poses;
  for (const auto& name : twin->object_names()) poses.push_back(twin->object_pose(name));
  VideoGenOptions options = VideoGenOptions::from_config(config);
  options.forced_artifacts = std::vector<Artifact>{testing::artifact(ArtifactKind::kScale, 0.8)};
  SimVideoGenerator generator(twin, options, testing::fresh_output_dir("videogen_state"));
  generator.draw(1);
  EXPECT_EQ(twin->time_s(), time);
  EXPECT_EQ(twin->arm_position(), q);
  const auto names = twin->object_names();
  for (size_t i = 0; i < names.size(); ++i)
    EXPECT_EQ(twin->object_pose(names[i]).matrix(), poses[i].matrix()) << names[i];
  // ... and it still simulates: the cup stays on the table.
  twin->advance(0.2);
  EXPECT_LT((twin->object_pose("cup").translation() - poses[0].translation()).norm(), 1e-3);
}

TEST(SimVideoGenerator, IsDeterministicPerSeed) {
  const core::Config config = small_config(10);
  auto twin = make_twin(config);
  VideoGenOptions options = VideoGenOptions::from_config(config);
  options.artifacts.clean_fraction = 0.0;
  SimVideoGenerator a(twin, options, testing::fresh_output_dir("videogen_seed_a"));
  SimVideoGenerator b(twin, options, testing::fresh_output_dir("videogen_seed_b"));
  options.seed = 99;
  SimVideoGenerator c(twin, options, testing::fresh_output_dir("videogen_seed_c"));
  a.draw(2);
  b.draw(2);
  c.draw(2);
  for (const std::string name : {"c0", "c1"}) {
    const auto ga = read_ground_truth(a.ground_truth_dir(), name);
    const auto gb = read_ground_truth(b.ground_truth_dir(), name);
    const auto gc = read_ground_truth(c.ground_truth_dir(), name);
    EXPECT_EQ(ga, gb);
    const auto fa = testing::decode(a.candidates_dir() / (name + ".mp4"));
    const auto fb = testing::decode(b.candidates_dir() / (name + ".mp4"));
    ASSERT_EQ(fa.size(), fb.size());
    for (size_t t = 0; t < fa.size(); ++t)
      EXPECT_EQ(cv::norm(fa[t], fb[t], cv::NORM_INF), 0.0) << name << " frame " << t;
    const cv::Mat da =
        cv::imread((a.mono_depth_dir() / name / "0005.png").string(), cv::IMREAD_UNCHANGED);
    const cv::Mat db =
        cv::imread((b.mono_depth_dir() / name / "0005.png").string(), cv::IMREAD_UNCHANGED);
    EXPECT_EQ(cv::norm(da, db, cv::NORM_INF), 0.0) << name;
    EXPECT_NE(ga.at("motion"), gc.at("motion"));
    EXPECT_FALSE(ga.at("artifacts").empty());
  }
  EXPECT_NE(read_ground_truth(a.ground_truth_dir(), "c0").at("motion"),
            read_ground_truth(a.ground_truth_dir(), "c1").at("motion"));
}

TEST(SimVideoGenerator, ImperfectionsChangeEveryFrameButTheFirstAndAreInTheGroundTruth) {
  core::Config config = small_config(8);
  auto twin = make_twin(config, "lifting");
  VideoGenOptions options = VideoGenOptions::from_config(config);
  options.artifacts.clean_fraction = 1.0;
  SimVideoGenerator clean(twin, options, testing::fresh_output_dir("videogen_clean"));
  config.merge_file(fs::path(GV2R_SOURCE_DIR) / "assets" / "config" / "imperfect_video.yaml");
  VideoGenOptions imperfect_options = VideoGenOptions::from_config(config);
  imperfect_options.artifacts.clean_fraction = 1.0;
  ASSERT_GT(imperfect_options.imperfections.wobble_px, 0.0);
  SimVideoGenerator imperfect(twin, imperfect_options,
                              testing::fresh_output_dir("videogen_imperfect"));
  clean.draw(1);
  imperfect.draw(1);
  const auto a = testing::decode(clean.candidates_dir() / "c0.mp4");
  const auto b = testing::decode(imperfect.candidates_dir() / "c0.mp4");
  ASSERT_EQ(a.size(), 8u);
  ASSERT_EQ(b.size(), 8u);
  // Frame 0 is the real first frame (equal up to the video codec); the others differ.
  EXPECT_LT(cv::norm(a[0], b[0], cv::NORM_L1) / a[0].total(), 0.5);
  for (size_t t = 1; t < a.size(); ++t)
    EXPECT_GT(cv::norm(a[t], b[t], cv::NORM_L1) / a[t].total(), 1.0) << "frame " << t;
  const auto truth = read_ground_truth(imperfect.ground_truth_dir(), "c0");
  EXPECT_TRUE(truth.at("clean").get<bool>()) << "no gross artifact";
  const auto& drawn = truth.at("imperfections");
  const double q = drawn.at("quality").get<double>();
  EXPECT_GE(q, imperfect_options.imperfections.quality_min);
  EXPECT_LE(q, imperfect_options.imperfections.quality_max);
  EXPECT_NEAR(drawn.at("wobble_px").get<double>(), q * imperfect_options.imperfections.wobble_px,
              1e-12);
  EXPECT_EQ(truth.at("motion")[0].at("imperfections").at("jitter_px"),
            nlohmann::json::array({0.0, 0.0}));
  EXPECT_EQ(read_ground_truth(clean.ground_truth_dir(), "c0").at("imperfections").at("wobble_px"),
            0.0);
}

TEST(VideoGenOptions, BadConfigValuesAreInputErrors) {
  for (const char* bad : {"videogen.fps=0", "videogen.clean_fraction=1.5",
                          "videogen.severity_max=0.1", "videogen.artifact_weights.drift=-1",
                          "videogen.mono_depth.png_scale=0", "videogen.max_artifacts=0"}) {
    core::Config config = small_config();
    config.set(bad);
    EXPECT_THROW(VideoGenOptions::from_config(config), core::InputError) << bad;
  }
  VideoGenOptions options = VideoGenOptions::from_config(small_config());
  options.forced_artifacts = std::vector<Artifact>{testing::artifact(ArtifactKind::kDrift, 1.5)};
  const core::Config config = small_config();
  SimVideoGenerator generator(make_twin(config), options,
                              testing::fresh_output_dir("videogen_bad"));
  EXPECT_THROW(generator.draw(1), core::InputError);
}

}  // namespace
}  // namespace gv2r::sim
