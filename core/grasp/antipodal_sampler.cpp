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

void add_approach(std::vector<Eigen::Vector3d>& approaches, Eigen::Vector3d a, double max_up) {
  if (a.norm() < 1e-6) return;
  a.normalize();
  if (a.dot(Eigen::Vector3d::UnitZ()) > max_up) return;  // from below: into the table
  for (const auto& existing : approaches)
    if (existing.dot(a) > kSameApproachCos) return;
  approaches.push_back(a);
}

// One sampled surface point p seen along one approach a, with the basis (e1, e2) of the plane
// perpendicular to the approach.
struct ApproachFrame {
  Eigen::Vector3d p, a, e1, e2;
};

// The jaws of one hypothesis: closing axis x, y = a x x, the TCP `tcp_along` along the approach
// from p (fingertips `insertion` past p) and `shift_y` along y.
struct JawFrame {
  Eigen::Vector3d x, y;
  double tcp_along, shift_y;
};

// The object points between the fingers: their middle along x (from the approach line) and their
// extent along x.
struct ClosingRegion {
  double centre_x = 0.0;
  double width = 0.0;
};

// What evaluating one hypothesis gave.
struct Evaluation {
  std::optional<GraspCandidate> candidate;  // empty when the hypothesis failed
  double touch_offset_y = 0.0;  // along y from the TCP to the middle of the two touch points
  // The closing axis the contact normals ask for, (cos, sin) in the (e1, e2) plane; set when the
  // contacts were found (whether or not they were antipodal).
  std::optional<Eigen::Vector2d> suggested_axis;
};

// sample_antipodal_grasps, step by step (the steps of antipodal_sampler.hpp):
//  - hypothesis generation: sample points, their approaches, closing axes, insertion depths;
//    each hypothesis may be turned to the axis its contacts ask for and re-centred on them;
//  - hypothesis evaluation: the closing region, the contacts at its extremes, the antipodal
//    test and the score;
//  - ranking and suppression: best first, non-maximum suppression, then the collision test.
// Holds the derived constants of one call, its working buffers and its statistics.
class AntipodalSampler {
 public:
  AntipodalSampler(const GraspScene& scene, const GripperModel& gripper,
                   const AntipodalOptions& options);

  /// The kept candidates, best first; stats() then holds the rejection counts.
  std::vector<GraspCandidate> run();
  const AntipodalStats& stats() const { return stats_; }

 private:
  // Hypothesis generation.
  void sample_point(const SurfacePoint& seed_point);
  std::vector<Eigen::Vector3d> approaches_for(const SurfacePoint& seed_point) const;
  void project_neighbours(const ApproachFrame& frame);
  void sweep_closing_axes(const ApproachFrame& frame);
  std::optional<GraspCandidate> refined_hypothesis(const ApproachFrame& frame, double c, double s,
                                                   double insertion);
  void build_slab(double c, double s, double shift_y, std::vector<Projected>& out) const;
  // Hypothesis evaluation.
  Evaluation evaluate(const ApproachFrame& frame, double c, double s, double insertion,
                      double shift_y, const std::vector<Projected>* prebuilt);
  bool find_closing_region(const std::vector<Projected>& slab, double tcp_along,
                           ClosingRegion& region);
  unsigned collect_contacts(const std::vector<Projected>& slab, double tcp_along,
                            const ClosingRegion& region, const Eigen::Vector3d& x);
  std::optional<double> antipodal_margin(const Eigen::Vector3d& c_right,
                                         const Eigen::Vector3d& c_left, const Eigen::Vector3d& a,
                                         const Eigen::Vector3d& x);
  GraspCandidate placed_candidate(const ApproachFrame& frame, const JawFrame& jaw,
                                  const ClosingRegion& region, unsigned covered_bins,
                                  const Eigen::Vector3d& c_right, const Eigen::Vector3d& c_left,
                                  double antipodal, double& touch_offset_y) const;
  // Ranking and suppression.
  std::vector<GraspCandidate> rank_and_suppress();
  bool suppressed(const std::vector<GraspCandidate>& kept, const GraspCandidate& candidate) const;

