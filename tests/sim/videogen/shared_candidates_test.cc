// Candidate videos of a trial generated once and reused by every variant: the claim
// protocol of the cache, its key, and two variants of one trial in the twin that judge
// bit-identical candidates while only the first renders them.

#include "sim/videogen/shared_candidates.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <stdexcept>
#include <thread>

#include "core/io/text_file.hpp"
#include "core/pipeline/motion_estimator.hpp"
#include "sim/trial/sim_trial.hpp"

namespace gv2r::sim {
namespace {
namespace fs = std::filesystem;

fs::path out_dir(const std::string& name) {
  const fs::path dir = fs::path(GV2R_TEST_OUTPUT_DIR) / "shared_candidates" / name;
  fs::remove_all(dir);
  return dir;
}

// ---- The cache protocol, with a stand-in render (no twin). --------------------------------

TEST(CandidateCache, ConcurrentCallersRenderEachCandidateOnceAndShareTheWork) {
  const fs::path dir = out_dir("protocol");
  CandidateCache cache(dir, "k");
  std::map<std::size_t, std::atomic<int>> renders;
  for (std::size_t k = 0; k < 6; ++k) renders[k] = 0;
  std::atomic<int> rendered_total{0};
  std::atomic<int> concurrent{0}, max_concurrent{0};
  auto render = [&](std::size_t k) {
    const int now = ++concurrent;
    max_concurrent = std::max(max_concurrent.load(), now);
    ++renders[k];
    std::this_thread::sleep_for(std::chrono::milliseconds(30));
    --concurrent;
  };
  std::vector<std::thread> threads;
  for (int t = 0; t < 3; ++t)
    threads.emplace_back([&] {
      rendered_total += cache.ensure({0, 1, 2}, render);
      // When ensure returns, every requested candidate is complete.
      for (std::size_t k = 0; k < 3; ++k) EXPECT_TRUE(cache.complete(k));
      rendered_total += cache.ensure({3, 4, 5}, render);
    });
  for (auto& thread : threads) thread.join();
  for (std::size_t k = 0; k < 6; ++k) EXPECT_EQ(renders[k].load(), 1) << "c" << k;
  EXPECT_EQ(rendered_total.load(), 6);
  // Callers render different candidates of a batch at the same time instead of waiting.
  EXPECT_GE(max_concurrent.load(), 2);

  // A later run (e.g. --resume) over the same folder reuses the completed candidates.
  CandidateCache again(dir, "k");
  EXPECT_EQ(again.ensure({0, 5}, [](std::size_t) { FAIL() << "rendered again"; }), 0);
}

TEST(CandidateCache, AFailedRenderIsNotCompleteAndIsRenderedAgain) {
  CandidateCache cache(out_dir("failed"), "k");
  EXPECT_THROW(cache.ensure({0}, [](std::size_t) { throw std::runtime_error("killed"); }),
               std::runtime_error);
  EXPECT_FALSE(cache.complete(0));
  int calls = 0;
  EXPECT_EQ(cache.ensure({0}, [&](std::size_t) { ++calls; }), 1);
  EXPECT_EQ(calls, 1);
  EXPECT_TRUE(cache.complete(0));
}

TEST(CandidateCache, KeyChangesWithWhatTheRenderingReadsOnly) {
  const core::Config base;
  const std::string key = candidate_cache_key(base, "pouring", "fixed", 7);
  EXPECT_EQ(key.rfind("videogen-", 0), 0u);
  EXPECT_EQ(key, candidate_cache_key(base, "pouring", "fixed", 7));
  auto with = [](const std::string& assignment) {
    core::Config config;
    config.set(assignment);
    return config;
  };
  // Other variants of the same trial share ...
  EXPECT_EQ(key, candidate_cache_key(with("verify.filter=false"), "pouring", "fixed", 7));
  EXPECT_EQ(key, candidate_cache_key(with("anchors.strategy=random"), "pouring", "fixed", 7));
  EXPECT_EQ(key,
            candidate_cache_key(with("depth_compensation.enabled=false"), "pouring", "fixed", 7));
  // ... unless the scene or the stand-in differ.
  EXPECT_NE(key, candidate_cache_key(with("videogen.frames=20"), "pouring", "fixed", 7));
  EXPECT_NE(key, candidate_cache_key(with("sim.image_width=320"), "pouring", "fixed", 7));
  EXPECT_NE(key, candidate_cache_key(base, "pouring", "fixed", 8));
  EXPECT_NE(key, candidate_cache_key(base, "pouring", "mild", 7));
  EXPECT_NE(key, candidate_cache_key(base, "lifting", "fixed", 7));
}

// ---- Two variants of one trial in the twin. -------------------------------------------

core::Config small_config(const std::vector<std::string>& overrides = {}) {
  core::Config config;
  for (const char* s : {"sim.image_width=320", "sim.image_height=240", "videogen.frames=24",
                        "run.candidates_per_batch=3", "run.candidate_budget=3"})
    config.set(s);
  for (const std::string& s : overrides) config.set(s);
  return config;
}

SimTrialOutcome run_variant(const core::Config& config, const fs::path& out,
                            const std::shared_ptr<CandidateCache>& cache) {
  static const auto chain =
      core::KinematicChain::from_urdf_file(core::KinematicChain::default_urdf_path());
  static const auto gripper =
      core::GripperModel::from_urdf_file(core::KinematicChain::default_urdf_path());
  auto estimator = core::make_rigid_verification_estimator();
  SimTrialRequest request;
  request.task = "lifting";
  request.seed = 3;
  request.out_dir = out;
  request.write_execution_video = false;
  if (cache)
    request.shared_candidates = [cache](const std::string& key) {
      EXPECT_EQ(key, cache->key());
      return cache;
    };
  return run_sim_trial(request, config, *estimator, chain, gripper);
}

std::string read_bytes(const fs::path& path) {
  return core::read_file_text(path).value_or(std::string());
}

// Verification statistics of two runs over the same candidates, equal bit for bit.
void expect_same_statistics(const hw::TrialResult& a, const hw::TrialResult& b) {
  ASSERT_EQ(a.estimated.size(), b.estimated.size());
  for (std::size_t i = 0; i < a.estimated.size(); ++i) {
    const core::CandidateResult& x = a.estimated[i];
    const core::CandidateResult& y = b.estimated[i];
    SCOPED_TRACE(x.name);
    EXPECT_EQ(x.name, y.name);
    EXPECT_EQ(x.e_mean, y.e_mean);
    EXPECT_EQ(x.e_max, y.e_max);
    EXPECT_EQ(x.r_valid, y.r_valid);
    EXPECT_EQ(x.L_invalid, y.L_invalid);
    EXPECT_EQ(x.anchor_survival, y.anchor_survival);
    ASSERT_EQ(x.frames.size(), y.frames.size());
    for (std::size_t t = 0; t < x.frames.size(); ++t) {
      EXPECT_EQ(x.frames[t].valid, y.frames[t].valid);
      EXPECT_EQ(x.frames[t].visible, y.frames[t].visible);
      EXPECT_EQ(x.frames[t].inliers, y.frames[t].inliers);
      EXPECT_EQ(x.frames[t].reprojection_error_px, y.frames[t].reprojection_error_px);
    }
  }
}

TEST(SharedCandidates, TwoVariantsOfATrialJudgeIdenticalCandidatesRenderedOnce) {
  const fs::path root = out_dir("two_variants");
  const core::Config with_filter = small_config();
  const core::Config without_filter = small_config({"verify.filter=false"});
  const std::string key = candidate_cache_key(with_filter, "lifting", "fixed", 3);
  ASSERT_EQ(key, candidate_cache_key(without_filter, "lifting", "fixed", 3));
  auto cache = std::make_shared<CandidateCache>(root / "shared" / key, key);

  const SimTrialOutcome first = run_variant(with_filter, root / "genvid2robot", cache);
  const SimTrialOutcome second = run_variant(without_filter, root / "without_filter", cache);
  // A private run of the first variant renders its own copy (`genvid2robot run`).
  const SimTrialOutcome alone = run_variant(with_filter, root / "alone", nullptr);

  ASSERT_EQ(first.result.candidates_drawn, 3);
  ASSERT_EQ(second.result.candidates_drawn, 3);
  // Timing-independent evidence: the first rendered every candidate, the second none.
  EXPECT_EQ(first.candidates_rendered, 3);
  EXPECT_EQ(first.candidates_reused, 0);
  EXPECT_EQ(second.candidates_rendered, 0);
  EXPECT_EQ(second.candidates_reused, 3);
  EXPECT_EQ(alone.candidates_rendered, 3);
  EXPECT_TRUE(second.trial_json["evaluation"]["videogen"]["shared"].get<bool>());
  EXPECT_EQ(second.trial_json["evaluation"]["videogen"]["reused"].get<int>(), 3);
  EXPECT_FALSE(fs::exists(root / "without_filter" / "videogen"));
  for (std::size_t k = 0; k < 3; ++k) EXPECT_TRUE(cache->complete(k));

  // Both variants estimated from the same files, so their statistics agree exactly; the
  // privately rendered copy gives the same (the render is deterministic), and so its video
  // file is the same bytes as the shared one.
  ASSERT_FALSE(first.result.estimated.empty());
  expect_same_statistics(first.result, second.result);
  expect_same_statistics(first.result, alone.result);
  EXPECT_EQ(read_bytes(root / "shared" / key / "candidates" / "c0.mp4"),
            read_bytes(root / "alone" / "videogen" / "candidates" / "c0.mp4"));
  // The statistics are not trivial: anchors were tracked and PnP ran.
  const core::CandidateResult& c0 = first.result.estimated.front();
  EXPECT_GT(c0.r_valid, 0.0);
  EXPECT_GT(c0.anchor_survival, 0.0);
  EXPECT_LE(c0.anchor_survival, 1.0);
  // The reusing variant executes the same trial: same selection and outcome as the private run.
  EXPECT_EQ(first.result.success, alone.result.success);
  EXPECT_EQ(first.trial_json["selected"], alone.trial_json["selected"]);
  EXPECT_EQ(first.trial_json["failure"], alone.trial_json["failure"]);
}

}  // namespace
}  // namespace gv2r::sim
