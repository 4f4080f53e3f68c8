#pragma once
// No semantic screening: every candidate passes (the default when no VLM verdicts exist).

#include "core/pipeline/semantic_screen.hpp"

namespace gv2r::core {

class AcceptAllScreen final : public SemanticScreen {
 public:
  ScreenVerdict screen(const CandidateVideo&, const std::string&) override { return {true, ""}; }
  std::string describe() const override { return "none (every candidate passes)"; }
};

}  // namespace gv2r::core