  const GraspScene& scene_;
  const GripperModel& gripper_;
  const AntipodalOptions& options_;
  const std::vector<SurfacePoint>& points_;
  const double max_up_;    // sine of the highest approach elevation
  const double cos_cone_;  // cosine of the friction cone's half-angle
  const double slack_;     // silhouette normal slack, radians
  const Eigen::Vector3d camera_base_;
  const double half_stroke_, half_finger_width_, tip_z_, root_z_;
  // A point can lie between the fingers only within the finger span along the approach (for some
  // insertion depth) and within a stroke (plus a pad re-centring) of the sample across it.
  double along_min_ = 0.0, along_max_ = 0.0, reach_ = 0.0;

  AntipodalStats stats_;
  std::vector<GraspCandidate> found_;
  std::vector<int> neighbours_;
  std::vector<Projected> projected_, base_slab_, own_slab_;
  std::vector<Contact> left_, right_;
};

AntipodalSampler::AntipodalSampler(const GraspScene& scene, const GripperModel& gripper,
                                   const AntipodalOptions& options)
    : scene_(scene),
      gripper_(gripper),
      options_(options),
      points_(scene.object_points()),
      max_up_(std::sin(options.max_approach_elevation_deg * std::numbers::pi / 180.0)),
      cos_cone_(std::cos(std::atan(options.friction_coefficient))),
      slack_(options.silhouette_normal_slack_deg * std::numbers::pi / 180.0),
      camera_base_(scene.T_base_camera().translation()),
      half_stroke_(0.5 * gripper.max_opening_m),
      half_finger_width_(0.5 * gripper.finger_width_m),
      tip_z_(gripper.fingertip_z_m),
      root_z_(gripper.finger_root_z_m) {
  if (options.insertion_depths_m.empty()) return;
  const auto [insertion_min, insertion_max] =
      std::minmax_element(options.insertion_depths_m.begin(), options.insertion_depths_m.end());
  along_min_ = root_z_ + *insertion_min - tip_z_;
  along_max_ = *insertion_max;
  reach_ = std::hypot(2.0 * half_stroke_ + 2.0 * half_finger_width_,
                      std::max(std::abs(along_min_), std::abs(along_max_)));
}

std::vector<GraspCandidate> AntipodalSampler::run() {
  std::vector<int> with_normal;
  for (size_t i = 0; i < points_.size(); ++i)
    if (points_[i].has_normal) with_normal.push_back(static_cast<int>(i));
  if (with_normal.empty()) return {};
  std::mt19937_64 rng(options_.seed);
  std::uniform_int_distribution<size_t> pick(0, with_normal.size() - 1);
  for (int sample = 0; sample < options_.samples; ++sample)
    sample_point(points_[static_cast<size_t>(with_normal[pick(rng)])]);
  return rank_and_suppress();
}

// ---- Hypothesis generation ----

void AntipodalSampler::sample_point(const SurfacePoint& seed_point) {
  const Eigen::Vector3d& p = seed_point.p_base;
  neighbours_.clear();
  for (size_t i = 0; i < points_.size(); ++i)
    if ((points_[i].p_base - p).squaredNorm() < reach_ * reach_)
      neighbours_.push_back(static_cast<int>(i));
  for (const Eigen::Vector3d& a : approaches_for(seed_point)) {
    // Basis of the plane perpendicular to the approach.
    const Eigen::Vector3d e1 = (std::abs(a.z()) < 0.9 ? a.cross(Eigen::Vector3d::UnitZ())
                                                      : a.cross(Eigen::Vector3d::UnitX()))
                                   .normalized();
    const ApproachFrame frame{p, a, e1, a.cross(e1)};
    project_neighbours(frame);
    sweep_closing_axes(frame);
  }
}

