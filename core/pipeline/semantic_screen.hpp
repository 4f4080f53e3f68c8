#pragma once
// The paper's VLM semantic screening (Phase 2): removes candidates whose task semantics,
// object identity, shape or overall motion direction disagree with the instruction, before
// any geometry is computed. No VLM runs here: implementations are AcceptAllScreen, a reader
// of a real VLM's verdict files (VerdictFileScreen) and, in the twin, an oracle over the
// stand-in's ground truth (sim/videogen/semantic_oracle.hpp) that is called an oracle.

#include <string>

#include "core/pipeline/candidate_source.hpp"

namespace gv2r::core {

struct ScreenVerdict {
  bool pass = true;
  std::string reason;  ///< why it failed (or "" when it passed)
};

class SemanticScreen {
 public:
  virtual ~SemanticScreen() = default;
  virtual ScreenVerdict screen(const CandidateVideo& candidate, const std::string& instruction) = 0;
  virtual std::string describe() const = 0;
};

}  // namespace gv2r::core
