#pragma once
// An ORACLE semantic screen for the twin's generated-video stand-in: it reads the ground
// truth written by SimVideoGenerator (<ground_truth_dir>/<name>.json) -- which a real VLM
// never has -- and fails candidates that carry a semantic failure (a wrong_semantics or identity
// artifact, is_semantic_failure). To model an
// imperfect VLM it errs both ways: a semantically wrong candidate passes with probability
// false_accept_rate, a semantically right one fails with probability false_reject_rate, decided
// per candidate name from the seed (the same candidate always gets the same verdict). At both
// rates 0 it is the exact oracle.

#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "core/config/config.hpp"
#include "core/pipeline/semantic_screen.hpp"

namespace gv2r::sim {

struct OracleScreenOptions {
  double false_accept_rate = 0.1;   ///< P(pass | semantically wrong), [0, 1]
  double false_reject_rate = 0.05;  ///< P(fail | semantically right), [0, 1]
  std::uint64_t seed = 0;
  /// Reads videogen.oracle.false_accept_rate, .false_reject_rate and .seed. Throws
  /// core::InputError for bad values.
  static OracleScreenOptions from_config(const core::Config& config);
  /// Throws core::InputError unless both rates are in [0, 1]; `where` prefixes the message.
  void validate(const std::string& where) const;
  bool operator==(const OracleScreenOptions&) const = default;
};

/// Whether a candidate's ground truth (SimVideoGenerator's <name>.json) carries a semantic
/// failure (is_semantic_failure): what the oracle screens for and what the evaluation counts its
/// errors against. Throws core::InputError for a malformed artifact list.
bool has_semantic_failure(const nlohmann::json& ground_truth, const std::string& where);

class OracleSemanticScreen : public core::SemanticScreen {
 public:
  /// Throws core::InputError for an error rate outside [0, 1].
  OracleSemanticScreen(std::filesystem::path ground_truth_dir, OracleScreenOptions options);
  /// Throws core::InputError when the candidate's ground truth is missing or malformed.
  core::ScreenVerdict screen(const core::CandidateVideo& candidate,
                             const std::string& instruction) override;
  /// "semantic ORACLE over sim videogen ground truth (false accept 0.1, false reject 0.05,
  /// seed 0)".
  std::string describe() const override;

 private:
  std::filesystem::path ground_truth_dir_;
  OracleScreenOptions options_;
};

}  // namespace gv2r::sim
