#include "core/tracking/anchor_template.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>

namespace gv2r::core {
namespace {

inline float bilinear(const cv::Mat& image, double u, double v) {
  const int x0 = static_cast<int>(u);
  const int y0 = static_cast<int>(v);
  const int x1 = std::min(x0 + 1, image.cols - 1);
  const int y1 = std::min(y0 + 1, image.rows - 1);
  const float ax = static_cast<float>(u - x0);
  const float ay = static_cast<float>(v - y0);
  const unsigned char* row0 = image.ptr<unsigned char>(y0);
  const unsigned char* row1 = image.ptr<unsigned char>(y1);
  const float top = row0[x0] + ax * (row0[x1] - row0[x0]);
  const float bottom = row1[x0] + ax * (row1[x1] - row1[x0]);
  return top + ay * (bottom - top);
}

inline bool inside(const cv::Mat& image, double u, double v) {
  return u >= 0.0 && v >= 0.0 && u <= image.cols - 1.0 && v <= image.rows - 1.0;
}

// The update dp of the Gauss-Newton system; false when it is not finite. A little damping
// keeps the deformation put where the texture does not constrain it.
inline bool solve_damped(Eigen::Matrix<double, 6, 6>& hessian,
                         const Eigen::Matrix<float, 6, 1>& gradient,
                         Eigen::Matrix<double, 6, 1>& dp) {
  hessian.diagonal().array() += 1e-6 * hessian.trace() + 1e-9;
  dp = hessian.ldlt().solve(gradient.cast<double>());
  return dp.allFinite();
}

// Inverse composition: W <- W o W(dp)^-1, W(dp): x -> (I + D) x + d. `step` gets the largest
// motion of any corner of the window (half side r). False, with A, b and step unchanged, when
// W(dp) is not invertible.
inline bool compose_inverse(const Eigen::Matrix<double, 6, 1>& dp, double r, Eigen::Matrix2d& A,
                            Eigen::Vector2d& b, double& step) {
  Eigen::Matrix2d I_plus_D;
  I_plus_D << 1 + dp(0), dp(2), dp(1), 1 + dp(3);
  if (std::abs(I_plus_D.determinant()) < 1e-6) return false;
  const Eigen::Matrix2d A_new = A * I_plus_D.inverse();
  const Eigen::Vector2d b_new = b - A_new * dp.segment<2>(4);
  double largest = 0;
  for (const double sx : {-r, r})
    for (const double sy : {-r, r})
      largest = std::max(largest, ((A_new - A) * Eigen::Vector2d(sx, sy) + (b_new - b)).norm());
  A = A_new;
  b = b_new;
  step = largest;
  return true;
}

// Whether the iterations settled at warp (A, start + drift): false when they diverged (the
// window collapsed, exploded, or wandered off by more than its size) or the last step was
// still large.
inline bool settled(const Eigen::Matrix2d& A, const Eigen::Vector2d& drift, int window_px,
                    double last_step, double epsilon_px) {
  const Eigen::JacobiSVD<Eigen::Matrix2d> svd(A);
  const auto singular = svd.singularValues();
  if (!(singular(0) < 4.0 && singular(1) > 0.25)) return false;
  if (drift.norm() > 2.0 * window_px) return false;
  return last_step < 10.0 * epsilon_px || last_step < 0.05;
}

}  // namespace

AnchorTemplate::AnchorTemplate(const FramePyramid& first_frame, const Eigen::Vector2d& uv,
                               int window_px, double min_texture, const cv::Mat& support)
    : uv_(uv), window_px_(window_px), radius_(window_px / 2) {
  const int level_count = first_frame.max_level() + 1;
  build(first_frame, Eigen::Matrix2d::Identity(), uv, min_texture, level_count,
        support.empty() ? Supports{} : supports_from(support, uv, level_count));
}

AnchorTemplate::Supports AnchorTemplate::supports_from(const cv::Mat& mask,
                                                       const Eigen::Vector2d& uv,
                                                       int level_count) const {
  const int side = window_px_;
  Supports supports(static_cast<size_t>(level_count));
  for (int l = 0; l < level_count; ++l) {
    // Level-l template offset (j - r, i - r) sits at uv + 2^l (j - r, i - r) in I0 pixels.
    const double scale = static_cast<double>(1 << l);
    std::vector<unsigned char> on(static_cast<size_t>(side * side), 0);
    bool all = true;
    for (int i = 0; i < side; ++i)
      for (int j = 0; j < side; ++j) {
        const int x = static_cast<int>(std::lround(uv.x() + scale * (j - radius_)));
        const int y = static_cast<int>(std::lround(uv.y() + scale * (i - radius_)));
        const bool covered =
            x >= 0 && y >= 0 && x < mask.cols && y < mask.rows && mask.at<unsigned char>(y, x);
        on[static_cast<size_t>(i * side + j)] = covered ? 1 : 0;
        all = all && covered;
      }
    if (!all) supports[static_cast<size_t>(l)] = std::move(on);
  }
  return supports;
}

AnchorTemplate AnchorTemplate::resampled(const FramePyramid& frame, const AffineWarp& warp,
                                         double min_texture) const {
  AnchorTemplate out;
  out.uv_ = uv_;
  out.window_px_ = window_px_;
  out.radius_ = radius_;
  const Supports support{levels_.empty() ? std::vector<unsigned char>{} : levels_[0].support};
  out.build(frame, warp.A, warp.b, min_texture, 1, support);  // aligned at full resolution only
  return out;
}

void AnchorTemplate::build(const FramePyramid& frame, const Eigen::Matrix2d& A,
                           const Eigen::Vector2d& b, double min_texture, int level_count,
                           const Supports& supports) {
  const int side = window_px_;
  const int n = side * side;
  levels_.assign(static_cast<size_t>(std::min(level_count, frame.max_level() + 1)), Level{});
  for (size_t l = 0; l < levels_.size(); ++l) {
    Level& level = levels_[l];
    const cv::Mat& image = frame.level(static_cast<int>(l));
    const double scale = 1.0 / static_cast<double>(1 << l);
    // Level-l template offset x -> level-l image position A x + b / 2^l (A = I for I0).
    const Eigen::Vector2d centre = b * scale;
    // The patch plus a one-pixel ring for central-difference gradients must lie in the image.
    const double reach = radius_ + 1.0;
    bool patch_inside = true;
    for (const double sx : {-reach, reach})
      for (const double sy : {-reach, reach}) {
        const Eigen::Vector2d corner = A * Eigen::Vector2d(sx, sy) + centre;
        patch_inside = patch_inside && inside(image, corner.x(), corner.y());
      }
    if (!patch_inside) continue;
    const int ring = side + 2;
    std::vector<float> patch(static_cast<size_t>(ring * ring));
    for (int i = 0; i < ring; ++i)
      for (int j = 0; j < ring; ++j) {
        const Eigen::Vector2d q = A * Eigen::Vector2d(j - radius_ - 1, i - radius_ - 1) + centre;
        patch[static_cast<size_t>(i * ring + j)] = bilinear(image, q.x(), q.y());
      }
    level.intensity.resize(n);
    level.steepest.resize(n, 6);
    for (int i = 0; i < side; ++i) {
      for (int j = 0; j < side; ++j) {
        const size_t p = static_cast<size_t>((i + 1) * ring + (j + 1));
        const float gx = 0.5f * (patch[p + 1] - patch[p - 1]);
        const float gy = 0.5f * (patch[p + ring] - patch[p - ring]);
        const float x = static_cast<float>(j - radius_), y = static_cast<float>(i - radius_);
        const int k = i * side + j;
        level.intensity[k] = patch[p];
        level.steepest.row(k) << gx * x, gy * x, gx * y, gy * y, gx, gy;
      }
    }
    if (l < supports.size()) level.support = supports[l];
    finish_level(level, min_texture);
  }
  textured_ = !levels_.empty() && levels_[0].usable;
}

void AnchorTemplate::finish_level(Level& level, double min_texture) const {
  const int n = static_cast<int>(level.intensity.size());
  Eigen::VectorXf weight = Eigen::VectorXf::Ones(n);
  for (size_t k = 0; k < level.support.size(); ++k)
    weight[static_cast<Eigen::Index>(k)] = level.support[k];
  level.support_count = static_cast<int>(weight.sum());
  if (!level.support.empty()) level.weight = weight;
  if (level.support_count < kMinSupportFraction * n) return;  // too little of the object
  const float count = static_cast<float>(level.support_count);
  level.steepest = weight.asDiagonal() * level.steepest;
  level.mean = level.intensity.dot(weight) / count;
  level.centered = weight.cwiseProduct((level.intensity.array() - level.mean).matrix());
  level.stddev = std::sqrt(level.centered.squaredNorm() / count);
  // Textured: the translation block of the Hessian (the structure tensor) is well posed.
  const Eigen::Matrix2d structure =
      (level.steepest.rightCols<2>().transpose() * level.steepest.rightCols<2>()).cast<double>() /
      count;
  // The error is normalised for brightness gain and offset, so the Jacobian must be too:
  // remove from each steepest-descent image its mean and its component along the centred
  // template. Without this, a patch with a brightness slope converges only linearly.
  const Eigen::Matrix<float, 1, 6> sd_mean = weight.transpose() * level.steepest / count;
  level.steepest -= weight * sd_mean;
  const float centered_norm2 = level.centered.squaredNorm();
  if (centered_norm2 > 1e-6f)
    level.steepest -=
        level.centered * (level.centered.transpose() * level.steepest) / centered_norm2;
  level.hessian = (level.steepest.transpose() * level.steepest).cast<double>();
  const double min_eigenvalue =
      0.5 * (structure.trace() - std::sqrt(std::pow(structure(0, 0) - structure(1, 1), 2) +
                                           4 * structure(0, 1) * structure(0, 1)));
  level.usable = min_eigenvalue >= min_texture && level.stddev > 1e-3f;
}

int AnchorTemplate::restrict_to_support(const Level& level, int valid, Workspace& workspace) const {
  if (level.support.empty()) return valid;
  int count = 0;
  for (size_t k = 0; k < level.support.size(); ++k) {
    workspace.valid[k] = workspace.valid[k] && level.support[k];
    count += workspace.valid[k];
  }
  return count;
}

int AnchorTemplate::sample(const cv::Mat& image, const Eigen::Matrix2d& A, const Eigen::Vector2d& b,
                           Workspace& workspace) const {
  const int side = window_px_;
  const int n = side * side;
  workspace.warped.resize(n);
  workspace.valid.resize(static_cast<size_t>(n));
  const double r = radius_;
  // The warped window is a parallelogram: inside when its four corners are.
  bool all_inside = true;
  for (const double sx : {-r, r})
    for (const double sy : {-r, r}) {
      const Eigen::Vector2d corner = A * Eigen::Vector2d(sx, sy) + b;
      all_inside = all_inside && corner.x() >= 0 && corner.y() >= 0 &&
                   corner.x() < image.cols - 1.0 && corner.y() < image.rows - 1.0;
    }
  float* warped = workspace.warped.data();
  if (all_inside) {
    // Float coordinates (exact enough within a frame) and one row at a time: the coordinate
    // and weight arithmetic vectorises, the four loads per pixel stay scalar.
    const int step = static_cast<int>(image.step);
    const unsigned char* data = image.data;
    const float a00 = static_cast<float>(A(0, 0)), a10 = static_cast<float>(A(1, 0));
    thread_local std::vector<float> fx, fy;
    thread_local std::vector<int> offset;
    fx.resize(static_cast<size_t>(side));
    fy.resize(static_cast<size_t>(side));
    offset.resize(static_cast<size_t>(side));
    for (int i = 0; i < side; ++i) {
      const double y = i - r;
      const float u0 = static_cast<float>(A(0, 0) * -r + A(0, 1) * y + b.x());
      const float v0 = static_cast<float>(A(1, 0) * -r + A(1, 1) * y + b.y());
      for (int j = 0; j < side; ++j) {
        const float u = u0 + a00 * j, v = v0 + a10 * j;
        const int x0 = static_cast<int>(u), y0 = static_cast<int>(v);
        fx[static_cast<size_t>(j)] = u - x0;
        fy[static_cast<size_t>(j)] = v - y0;
        offset[static_cast<size_t>(j)] = y0 * step + x0;
      }
      float* out = warped + i * side;
      for (int j = 0; j < side; ++j) {
        const unsigned char* p0 = data + offset[static_cast<size_t>(j)];
        const unsigned char* p1 = p0 + step;
        const float ax = fx[static_cast<size_t>(j)];
        const float top = p0[0] + ax * (p0[1] - p0[0]);
        const float bottom = p1[0] + ax * (p1[1] - p1[0]);
        out[j] = top + fy[static_cast<size_t>(j)] * (bottom - top);
      }
    }
    std::fill(workspace.valid.begin(), workspace.valid.end(), 1);
    return n;
  }
  int count = 0;
  for (int i = 0; i < side; ++i) {
    const double y = i - r;
    double u = A(0, 0) * -r + A(0, 1) * y + b.x();
    double v = A(1, 0) * -r + A(1, 1) * y + b.y();
    for (int j = 0; j < side; ++j, u += A(0, 0), v += A(1, 0)) {
      const size_t k = static_cast<size_t>(i * side + j);
      if (inside(image, u, v)) {
        warped[k] = bilinear(image, u, v);
        workspace.valid[k] = 1;
        ++count;
      } else {
        warped[k] = 0;
        workspace.valid[k] = 0;
      }
    }
  }
  return count;
}

double AnchorTemplate::correlation_at(int level_index, int valid,
                                      const Workspace& workspace) const {
  const Level& level = levels_[static_cast<size_t>(level_index)];
  const int n = window_px_ * window_px_;
  if (valid == n) {
    const float mean_i = workspace.warped.mean();
    const double var_i = (workspace.warped.array() - mean_i).square().sum();
    const double var_t = level.centered.squaredNorm();
    if (var_t <= 1e-9 || var_i <= 1e-9) return -1.0;
    return level.centered.dot(workspace.warped) / std::sqrt(var_t * var_i);
  }
  double st = 0, si = 0, stt = 0, sii = 0, sti = 0;
  int count = 0;
  for (int k = 0; k < n; ++k) {
    if (!workspace.valid[static_cast<size_t>(k)]) continue;
    const double t = level.intensity[k], i = workspace.warped[k];
    st += t, si += i, stt += t * t, sii += i * i, sti += t * i;
    ++count;
  }
  if (count < 2) return -1.0;
  const double var_t = stt - st * st / count, var_i = sii - si * si / count;
  if (var_t <= 1e-9 || var_i <= 1e-9) return -1.0;
  return (sti - st * si / count) / std::sqrt(var_t * var_i);
}

bool AnchorTemplate::normal_equations_full(const Level& level, int valid, Workspace& workspace,
                                           Eigen::Matrix<float, 6, 1>& gradient,
                                           Eigen::Matrix<double, 6, 6>& hessian) const {
  const int n = window_px_ * window_px_;
  // Every template pixel is in the image: the statistics and the Hessian precomputed over
  // the support hold (off the support, the steepest-descent rows are zero).
  float mean_i, std_i;
  if (level.weight.size() == 0) {
    mean_i = workspace.warped.mean();
    std_i = std::sqrt((workspace.warped.array() - mean_i).square().sum() / static_cast<float>(n));
  } else {
    const float count = static_cast<float>(valid);
    mean_i = workspace.warped.dot(level.weight) / count;
    std_i =
        std::sqrt((workspace.warped.array() - mean_i).square().matrix().dot(level.weight) / count);
  }
  if (std_i < 1e-3f) return false;
  const float gain = level.stddev / std_i;
  workspace.error = gain * (workspace.warped.array() - mean_i).matrix() - level.centered;
  gradient.noalias() = level.steepest.transpose() * workspace.error;
  hessian = level.hessian;
  return true;
}

bool AnchorTemplate::normal_equations_partial(const Level& level, int valid,
                                              const Workspace& workspace,
                                              Eigen::Matrix<float, 6, 1>& gradient,
                                              Eigen::Matrix<double, 6, 6>& hessian) const {
  const int n = window_px_ * window_px_;
  // Part of the window left the image: statistics and Hessian of the remaining pixels.
  double sum_i = 0, sum_ii = 0, sum_t = 0, sum_tt = 0;
  for (int k = 0; k < n; ++k) {
    if (!workspace.valid[static_cast<size_t>(k)]) continue;
    const double i = workspace.warped[k], t = level.intensity[k];
    sum_i += i, sum_ii += i * i, sum_t += t, sum_tt += t * t;
  }
  const double mean_i = sum_i / valid, mean_t = sum_t / valid;
  const double std_i = std::sqrt(std::max(0.0, sum_ii / valid - mean_i * mean_i));
  const double std_t = std::sqrt(std::max(0.0, sum_tt / valid - mean_t * mean_t));
  if (std_i < 1e-3 || std_t < 1e-3) return false;
  const float gain = static_cast<float>(std_t / std_i);
  gradient.setZero();
  Eigen::Matrix<float, 6, 6> partial = Eigen::Matrix<float, 6, 6>::Zero();
  Eigen::Matrix<float, 6, 1> sd_sum = Eigen::Matrix<float, 6, 1>::Zero();
  for (int k = 0; k < n; ++k) {
    if (!workspace.valid[static_cast<size_t>(k)]) continue;
    const float e = gain * (workspace.warped[k] - static_cast<float>(mean_i)) -
                    (level.intensity[k] - static_cast<float>(mean_t));
    const Eigen::Matrix<float, 6, 1> sd = level.steepest.row(k).transpose();
    gradient += sd * e;
    partial += sd * sd.transpose();
    sd_sum += sd;
  }
  // Centred over the pixels that remain (the offset is estimated from them alone).
  hessian = (partial - sd_sum * sd_sum.transpose() / static_cast<float>(valid)).cast<double>();
  return true;
}

bool AnchorTemplate::align_level(const cv::Mat& image, int level_index, Eigen::Matrix2d& A,
                                 Eigen::Vector2d& b, const TemplateAlignOptions& options,
                                 Workspace& workspace, int& iterations, double& ncc) const {
  const Level& level = levels_[static_cast<size_t>(level_index)];
  const int n = window_px_ * window_px_;
  const Eigen::Vector2d b_start = b;
  double last_step = std::numeric_limits<double>::infinity();
  iterations = 0;
  workspace.error.resize(n);
  int valid = 0;
  for (int it = 0; it < options.max_iterations; ++it) {
    iterations = it + 1;
    valid = restrict_to_support(level, sample(image, A, b, workspace), workspace);
    if (valid < options.min_valid_fraction * level.support_count) return false;
    // Brightness model: frame = gain * template + offset, over the pixels in the image.
    Eigen::Matrix<float, 6, 1> gradient;
    Eigen::Matrix<double, 6, 6> hessian;
    const bool textured =
        valid == level.support_count
            ? normal_equations_full(level, valid, workspace, gradient, hessian)
            : normal_equations_partial(level, valid, workspace, gradient, hessian);
    if (!textured) return false;
    Eigen::Matrix<double, 6, 1> dp;
    if (!solve_damped(hessian, gradient, dp)) return false;
    if (!compose_inverse(dp, radius_, A, b, last_step)) return false;
    if (last_step < options.epsilon_px) break;
  }
  // The workspace still holds the last patch sampled (the final update moved it < epsilon).
  ncc = correlation_at(level_index, valid, workspace);
  return settled(A, b - b_start, window_px_, last_step, options.epsilon_px);
}

TemplateAlignResult AnchorTemplate::align(const FramePyramid& frame, AffineWarp& warp,
                                          int coarsest_level, const TemplateAlignOptions& options,
                                          Workspace& workspace) const {
  TemplateAlignResult result;
  if (!textured_) return result;
  Eigen::Matrix2d A = warp.A;
  Eigen::Vector2d b = warp.b;
  const int top =
      std::min({coarsest_level, frame.max_level(), static_cast<int>(levels_.size()) - 1});
  double ncc = -1.0;
  for (int l = top; l >= 0; --l) {
    const Level& level = levels_[static_cast<size_t>(l)];
    if (!level.usable) continue;  // too flat or too close to the border at this scale
    const double scale = static_cast<double>(1 << l);
    Eigen::Vector2d b_level = b / scale;
    int iterations = 0;
    const bool ok = align_level(frame.level(l), l, A, b_level, options, workspace, iterations, ncc);
    if (l == 0) {
      if (!ok) return result;
      result.iterations = iterations;
    } else if (!ok) {
      // A coarse level that fails leaves the start for the finer levels unchanged.
      A = warp.A;
      b = warp.b;
      continue;
    }
    b = b_level * scale;
  }
  if ((A - warp.A).norm() > options.max_deformation_change) return result;
  // The correlation of the last patch sampled (the final update moved it by < epsilon).
  result.ncc = ncc;
  result.converged = true;
  warp.A = A;
  warp.b = b;
  return result;
}

double AnchorTemplate::correlation(const FramePyramid& frame, const AffineWarp& warp,
                                   Workspace& workspace) const {
  if (levels_.empty() || levels_[0].intensity.size() == 0) return -1.0;
  const int valid =
      restrict_to_support(levels_[0], sample(frame.level(0), warp.A, warp.b, workspace), workspace);
  if (valid <= 1) return -1.0;
  return correlation_at(0, valid, workspace);
}

}  // namespace gv2r::core
