#include "sim/evaluation/witness_video.hpp"

namespace gv2r::sim {

WitnessVideo::WitnessVideo(std::shared_ptr<Twin> twin, std::filesystem::path path, double fps)
    : twin_(std::move(twin)), video_(std::move(path), fps) {}

void WitnessVideo::on_frame(const hw::RgbdFrame& frame) {
  hw::RgbdFrame witness;
  witness.stamp_s = frame.stamp_s;
  witness.rgb = twin_->render_witness();
  video_.on_frame(witness);
}

}  // namespace gv2r::sim
