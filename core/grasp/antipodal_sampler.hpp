#pragma once
// Built-in grasp candidate generator for a parallel-jaw gripper on the RGB-D point cloud (the
// stand-in for AnyGrasp). For surface points sampled from the object mask and a few approach
// directions (against the surface normal, straight down, horizontal, along the line of sight),
// closing axes are swept
// around the approach and the fingers are placed a few insertion depths past the surface. The
// object points between the fingers (the closing region) give the width, which must fit the
// stroke with clearance on both sides; the contacts are the points at the two extremes along
// the closing axis, and the grasp is antipodal when the line between the contact centroids
// lies inside both friction cones. The score s_j in [0, 1] is the antipodal margin (how far
// inside the cones; 1 = contact normals exactly along the closing axis) times a pad factor in
// [0.5, 1]: the pads should bear on the object across their width and touch it with some
// finger length to spare rather than at the very tips. Approaches pointing upwards, fingers
// below the table plane
// and fingers or palm in collision with the scene are rejected. The survivors are ranked by the
// antipodal score s_j and thinned by non-maximum suppression.
//
// Frames: candidates in the base frame, TCP convention (z approach, x closing).

#include <cstdint>
#include <vector>

#include "core/config/config.hpp"
#include "core/grasp/grasp_candidate.hpp"
#include "core/grasp/grasp_scene.hpp"
#include "core/kinematics/gripper_model.hpp"

namespace gv2r::core {

struct AntipodalOptions {
  int samples = 120;  ///< surface points drawn from the mask
  uint64_t seed = 0;
  int closing_angles = 8;  ///< closing-axis directions per approach, over 180 degrees
  std::vector<double> insertion_depths_m = {0.015, 0.03};  ///< fingertips past the surface point
  double finger_clearance_m = 0.01;  ///< free space each side of the object when opened
  double min_width_m = 0.005;
  double contact_band_m = 0.004;      ///< depth of the contact sets at the two extremes
  int min_contact_points = 3;         ///< per side, with normals
  int min_region_points = 10;         ///< object points between the fingers
  double friction_coefficient = 0.5;  ///< mu: friction cone half-angle atan(mu)
  /// A contact on the silhouette sees only the rim of a hidden face, whose normal may turn this
  /// far away from the camera; the antipodal test allows it.
  double silhouette_normal_slack_deg = 30.0;
  double max_approach_elevation_deg = 10.0;  ///< approach at most this far above horizontal
  double table_clearance_m = 0.005;          ///< gripper shapes must stay this far above the table
  double probe_spacing_m = 0.008;            ///< collision probe spacing on the gripper shapes
  int max_candidates = 40;                   ///< kept after non-maximum suppression
  double nms_distance_m = 0.01;
  double nms_angle_deg = 15.0;

  /// Reads the `grasp` section. Throws InputError.
  static AntipodalOptions from_config(const Config& config);
  /// Member-wise (the defaults test compares from_config(defaults) with X{}).
  bool operator==(const AntipodalOptions&) const = default;
};

/// Why grasp hypotheses were dropped (for diagnosis: "why is there no grasp?").
struct AntipodalStats {
  long hypotheses = 0;      ///< (sample, approach, closing axis, insertion) evaluated
  long too_few_points = 0;  ///< fewer than min_region_points between the fingers
  long too_thin = 0;        ///< width below min_width_m
  long too_wide = 0;        ///< width + clearance beyond the stroke
  long no_contacts = 0;     ///< too few contact points with normals on a side
  long not_antipodal = 0;   ///< contact normals outside the friction cones
  long collisions = 0;      ///< gripper in collision (tested after suppression)
  long kept = 0;
};

/// Candidates sorted by score (best first); empty when the mask holds no graspable surface.
/// Deterministic for a given options.seed. `stats`, when given, receives the rejection counts.
std::vector<GraspCandidate> sample_antipodal_grasps(const GraspScene& scene,
                                                    const GripperModel& gripper,
                                                    const AntipodalOptions& options,
                                                    AntipodalStats* stats = nullptr);

/// Rotation distance between two grasps treating a half turn about the approach axis as the
/// same grasp (the jaws are symmetric), radians.
double grasp_rotation_distance(const Pose& a, const Pose& b);

}  // namespace gv2r::core
