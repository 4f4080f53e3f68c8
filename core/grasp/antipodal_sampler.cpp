#include "core/grasp/antipodal_sampler.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <numbers>
#include <optional>
#include <random>

#include "core/common/error.hpp"
#include "core/grasp/gripper_collision.hpp"

namespace gv2r::core {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr int kPadBins = 10;                  // pad-width coverage resolution
constexpr double kTipMarginFraction = 0.2;    // touching this far from the tips is full margin
constexpr double kRecentreThreshold = 0.001;  // pads slide to the touch points beyond this
constexpr size_t kTouchPoints = 3;            // contacts closest to an extreme: where a jaw touches
constexpr double kAxisRefineCos = 0.99966;    // turn the closing axis when off by > 1.5 degrees
constexpr double kSameApproachCos = 0.94;     // approaches within 20 degrees are one

// A neighbour of the sampled point expressed for one approach direction: its coordinates in
// the plane perpendicular to the approach (along e1, e2) and along the approach.
struct Projected {
  double e1, e2, along;
  int index;
};

// One contact set: (alignment of the normal with the outward closing direction, point index,
// distance inside the extreme along the closing axis).
struct Contact {
  double alignment;
  int index;
  double depth;
};

// Where and how the jaw touches one side: the touch points are the (up to) kTouchPoints
// contacts closest to the extreme (the first points a closing jaw meets; moved to the front of
// `contacts`), `touch` their centroid and `normal` their mean normal.
bool contact_summary(std::vector<Contact>& contacts, const std::vector<SurfacePoint>& points,
                     int min_points, Eigen::Vector3d& normal, Eigen::Vector3d& touch) {
  if (static_cast<int>(contacts.size()) < min_points) return false;
  const size_t touching = std::min<size_t>(kTouchPoints, contacts.size());
  std::partial_sort(contacts.begin(), contacts.begin() + static_cast<long>(touching),
                    contacts.end(),
                    [](const Contact& a, const Contact& b) { return a.depth < b.depth; });
  normal.setZero();
  touch.setZero();
  for (size_t i = 0; i < touching; ++i) {
    touch += points[static_cast<size_t>(contacts[i].index)].p_base;
    normal += points[static_cast<size_t>(contacts[i].index)].n_base;
  }
  touch /= static_cast<double>(touching);
  if (normal.norm() < 1e-9) return false;
  normal.normalize();
  return true;
}

// Mean alignment of the touch points' normals with the direction `d` the jaw pushes against.
// A silhouette normal only bounds a hidden face: its true normal may turn away from the camera
// (towards the viewing ray) by up to `slack_rad`, and the most favourable such turn is used.
double touch_alignment(const std::vector<Contact>& contacts,
                       const std::vector<SurfacePoint>& points, const Eigen::Vector3d& d,
                       const Eigen::Vector3d& camera_base, double slack_rad) {
  const size_t touching = std::min<size_t>(kTouchPoints, contacts.size());
  double sum = 0.0;
  for (size_t i = 0; i < touching; ++i) {
    const SurfacePoint& point = points[static_cast<size_t>(contacts[i].index)];
    const double along_normal = point.n_base.dot(d);
    if (!point.silhouette || slack_rad <= 0.0) {
      sum += along_normal;
      continue;
    }
    const double along_ray = (point.p_base - camera_base).normalized().dot(d);
    const double turn = std::clamp(std::atan2(along_ray, along_normal), 0.0, slack_rad);
    sum += std::cos(turn) * along_normal + std::sin(turn) * along_ray;
  }
  return touching > 0 ? sum / static_cast<double>(touching) : -1.0;
}

}  // namespace

