#pragma once
// Visual check of Phase 1: anchors drawn on the first frame, coloured by part, with their ids.

#include <opencv2/core.hpp>

#include "core/anchors/anchor_set.hpp"

namespace gv2r::core {

/// A colour per part name, stable across runs (hash of the name).
cv::Scalar part_colour(const std::string& part);

/// A copy of `rgb_bgr` with the part masks' outlines (optional, may be empty) and the anchors.
cv::Mat draw_anchor_overlay(const cv::Mat& rgb_bgr, const AnchorSet& anchors);

}  // namespace gv2r::core
