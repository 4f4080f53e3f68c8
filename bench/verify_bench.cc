// Phase 2-3 runtime in the paper's setting (Table "Runtime profiling"): 5 candidates of 153
// frames at 640x480 with 18 anchors (2 rigid, 2 non-rigid, 1 occluded). Compares our PnP stage
// (seeded P3P RANSAC, verify.ransac_solver=p3p) with the plain OpenCV way (cv::solvePnPRansac
// per frame: a default loop, and the whole verify with verify.ransac_solver=opencv_epnp), the
// whole verify with merely decoding the five videos (plain cv::VideoCapture, and our strict
// decoder), and a plain OpenCV pipeline (VideoCapture, chained calcOpticalFlowPyrLK,
// solvePnPRansac per frame) on the same videos; prints the ratios at the end.
//
//   ./build/bench/verify_bench --benchmark_min_time=1 --benchmark_repetitions=3
#include <benchmark/benchmark.h>

#include <cstdio>
#include <filesystem>
#include <map>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>
#include <opencv2/videoio.hpp>

#include "core/anchors/anchor_sampler.hpp"
#include "core/config/config.hpp"
#include "core/io/scene_bundle.hpp"
#include "core/io/video_source.hpp"
#include "core/pipeline/verify_run.hpp"
#include "core/synthetic/synthetic_candidates.hpp"
#include "core/tracking/frame_pyramid.hpp"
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
  Tracks nonrigid_tracks;  // a corrupted candidate: the warm start fails on most frames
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
    rigid_tracks = track_candidate(scene.rgb, anchors, video, TrackingParams::from_config(config));
    VideoSource corrupted(candidates / "c1.mp4", {scene.rgb.cols, scene.rgb.rows}, FitMode::none);
    nonrigid_tracks =
        track_candidate(scene.rgb, anchors, corrupted, TrackingParams::from_config(config));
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
BENCHMARK(BM_DecodeFiveVideos)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();

// The plain way to only decode them: cv::VideoCapture (FFmpeg, its own decoding threads, no
// damage detection).
void BM_DecodeFiveVideos_OpenCv(benchmark::State& state) {
  auto& f = fixture();
  for (auto _ : state) {
    for (const auto& c : list_candidates(f.candidates)) {
      cv::VideoCapture capture(c.path.string(), cv::CAP_FFMPEG);
      cv::Mat frame;
      while (capture.read(frame)) benchmark::DoNotOptimize(frame.data);
    }
  }
}
BENCHMARK(BM_DecodeFiveVideos_OpenCv)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();

// A plain OpenCV verifier on the same videos and anchors: VideoCapture, pyramidal LK chained
// frame to frame from I0 (21 px window, 3 levels, as tracking.*), a forward-backward check,
// and a default solvePnPRansac (SOLVEPNP_ITERATIVE) per frame with an inlier-ratio test.
void BM_PlainOpenCvLkPnp(benchmark::State& state) {
  auto& f = fixture();
  std::vector<cv::Point3d> object;
  std::vector<cv::Point2f> start;
  for (const auto& a : f.anchors) {
    object.emplace_back(a.p_camera.x(), a.p_camera.y(), a.p_camera.z());
    start.emplace_back(static_cast<float>(a.uv.x()), static_cast<float>(a.uv.y()));
  }
  cv::Mat first_gray;
  cv::cvtColor(f.scene.rgb, first_gray, cv::COLOR_BGR2GRAY);
  const cv::Size window(21, 21);
  for (auto _ : state) {
    for (const auto& c : list_candidates(f.candidates)) {
      cv::VideoCapture capture(c.path.string(), cv::CAP_FFMPEG);
      cv::Mat frame, gray, previous = first_gray;
      std::vector<cv::Point2f> points = start, next, back;
      std::vector<unsigned char> status, back_status;
      std::vector<float> error;
      int valid = 0;
      while (capture.read(frame)) {
        cv::cvtColor(frame, gray, cv::COLOR_BGR2GRAY);
        cv::calcOpticalFlowPyrLK(previous, gray, points, next, status, error, window, 3);
        cv::calcOpticalFlowPyrLK(gray, previous, next, back, back_status, error, window, 3);
        std::vector<cv::Point3d> kept_object;
        std::vector<cv::Point2d> kept_image;
        for (size_t k = 0; k < next.size(); ++k)
          if (status[k] && back_status[k] && cv::norm(back[k] - points[k]) < 1.0f) {
            kept_object.push_back(object[k]);
            kept_image.emplace_back(next[k].x, next[k].y);
          }
        if (kept_object.size() >= 6) {
          cv::Mat rvec, tvec;
          std::vector<int> inliers;
          cv::solvePnPRansac(kept_object, kept_image, f.scene.intrinsics.K_cv(), cv::noArray(),
                             rvec, tvec, false, 100, 8.0f, 0.99, inliers);
          valid += inliers.size() * 2 >= kept_object.size() ? 1 : 0;
        }
        points = next;
        previous = gray.clone();
      }
      benchmark::DoNotOptimize(valid);
    }
  }
}
BENCHMARK(BM_PlainOpenCvLkPnp)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();

