// Fuzz suite: seeded mutations of every input file the commands read (scene bundle, candidate
// videos and frame folders, CoTracker .npy tracks, result.json, --config YAML, experiment
// definitions), each run in a forked child as the command would run it. Every case must end
// in a refusal (exit 2 with a one-line message, 3 not achieved, 4 hardware fault) or a correct
// result: never a crash (signal or internal error, including an allocation beyond the
// address-space cap), never a hang, never an accepted motion further than the gate's
// tolerance from the synthetic scene's truth. Prints: tried / refused / correct / crash.
// GV2R_FUZZ_SEED changes the mutations (default 1).
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <opencv2/core.hpp>
#include <random>
#include <set>

#include "tests/fuzz/fuzz_targets.hpp"
#include "tests/fuzz/mutations.hpp"
#include "tests/fuzz/sandbox.hpp"
#include "tests/fuzz/seed_case.hpp"

namespace gv2r::fuzz {
namespace {

enum class Runner { verify, verify_tracks, plan, config, experiment };
enum class Damage { text, bytes, npy };

struct Target {
  std::string file;  ///< relative to the case folder
  Damage damage;
  Runner runner;
  int cases;
  int huge_png_cases = 0;     ///< of those, PNG headers claiming a huge image
  bool truth_applies = true;  ///< false: the mutation changes what the truth is expressed in
};

const Target kTargets[] = {
    {"scene/camera.json", Damage::text, Runner::verify, 40, 0, false},
    {"scene/task.json", Damage::text, Runner::verify, 20},
    {"scene/depth.png", Damage::bytes, Runner::verify, 24, 4},
    {"scene/rgb.png", Damage::bytes, Runner::verify, 18, 3},
    {"scene/masks/top.png", Damage::bytes, Runner::verify, 14, 2},
    {"candidates/rigid.mp4", Damage::bytes, Runner::verify, 40},
    {"candidates/rigidf/5.png", Damage::bytes, Runner::verify, 18, 3},
    {"tracks/rigid.tracks.npy", Damage::npy, Runner::verify_tracks, 25},
    {"tracks/rigid.visibility.npy", Damage::npy, Runner::verify_tracks, 15},
    {"plan/result.json", Damage::text, Runner::plan, 30},
    {"plan/scene/camera.json", Damage::text, Runner::plan, 10},
    {"config.yaml", Damage::text, Runner::config, 15},
    {"default.yaml", Damage::text, Runner::config, 15},
    {"experiment.yaml", Damage::text, Runner::experiment, 30},
};

constexpr int kTimeoutS = 20;
constexpr long kMemoryCapBytes = 1L << 30;  // beyond the process's own size: 1 GiB

std::string read_bytes(const fs::path& path) { return fixtures::read_whole_file(path); }

void write_bytes(const fs::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary | std::ios::trunc)
      .write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

// The case folder: the seed's inputs the target's runner reads, with only the candidate the
// target is about.
void copy_inputs(const SeedCase& seed, const Target& target, const fs::path& dir) {
  fs::create_directories(dir);
  if (target.runner == Runner::verify || target.runner == Runner::verify_tracks) {
    fs::create_directories(dir / "candidates");
    fs::copy(seed.root / "scene", dir / "scene", fs::copy_options::recursive);
    if (target.file.rfind("candidates/rigidf/", 0) == 0)
      fs::copy(seed.root / "candidates" / "rigidf", dir / "candidates" / "rigidf",
               fs::copy_options::recursive);
    else
      fs::copy_file(seed.root / "candidates" / "rigid.mp4", dir / "candidates" / "rigid.mp4");
    if (target.runner == Runner::verify_tracks)
      fs::copy(seed.root / "tracks", dir / "tracks", fs::copy_options::recursive);
  } else if (target.runner == Runner::plan) {
    fs::copy(seed.root / "plan", dir / "plan", fs::copy_options::recursive);
  } else if (target.file == "config.yaml") {
    std::ofstream(dir / "config.yaml")
        << "verify:\n  eps_mean_px: 4.0\n  ransac_iterations: 80\n"
           "tracking:\n  tracker: lk\n  window_px: 15\n"
           "robot:\n  tcp_offset_m: [0.0, 0.0, 0.13]\n"
           "ik:\n  home_joints_rad: [0.0, 0.6, 0.0, 1.4, 0.0, 1.1, 0.0]\n";
  } else if (target.file == "default.yaml") {
    fs::copy_file(fs::path(GV2R_SOURCE_DIR) / "assets" / "config" / "default.yaml",
                  dir / "default.yaml");
  } else {
    fs::copy_file(fs::path(GV2R_SOURCE_DIR) / "experiments" / "ci_smoke.yaml",
                  dir / "experiment.yaml");
  }
}

Mutation mutate(const Target& target, int index, const std::string& bytes, std::mt19937_64& rng) {
  if (index < target.huge_png_cases) {
    const uint32_t sides[] = {0, 1, 65535, 100000, 0x7fffffffu};
    return png_claiming(bytes, sides[pick(rng, 5)], sides[pick(rng, 5)]);
  }
  if (target.damage == Damage::text) return mutate_text(bytes, rng);
  if (target.damage == Damage::npy && pick(rng, 2) == 0) {
    // The header's text: dtype, order, shape.
    const size_t end = std::min(bytes.size(), bytes.find('\n') + 1);
    Mutation header = mutate_text(bytes.substr(0, end), rng);
    header.bytes += bytes.substr(end);
    header.description = "header: " + header.description;
    return header;
  }
  return mutate_bytes(bytes, rng);
}

int run_case(const Target& target, const SeedCase& seed, const fs::path& dir,
             std::string& message) {
  setenv("OPENCV_FFMPEG_LOGLEVEL", "-8", 1);
  cv::setNumThreads(1);
  const Truth truth =
      target.truth_applies ? Truth{seed.truth_dT_base, seed.anchor_centroid_base} : Truth{};
  switch (target.runner) {
    case Runner::verify:
      return verify_case(dir, false, truth, message);
    case Runner::verify_tracks:
      return verify_case(dir, true, truth, message);
    case Runner::plan:
      return plan_case(dir / "plan", message);
    case Runner::config:
      return config_case(dir / target.file, message);
    case Runner::experiment:
      return experiment_case(dir / target.file, message);
  }
  return 1;
}

struct Counts {
  int tried = 0, bad_input = 0, not_achieved = 0, hardware_fault = 0, correct = 0, crash = 0,
      hang = 0, wrong = 0, multi_line = 0;
  int refused() const { return bad_input + not_achieved + hardware_fault; }
};

// Counts the case; returns a line describing it when it is a failure.
std::string record(const CaseResult& r, Counts& counts) {
  ++counts.tried;
  switch (r.outcome) {
    case Outcome::correct:
      ++counts.correct;
      return "";
    case Outcome::bad_input:
      ++counts.bad_input;
      if (!r.message.empty() && r.message.find('\n') == std::string::npos) return "";
      ++counts.multi_line;
      return "bad input without a one-line message: '" + r.message + "'";
    case Outcome::not_achieved:
      ++counts.not_achieved;
      return "";
    case Outcome::hardware_fault:
      ++counts.hardware_fault;
      return "";
    case Outcome::wrong:
      ++counts.wrong;
      return "wrong result: " + r.message;
    case Outcome::crash:
      ++counts.crash;
      return "crash (exit " + std::to_string(r.exit_code) + "): " + r.message;
    case Outcome::hang:
      ++counts.hang;
      return "hang: " + r.message;
  }
  return "unknown outcome";
}

TEST(FileFuzz, EveryMutatedInputIsRefusedOrHandledCorrectly) {
  const auto start = std::chrono::steady_clock::now();
  const fs::path work = fs::path(GV2R_TEST_OUTPUT_DIR) / ("file_fuzz" + std::to_string(getpid()));
  const SeedCase seed = make_seed_case(work / "seed");
  ASSERT_FALSE(HasFailure());
  const char* seed_env = std::getenv("GV2R_FUZZ_SEED");
  const uint64_t base_seed = seed_env ? std::strtoull(seed_env, nullptr, 10) : 1;
  Counts counts;
  std::vector<std::string> failures;
  std::set<Runner> controlled;
  for (const Target& target : kTargets) {
    std::mt19937_64 rng(base_seed * 1000003u + std::hash<std::string>{}(target.file));
    const fs::path dir = work / "case";
    if (controlled.insert(target.runner).second) {
      // The unmutated inputs: a correct result (and so a truth the gate meets).
      fs::remove_all(dir);
      copy_inputs(seed, target, dir);
      const CaseResult control =
          run_sandboxed([&](std::string& message) { return run_case(target, seed, dir, message); },
                        kTimeoutS, kMemoryCapBytes);
      EXPECT_EQ(control.outcome, Outcome::correct) << target.file << ": " << control.message;
    }
    for (int i = 0; i < target.cases; ++i) {
      fs::remove_all(dir);
      copy_inputs(seed, target, dir);
      const Mutation m = mutate(target, i, read_bytes(dir / target.file), rng);
      write_bytes(dir / target.file, m.bytes);
      const CaseResult r =
          run_sandboxed([&](std::string& message) { return run_case(target, seed, dir, message); },
                        kTimeoutS, kMemoryCapBytes);
      const std::string id = target.file + " #" + std::to_string(i);
      const std::string failure = record(r, counts);
      if (!failure.empty()) failures.push_back(id + " (" + m.description + "): " + failure);
    }
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf(
      "fuzz: tried %d, refused %d (exit 2: %d, exit 3: %d, exit 4: %d), correct %d, crash %d, "
      "hang %d, wrong %d, multi-line messages %d; seed %llu, %.1f s\n",
      counts.tried, counts.refused(), counts.bad_input, counts.not_achieved, counts.hardware_fault,
      counts.correct, counts.crash, counts.hang, counts.wrong, counts.multi_line,
      static_cast<unsigned long long>(base_seed), seconds);
  for (const std::string& failure : failures) std::printf("  FAIL %s\n", failure.c_str());
  EXPECT_GE(counts.tried, 300);
  EXPECT_TRUE(failures.empty()) << failures.size() << " failing cases (listed above)";
  EXPECT_GT(counts.correct, 0);
  EXPECT_GT(counts.bad_input, 0);
  fs::remove_all(work);
}

}  // namespace
}  // namespace gv2r::fuzz
