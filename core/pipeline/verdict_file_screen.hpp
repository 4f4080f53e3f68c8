#pragma once
// Semantic screening by a real VLM run elsewhere: its verdict for candidate <name> is read from
// `<verdict_dir>/<name>.screen.json` = {"pass": true|false, "reason": "..."} (reason optional).
// A candidate without a verdict file fails with reason "no verdict" (a missing answer is not
// a pass).

#include <filesystem>

#include "core/pipeline/semantic_screen.hpp"

namespace gv2r::core {

class VerdictFileScreen final : public SemanticScreen {
 public:
  /// Throws InputError when `verdict_dir` does not exist.
  explicit VerdictFileScreen(const std::filesystem::path& verdict_dir);
  /// Throws InputError naming the file when a verdict file is malformed.
  ScreenVerdict screen(const CandidateVideo& candidate, const std::string& instruction) override;
  std::string describe() const override;

 private:
  std::filesystem::path dir_;
};

}  // namespace gv2r::core
