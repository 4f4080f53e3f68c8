// Twin benchmarks: 640x480 RGB + depth + segmentation rendering through OSMesa (llvmpipe),
// and physics of each task scene relative to real time.
//   ./build/bench/sim_bench --benchmark_counters_tabular=true
// Counters: frames_per_s (rendering), real_time_factor = simulated s / wall s (physics),
// real_time_factor_cpu = simulated s / CPU s of the benchmark thread (physics; less
// sensitive than wall time to other processes on a shared machine). Report the medians of
// --benchmark_repetitions=3 --benchmark_report_aggregates_only=true.

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdlib>
#include <ctime>

#include "core/config/config.hpp"
#include "sim/twin/twin.hpp"

namespace {

using namespace gv2r;

double thread_cpu_s() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

sim::TwinOptions options(const std::string& task, int width, int height) {
  ::unsetenv("DISPLAY");
  core::Config config;
  config.set("sim.image_width=" + std::to_string(width));
  config.set("sim.image_height=" + std::to_string(height));
  return sim::TwinOptions::from_config(config, task, sim::LayoutLevel::kMild, 1);
}

void BM_RenderRgbDepthSegmentation(benchmark::State& state) {
  sim::Twin twin(options("pouring", 640, 480));
  twin.render();  // context creation and texture upload are not part of a frame
  for (auto _ : state) {
    const sim::RenderedFrame frame = twin.render();
    benchmark::DoNotOptimize(frame.geom_ids.data);
  }
  state.counters["frames_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RenderRgbDepthSegmentation)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_RenderRgbOnly(benchmark::State& state) {
  sim::Twin twin(options("pouring", 640, 480));
  sim::RenderOptions rgb_only;
  rgb_only.depth = false;
  rgb_only.segmentation = false;
  twin.render(rgb_only);
  for (auto _ : state) benchmark::DoNotOptimize(twin.render(rgb_only).rgb.data);
  state.counters["frames_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RenderRgbOnly)->Unit(benchmark::kMillisecond)->UseRealTime();

// One second of simulated time per iteration while the arm streams a joint sweep (the
// objects rest on the table; in pouring the spheres rest in the cup).
void BM_PhysicsWithStreamedArm(benchmark::State& state, const std::string& task) {
  sim::Twin twin(options(task, 160, 120));
  const Eigen::VectorXd home = twin.arm_position();
  const double period = twin.options().arm.stream_period_s;
  int k = 0;
  const double cpu_start = thread_cpu_s();
  for (auto _ : state) {
    for (int i = 0; i < static_cast<int>(std::lround(1.0 / period)); ++i, ++k) {
      Eigen::VectorXd q = home;
      q(0) += 0.3 * std::sin(0.02 * k);
      twin.stream_arm_target(q);
    }
  }
  state.counters["real_time_factor"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["real_time_factor_cpu"] =
      static_cast<double>(state.iterations()) / (thread_cpu_s() - cpu_start);
  state.counters["contacts"] = twin.data()->ncon;
}
BENCHMARK_CAPTURE(BM_PhysicsWithStreamedArm, pouring, std::string("pouring"))
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_PhysicsWithStreamedArm, lifting, std::string("lifting"))
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_PhysicsWithStreamedArm, delivery, std::string("delivery"))
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_PhysicsWithStreamedArm, sweeping, std::string("sweeping"))
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// Pouring while the spheres are in flight: the cup is turned over kinematically above the
// bowl, then one second of physics is timed.
void BM_PhysicsSpheresInFlight(benchmark::State& state) {
  sim::Twin twin(options("pouring", 160, 120));
  const sim::TwinState start = twin.save_state();
  double cpu_s = 0.0;
  for (auto _ : state) {
    state.PauseTiming();
    twin.restore_state(start);
    core::Pose T_cup = twin.object_pose("cup");
    const Eigen::Vector3d lift(0.0, 0.0, 0.12);
    for (const auto& name : twin.object_names()) {
      if (name != "cup" && name.rfind("sphere_", 0) != 0) continue;
      core::Pose T = twin.object_pose(name);
      T.translation() += lift;
      twin.set_object_pose(name, T);
    }
    (void)T_cup;
    state.ResumeTiming();
    const double cpu_start = thread_cpu_s();
    twin.advance(1.0);
    cpu_s += thread_cpu_s() - cpu_start;
  }
  state.counters["real_time_factor"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["real_time_factor_cpu"] = static_cast<double>(state.iterations()) / cpu_s;
}
BENCHMARK(BM_PhysicsSpheresInFlight)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
