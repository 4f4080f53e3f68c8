#pragma once
// The plane the objects of a real RGB-D observation stand on (a table), fitted to the depth of
// the lower part of the image, where the table shows in a tabletop scene.

#include <opencv2/core.hpp>
#include <optional>

#include "core/geometry/plane_fit.hpp"
#include "core/io/scene_bundle.hpp"

namespace gv2r::core {

/// Fits the support plane to the valid depth pixels of the lowest `band` fraction of the image
/// that are not in `exclude` (CV_8U, nonzero = object; may be empty), RANSAC with a 6 mm
/// threshold. The normal points up, towards the camera's -y half-space. nullopt when fewer
/// than 100 pixels qualify or no plane holds a third of them.
std::optional<Plane> fit_support_plane(const SceneBundle& scene, const cv::Mat& exclude,
                                       double band = 0.3);

}  // namespace gv2r::core
