// Phase 2-3 runtime in the paper's setting (Table "Runtime profiling"): 5 candidates of 153
// frames at 640x480 with 18 anchors. Compares our PnP stage with a plain per-frame default
// cv::solvePnPRansac loop, and the whole verify with merely decoding the five videos.
//
//   ./build/bench/verify_bench --benchmark_min_time=2
#include <benchmark/benchmark.h>

#include <filesystem>
#include <opencv2/calib3d.hpp>

#include "core/anchors/anchor_sampler.hpp"
#include "core/config/config.hpp"
#include "core/io/scene_bundle.hpp"
#include "core/io/video_source.hpp"
#include "core/pipeline/verify_run.hpp"
#include "core/synthetic/synthetic_candidates.hpp"
#include "core/tracking/track_candidate.hpp"
#include "core/verify/rigid_verifier.hpp"

namespace {
namespace fs = std::filesystem;
using namespace gv2r::core;

struct Fixture {
  fs::path candidates;
  SceneBundle scene;
  Config config;
  AnchorSet anchors;
  Tracks rigid_tracks;
  Fixture() {
    const fs::path root = fs::temp_directory_path() / "gv2r_verify_bench";
    SyntheticCaseOptions options;  // 640x480
    options.frames = 153;
    if (!fs::exists(root / "bench_candidates" / "c4.mp4")) {
      fs::remove_all(root);
      write_synthetic_case(root, options);
      fs::create_directories(root / "bench_candidates");
      const char* sources[5] = {"rigid", "nonrigid", "occluded", "rigid", "nonrigid"};
      for (int i = 0; i < 5; ++i) {
        fs::path target = root / "bench_candidates" / "c";
        target += std::to_string(i);  // built stepwise: GCC 12 warns (-Wrestrict) on a + b + c
        target += ".mp4";
        fs::path source = root / "candidates" / sources[i];
        source += ".mp4";
        fs::copy_file(source, target);
      }
    }
    candidates = root / "bench_candidates";
    scene = read_scene_bundle(root / "scene");
    config.set("anchors.clusters_per_part=6");  // 3 parts x 6 = the paper's 18 anchors
    anchors = sample_anchors(scene, AnchorParams::from_config(config));
    VideoSource video(candidates / "c0.mp4", {scene.rgb.cols, scene.rgb.rows}, FitMode::none);
    rigid_tracks = track_candidate(scene.rgb, anchors, video, tracking_params_from_config(config));
  }
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

void BM_DecodeFiveVideos(benchmark::State& state) {
  auto& f = fixture();
  for (auto _ : state) {
    for (const auto& c : list_candidates(f.candidates)) {
      VideoSource video(c, {f.scene.rgb.cols, f.scene.rgb.rows}, FitMode::none);
      cv::Mat frame;
      while (video.read(frame)) benchmark::DoNotOptimize(frame.data);
    }
  }
}
BENCHMARK(BM_DecodeFiveVideos)->Unit(benchmark::kMillisecond);

void BM_TrackFiveVideos(benchmark::State& state) {
  auto& f = fixture();
  const auto params = tracking_params_from_config(f.config);
  state.counters["anchors"] = static_cast<double>(f.anchors.size());
  for (auto _ : state) {
    for (const auto& c : list_candidates(f.candidates)) {
      VideoSource video(c, {f.scene.rgb.cols, f.scene.rgb.rows}, FitMode::none);
      benchmark::DoNotOptimize(track_candidate(f.scene.rgb, f.anchors, video, params));
    }
  }
}
BENCHMARK(BM_TrackFiveVideos)->Unit(benchmark::kMillisecond);

void BM_PnpOneCandidate_Ours(benchmark::State& state) {
  auto& f = fixture();
  const auto params = VerifyParams::from_config(f.config);
  for (auto _ : state)
    benchmark::DoNotOptimize(
        verify_candidate("c0", f.anchors, f.rigid_tracks, f.scene.intrinsics, params));
}
BENCHMARK(BM_PnpOneCandidate_Ours)->Unit(benchmark::kMillisecond);

// Baseline: what a straightforward implementation does -- one default solvePnPRansac per frame
// (default iterations 100, reprojection threshold 8 px, SOLVEPNP_ITERATIVE) on visible anchors.
void BM_PnpOneCandidate_DefaultSolvePnPRansacLoop(benchmark::State& state) {
  auto& f = fixture();
  const auto& tracks = f.rigid_tracks;
  for (auto _ : state) {
    for (int t = 0; t < tracks.frames; ++t) {
      std::vector<cv::Point3d> object;
      std::vector<cv::Point2d> image;
      for (int k = 0; k < tracks.anchors; ++k) {
        if (tracks.alpha(t, k) < 0.5) continue;
        const auto& p = f.anchors[static_cast<size_t>(k)].p_camera;
        object.emplace_back(p.x(), p.y(), p.z());
        image.emplace_back(tracks.at(t, k).x(), tracks.at(t, k).y());
      }
      if (object.size() < 4) continue;
      cv::Mat rvec, tvec;
      std::vector<int> inliers;
      cv::solvePnPRansac(object, image, f.scene.intrinsics.K_cv(), cv::noArray(), rvec, tvec, false,
                         100, 8.0f, 0.99, inliers);
      benchmark::DoNotOptimize(rvec.data);
    }
  }
}
BENCHMARK(BM_PnpOneCandidate_DefaultSolvePnPRansacLoop)->Unit(benchmark::kMillisecond);

void BM_VerifyFiveVideos(benchmark::State& state) {
  auto& f = fixture();
  VerifyRunOptions options;  // no output files: the pure pipeline
  for (auto _ : state)
    benchmark::DoNotOptimize(run_verify(f.scene, f.candidates, f.config, options));
}
BENCHMARK(BM_VerifyFiveVideos)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
