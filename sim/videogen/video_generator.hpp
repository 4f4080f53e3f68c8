#pragma once
// The generated-video stand-in (Phase 2 in the twin): a CandidateSource that renders motion
// hypotheses of the manipulated object from the twin's camera (true pose; robot hidden; the
// object follows its task motion script, seeded per candidate; other objects stay, except
// that the cup's spheres ride along with it) with seeded artifacts (artifacts.hpp), and writes
//   <out>/candidates/<name>.mp4             the video (mp4v, the twin camera's size)
//   <out>/mono_depth/<name>/NNNN.png        simulated monocular depth, 16 bit:
//                                           value * png_scale = a * d + b + noise (d: true
//                                           metric depth; a, b unknown per video, in the gt)
//   <out>/ground_truth/<name>.json          the truth (format: ground_truth_json below)
// The pipeline reads only candidates/ (and mono_depth/ for baselines): ground truth stays in
// ground_truth/. draw() leaves the twin exactly as it found it (save_state/restore_state).

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/config/config.hpp"
#include "core/pipeline/candidate_source.hpp"
#include "sim/videogen/artifacts.hpp"
#include "sim/videogen/imperfections.hpp"
#include "sim/videogen/motion_script.hpp"

namespace gv2r::sim {

class Twin;

struct MonoDepthOptions {
  double scale_min = 0.5, scale_max = 2.0;         ///< a
  double offset_min_m = -0.2, offset_max_m = 0.3;  ///< b
  double noise_rel = 0.02;                         ///< RMS noise as a fraction of the true depth
  double png_scale = 0.0002;                       ///< PNG value * png_scale = affine depth
  bool operator==(const MonoDepthOptions&) const = default;
};

struct VideoGenOptions {
  MotionScriptOptions script;  ///< script.frames = frames per video
  double fps = 10.0;
  std::uint64_t seed = 0;  ///< mixed with the twin's scene seed
  ArtifactSampling artifacts;
  ImperfectionOptions imperfections;  ///< carried by every candidate
  MonoDepthOptions mono_depth;
  /// When set, every candidate gets exactly these artifacts (an empty list = clean); entries
  /// with first_frame < 0 get a seeded frame range, empty variants a seeded variant.
  std::optional<std::vector<Artifact>> forced_artifacts;

  /// Reads section `videogen` (frames, fps, seed, clean_fraction, max_artifacts, severity_*,
  /// artifact_weights.*, imperfections.*, mono_depth.*,
  /// script.*). Throws core::InputError for bad values.
  static VideoGenOptions from_config(const core::Config& config);
  bool operator==(const VideoGenOptions&) const = default;
};

class SimVideoGenerator : public core::CandidateSource {
 public:
  /// `out_dir` receives candidates/, ground_truth/ and mono_depth/ (created). Throws
  /// core::InputError when the directories cannot be created.
  SimVideoGenerator(std::shared_ptr<Twin> twin, VideoGenOptions options,
                    std::filesystem::path out_dir);

  /// Renders and writes `count` new candidates c<k>, c<k+1>, ... (never exhausted).
  std::vector<core::CandidateVideo> draw(std::size_t count) override;
  std::string describe() const override;

  /// Renders and writes candidate c<index> (whatever drawn() is; draw() does not count it).
  /// The result depends only on the twin's state, the options and `index`.
  core::CandidateVideo render(std::size_t index);
  /// The files of candidate c<index> under out_dir (whether or not they exist).
  core::CandidateVideo files(std::size_t index) const;

  std::size_t drawn() const { return drawn_; }
  std::filesystem::path candidates_dir() const { return out_ / "candidates"; }
  std::filesystem::path ground_truth_dir() const { return out_ / "ground_truth"; }
  std::filesystem::path mono_depth_dir() const { return out_ / "mono_depth"; }
  const VideoGenOptions& options() const { return options_; }

 private:
  /// The ground-truth record of a rendered candidate (<ground_truth_dir>/<name>.json).
  /// `T_base_camera` is passed in: reading it from the twin runs its kinematics.
  nlohmann::json ground_truth(const std::string& name, const MotionScript& script,
                              std::uint64_t candidate_seed, const std::vector<Artifact>& artifacts,
                              const core::Pose& T_base_camera, double a_depth, double b_depth,
                              nlohmann::json motion) const;

  std::shared_ptr<Twin> twin_;
  VideoGenOptions options_;
  std::filesystem::path out_;
  std::size_t drawn_ = 0;
};

/// Reads <ground_truth_dir>/<name>.json. Throws core::InputError naming the file.
nlohmann::json read_ground_truth(const std::filesystem::path& ground_truth_dir,
                                 const std::string& name);

}  // namespace gv2r::sim
