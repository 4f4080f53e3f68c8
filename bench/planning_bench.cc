// Phase 4 benchmarks (their numbers are reported, never asserted in tests):
//   BM_IkFeasibilityAndSmoothing/153  — per-frame IK warm-started, velocity-limited timing,
//       spline + Savitzky-Golay joint smoothing and the FK back-check of a 153-frame trajectory
//       (the paper: 0.5 s in PyBullet; target < 20 ms);
//   BM_GraspGenerationAndSelection    — grasp scene, antipodal sampling and S_j selection on a
//       640x480 depth image (the paper: AnyGrasp 2.1 s on a GPU; target < 200 ms); the
//       trajectory-aware variant also checks the induced 153-frame trajectories.
//   BM_GraspGenerationRealScene       — the same on the real 1280x720 watering-can observation.
// Run: build/bench/planning_bench

#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>

#include "core/grasp/antipodal_sampler.hpp"
#include "core/grasp/grasp_selection.hpp"
#include "core/trajectory/trajectory_planner.hpp"
#include "tests/fixtures/motions.hpp"
#include "tests/fixtures/synthetic_rgbd.hpp"

namespace {
using namespace gv2r;

const core::KinematicChain& chain() {
  static const auto c =
      core::KinematicChain::from_urdf_file(core::KinematicChain::default_urdf_path());
  return c;
}
const core::GripperModel& gripper() {
  static const auto g =
      core::GripperModel::from_urdf_file(core::KinematicChain::default_urdf_path());
  return g;
}

void BM_IkFeasibilityAndSmoothing(benchmark::State& state) {
  const int frames = static_cast<int>(state.range(0));
  const core::Config config;
  const auto options = core::TrajectoryOptions::from_config(config);
  Eigen::VectorXd q_grasp(7);
  q_grasp << 0.0, 0.6, 0.0, 1.4, 0.0, 1.1, 0.0;
  const core::Pose T_base_grasp = chain().fk(q_grasp);
  // A pouring-like motion: lift 12 cm and tilt 60 degrees about a horizontal axis.
  const auto tcp = core::induce_tcp_trajectory(
      fixtures::lift_and_tilt(frames, T_base_grasp.translation(), 0.12, 60.0 * M_PI / 180.0),
      T_base_grasp);
  core::IkWorkspace workspace(chain());
  bool feasible = true;
  for (auto _ : state) {
    const auto plan = core::plan_joint_trajectory(chain(), tcp, q_grasp, options, workspace);
    feasible = feasible && plan.feasible;
    benchmark::DoNotOptimize(plan.smoothed.trajectory.q.data());
  }
  state.counters["feasible"] = feasible ? 1 : 0;
}
BENCHMARK(BM_IkFeasibilityAndSmoothing)->Arg(153)->Unit(benchmark::kMillisecond);

void grasp_benchmark(benchmark::State& state, const core::SceneBundle& bundle,
                     const std::vector<core::MotionSample>* motion) {
  core::Config config;
  const auto scene_options = core::GraspSceneOptions::from_config(config);
  const auto sampler_options = core::AntipodalOptions::from_config(config);
  const auto selection_options = core::GraspSelectionOptions::from_config(config);
  const auto trajectory_options = core::TrajectoryOptions::from_config(config);
  const core::TrajectoryContext context{motion, trajectory_options};
  size_t candidates = 0;
  core::AntipodalStats stats;
  bool selected = true;
  for (auto _ : state) {
    const auto scene = core::GraspScene::from_bundle(bundle, scene_options);
    const auto grasps = core::sample_antipodal_grasps(scene, gripper(), sampler_options, &stats);
    const auto selection = core::select_grasp(scene, gripper(), chain(), grasps, selection_options,
                                              trajectory_options.ik, motion ? &context : nullptr);
    candidates = grasps.size();
    selected = selected && selection.best() != nullptr;
    benchmark::DoNotOptimize(selection.scored.data());
  }
  state.counters["candidates"] = static_cast<double>(candidates);
  state.counters["hypotheses"] = static_cast<double>(stats.hypotheses);
  state.counters["selected"] = selected ? 1 : 0;
}

const core::SceneBundle& box_scene() {
  static const auto bundle = fixtures::render_on_table(fixtures::Box{}, fixtures::default_camera(),
                                                       fixtures::vga_intrinsics());
  return bundle;
}

void BM_GraspGenerationAndSelection(benchmark::State& state) {
  grasp_benchmark(state, box_scene(), nullptr);
}
BENCHMARK(BM_GraspGenerationAndSelection)->Unit(benchmark::kMillisecond);

void BM_GraspGenerationAndSelectionTrajectoryAware(benchmark::State& state) {
  static const auto motion =
      fixtures::lift_and_tilt(153, Eigen::Vector3d(0.4, 0.0, 0.04), 0.10, 40.0 * M_PI / 180.0);
  grasp_benchmark(state, box_scene(), &motion);
}
BENCHMARK(BM_GraspGenerationAndSelectionTrajectoryAware)->Unit(benchmark::kMillisecond);

void BM_GraspGenerationRealScene(benchmark::State& state) {
  // The optional real scene bundle, found through GV2R_SHARED_DATA_DIR (README.md).
  const std::string scene = std::string(GV2R_SHARED_DATA_DIR) + "/rigvid-wateringcan/scene";
  if (!std::filesystem::exists(scene)) {
    state.SkipWithError(("no real scene bundle in GV2R_SHARED_DATA_DIR: " + scene).c_str());
    return;
  }
  static const auto bundle = core::read_scene_bundle(scene);
  grasp_benchmark(state, bundle, nullptr);
}
BENCHMARK(BM_GraspGenerationRealScene)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
