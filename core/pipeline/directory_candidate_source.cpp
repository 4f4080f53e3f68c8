#include "core/pipeline/directory_candidate_source.hpp"

#include "core/common/error.hpp"

namespace gv2r::core {
namespace fs = std::filesystem;

DirectoryCandidateSource::DirectoryCandidateSource(const fs::path& dir,
                                                   const fs::path& mono_depth_dir)
    : dir_(dir), mono_depth_dir_(mono_depth_dir), listed_(list_candidates(dir)) {
  require_input(mono_depth_dir.empty() || fs::is_directory(mono_depth_dir),
                mono_depth_dir.string() + ": mono-depth directory does not exist");
}

std::vector<CandidateVideo> DirectoryCandidateSource::draw(std::size_t count) {
  std::vector<CandidateVideo> drawn;
  while (drawn.size() < count && next_ < listed_.size()) {
    const Candidate& c = listed_[next_++];
    CandidateVideo video{c.name, c.path, {}};
    if (!mono_depth_dir_.empty() && fs::is_directory(mono_depth_dir_ / c.name))
      video.mono_depth = mono_depth_dir_ / c.name;
    drawn.push_back(std::move(video));
  }
  return drawn;
}

std::string DirectoryCandidateSource::describe() const {
  return "candidate videos from " + dir_.string() + " (" + std::to_string(listed_.size()) +
         " listed)";
}

}  // namespace gv2r::core
