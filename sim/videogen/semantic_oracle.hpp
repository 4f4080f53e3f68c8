#pragma once
// An ORACLE semantic screen for the twin's generated-video stand-in: it reads the ground
// truth written by SimVideoGenerator (<ground_truth_dir>/<name>.json) -- which a real VLM
// never has -- and fails candidates that carry a wrong_semantics artifact. To model an
// imperfect VLM, its verdict is flipped with probability error_rate, decided per candidate
// name from the seed (the same candidate always gets the same verdict).

#include <cstdint>
#include <filesystem>
#include <string>

#include "core/config/config.hpp"
#include "core/pipeline/semantic_screen.hpp"

namespace gv2r::sim {

struct OracleScreenOptions {
  double error_rate = 0.0;  ///< probability of a flipped verdict, [0, 1]
  std::uint64_t seed = 0;
  /// Reads videogen.oracle.error_rate and .seed. Throws core::InputError for bad values.
  static OracleScreenOptions from_config(const core::Config& config);
  bool operator==(const OracleScreenOptions&) const = default;
};

class OracleSemanticScreen : public core::SemanticScreen {
 public:
  /// Throws core::InputError for an error rate outside [0, 1].
  OracleSemanticScreen(std::filesystem::path ground_truth_dir, OracleScreenOptions options);
  /// Throws core::InputError when the candidate's ground truth is missing or malformed.
  core::ScreenVerdict screen(const core::CandidateVideo& candidate,
                             const std::string& instruction) override;
  /// "semantic ORACLE over sim videogen ground truth (error rate 0.1, seed 0)".
  std::string describe() const override;

 private:
  std::filesystem::path ground_truth_dir_;
  OracleScreenOptions options_;
};

}  // namespace gv2r::sim
