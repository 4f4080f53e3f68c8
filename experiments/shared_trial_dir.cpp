#include "experiments/shared_trial_dir.hpp"

#include <fstream>

namespace gv2r::exp {

void SharedTrialDir::ensure(const std::function<void(const std::filesystem::path&)>& make) {
  const std::lock_guard<std::mutex> guard(mutex_);
  const std::filesystem::path marker = dir_ / ".complete";
  if (std::filesystem::exists(marker)) return;
  // Leftovers of an interrupted make are not trusted.
  std::filesystem::remove_all(dir_);
  std::filesystem::create_directories(dir_);
  make(dir_);
  std::ofstream(marker) << "complete\n";
}

}  // namespace gv2r::exp