// Approaches: into the surface, straight down, horizontal into the surface, and along the line of
// sight (fingers passing beside the silhouette stay in space the camera saw free).
std::vector<Eigen::Vector3d> AntipodalSampler::approaches_for(
    const SurfacePoint& seed_point) const {
  std::vector<Eigen::Vector3d> approaches;
  add_approach(approaches, -seed_point.n_base, max_up_);
  add_approach(approaches, -Eigen::Vector3d::UnitZ(), max_up_);
  Eigen::Vector3d horizontal = -seed_point.n_base;
  horizontal.z() = 0.0;
  if (horizontal.norm() > 0.5) add_approach(approaches, horizontal, max_up_);
  add_approach(approaches, seed_point.p_base - camera_base_, max_up_);
  return approaches;
}

// The neighbours that can lie between the fingers, in the approach's coordinates.
void AntipodalSampler::project_neighbours(const ApproachFrame& frame) {
  projected_.clear();
  for (int index : neighbours_) {
    const Eigen::Vector3d d = points_[static_cast<size_t>(index)].p_base - frame.p;
    const double along = d.dot(frame.a);
    if (along < along_min_ || along > along_max_) continue;  // never between the fingers
    projected_.push_back({d.dot(frame.e1), d.dot(frame.e2), along, index});
  }
}

void AntipodalSampler::sweep_closing_axes(const ApproachFrame& frame) {
  for (int k = 0; k < options_.closing_angles; ++k) {
    const double theta = std::numbers::pi * k / options_.closing_angles;
    const double c = std::cos(theta), s = std::sin(theta);
    build_slab(c, s, 0.0, base_slab_);
    for (double insertion : options_.insertion_depths_m)
      if (std::optional<GraspCandidate> candidate = refined_hypothesis(frame, c, s, insertion))
        found_.push_back(*candidate);
  }
}

// The hypothesis at the sampled closing axis (c, s), turned to where the contact normals point (the
// sampled axes are std::numbers::pi / closing_angles apart) when the turned one is valid and
// better, then slid along y to where the jaws touch (a single view often shows the widest visible
// chord at one edge of the pads) when the re-centred one is valid.
std::optional<GraspCandidate> AntipodalSampler::refined_hypothesis(const ApproachFrame& frame,
                                                                   double c, double s,
                                                                   double insertion) {
  Evaluation evaluation = evaluate(frame, c, s, insertion, 0.0, &base_slab_);
  if (evaluation.suggested_axis) {
    const Eigen::Vector2d axis = *evaluation.suggested_axis;
    if (std::abs(axis.x() * c + axis.y() * s) < kAxisRefineCos) {
      Evaluation turned = evaluate(frame, axis.x(), axis.y(), insertion, 0.0, nullptr);
      if (turned.candidate &&
          (!evaluation.candidate || turned.candidate->score > evaluation.candidate->score))
        evaluation = turned;
    }
  }
  if (!evaluation.candidate) return std::nullopt;
  if (std::abs(evaluation.touch_offset_y) > kRecentreThreshold) {
    const Eigen::Vector3d x = evaluation.candidate->T_base_tcp.linear().col(0);
    const Evaluation recentred = evaluate(frame, x.dot(frame.e1), x.dot(frame.e2), insertion,
                                          evaluation.touch_offset_y, nullptr);
    if (recentred.candidate) evaluation = recentred;
  }
  return evaluation.candidate;
}

// Points inside the finger slab |y - shift| <= half width for the closing axis (c, s) in the
// (e1, e2) plane: their x, y and approach coordinates.
void AntipodalSampler::build_slab(double c, double s, double shift_y,
                                  std::vector<Projected>& out) const {
  out.clear();
  for (const auto& q : projected_) {
    const double ly = -s * q.e1 + c * q.e2 - shift_y;
    if (std::abs(ly) <= half_finger_width_)
      out.push_back({c * q.e1 + s * q.e2, ly, q.along, q.index});
  }
}

