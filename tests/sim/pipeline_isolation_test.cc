// No ground truth reaches the pipeline. By construction: core/ and hardware/ cannot include the
// simulator, and hw::run_trial takes only interfaces. By test: a trial driven through forwarding
// proxies (the pipeline cannot reach the twin behind them: twin_of() is null), with candidate
// videos copied to a folder that holds nothing but pixels, succeeds -- and every interface call the
// pipeline made is counted.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

#include "core/pipeline/accept_all_screen.hpp"
#include "core/pipeline/motion_estimator.hpp"
#include "hardware/execution/trial_runner.hpp"
#include "sim/backend/sim_backend.hpp"
#include "sim/twin/twin_options.hpp"
#include "sim/videogen/video_generator.hpp"

namespace gv2r::sim {
namespace {
namespace fs = std::filesystem;

TEST(PipelineIsolation, CoreAndHardwareNeverIncludeTheSimulator) {
  const std::regex forbidden(R"(#\s*include\s*[<"](sim/|mujoco|GL/osmesa))");
  int files = 0;
  for (const char* folder : {"core", "hardware"})
    for (const auto& entry : fs::recursive_directory_iterator(fs::path(GV2R_SOURCE_DIR) / folder)) {
      const std::string ext = entry.path().extension().string();
      if (ext != ".hpp" && ext != ".cpp") continue;
      ++files;
      std::ifstream in(entry.path());
      for (std::string line; std::getline(in, line);)
        EXPECT_FALSE(std::regex_search(line, forbidden)) << entry.path() << ": " << line;
    }
  EXPECT_GT(files, 50);
}

struct CallCounts {
  int captures = 0, moves = 0, streamed = 0, gripper = 0;
};

class CountingCamera final : public hw::RgbdCamera {
 public:
  CountingCamera(hw::RgbdCamera& inner, CallCounts& n) : inner_(inner), n_(n) {}
  hw::RgbdFrame capture() override {
    ++n_.captures;
    return inner_.capture();
  }
  core::Intrinsics intrinsics() const override { return inner_.intrinsics(); }
  core::Pose T_base_camera() const override { return inner_.T_base_camera(); }

 private:
  hw::RgbdCamera& inner_;
  CallCounts& n_;
};

class CountingArm final : public hw::Arm {
 public:
  CountingArm(hw::Arm& inner, CallCounts& n) : inner_(inner), n_(n) {}
  int dof() const override { return inner_.dof(); }
  hw::JointState joint_state() override { return inner_.joint_state(); }
  void move_to_joints(const Eigen::VectorXd& q, double speed) override {
    ++n_.moves;
    inner_.move_to_joints(q, speed);
  }
  double stream_period_s() const override { return inner_.stream_period_s(); }
  void stream_joint_target(const Eigen::VectorXd& q) override {
    ++n_.streamed;
    inner_.stream_joint_target(q);
  }
  void stop() noexcept override { inner_.stop(); }

 private:
  hw::Arm& inner_;
  CallCounts& n_;
};

class CountingGripper final : public hw::Gripper {
 public:
  CountingGripper(hw::Gripper& inner, CallCounts& n) : inner_(inner), n_(n) {}
  void open() override {
    ++n_.gripper;
    inner_.open();
  }
  void close(double force_n) override {
    ++n_.gripper;
    inner_.close(force_n);
  }
  double width_m() override { return inner_.width_m(); }
  bool holding_object() override { return inner_.holding_object(); }

 private:
  hw::Gripper& inner_;
  CallCounts& n_;
};

// Draws from the stand-in, then hands the pipeline copies of the pixels only.
class PixelsOnlySource final : public core::CandidateSource {
 public:
  PixelsOnlySource(core::CandidateSource& inner, fs::path dir)
      : inner_(inner), dir_(std::move(dir)) {
    fs::create_directories(dir_);
  }
  std::vector<core::CandidateVideo> draw(std::size_t count) override {
    std::vector<core::CandidateVideo> out;
    for (const core::CandidateVideo& c : inner_.draw(count)) {
      core::CandidateVideo copy;
      copy.name = c.name;
      copy.video = dir_ / c.video.filename();
      fs::copy_file(c.video, copy.video, fs::copy_options::overwrite_existing);
      out.push_back(copy);
    }
    return out;
  }
  std::string describe() const override { return "pixels only"; }

