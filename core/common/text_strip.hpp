#pragma once
// Text on images that must stay readable on any background: a line of text on a black strip
// across the image (the verification overlays, the execution video, the stand-in's contact
// sheets). A strip costs a tenth of an outlined text.

#include <opencv2/core.hpp>
#include <string>

namespace gv2r::core {

/// Draws `text` (cv::FONT_HERSHEY_SIMPLEX at `font_scale`, in `colour`) on a black strip across
/// `image` from row `top` down; returns the strip's height in pixels.
int draw_text_strip(cv::Mat& image, const std::string& text, double font_scale,
                    const cv::Scalar& colour = cv::Scalar(255, 255, 255), int top = 0);

}  // namespace gv2r::core
