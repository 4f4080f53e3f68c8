#pragma once
// The folder that every variant of one trial shares, e.g. for the trial's generated candidate
// videos: they depend on the trial seed only, so they are made once and reused by each
// variant (GenVid2Robot, its ablations and the baselines all judge the same candidates).

#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <typeindex>
#include <utility>

namespace gv2r::exp {

class SharedTrialDir {
 public:
  explicit SharedTrialDir(std::filesystem::path dir) : dir_(std::move(dir)) {}
  SharedTrialDir(const SharedTrialDir&) = delete;
  SharedTrialDir& operator=(const SharedTrialDir&) = delete;

  /// The folder (not created until ensure() or the caller creates it).
  const std::filesystem::path& path() const { return dir_; }

  /// The cache hook. Runs `make(path())` unless a previous call (in this run or an earlier,
  /// resumed run) completed it; the folder is created first. Holds this trial's lock while it
  /// checks and makes, so variants running concurrently on other workers wait for the first
  /// one and then reuse its files. Completion is marked by a file `.complete` written after
  /// `make` returns, so a run killed while making starts over cleanly (the folder is emptied).
  /// Exceptions from `make` propagate and leave the folder incomplete.
  void ensure(const std::function<void(const std::filesystem::path&)>& make);

  /// For callers that need their own protocol: the lock ensure() uses.
  std::unique_lock<std::mutex> lock() { return std::unique_lock<std::mutex>(mutex_); }

  /// An in-memory object shared by every variant of this trial within this run, made by `make`
  /// on the first call with `name` (e.g. the coordination of the trial's candidate cache,
  /// sim::CandidateCache, which keeps its files under path()). Thread-safe. Throws
  /// std::logic_error when `name` was made with another type.
  template <class T>
  std::shared_ptr<T> object(const std::string& name,
                            const std::function<std::shared_ptr<T>()>& make) {
    const std::lock_guard<std::mutex> guard(objects_mutex_);
    auto found = objects_.find(name);
    if (found == objects_.end())
      found = objects_.emplace(name, Slot{std::type_index(typeid(T)), make()}).first;
    if (found->second.type != std::type_index(typeid(T)))
      throw std::logic_error("shared trial object '" + name + "' has another type");
    return std::static_pointer_cast<T>(found->second.object);
  }

 private:
  struct Slot {
    std::type_index type;
    std::shared_ptr<void> object;
  };
  std::filesystem::path dir_;
  std::mutex mutex_;
  std::mutex objects_mutex_;
  std::map<std::string, Slot> objects_;
};

}  // namespace gv2r::exp
