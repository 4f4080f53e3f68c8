#pragma once
// The pixels of an object mask that the lk tracker's templates keep (tracking.mask_templates):
// the mask without its outline, where object and background mix (and a segmentation's outline
// is uncertain by a pixel or two). The anchor sampler takes an anchor's depths from the same
// pixels.

#include <opencv2/core.hpp>

namespace gv2r::core {

/// `mask` (CV_8U, nonzero = object) eroded by two pixels (3x3 neighbourhood, twice). Empty for
/// an empty mask.
cv::Mat lk_template_support(const cv::Mat& mask);

}  // namespace gv2r::core
