// Phase 2 timing in the paper's runtime setting: one 153-frame 640x480 candidate, 18 anchors.
//   BM_Decode            VideoSource over every frame of the mp4 (the decode-only floor)
//   BM_TrackLk           decode + built-in drift-free LK tracker
//   BM_TrackLkDecoded    the LK tracker alone, on frames decoded beforehand
//   BM_TrackDis          decode + chained DIS flow tracker (preset "fast")
// The fixture is a textured disc turning 60 degrees and shifting over a textured background,
// written once with cv::VideoWriter ('mp4v') into a temporary folder; `max_err_px` is the
// largest distance of a visible LK/DIS track from the true projection over all frames.
// `process_cpu_ms` is the CPU time of the whole process per iteration, all threads included
// (ffmpeg decodes on its own threads, which the CPU column of Google Benchmark does not see).
// Run: build/bench/tracking_bench

#include <benchmark/benchmark.h>

#include <sys/resource.h>

#include <filesystem>
#include <numbers>
#include <opencv2/videoio.hpp>

#include "core/io/video_source.hpp"
#include "core/tracking/dis_tracker.hpp"
#include "core/tracking/lk_tracker.hpp"
#include "tests/fixtures/synthetic_video.hpp"

namespace {
namespace fs = std::filesystem;
using namespace gv2r::core;

constexpr int kFrames = 153;
constexpr int kAnchors = 18;
const cv::Size kSize(640, 480);

struct Fixture {
  fs::path mp4;
  cv::Mat first;
  AnchorSet anchors;
  std::vector<cv::Matx23d> motion;
  std::vector<cv::Mat> decoded;
};

const Fixture& fixture() {
  static const Fixture f = [] {
    Fixture f;
    testing::ObjectScene scene;
    testing::ObjectRenderer renderer(scene);
    const testing::SyntheticVideo video = testing::turning_object_video(
        renderer, scene, kFrames, 60 * std::numbers::pi / 180, cv::Point2d(60, 30));
    const fs::path dir = fs::temp_directory_path() / "gv2r_tracking_bench";
    fs::create_directories(dir);
    f.mp4 = dir / "c0.mp4";
    cv::VideoWriter writer(f.mp4.string(), cv::VideoWriter::fourcc('m', 'p', '4', 'v'), 30, kSize);
    for (const auto& frame : video.frames) writer.write(frame);
    writer.release();
    f.first = video.first;
    f.anchors = renderer.anchors(kAnchors, 20, 17);
    f.motion = video.motion;
    VideoSource source(f.mp4, kSize, FitMode::none);
    cv::Mat frame;
    while (source.read(frame)) f.decoded.push_back(frame);
    return f;
  }();
  return f;
}

double process_cpu_s() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_utime.tv_sec + usage.ru_stime.tv_sec +
         1e-6 * (usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}

// Adds the process CPU time per iteration as a counter.
class ProcessCpu {
 public:
  explicit ProcessCpu(benchmark::State& state) : state_(state), start_(process_cpu_s()) {}
  ~ProcessCpu() {
    state_.counters["process_cpu_ms"] =
        1e3 * (process_cpu_s() - start_) / static_cast<double>(state_.iterations());
  }

 private:
  benchmark::State& state_;
  double start_;
};

double max_error(const Tracks& tracks, const Fixture& f) {
  double worst = 0;
  for (int t = 0; t < tracks.frames; ++t)
    for (int k = 0; k < tracks.anchors; ++k)
      if (tracks.alpha(t, k) > 0)
        worst =
            std::max(worst, (tracks.at(t, k) - testing::apply(f.motion[static_cast<size_t>(t)],
                                                              f.anchors[static_cast<size_t>(k)].uv))
                                .norm());
  return worst;
}

double visible_fraction(const Tracks& tracks) {
  int visible = 0;
  for (const double a : tracks.confidence) visible += a > 0;
  return static_cast<double>(visible) / static_cast<double>(tracks.confidence.size());
}

void BM_Decode(benchmark::State& state) {
  const Fixture& f = fixture();
  ProcessCpu cpu(state);
  for (auto _ : state) {
    VideoSource source(f.mp4, kSize, FitMode::none);
    cv::Mat frame;
    int frames = 0;
    while (source.read(frame)) ++frames;
    benchmark::DoNotOptimize(frames);
    if (frames != kFrames) state.SkipWithError("wrong frame count");
  }
}

void BM_TrackLk(benchmark::State& state) {
  const Fixture& f = fixture();
  ProcessCpu cpu(state);
  Tracks tracks;
  for (auto _ : state) {
    VideoSource source(f.mp4, kSize, FitMode::none);
    tracks = track_lk(f.first, f.anchors, source, TrackingParams{});
  }
  state.counters["max_err_px"] = max_error(tracks, f);
  state.counters["visible"] = visible_fraction(tracks);
}

void BM_TrackLkDecoded(benchmark::State& state) {
  const Fixture& f = fixture();
  ProcessCpu cpu(state);
  Tracks tracks;
  for (auto _ : state) {
    VideoSource source(f.decoded, "decoded", kSize, FitMode::none);
    tracks = track_lk(f.first, f.anchors, source, TrackingParams{});
  }
  state.counters["max_err_px"] = max_error(tracks, f);
}

void BM_TrackDis(benchmark::State& state) {
  const Fixture& f = fixture();
  ProcessCpu cpu(state);
  Tracks tracks;
  for (auto _ : state) {
    VideoSource source(f.mp4, kSize, FitMode::none);
    tracks = track_dis(f.first, f.anchors, source, TrackingParams{});
  }
  state.counters["max_err_px"] = max_error(tracks, f);
  state.counters["visible"] = visible_fraction(tracks);
}

BENCHMARK(BM_Decode)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(BM_TrackLk)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(BM_TrackLkDecoded)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(BM_TrackDis)->Unit(benchmark::kMillisecond)->MinTime(1.0);

}  // namespace

BENCHMARK_MAIN();
