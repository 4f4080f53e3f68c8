#pragma once
// What identifies a trial of an experiment, and everything derived from that identity
// deterministically: the seed, the key shared by all variants of the trial, and the shard a
// trial belongs to.
//
// A trial is (variant, task, perturbation level, trial index). Its seed depends on the
// definition's base seed, the task and the trial index only -- not on the variant, so every
// variant of a trial sees the same scene and the same generated candidate videos, and not on
// the perturbation level, so the levels are compared on the same random draws.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace gv2r::exp {

/// The task names (docs/architecture.md), in canonical order.
const std::vector<std::string>& known_tasks();
/// The layout perturbation levels (the paper's Fig. "layout perturbation"), in order.
const std::vector<std::string>& known_perturb_levels();

/// Largest number of trials per task a definition may ask for (seeds of one task are
/// base_seed + kSeedStridePerTask * task_code + trial_index, so they never overlap).
inline constexpr int kSeedStridePerTask = 10000;

/// Seed of trial `trial_index` of `task` (a known task; throws core::InputError otherwise):
/// base_seed + kSeedStridePerTask * (position of task in known_tasks()) + trial_index.
/// Readable on purpose: `genvid2robot run --task pouring --seed <it>` reproduces the trial.
std::uint64_t derive_trial_seed(std::uint64_t base_seed, std::string_view task, int trial_index);

/// Key shared by every variant of one trial, safe as a folder name: "pouring-fixed-007".
std::string make_trial_key(std::string_view task, std::string_view perturb, int trial_index);

struct TrialId {
  std::string variant;
  std::string task;
  std::string perturb;
  int trial_index = 0;

  std::string trial_key() const { return make_trial_key(task, perturb, trial_index); }
  /// "variant/task/perturb/index", for messages.
  std::string to_string() const;
  friend bool operator==(const TrialId&, const TrialId&) = default;
  friend auto operator<=>(const TrialId&, const TrialId&) = default;
};

/// A deterministic slice of an experiment: trial keys are numbered in plan order and key k
/// belongs to shard (k mod count). All variants of a trial are in the same shard, so the
/// generated videos of a trial are made once per shard.
struct Shard {
  int index = 0;  // 0-based, < count
  int count = 1;
  bool contains_key_number(int key_number) const { return key_number % count == index; }
};

/// Parses "i/N" (0 <= i < N). Throws core::InputError "--shard <text>: ..." otherwise.
Shard parse_shard(const std::string& text);

}  // namespace gv2r::exp