AntipodalOptions AntipodalOptions::from_config(const Config& config) {
  AntipodalOptions o;
  o.samples = config.get<int>("grasp.samples");
  o.seed = config.get<uint64_t>("grasp.seed");
  o.closing_angles = config.get<int>("grasp.closing_angles");
  o.insertion_depths_m = config.get<std::vector<double>>("grasp.insertion_depths_m");
  o.finger_clearance_m = config.get<double>("grasp.finger_clearance_m");
  o.min_width_m = config.get<double>("grasp.min_width_m");
  o.contact_band_m = config.get<double>("grasp.contact_band_m");
  o.min_contact_points = config.get<int>("grasp.min_contact_points");
  o.min_region_points = config.get<int>("grasp.min_region_points");
  o.friction_coefficient = config.get<double>("grasp.friction_coefficient");
  o.silhouette_normal_slack_deg = config.get<double>("grasp.silhouette_normal_slack_deg");
  o.max_approach_elevation_deg = config.get<double>("grasp.max_approach_elevation_deg");
  o.table_clearance_m = config.get<double>("grasp.table_clearance_m");
  o.probe_spacing_m = config.get<double>("grasp.probe_spacing_m");
  o.max_candidates = config.get<int>("grasp.max_candidates");
  o.nms_distance_m = config.get<double>("grasp.nms_distance_m");
  o.nms_angle_deg = config.get<double>("grasp.nms_angle_deg");
  require_input(
      o.samples >= 1 && o.closing_angles >= 1 && o.max_candidates >= 1,
      "config: grasp.samples, grasp.closing_angles and grasp.max_candidates must be >= 1");
  require_input(!o.insertion_depths_m.empty(),
                "config: grasp.insertion_depths_m must not be empty");
  require_input(o.friction_coefficient > 0.0, "config: grasp.friction_coefficient must be > 0");
  require_input(o.probe_spacing_m > 0.0, "config: grasp.probe_spacing_m must be > 0");
  return o;
}

