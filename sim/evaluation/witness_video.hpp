#pragma once
// The third-person video of an execution in the twin (execution_witness.mp4): at every camera
// read of the executor, the twin's witness camera is rendered too. Evaluation only: it holds
// the twin, and the pipeline never sees what it renders.

#include <filesystem>
#include <memory>

#include "hardware/execution/execution_video.hpp"
#include "sim/twin/twin.hpp"

namespace gv2r::sim {

class WitnessVideo final : public hw::ExecutionObserver {
 public:
  /// `fps` = 1 / the executor's measure period, as the execution video.
  WitnessVideo(std::shared_ptr<Twin> twin, std::filesystem::path path, double fps);

  void on_frame(const hw::RgbdFrame& frame) override;
  /// Writes the last frame; frames() counts it from then on.
  void flush() { video_.flush(); }
  int frames() const { return video_.frames(); }

 private:
  std::shared_ptr<Twin> twin_;
  hw::ExecutionVideo video_;  // given no samples: the frames are written as rendered
};

}  // namespace gv2r::sim