 private:
  core::CandidateSource& inner_;
  fs::path dir_;
};

TEST(PipelineIsolation, ATrialThroughProxiesWithPixelOnlyCandidatesSucceeds) {
  core::Config config;
  for (const char* s :
       {"sim.image_width=320", "sim.image_height=240", "videogen.frames=40",
        "verify.pose_gate=false",  // at 320x240 beyond the rule: the isolation is tested here
        "videogen.clean_fraction=1.0", "run.candidates_per_batch=2", "run.candidate_budget=4"})
    config.set(s);
  const fs::path out = fs::path(GV2R_TEST_OUTPUT_DIR) / "pipeline_isolation";
  fs::remove_all(out);
  auto twin =
      std::make_shared<Twin>(TwinOptions::from_config(config, "delivery", LayoutLevel::kFixed, 1));
  hw::Backend sim_backend = make_sim_backend(twin);
  CallCounts counts;
  hw::Backend proxy;
  proxy.camera = std::make_unique<CountingCamera>(*sim_backend.camera, counts);
  proxy.arm = std::make_unique<CountingArm>(*sim_backend.arm, counts);
  proxy.gripper = std::make_unique<CountingGripper>(*sim_backend.gripper, counts);
  ASSERT_EQ(twin_of(proxy), nullptr);  // the pipeline has no way back to the twin

  SimVideoGenerator generator(twin, VideoGenOptions::from_config(config), out / "videogen");
  PixelsOnlySource candidates(generator, out / "pixels");
  core::AcceptAllScreen screen;
  auto estimator = core::make_rigid_verification_estimator();
  // The first observation as the camera gives it, plus the part masks (SAM's role; here the
  // renderer's segmentation, taken once before the trial like a SAM run on the first frame).
  const core::SceneBundle masks_source = twin->observation();
  hw::TrialInterfaces in;
  in.backend = &proxy;
  in.snapshot = [&] {
    const hw::RgbdFrame frame = proxy.camera->capture();
    core::SceneBundle o = masks_source;
    o.rgb = frame.rgb;
    o.depth_m = frame.depth_m;
    o.T_base_camera = proxy.camera->T_base_camera();
    return o;
  };
  in.candidates = &candidates;
  in.screen = &screen;
  in.estimator = estimator.get();
  hw::TrialSetup setup = hw::TrialSetup::from_config(config);
  setup.task = "delivery";
  setup.out_dir = out / "trial";
  const auto chain =
      core::KinematicChain::from_urdf_file(core::KinematicChain::default_urdf_path());
  const auto gripper =
      core::GripperModel::from_urdf_file(core::KinematicChain::default_urdf_path());
  const hw::TrialResult result = hw::run_trial(in, chain, gripper, config, setup);
  ASSERT_EQ(result.failure, core::TrialFailure::none)
      << to_string(result.failure) << ": " << result.failure_detail;
  // Success judged outside the pipeline, from the physics state.
  EXPECT_TRUE(twin->task_outcome().success) << twin->task_outcome().summary;
  EXPECT_GT(counts.captures, 10);
  EXPECT_GE(counts.moves, 1);
  EXPECT_GT(counts.streamed, 50);
  EXPECT_GE(counts.gripper, 2);
  // Nothing but mp4 files in the folder the pipeline read candidates from.
  for (const auto& entry : fs::directory_iterator(out / "pixels"))
    EXPECT_EQ(entry.path().extension(), ".mp4") << entry.path();
}

}  // namespace
}  // namespace gv2r::sim
