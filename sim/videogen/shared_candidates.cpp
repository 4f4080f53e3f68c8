#include "sim/videogen/shared_candidates.hpp"

#include <cstdio>
#include <fstream>
#include <optional>

#include "core/common/error.hpp"
#include "core/common/random.hpp"

namespace gv2r::sim {

std::string candidate_cache_key(const core::Config& config, const std::string& task,
                                const std::string& perturb, std::uint64_t seed) {
  const nlohmann::json resolved = config.to_json();
  // nlohmann::json objects are ordered by key: the dump is canonical.
  const std::string fingerprint = task + "\n" + perturb + "\n" + std::to_string(seed) + "\n" +
                                  resolved.value("sim", nlohmann::json()).dump() + "\n" +
                                  resolved.value("videogen", nlohmann::json()).dump();
  char hex[17];
  std::snprintf(hex, sizeof(hex), "%016llx",
                static_cast<unsigned long long>(core::Random::label(fingerprint)));
  return std::string("videogen-") + hex;
}

CandidateCache::CandidateCache(std::filesystem::path dir, std::string key)
    : dir_(std::move(dir)), key_(std::move(key)) {}

std::filesystem::path CandidateCache::marker(std::size_t index) const {
  std::string name = "c";  // (not "c" + ...: GCC 12 warns falsely, -Wrestrict)
  name += std::to_string(index);
  return dir_ / "complete" / name;
}

bool CandidateCache::complete(std::size_t index) const {
  return std::filesystem::exists(marker(index));
}

int CandidateCache::ensure(const std::vector<std::size_t>& indices,
                           const std::function<void(std::size_t)>& render) {
  int rendered = 0;
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    // Claim the first candidate nobody has; wait only when all missing ones are claimed.
    bool waiting = false;
    std::optional<std::size_t> claimed;
    for (const std::size_t index : indices) {
      if (complete(index)) continue;
      if (rendering_.count(index)) {
        waiting = true;
        continue;
      }
      claimed = index;
      break;
    }
    if (!claimed) {
      if (!waiting) return rendered;
      changed_.wait(lock);
      continue;
    }
    rendering_.insert(*claimed);
    lock.unlock();
    try {
      // Leftovers of a render killed in an earlier run are overwritten file by file.
      render(*claimed);
      std::filesystem::create_directories(marker(*claimed).parent_path());
      std::ofstream(marker(*claimed)) << "complete\n";
      if (!complete(*claimed))
        throw core::InputError(marker(*claimed).string() + ": cannot write the marker");
    } catch (...) {
      lock.lock();
      rendering_.erase(*claimed);
      changed_.notify_all();
      throw;
    }
    lock.lock();
    rendering_.erase(*claimed);
    ++rendered;
    changed_.notify_all();
  }
}

namespace {

const std::shared_ptr<CandidateCache>& checked(const std::shared_ptr<CandidateCache>& cache) {
  core::require_input(cache != nullptr, "videogen: no candidate cache");
  return cache;
}

}  // namespace

SharedVideoGenerator::SharedVideoGenerator(std::shared_ptr<Twin> twin, VideoGenOptions options,
                                           std::shared_ptr<CandidateCache> cache)
    : cache_(checked(cache)), generator_(std::move(twin), std::move(options), cache_->dir()) {}

std::vector<core::CandidateVideo> SharedVideoGenerator::draw(std::size_t count) {
  std::vector<std::size_t> indices;
  for (std::size_t k = 0; k < count; ++k) indices.push_back(drawn_ + k);
  rendered_ += static_cast<std::size_t>(
      cache_->ensure(indices, [this](std::size_t index) { generator_.render(index); }));
  drawn_ += count;
  std::vector<core::CandidateVideo> out;
  for (const std::size_t index : indices) out.push_back(generator_.files(index));
  return out;
}

std::string SharedVideoGenerator::describe() const {
  return generator_.describe() + "; shared by the variants of the trial (" + cache_->key() + ")";
}

}  // namespace gv2r::sim
