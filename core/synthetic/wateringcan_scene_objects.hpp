#pragma once
// Object masks of the shared real observation rigvid-wateringcan (a white watering can, a
// green plant in a white pot on a blue/white checked tablecloth before a dark cloth), computed
// from its colour and depth: the objects a re-rendered test case can move besides the can.
// Regions are given as fractions of the image size, so any resolution of the frame works.
//
//   "can"          the bundle's own part mask "can" (the union of its parts when absent)
//   "plant"        the plant and its pot: yellow-green leaf pixels inside the plant's box and
//                  bright neutral-white pot pixels inside the pot's box (the tablecloth's light
//                  cells are bluish), nearer than the cloth behind, largest connected region
//                  (a textured, non-convex object)
//   "cloth_patch"  a quadrilateral of the checked tablecloth in front of the objects (a
//                  textured planar object, like the top of a box)

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "core/io/scene_bundle.hpp"

namespace gv2r::core {

/// The names above, in that order.
std::vector<std::string> wateringcan_scene_object_names();

/// The mask (CV_8U 0/255, the scene's size) of the named object. Throws InputError for an
/// unknown name or when the mask comes out empty (the scene is not this frame).
cv::Mat wateringcan_scene_object_mask(const SceneBundle& scene, const std::string& name);

}  // namespace gv2r::core