// ---- Hypothesis evaluation ----

// One hypothesis: approach frame.a, closing axis (c, s) in the (e1, e2) plane, fingertips
// `insertion` past frame.p, TCP shifted by `shift_y` along y. `prebuilt`, when given, is the finger
// slab of (c, s) at shift 0.
Evaluation AntipodalSampler::evaluate(const ApproachFrame& frame, double c, double s,
                                      double insertion, double shift_y,
                                      const std::vector<Projected>* prebuilt) {
  Evaluation out;
  ++stats_.hypotheses;
  const Eigen::Vector3d x = c * frame.e1 + s * frame.e2;  // closing axis
  if (!prebuilt) {
    build_slab(c, s, shift_y, own_slab_);
    prebuilt = &own_slab_;
  }
  const std::vector<Projected>& slab = *prebuilt;
  // TCP on the approach line so that the fingertips are `insertion` past p; its offset along x is
  // re-centred on the object between the fingers.
  const JawFrame jaw{x, frame.a.cross(x), insertion - tip_z_, shift_y};
  ClosingRegion region;
  if (!find_closing_region(slab, jaw.tcp_along, region)) return out;
  const unsigned covered_bins = collect_contacts(slab, jaw.tcp_along, region, x);
  Eigen::Vector3d n_right, n_left, c_right, c_left;
  if (!contact_summary(right_, points_, options_.min_contact_points, n_right, c_right) ||
      !contact_summary(left_, points_, options_.min_contact_points, n_left, c_left)) {
    ++stats_.no_contacts;
    return out;
  }
  // The axis both normals agree with best: n_right - n_left, in the plane of the closing axes.
  const Eigen::Vector2d wanted((n_right - n_left).dot(frame.e1), (n_right - n_left).dot(frame.e2));
  if (wanted.norm() > 1e-6) out.suggested_axis = wanted.normalized();
  const std::optional<double> antipodal = antipodal_margin(c_right, c_left, frame.a, x);
  if (!antipodal) return out;
  out.candidate = placed_candidate(frame, jaw, region, covered_bins, c_right, c_left, *antipodal,
                                   out.touch_offset_y);
  return out;
}

// The object points between the fingers (within the finger span along the approach and a stroke
// across), centred on twice; false (counted) when too few, too thin or too wide.
bool AntipodalSampler::find_closing_region(const std::vector<Projected>& slab, double tcp_along,
                                           ClosingRegion& region) {
  double centre_x = 0.0, x_min = 0.0, x_max = 0.0;
  int count = 0;
  for (int pass = 0; pass < 2; ++pass) {
    x_min = 1e9;
    x_max = -1e9;
    count = 0;
    for (const auto& q : slab) {
      const double lz = q.along - tcp_along;
      if (lz < root_z_ || lz > tip_z_) continue;
      const double lx = q.e1 - centre_x;
      if (std::abs(lx) > half_stroke_) continue;
      x_min = std::min(x_min, lx);
      x_max = std::max(x_max, lx);
      ++count;
    }
    if (count == 0) {
      ++stats_.too_few_points;
      return false;
    }
    centre_x += 0.5 * (x_min + x_max);
  }
  if (count < options_.min_region_points) {
    ++stats_.too_few_points;
    return false;
  }
  const double width = x_max - x_min;
  if (width < options_.min_width_m) {
    ++stats_.too_thin;
    return false;
  }
  if (width + 2.0 * options_.finger_clearance_m > gripper_.max_opening_m) {
    ++stats_.too_wide;
    return false;
  }
  region = {centre_x, width};
  return true;
}

