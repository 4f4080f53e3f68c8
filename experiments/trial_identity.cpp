#include "experiments/trial_identity.hpp"

#include <algorithm>
#include <charconv>
#include <cstdio>

#include "core/common/error.hpp"

namespace gv2r::exp {

const std::vector<std::string>& known_tasks() {
  static const std::vector<std::string> tasks = {"pouring", "lifting", "delivery", "sweeping"};
  return tasks;
}

const std::vector<std::string>& known_perturb_levels() {
  static const std::vector<std::string> levels = {"fixed", "mild", "moderate"};
  return levels;
}

std::uint64_t derive_trial_seed(std::uint64_t base_seed, std::string_view task, int trial_index) {
  const auto& tasks = known_tasks();
  const auto it = std::find(tasks.begin(), tasks.end(), task);
  core::require_input(it != tasks.end(), "unknown task '" + std::string(task) + "'");
  core::require_input(trial_index >= 0 && trial_index < kSeedStridePerTask,
                      "trial index " + std::to_string(trial_index) + " out of range");
  const auto task_code = static_cast<std::uint64_t>(it - tasks.begin());
  return base_seed + static_cast<std::uint64_t>(kSeedStridePerTask) * task_code +
         static_cast<std::uint64_t>(trial_index);
}

std::string make_trial_key(std::string_view task, std::string_view perturb, int trial_index) {
  char index[16];
  std::snprintf(index, sizeof(index), "%03d", trial_index);
  return std::string(task) + "-" + std::string(perturb) + "-" + index;
}

std::string TrialId::to_string() const {
  return variant + "/" + task + "/" + perturb + "/" + std::to_string(trial_index);
}

namespace {

bool parse_int(std::string_view text, int& value) {
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  return ec == std::errc() && end == text.data() + text.size() && !text.empty();
}

}  // namespace

Shard parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  Shard shard;
  const bool parsed = slash != std::string::npos &&
                      parse_int(std::string_view(text).substr(0, slash), shard.index) &&
                      parse_int(std::string_view(text).substr(slash + 1), shard.count);
  core::require_input(parsed, "--shard " + text + ": expected i/N, e.g. 0/4");
  core::require_input(shard.count >= 1 && shard.index >= 0 && shard.index < shard.count,
                      "--shard " + text + ": need 0 <= i < N (shards are numbered from 0)");
  return shard;
}

}  // namespace gv2r::exp
