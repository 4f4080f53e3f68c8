// Twin benchmarks: 640x480 RGB + depth + segmentation rendering through OSMesa (llvmpipe),
// and physics of each task scene relative to real time.
//   ./build/bench/sim_bench --benchmark_counters_tabular=true
// Counters: frames_per_s (rendering), real_time_factor = simulated s / wall s (physics).

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdlib>

#include "core/config/config.hpp"
#include "sim/twin/twin.hpp"

namespace {

using namespace gv2r;

sim::TwinOptions options(const std::string& task, int width, int height) {
  ::unsetenv("DISPLAY");
  core::Config config;
  config.set("sim.image_width=" + std::to_string(width));
  config.set("sim.image_height=" + std::to_string(height));
  return sim::twin_options_from_config(config, task, sim::LayoutLevel::kMild, 1);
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
  for (auto _ : state) {
    for (int i = 0; i < static_cast<int>(std::lround(1.0 / period)); ++i, ++k) {
      Eigen::VectorXd q = home;
      q(0) += 0.3 * std::sin(0.02 * k);
      twin.stream_arm_target(q);
    }
  }
  state.counters["real_time_factor"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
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
    twin.advance(1.0);
  }
  state.counters["real_time_factor"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_PhysicsSpheresInFlight)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