// The contact sets at the two extremes (in the centred frame: +-width/2) into left_ and right_;
// returns the pad coverage (a bit per strip of the pad width holding object points).
unsigned AntipodalSampler::collect_contacts(const std::vector<Projected>& slab, double tcp_along,
                                            const ClosingRegion& region, const Eigen::Vector3d& x) {
  const double width = region.width;
  left_.clear();
  right_.clear();
  unsigned covered_bins = 0;
  for (const auto& q : slab) {
    const double lz = q.along - tcp_along;
    if (lz < root_z_ || lz > tip_z_) continue;
    const double lx = q.e1 - region.centre_x;
    if (std::abs(lx) > 0.5 * width + 1e-9) continue;
    const int bin = std::clamp(
        static_cast<int>((q.e2 + half_finger_width_) / (2.0 * half_finger_width_) * kPadBins), 0,
        kPadBins - 1);
    covered_bins |= 1u << bin;
    const SurfacePoint& point = points_[static_cast<size_t>(q.index)];
    if (!point.has_normal) continue;
    if (lx >= 0.5 * width - options_.contact_band_m)
      right_.push_back({point.n_base.dot(x), q.index, 0.5 * width - lx});
    else if (lx <= -0.5 * width + options_.contact_band_m)
      left_.push_back({-point.n_base.dot(x), q.index, lx + 0.5 * width});
  }
  return covered_bins;
}

// Antipodal: the line between the touch points inside both friction cones (depth differences
// along the approach a do not tilt the jaws), and the normals along the closing axis x. The
// margin in [0, 1] (how far inside the cones), or nothing (counted when outside the cones).
std::optional<double> AntipodalSampler::antipodal_margin(const Eigen::Vector3d& c_right,
                                                         const Eigen::Vector3d& c_left,
                                                         const Eigen::Vector3d& a,
                                                         const Eigen::Vector3d& x) {
  Eigen::Vector3d line = c_right - c_left;
  line -= line.dot(a) * a;
  if (line.norm() < 1e-6) return std::nullopt;
  line.normalize();
  const double alignment = std::min(touch_alignment(right_, points_, line, camera_base_, slack_),
                                    touch_alignment(left_, points_, -line, camera_base_, slack_));
  const double closing_alignment =
      std::min(touch_alignment(right_, points_, x, camera_base_, slack_),
               touch_alignment(left_, points_, -x, camera_base_, slack_));
  const double worst = std::min(alignment, closing_alignment);
  if (worst < cos_cone_) {
    ++stats_.not_antipodal;
    return std::nullopt;
  }
  return (worst - cos_cone_) / (1.0 - cos_cone_);
}

// The grasp of a hypothesis that passed: TCP pose, width and score s_j = antipodal margin times the
// pad factor. The pads should bear on the object across their width and touch it with some finger
// length to spare, not at the very tips. A strip of the pad without visible object points still
// counts as covered when it lies in occluded space (the hidden side of the object): only strips the
// camera saw empty are not.
GraspCandidate AntipodalSampler::placed_candidate(const ApproachFrame& frame, const JawFrame& jaw,
                                                  const ClosingRegion& region,
                                                  unsigned covered_bins,
                                                  const Eigen::Vector3d& c_right,
                                                  const Eigen::Vector3d& c_left, double antipodal,
                                                  double& touch_offset_y) const {
  GraspCandidate candidate;
  Pose& T_base_tcp = candidate.T_base_tcp;
  T_base_tcp = Pose::Identity();
  T_base_tcp.linear().col(0) = jaw.x;
  T_base_tcp.linear().col(1) = jaw.y;
  T_base_tcp.linear().col(2) = frame.a;
  T_base_tcp.translation() =
      frame.p + jaw.tcp_along * frame.a + region.centre_x * jaw.x + jaw.shift_y * jaw.y;
  const Eigen::Vector3d touch_mid = 0.5 * (c_right + c_left) - T_base_tcp.translation();
  for (int bin = 0; bin < kPadBins; ++bin) {
    if (covered_bins & (1u << bin)) continue;
    const double bin_y = ((bin + 0.5) / kPadBins * 2.0 - 1.0) * half_finger_width_;
    if (scene_.occupied(T_base_tcp.translation() + bin_y * jaw.y +
                        touch_mid.dot(frame.a) * frame.a))
      covered_bins |= 1u << bin;
  }
  const double coverage = std::popcount(covered_bins) / static_cast<double>(kPadBins);
  const double tip_margin = std::clamp(
      (tip_z_ - touch_mid.dot(frame.a)) / (kTipMarginFraction * gripper_.finger_length_m), 0.0,
      1.0);
  candidate.width_m = region.width;
  candidate.score = antipodal * (0.5 + 0.5 * std::min(coverage, tip_margin));
  candidate.source = "antipodal";
  touch_offset_y = touch_mid.dot(jaw.y);
  return candidate;
}

