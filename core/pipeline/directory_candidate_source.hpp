#pragma once
// Candidates that a real image-to-video model (e.g. Kling 1.6, five per task in the paper)
// already wrote to a directory (docs/architecture.md "Candidates"). draw() hands them out in name
// order; the directory is the whole budget.

#include <filesystem>
#include <vector>

#include "core/io/video_source.hpp"
#include "core/pipeline/candidate_source.hpp"

namespace gv2r::core {

class DirectoryCandidateSource final : public CandidateSource {
 public:
  /// Lists `dir` (list_candidates: InputError when it is missing or holds no candidate).
  /// `mono_depth_dir`, when given, holds one folder `<name>/` of 16-bit PNG depth frames per
  /// candidate (a monocular video-depth model's output, for the baselines); a candidate
  /// without one gets an empty CandidateVideo::mono_depth.
  explicit DirectoryCandidateSource(const std::filesystem::path& dir,
                                    const std::filesystem::path& mono_depth_dir = {});

  std::vector<CandidateVideo> draw(std::size_t count) override;
  std::string describe() const override;
  std::size_t remaining() const { return listed_.size() - next_; }

 private:
  std::filesystem::path dir_, mono_depth_dir_;
  std::vector<Candidate> listed_;
  std::size_t next_ = 0;
};

}  // namespace gv2r::core
