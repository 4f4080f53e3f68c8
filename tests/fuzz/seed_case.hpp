#pragma once
// The fuzz suite's seed: a small synthetic case written by `genvid2robot synth` (textured box,
// 320x240, one rigid candidate as an mp4 and as a frame folder), the verify run that accepts it
// (anchors.json), exact CoTracker-style tracks of its anchors projected through the true
// motion, and that true motion in the base frame; beside it a plannable case (plan/: a box on
// a table the gripper can take at 320x240, and a result.json whose motion the arm can follow).
// Header-only.

#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>
#include <string>
#include <vector>

#include "core/geometry/pose.hpp"
#include "core/io/json_file.hpp"
#include "core/io/npy.hpp"
#include "tests/fixtures/cli.hpp"
#include "tests/fixtures/motions.hpp"
#include "tests/fixtures/synthetic_rgbd.hpp"
#include "tests/fuzz/sandbox.hpp"

namespace gv2r::fuzz {
namespace fs = std::filesystem;

struct SeedCase {
  fs::path root;                          ///< scene/, candidates/, tracks/, result.json
  std::vector<core::Pose> truth_dT_base;  ///< per frame
  Eigen::Vector3d anchor_centroid_base;   ///< where motion errors are measured (base frame)
};

inline nlohmann::json read_json(const fs::path& path) {
  return nlohmann::json::parse(fixtures::read_whole_file(path));
}

// candidates/rigid.mp4 -> candidates/rigidf/<t>.png, decoded in a child (no decoder threads in
// the parent, which forks every case).
inline void add_frame_folder(const fs::path& candidates) {
  const CaseResult r = run_sandboxed(
      [&](std::string&) {
        cv::VideoCapture video((candidates / "rigid.mp4").string(), cv::CAP_FFMPEG);
        fs::create_directories(candidates / "rigidf");
        cv::Mat frame;
        for (int t = 0; video.read(frame); ++t)
          cv::imwrite((candidates / "rigidf" / (std::to_string(t) + ".png")).string(), frame);
        return 0;
      },
      60, 1L << 31);
  ASSERT_EQ(r.outcome, Outcome::correct) << r.message;
}

// Exact tracks: the anchors' 3D points moved by the true camera-frame motion, projected.
inline void write_true_tracks(const fs::path& root, const nlohmann::json& gt_frames) {
  const auto camera = read_json(root / "scene" / "camera.json");
  const auto anchors = read_json(root / "verify" / "anchors.json").at("anchors");
  const int64_t T = static_cast<int64_t>(gt_frames.size()),
                K = static_cast<int64_t>(anchors.size());
  core::NpyArray tracks{{T, K, 2}, {}, core::NpyDtype::float32};
  core::NpyArray visibility{{T, K}, {}, core::NpyDtype::float32};
  for (const auto& frame : gt_frames) {
    const core::Pose dT =
        core::pose_from_row_major(frame.at("dT_camera").get<std::vector<double>>(), "gt.json");
    for (const auto& anchor : anchors) {
      const auto p = anchor.at("p_camera").get<std::vector<double>>();
      const Eigen::Vector3d q = dT * Eigen::Vector3d(p[0], p[1], p[2]);
      tracks.values.push_back(camera.at("fx").get<double>() * q.x() / q.z() +
                              camera.at("cx").get<double>());
      tracks.values.push_back(camera.at("fy").get<double>() * q.y() / q.z() +
                              camera.at("cy").get<double>());
      visibility.values.push_back(1.0);
    }
  }
  fs::create_directories(root / "tracks");
  core::write_npy(root / "tracks" / "rigid.tracks.npy", tracks, core::NpyDtype::float32);
  core::write_npy(root / "tracks" / "rigid.visibility.npy", visibility, core::NpyDtype::float32);
}

// plan/scene and plan/result.json, written in a child (the renderer uses OpenCV).
inline void add_plannable_case(const fs::path& dir) {
  const CaseResult r = run_sandboxed(
      [&](std::string&) {
        core::Intrinsics K;
        K.width = 320;
        K.height = 240;
        K.fx = K.fy = 300.0;
        K.cx = 159.5;
        K.cy = 119.5;
        core::write_scene_bundle(
            dir / "scene",
            fixtures::render_on_table(fixtures::Box{}, fixtures::default_camera(), K));
        core::write_json_file(dir / "result.json",
                              core::to_json(fixtures::accepted_lift_and_tilt_result(12, 1.0)));
        return 0;
      },
      60, 1L << 31);
  ASSERT_EQ(r.outcome, Outcome::correct) << r.message;
}

inline SeedCase make_seed_case(const fs::path& root) {
  SeedCase seed{root, {}, Eigen::Vector3d::Zero()};
  fs::remove_all(root);
  const auto synth = fixtures::run_cli(
      "synth --width 320 --height 240 --frames 12 "
      "--rotation-deg 10 --candidates rigid --out " +
      root.string());
  EXPECT_EQ(synth.exit_code, 0) << synth.output();
  const auto verify = fixtures::run_cli(
      "verify --no-overlays --scene " + (root / "scene").string() + " --candidates " +
      (root / "candidates").string() + " --out " + (root / "verify").string());
  EXPECT_EQ(verify.exit_code, 0) << verify.output();
  add_plannable_case(root / "plan");
  const auto gt = read_json(root / "gt.json").at("candidates").at(0);
  EXPECT_EQ(gt.at("name"), "rigid");
  const core::Pose T_base_camera = core::pose_from_row_major(
      read_json(root / "scene" / "camera.json").at("T_base_camera").get<std::vector<double>>(),
      "camera.json");
  for (const auto& frame : gt.at("frames"))
    seed.truth_dT_base.push_back(
        T_base_camera *
        core::pose_from_row_major(frame.at("dT_camera").get<std::vector<double>>(), "gt.json") *
        T_base_camera.inverse());
  const auto anchors = read_json(root / "verify" / "anchors.json").at("anchors");
  for (const auto& anchor : anchors) {
    const auto p = anchor.at("p_camera").get<std::vector<double>>();
    seed.anchor_centroid_base += T_base_camera * Eigen::Vector3d(p[0], p[1], p[2]);
  }
  seed.anchor_centroid_base /= static_cast<double>(std::max<size_t>(1, anchors.size()));
  write_true_tracks(root, gt.at("frames"));
  add_frame_folder(root / "candidates");
  return seed;
}

}  // namespace gv2r::fuzz