// ---- Ranking and suppression ----

// Best first (ties: deterministic order of discovery), then non-maximum suppression among the
// collision-free ones; the collision test (the costly part) runs only on candidates that survive
// suppression.
std::vector<GraspCandidate> AntipodalSampler::rank_and_suppress() {
  const GripperProbes probes(gripper_, options_.probe_spacing_m);
  std::stable_sort(
      found_.begin(), found_.end(),
      [](const GraspCandidate& a, const GraspCandidate& b) { return a.score > b.score; });
  std::vector<GraspCandidate> kept;
  for (const auto& candidate : found_) {
    if (suppressed(kept, candidate)) continue;
    const double opening =
        std::min(gripper_.max_opening_m, candidate.width_m + 2.0 * options_.finger_clearance_m);
    if (probes.check(scene_, candidate.T_base_tcp, opening, options_.table_clearance_m, true)
            .collides()) {
      ++stats_.collisions;
      continue;
    }
    kept.push_back(candidate);
    if (static_cast<int>(kept.size()) >= options_.max_candidates) break;
  }
  stats_.kept = static_cast<long>(kept.size());
  return kept;
}

// Within nms_distance_m and nms_angle_deg of a kept (better) candidate.
bool AntipodalSampler::suppressed(const std::vector<GraspCandidate>& kept,
                                  const GraspCandidate& candidate) const {
  const double nms_angle = options_.nms_angle_deg * std::numbers::pi / 180.0;
  for (const auto& k : kept)
    if (translation_distance(k.T_base_tcp, candidate.T_base_tcp) < options_.nms_distance_m &&
        grasp_rotation_distance(k.T_base_tcp, candidate.T_base_tcp) < nms_angle)
      return true;
  return false;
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
  require_input(o.samples >= 1 && o.closing_angles >= 1 && o.max_candidates >= 1,
                "config: grasp.samples, grasp.closing_angles and "
                "grasp.max_candidates must be >= 1");
  require_input(!o.insertion_depths_m.empty(),
                "config: grasp.insertion_depths_m must not be empty");
  require_input(o.friction_coefficient > 0.0, "config: grasp.friction_coefficient must be > 0");
  require_input(o.probe_spacing_m > 0.0, "config: grasp.probe_spacing_m must be > 0");
  return o;
}

double grasp_rotation_distance(const Pose& a, const Pose& b) {
  Pose b_flipped = b;
  b_flipped.linear() =
      b.linear() * Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return std::min(rotation_distance(a, b), rotation_distance(a, b_flipped));
}

std::vector<GraspCandidate> sample_antipodal_grasps(const GraspScene& scene,
                                                    const GripperModel& gripper,
                                                    const AntipodalOptions& options,
                                                    AntipodalStats* stats_out) {
  AntipodalSampler sampler(scene, gripper, options);
  std::vector<GraspCandidate> kept = sampler.run();
  if (stats_out) *stats_out = sampler.stats();
  return kept;
}

}  // namespace gv2r::core