void BM_TrackFiveVideos(benchmark::State& state) {
  auto& f = fixture();
  const auto params = TrackingParams::from_config(f.config);
  state.counters["anchors"] = static_cast<double>(f.anchors.size());
  for (auto _ : state) {
    for (const auto& c : list_candidates(f.candidates)) {
      VideoSource video(c, {f.scene.rgb.cols, f.scene.rgb.rows}, FitMode::none);
      benchmark::DoNotOptimize(track_candidate(f.scene.rgb, f.anchors, video, params));
    }
  }
}
BENCHMARK(BM_TrackFiveVideos)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();

// The five videos' frames decoded once (about 700 MB), to time what follows decoding alone.
const std::vector<std::vector<cv::Mat>>& decoded_frames() {
  static const std::vector<std::vector<cv::Mat>> frames = [] {
    auto& f = fixture();
    std::vector<std::vector<cv::Mat>> all;
    for (const auto& c : list_candidates(f.candidates)) {
      VideoSource video(c, {f.scene.rgb.cols, f.scene.rgb.rows}, FitMode::none);
      all.emplace_back();
      cv::Mat frame;
      while (video.read(frame)) all.back().push_back(frame.clone());
    }
    return all;
  }();
  return frames;
}

// Tracking alone: the same tracker on the frames already in memory (no decoding).
void BM_TrackFiveVideos_PreDecoded(benchmark::State& state) {
  auto& f = fixture();
  const auto params = TrackingParams::from_config(f.config);
  const auto& all = decoded_frames();
  for (auto _ : state) {
    for (size_t i = 0; i < all.size(); ++i) {
      VideoSource video(all[i], "in-memory candidate", {f.scene.rgb.cols, f.scene.rgb.rows},
                        FitMode::none);
      benchmark::DoNotOptimize(track_candidate(f.scene.rgb, f.anchors, video, params));
    }
  }
}
BENCHMARK(BM_TrackFiveVideos_PreDecoded)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();

// The part of tracking every frame pays whatever the anchors do: BGR -> gray and the pyramid.
void BM_GrayPyramidFiveVideos_PreDecoded(benchmark::State& state) {
  auto& f = fixture();
  const auto params = TrackingParams::from_config(f.config);
  const auto& all = decoded_frames();
  FramePyramid pyramid;
  for (auto _ : state)
    for (const auto& frames : all)
      for (const auto& frame : frames) {
        pyramid.build(frame, params.window_px, params.pyramid_levels);
        benchmark::DoNotOptimize(pyramid.level(pyramid.max_level()).data);
      }
}
BENCHMARK(BM_GrayPyramidFiveVideos_PreDecoded)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime();

