#pragma once
// Candidate videos of one trial rendered once and reused by every variant that judges them
// (GenVid2Robot, its ablations and the baselines in one experiment): the stand-in's candidate
// c<k> depends only on the twin's scene (task, layout level, seed, config sections `sim` and
// `videogen`) and k, so the first variant that needs c<k> renders it into a shared folder and
// the others read the same files. Every variant -- the one that rendered and the ones that
// reuse -- reads the candidate from those files (the pipeline only ever reads video files), so
// all of them see bit-identical frames.
//
//   CandidateCache          the folder + the coordination of the variants of one trial in one
//                           process: which candidates are complete (marker files, so a resumed
//                           run reuses them too) and which are being rendered right now
//   SharedVideoGenerator    the CandidateSource over a CandidateCache: draws candidates lazily
//                           batch by batch as SimVideoGenerator does, rendering only the missing

#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <vector>

#include "core/config/config.hpp"
#include "core/pipeline/candidate_source.hpp"
#include "sim/videogen/video_generator.hpp"

namespace gv2r::sim {

/// The name of a trial's candidate cache: "videogen-" + 16 hex digits fingerprinting what the
/// candidates depend on -- the task, layout level and seed, and the config sections `sim` (the
/// scene, image size, physics of the initial settle) and `videogen`. Sections the rendering
/// does not read (e.g. `sensor`: the stand-in renders noise-free from the true camera) are not
/// part of it. Variants whose names differ must not share candidates.
std::string candidate_cache_key(const core::Config& config, const std::string& task,
                                const std::string& perturb, std::uint64_t seed);

class CandidateCache {
 public:
  /// `dir` holds the candidates as SimVideoGenerator writes them (candidates/, mono_depth/,
  /// ground_truth/) plus complete/c<k> markers; created on first use.
  CandidateCache(std::filesystem::path dir, std::string key);
  CandidateCache(const CandidateCache&) = delete;
  CandidateCache& operator=(const CandidateCache&) = delete;

  const std::filesystem::path& dir() const { return dir_; }
  const std::string& key() const { return key_; }

  /// Makes sure candidates `indices` are complete in dir(): each one that is neither complete
  /// nor being rendered by another caller is claimed and rendered by `render(index)`, called
  /// WITHOUT the lock (two variants render different candidates at once); the call then waits
  /// for the candidates others are rendering. A candidate is complete when `render` returned
  /// (its marker is written after). If `render` throws, the claim is released (another caller
  /// may render it) and the exception propagates. Returns how many this call rendered.
  int ensure(const std::vector<std::size_t>& indices,
             const std::function<void(std::size_t)>& render);

  /// True when candidate c<index> is complete (e.g. from an earlier, resumed run).
  bool complete(std::size_t index) const;

 private:
  std::filesystem::path marker(std::size_t index) const;
  std::filesystem::path dir_;
  std::string key_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::set<std::size_t> rendering_;
};

class SharedVideoGenerator : public core::CandidateSource {
 public:
  /// Renders with a SimVideoGenerator over `twin` into cache->dir(). Throws core::InputError
  /// when the folders cannot be created.
  SharedVideoGenerator(std::shared_ptr<Twin> twin, VideoGenOptions options,
                       std::shared_ptr<CandidateCache> cache);

  /// Candidates c<k> .. c<k+count-1> (never exhausted), rendered only where missing.
  std::vector<core::CandidateVideo> draw(std::size_t count) override;
  std::string describe() const override;

  std::size_t drawn() const { return drawn_; }
  /// Of the candidates drawn, how many this source rendered itself (the rest were reused).
  std::size_t rendered() const { return rendered_; }

 private:
  std::shared_ptr<CandidateCache> cache_;
  SimVideoGenerator generator_;
  std::size_t drawn_ = 0;
  std::size_t rendered_ = 0;
};

}  // namespace gv2r::sim
