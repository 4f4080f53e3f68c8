#pragma once
// Where generated-video candidates come from (Phase 2, Eq. "generated video candidates"): a
// video model conditioned on the real first image and the instruction. The pipeline only
// draws candidates through this interface, so the same run uses files from a real
// image-to-video model (DirectoryCandidateSource) or the twin's stand-in (sim/videogen).

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace gv2r::core {

/// One drawn candidate, as files the pipeline reads (never in-memory ground truth).
struct CandidateVideo {
  std::string name;             ///< unique within a run, e.g. "c0"
  std::filesystem::path video;  ///< <name>.mp4 or a folder of frame images (docs/architecture.md)
  /// Optional estimated (monocular) depth video for baselines: a folder of 16-bit PNG frames,
  /// depth up to an unknown per-video affine map (units arbitrary). Empty when not available.
  std::filesystem::path mono_depth;
};

class CandidateSource {
 public:
  virtual ~CandidateSource() = default;
  /// Draws up to `count` new candidates (fewer, possibly none, once the source is exhausted).
  /// Names never repeat within one source. Throws InputError for unreadable inputs.
  virtual std::vector<CandidateVideo> draw(std::size_t count) = 0;
  /// One line saying what the source is (e.g. "sim videogen (stand-in), seed 7").
  virtual std::string describe() const = 0;
};

}  // namespace gv2r::core