const Tracks& tracks_of(const benchmark::State& state) {
  return state.range(0) == 0 ? fixture().rigid_tracks : fixture().nonrigid_tracks;
}

// Our PnP stage on one candidate (arg 0: rigid c0, 1: non-rigid c1) with the given solver.
void pnp_one_candidate(benchmark::State& state, const char* solver) {
  auto& f = fixture();
  Config config = f.config;
  config.set(std::string("verify.ransac_solver=") + solver);
  const auto params = VerifyParams::from_config(config);
  const Tracks& tracks = tracks_of(state);
  for (auto _ : state)
    benchmark::DoNotOptimize(verify_candidate("c", f.anchors, tracks, f.scene.intrinsics, params));
}
void BM_PnpOneCandidate_Ours(benchmark::State& state) { pnp_one_candidate(state, "p3p"); }
BENCHMARK(BM_PnpOneCandidate_Ours)
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime();
void BM_PnpOneCandidate_OursWithOpenCvRansac(benchmark::State& state) {
  pnp_one_candidate(state, "opencv_epnp");
}
BENCHMARK(BM_PnpOneCandidate_OursWithOpenCvRansac)
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime();

// Baseline: what a straightforward implementation does -- one default solvePnPRansac per frame
// (default iterations 100, reprojection threshold 8 px, SOLVEPNP_ITERATIVE) on visible anchors.
void BM_PnpOneCandidate_DefaultSolvePnPRansacLoop(benchmark::State& state) {
  auto& f = fixture();
  const Tracks& tracks = tracks_of(state);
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
BENCHMARK(BM_PnpOneCandidate_DefaultSolvePnPRansacLoop)
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime();

// The whole verify (anchors, decoding, tracking, PnP, statistics, selection; no output files).
void verify_five_videos(benchmark::State& state, const char* solver) {
  auto& f = fixture();
  Config config = f.config;
  config.set(std::string("verify.ransac_solver=") + solver);
  VerifyRunOptions options;  // no output files: the pure pipeline
  VerifyTimings timings;
  for (auto _ : state) {
    const VerifyRun run = run_verify(f.scene, f.candidates, config, options);
    timings = run.timings;
    benchmark::DoNotOptimize(run.result.selected);
  }
  state.counters["anchors_ms"] = timings.anchors_s * 1e3;
  state.counters["tracking_ms"] = timings.tracking_s * 1e3;
  state.counters["pnp_ms"] = timings.pnp_s * 1e3;
}
// The whole verify as `genvid2robot verify` runs it: anchors.json, result.json and the five
// overlay videos written too.
void BM_VerifyFiveVideos_WithOverlays(benchmark::State& state) {
  auto& f = fixture();
  VerifyRunOptions options;
  options.out_dir = fs::temp_directory_path() / "gv2r_verify_bench_out";
  options.write_overlays = true;
  VerifyTimings timings;
  for (auto _ : state) {
    const VerifyRun run = run_verify(f.scene, f.candidates, f.config, options);
    timings = run.timings;
    benchmark::DoNotOptimize(run.result.selected);
  }
  state.counters["overlay_ms"] = timings.overlay_s * 1e3;
  fs::remove_all(options.out_dir);
}
BENCHMARK(BM_VerifyFiveVideos_WithOverlays)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();

void BM_VerifyFiveVideos(benchmark::State& state) { verify_five_videos(state, "p3p"); }
BENCHMARK(BM_VerifyFiveVideos)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();
void BM_VerifyFiveVideos_OpenCvRansac(benchmark::State& state) {
  verify_five_videos(state, "opencv_epnp");
}
BENCHMARK(BM_VerifyFiveVideos_OpenCvRansac)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();

// The console output plus the target ratios at the end, from the fastest repetition of each
// benchmark (the least disturbed by other load): wall time and process CPU time (all threads,
// so the decoder's own threads count too).
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const auto& run : runs) {
      if (run.run_type != Run::RT_Iteration || run.error_occurred) continue;
      std::string name = run.benchmark_name();
      const std::string suffix = "/process_time";
      if (name.size() > suffix.size() && name.ends_with(suffix))
        name.resize(name.size() - suffix.size());
      const double wall = run.GetAdjustedRealTime(), cpu = run.GetAdjustedCPUTime();  // ms
      if (!wall_ms_.count(name) || wall < wall_ms_[name]) wall_ms_[name] = wall;
      if (!cpu_ms_.count(name) || cpu < cpu_ms_[name]) cpu_ms_[name] = cpu;
    }
    ConsoleReporter::ReportRuns(runs);
  }
  void Finalize() override {
    ConsoleReporter::Finalize();
    for (auto* times : {&wall_ms_, &cpu_ms_}) {
      auto& t = *times;
      auto ratio = [&](const std::string& what, const std::string& a, const std::string& b) {
        if (t.count(a) && t.count(b))
          std::printf("%-64s %7.2f  (%.2f ms / %.2f ms)\n", what.c_str(), t[a] / t[b], t[a], t[b]);
      };
      std::printf("\nRatios (%s, fastest repetition):\n",
                  times == &wall_ms_ ? "wall time" : "process CPU time");
      ratio("decode (our strict decoder) / decode (cv::VideoCapture)", "BM_DecodeFiveVideos",
            "BM_DecodeFiveVideos_OpenCv");
      ratio("verify with files and overlays / decode (cv::VideoCapture)  [target <= 2]",
            "BM_VerifyFiveVideos_WithOverlays", "BM_DecodeFiveVideos_OpenCv");
      ratio("whole verify (ours) / decode (cv::VideoCapture)", "BM_VerifyFiveVideos",
            "BM_DecodeFiveVideos_OpenCv");
      ratio("plain OpenCV LK + solvePnPRansac / decode (cv::VideoCapture)", "BM_PlainOpenCvLkPnp",
            "BM_DecodeFiveVideos_OpenCv");
      ratio("verify with files and overlays / plain OpenCV LK + solvePnPRansac",
            "BM_VerifyFiveVideos_WithOverlays", "BM_PlainOpenCvLkPnp");
      ratio("decode + tracking / decode", "BM_TrackFiveVideos", "BM_DecodeFiveVideos");
      ratio("tracking alone (pre-decoded) / decode", "BM_TrackFiveVideos_PreDecoded",
            "BM_DecodeFiveVideos");
      ratio("gray + pyramid alone (pre-decoded) / decode", "BM_GrayPyramidFiveVideos_PreDecoded",
            "BM_DecodeFiveVideos");
      ratio("whole verify (ours) / decode  [target <= 2]", "BM_VerifyFiveVideos",
            "BM_DecodeFiveVideos");
      ratio("whole verify (OpenCV RANSAC) / decode", "BM_VerifyFiveVideos_OpenCvRansac",
            "BM_DecodeFiveVideos");
      ratio("verify with files and overlays / decode  [target <= 2]",
            "BM_VerifyFiveVideos_WithOverlays", "BM_DecodeFiveVideos");
      for (const std::string arg : {"/0", "/1"}) {
        const std::string which = arg == "/0" ? "rigid c0" : "non-rigid c1";
        const std::string ours = "BM_PnpOneCandidate_Ours" + arg;
        ratio("PnP one candidate, solvePnPRansac loop / ours, " + which,
              "BM_PnpOneCandidate_DefaultSolvePnPRansacLoop" + arg, ours);
        if (t.count(ours))
          std::printf("%-64s %7.1f  (204 ms / %.2f ms)\n",
                      ("PnP one candidate, paper's 0.204 s / ours, " + which).c_str(),
                      204.0 / t[ours], t[ours]);
      }
    }
  }

 private:
  std::map<std::string, double> wall_ms_, cpu_ms_;
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  return 0;
}