double grasp_rotation_distance(const Pose& a, const Pose& b) {
  Pose b_flipped = b;
  b_flipped.linear() =
      b.linear() * Eigen::AngleAxisd(kPi, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return std::min(rotation_distance(a, b), rotation_distance(a, b_flipped));
}

std::vector<GraspCandidate> sample_antipodal_grasps(const GraspScene& scene,
                                                    const GripperModel& gripper,
                                                    const AntipodalOptions& options,
                                                    AntipodalStats* stats_out) {
  AntipodalStats stats;
  const auto& points = scene.object_points();
  std::vector<int> with_normal;
  for (size_t i = 0; i < points.size(); ++i)
    if (points[i].has_normal) with_normal.push_back(static_cast<int>(i));
  if (with_normal.empty()) {
    if (stats_out) *stats_out = stats;
    return {};
  }

  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  const double max_up = std::sin(options.max_approach_elevation_deg * kPi / 180.0);
  const double cos_cone = std::cos(std::atan(options.friction_coefficient));
  const double slack = options.silhouette_normal_slack_deg * kPi / 180.0;
  const Eigen::Vector3d camera_base = scene.T_base_camera().translation();
  const double half_stroke = 0.5 * gripper.max_opening_m;
  const double half_finger_width = 0.5 * gripper.finger_width_m;
  const double tip_z = gripper.fingertip_z_m, root_z = gripper.finger_root_z_m;
  // A point can lie between the fingers only within the finger span along the approach (for
  // some insertion depth) and within a stroke (plus a pad re-centring) of the sample across it.
  const auto [insertion_min, insertion_max] =
      std::minmax_element(options.insertion_depths_m.begin(), options.insertion_depths_m.end());
  const double along_min = root_z + *insertion_min - tip_z;
  const double along_max = *insertion_max;
  const double reach = std::hypot(2.0 * half_stroke + 2.0 * half_finger_width,
                                  std::max(std::abs(along_min), std::abs(along_max)));

  std::mt19937_64 rng(options.seed);
  std::uniform_int_distribution<size_t> pick(0, with_normal.size() - 1);
  std::vector<GraspCandidate> found;
  std::vector<int> neighbours;
  std::vector<Projected> projected, base_slab, own_slab;
  std::vector<Contact> left, right;

  // One grasp hypothesis: approach a, closing axis (c, s) in the (e1, e2) plane, fingertips
  // `insertion` past the sample p, TCP shifted by `shift_y` along y. Returns the candidate and
  // the offset along y from the TCP to the middle of the two touch points.
  struct Evaluation {
    std::optional<GraspCandidate> candidate;  ///< empty when the hypothesis failed
    double touch_offset_y = 0.0;
    /// The closing axis the contact normals ask for, (cos, sin) in the (e1, e2) plane; set when
    /// the contacts were found (whether or not they were antipodal).
    std::optional<Eigen::Vector2d> suggested_axis;
  };
  // Points inside the finger slab |y - shift| <= half width for the closing axis (c, s) in the
  // (e1, e2) plane: their x, y and approach coordinates.
  auto build_slab = [&](double c, double s, double shift_y, std::vector<Projected>& out) {
    out.clear();
    for (const auto& q : projected) {
      const double ly = -s * q.e1 + c * q.e2 - shift_y;
      if (std::abs(ly) <= half_finger_width)
        out.push_back({c * q.e1 + s * q.e2, ly, q.along, q.index});
    }
  };
  auto evaluate = [&](const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& e1,
                      const Eigen::Vector3d& e2, double c, double s, double insertion,
                      double shift_y, const std::vector<Projected>* prebuilt) -> Evaluation {
    Evaluation out;
    ++stats.hypotheses;
    const Eigen::Vector3d x = c * e1 + s * e2;  // closing axis
    const Eigen::Vector3d y = a.cross(x);
    if (!prebuilt) {
      build_slab(c, s, shift_y, own_slab);
      prebuilt = &own_slab;
    }
    const std::vector<Projected>& slab = *prebuilt;
    // TCP on the approach line so that the fingertips are `insertion` past p; its offset along
    // x is re-centred on the object between the fingers.
    const double tcp_along = insertion - tip_z;
    double centre_x = 0.0, x_min = 0.0, x_max = 0.0;
    int region = 0;
    for (int pass = 0; pass < 2; ++pass) {
      x_min = 1e9;
      x_max = -1e9;
      region = 0;
      for (const auto& q : slab) {
        const double lz = q.along - tcp_along;
        if (lz < root_z || lz > tip_z) continue;
        const double lx = q.e1 - centre_x;
        if (std::abs(lx) > half_stroke) continue;
        x_min = std::min(x_min, lx);
        x_max = std::max(x_max, lx);
        ++region;
      }
      if (region == 0) {
        ++stats.too_few_points;
        return out;
      }
      centre_x += 0.5 * (x_min + x_max);
    }
    if (region < options.min_region_points) {
      ++stats.too_few_points;
      return out;
    }
    const double width = x_max - x_min;
    if (width < options.min_width_m) {
      ++stats.too_thin;
      return out;
    }
    if (width + 2.0 * options.finger_clearance_m > gripper.max_opening_m) {
      ++stats.too_wide;
      return out;
    }
    // Contact sets at the two extremes (in the centred frame: +-width/2), and the pad coverage.
    left.clear();
    right.clear();
    unsigned covered_bins = 0;
    for (const auto& q : slab) {
      const double lz = q.along - tcp_along;
      if (lz < root_z || lz > tip_z) continue;
      const double lx = q.e1 - centre_x;
      if (std::abs(lx) > 0.5 * width + 1e-9) continue;
      const int bin = std::clamp(
          static_cast<int>((q.e2 + half_finger_width) / (2.0 * half_finger_width) * kPadBins), 0,
          kPadBins - 1);
      covered_bins |= 1u << bin;
      const SurfacePoint& point = points[static_cast<size_t>(q.index)];
      if (!point.has_normal) continue;
      if (lx >= 0.5 * width - options.contact_band_m)
        right.push_back({point.n_base.dot(x), q.index, 0.5 * width - lx});
      else if (lx <= -0.5 * width + options.contact_band_m)
        left.push_back({-point.n_base.dot(x), q.index, lx + 0.5 * width});
    }
    Eigen::Vector3d n_right, n_left, c_right, c_left;
    if (!contact_summary(right, points, options.min_contact_points, n_right, c_right) ||
        !contact_summary(left, points, options.min_contact_points, n_left, c_left)) {
      ++stats.no_contacts;
      return out;
    }
    // The axis both normals agree with best: n_right - n_left, in the plane of the closing axes.
    const Eigen::Vector2d wanted((n_right - n_left).dot(e1), (n_right - n_left).dot(e2));
    if (wanted.norm() > 1e-6) out.suggested_axis = wanted.normalized();
    // Antipodal: the line between the touch points inside both friction cones (depth differences
    // along the approach do not tilt the jaws), and the normals along the closing axis.
    Eigen::Vector3d line = c_right - c_left;
    line -= line.dot(a) * a;
    if (line.norm() < 1e-6) return out;
    line.normalize();
    const double alignment = std::min(touch_alignment(right, points, line, camera_base, slack),
                                      touch_alignment(left, points, -line, camera_base, slack));
    const double closing_alignment =
        std::min(touch_alignment(right, points, x, camera_base, slack),
                 touch_alignment(left, points, -x, camera_base, slack));
    const double worst = std::min(alignment, closing_alignment);
    if (worst < cos_cone) {
      ++stats.not_antipodal;
      return out;
    }
    const double antipodal = (worst - cos_cone) / (1.0 - cos_cone);

    GraspCandidate& candidate = out.candidate.emplace();
    Pose& T_base_tcp = candidate.T_base_tcp;
    T_base_tcp = Pose::Identity();
    T_base_tcp.linear().col(0) = x;
    T_base_tcp.linear().col(1) = y;
    T_base_tcp.linear().col(2) = a;
    T_base_tcp.translation() = p + tcp_along * a + centre_x * x + shift_y * y;
    // The pads should bear on the object across their width and touch it with some finger
    // length to spare, not at the very tips. A strip of the pad without visible object points
    // still counts as covered when it lies in occluded space (the hidden side of the object):
    // only strips the camera saw empty are not.
    const Eigen::Vector3d touch_mid = 0.5 * (c_right + c_left) - T_base_tcp.translation();
    for (int bin = 0; bin < kPadBins; ++bin) {
      if (covered_bins & (1u << bin)) continue;
      const double bin_y = ((bin + 0.5) / kPadBins * 2.0 - 1.0) * half_finger_width;
      if (scene.occupied(T_base_tcp.translation() + bin_y * y + touch_mid.dot(a) * a))
        covered_bins |= 1u << bin;
    }
    const double coverage = std::popcount(covered_bins) / static_cast<double>(kPadBins);
    const double tip_margin = std::clamp(
        (tip_z - touch_mid.dot(a)) / (kTipMarginFraction * gripper.finger_length_m), 0.0, 1.0);
    candidate.width_m = width;
    candidate.score = antipodal * (0.5 + 0.5 * std::min(coverage, tip_margin));
    candidate.source = "antipodal";
    out.touch_offset_y = touch_mid.dot(y);
    return out;
  };

  for (int sample = 0; sample < options.samples; ++sample) {
    const SurfacePoint& seed_point = points[static_cast<size_t>(with_normal[pick(rng)])];
    const Eigen::Vector3d& p = seed_point.p_base;
    neighbours.clear();
    for (size_t i = 0; i < points.size(); ++i)
      if ((points[i].p_base - p).squaredNorm() < reach * reach)
        neighbours.push_back(static_cast<int>(i));

    // Approaches: into the surface, straight down, horizontal into the surface, and along the
    // line of sight (fingers passing beside the silhouette stay in space the camera saw free).
    std::vector<Eigen::Vector3d> approaches;
    auto add_approach = [&](Eigen::Vector3d a) {
      if (a.norm() < 1e-6) return;
      a.normalize();
      if (a.dot(up) > max_up) return;  // from below: the gripper would enter the table
      for (const auto& existing : approaches)
        if (existing.dot(a) > kSameApproachCos) return;
      approaches.push_back(a);
    };
    add_approach(-seed_point.n_base);
    add_approach(-up);
    Eigen::Vector3d horizontal = -seed_point.n_base;
    horizontal.z() = 0.0;
    if (horizontal.norm() > 0.5) add_approach(horizontal);
    add_approach(p - camera_base);

    for (const Eigen::Vector3d& a : approaches) {
      // Basis of the plane perpendicular to the approach.
      const Eigen::Vector3d e1 =
          (std::abs(a.z()) < 0.9 ? a.cross(up) : a.cross(Eigen::Vector3d::UnitX())).normalized();
      const Eigen::Vector3d e2 = a.cross(e1);
      projected.clear();
      for (int index : neighbours) {
        const Eigen::Vector3d d = points[static_cast<size_t>(index)].p_base - p;
        const double along = d.dot(a);
        if (along < along_min || along > along_max) continue;  // never between the fingers
        projected.push_back({d.dot(e1), d.dot(e2), along, index});
      }
      for (int k = 0; k < options.closing_angles; ++k) {
        const double theta = kPi * k / options.closing_angles;
        const double c = std::cos(theta), s = std::sin(theta);
        build_slab(c, s, 0.0, base_slab);
        for (double insertion : options.insertion_depths_m) {
          Evaluation evaluation = evaluate(p, a, e1, e2, c, s, insertion, 0.0, &base_slab);
          // Turn the closing axis to where the contact normals point (the sampled axes are
          // kPi / closing_angles apart); keep the turned hypothesis when it is valid and better.
          if (evaluation.suggested_axis) {
            const Eigen::Vector2d axis = *evaluation.suggested_axis;
            if (std::abs(axis.x() * c + axis.y() * s) < kAxisRefineCos) {
              Evaluation turned =
                  evaluate(p, a, e1, e2, axis.x(), axis.y(), insertion, 0.0, nullptr);
              if (turned.candidate &&
                  (!evaluation.candidate || turned.candidate->score > evaluation.candidate->score))
                evaluation = turned;
            }
          }
          if (!evaluation.candidate) continue;
          // Slide the pads along y to where the jaws touch (a single view often shows the
          // widest visible chord at one edge of the pads); keep the re-centred grasp if valid.
          if (std::abs(evaluation.touch_offset_y) > kRecentreThreshold) {
            const Eigen::Vector3d x = evaluation.candidate->T_base_tcp.linear().col(0);
            const Evaluation recentred = evaluate(p, a, e1, e2, x.dot(e1), x.dot(e2), insertion,
                                                  evaluation.touch_offset_y, nullptr);
            if (recentred.candidate) evaluation = recentred;
          }
          found.push_back(*evaluation.candidate);
        }
      }
    }
  }

  const GripperProbes probes(gripper, options.probe_spacing_m);
  // Best first (ties: deterministic order of discovery), then non-maximum suppression among
  // the collision-free ones; the collision test (the costly part) runs only on candidates that
  // survive suppression.
  std::stable_sort(
      found.begin(), found.end(),
      [](const GraspCandidate& a, const GraspCandidate& b) { return a.score > b.score; });
  std::vector<GraspCandidate> kept;
  const double nms_angle = options.nms_angle_deg * kPi / 180.0;
  for (const auto& candidate : found) {
    bool suppressed = false;
    for (const auto& k : kept)
      if (translation_distance(k.T_base_tcp, candidate.T_base_tcp) < options.nms_distance_m &&
          grasp_rotation_distance(k.T_base_tcp, candidate.T_base_tcp) < nms_angle) {
        suppressed = true;
        break;
      }
    if (suppressed) continue;
    const double opening =
        std::min(gripper.max_opening_m, candidate.width_m + 2.0 * options.finger_clearance_m);
    if (probes.check(scene, candidate.T_base_tcp, opening, options.table_clearance_m, true)
            .collides()) {
      ++stats.collisions;
      continue;
    }
    kept.push_back(candidate);
    if (static_cast<int>(kept.size()) >= options.max_candidates) break;
  }
  stats.kept = static_cast<long>(kept.size());
  if (stats_out) *stats_out = stats;
  return kept;
}

}  // namespace gv2r::core
