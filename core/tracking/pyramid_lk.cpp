#include "core/tracking/pyramid_lk.hpp"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>

namespace gv2r::core {
namespace {

// Per-thread buffers of LkWindow::track_into.
struct Scratch {
  std::vector<float> warped, diff;
};

Scratch& scratch(int side) {
  thread_local Scratch s;
  const size_t n = static_cast<size_t>(side) * side;
  if (s.warped.size() < n) {
    s.warped.resize(n);
    s.diff.resize(n);
  }
  return s;
}

// True when a side x side window with top-left sample (x, y) can be sampled bilinearly.
inline bool window_inside(const cv::Mat& image, double x, double y, int side) {
  return x >= 0 && y >= 0 && x + side < image.cols - 1 && y + side < image.rows - 1;
}

// Bilinear samples of a side x side window with top-left sample (x, y): one fractional offset
// for the whole window, so the inner loops are fixed stencils. Pixels beyond the image
// repeat its border (as a replicated-border pyramid would), on a slower path.
void sample_window(const cv::Mat& image, double x, double y, int side, float* out) {
  const int x0 = static_cast<int>(std::floor(x)), y0 = static_cast<int>(std::floor(y));
  const float ax = static_cast<float>(x - x0), ay = static_cast<float>(y - y0);
  if (window_inside(image, x, y, side)) {
    // Separable: interpolate each source row horizontally once, then blend row pairs.
    thread_local std::vector<float> rows;
    rows.resize(static_cast<size_t>(side + 1) * side);
    for (int i = 0; i <= side; ++i) {
      const unsigned char* r = image.ptr<unsigned char>(y0 + i) + x0;
      float* h = &rows[static_cast<size_t>(i) * side];
      for (int j = 0; j < side; ++j) h[j] = r[j] + ax * (static_cast<float>(r[j + 1]) - r[j]);
    }
    for (int i = 0; i < side; ++i) {
      const float* h0 = &rows[static_cast<size_t>(i) * side];
      const float* h1 = h0 + side;
      float* o = out + static_cast<size_t>(i) * side;
      for (int j = 0; j < side; ++j) o[j] = h0[j] + ay * (h1[j] - h0[j]);
    }
    return;
  }
  const float w00 = (1 - ax) * (1 - ay), w01 = ax * (1 - ay), w10 = (1 - ax) * ay, w11 = ax * ay;
  auto clamp_x = [&](int v) { return std::clamp(v, 0, image.cols - 1); };
  auto clamp_y = [&](int v) { return std::clamp(v, 0, image.rows - 1); };
  for (int i = 0; i < side; ++i) {
    const unsigned char* r0 = image.ptr<unsigned char>(clamp_y(y0 + i));
    const unsigned char* r1 = image.ptr<unsigned char>(clamp_y(y0 + i + 1));
    float* o = out + static_cast<size_t>(i) * side;
    for (int j = 0; j < side; ++j) {
      const int c0 = clamp_x(x0 + j), c1 = clamp_x(x0 + j + 1);
      o[j] = w00 * r0[c0] + w01 * r0[c1] + w10 * r1[c0] + w11 * r1[c1];
    }
  }
}

using ConstVec = Eigen::Map<const Eigen::VectorXf>;
using Vec = Eigen::Map<Eigen::VectorXf>;

}  // namespace

void LkWindow::build(const FramePyramid& frame, const cv::Point2f& uv,
                     const PyramidLkOptions& options) {
  const int side = options.window_px, radius = side / 2, ring = side + 2;
  const int n = side * side;
  uv_ = uv;
  const cv::Size size = frame.size();
  inside_ = uv.x >= 0 && uv.y >= 0 && uv.x <= size.width - 1 && uv.y <= size.height - 1;
  top_ = std::min(options.max_level, frame.max_level());
  if (!inside_) return;
  if (levels_.size() < static_cast<size_t>(top_) + 1) levels_.resize(static_cast<size_t>(top_) + 1);
  thread_local std::vector<float> ring_buffer;
  ring_buffer.resize(static_cast<size_t>(ring) * ring);
  for (int l = 0; l <= top_; ++l) {
    Level& level = levels_[static_cast<size_t>(l)];
    level.templ.resize(static_cast<size_t>(n));
    level.gx.resize(static_cast<size_t>(n));
    level.gy.resize(static_cast<size_t>(n));
    const double scale = 1.0 / (1 << l);
    sample_window(frame.level(l), uv.x * scale - radius - 1, uv.y * scale - radius - 1, ring,
                  ring_buffer.data());
    for (int i = 0; i < side; ++i) {
      const float* row = &ring_buffer[static_cast<size_t>((i + 1) * ring + 1)];
      float* t = &level.templ[static_cast<size_t>(i * side)];
      float* gx = &level.gx[static_cast<size_t>(i * side)];
      float* gy = &level.gy[static_cast<size_t>(i * side)];
      for (int j = 0; j < side; ++j) {
        t[j] = row[j];
        gx[j] = 0.5f * (row[j + 1] - row[j - 1]);
        gy[j] = 0.5f * (row[j + ring] - row[j - ring]);
      }
    }
    const ConstVec templ(level.templ.data(), n), gx(level.gx.data(), n), gy(level.gy.data(), n);
    level.mean_t = templ.mean();
    level.sum_gx = gx.sum();
    level.sum_gy = gy.sum();
    // The offset is estimated, so the normal equations use centred gradients (else a window
    // with a brightness slope converges only linearly).
    level.sxx = gx.squaredNorm() - level.sum_gx * level.sum_gx / n;
    level.sxy = gx.dot(gy) - level.sum_gx * level.sum_gy / n;
    level.syy = gy.squaredNorm() - level.sum_gy * level.sum_gy / n;
    const float trace = level.sxx + level.syy;
    const float min_eigenvalue =
        0.5f *
        (trace -
         std::sqrt((level.sxx - level.syy) * (level.sxx - level.syy) + 4 * level.sxy * level.sxy)) /
        n;
    level.det = level.sxx * level.syy - level.sxy * level.sxy;
    level.usable = min_eigenvalue >= options.min_eigenvalue && level.det > 0;
  }
}

bool LkWindow::track_into(const FramePyramid& to, const cv::Point2f& start, cv::Point2f& result,
                          const PyramidLkOptions& options) const {
  if (!inside_) return false;
  const int side = options.window_px, radius = side / 2;
  const int n = side * side;
  const int top = std::min(top_, to.max_level());
  if (top < 0 || !levels_[0].usable) return false;
  Scratch& s = scratch(side);
  double dx = (start.x - uv_.x) / (1 << top), dy = (start.y - uv_.y) / (1 << top);
  for (int l = top; l >= 0; --l) {
    // Coarse levels only need to land in the next level's basin.
    const double eps = l == 0 ? options.epsilon_px : std::max(options.epsilon_px, 0.1);
    const double eps2 = eps * eps;
    if (l != top) {
      dx *= 2;
      dy *= 2;
    }
    const Level& level = levels_[static_cast<size_t>(l)];
    if (!level.usable) continue;  // flat at this scale: the finer levels decide
    const double scale = 1.0 / (1 << l);
    const double px = uv_.x * scale, py = uv_.y * scale;
    const cv::Mat& target = to.level(l);
    const ConstVec templ(level.templ.data(), n), gx(level.gx.data(), n), gy(level.gy.data(), n);
    for (int it = 0; it < options.max_iterations; ++it) {
      // A point whose centre leaves the level image is lost.
      const double cx = px + dx, cy = py + dy;
      if (!(cx >= 0 && cy >= 0 && cx <= target.cols - 1.0 && cy <= target.rows - 1.0)) return false;
      sample_window(target, cx - radius, cy - radius, side, s.warped.data());
      const ConstVec warped(s.warped.data(), n);
      Vec diff(s.diff.data(), n);
      diff = warped - templ;
      // Mean brightness difference compensated: e = I - T - (mean_I - mean_T).
      const float offset = warped.mean() - level.mean_t;
      const float bx = gx.dot(diff) - offset * level.sum_gx;
      const float by = gy.dot(diff) - offset * level.sum_gy;
      const double step_x = (level.syy * bx - level.sxy * by) / level.det;
      const double step_y = (level.sxx * by - level.sxy * bx) / level.det;
      dx -= step_x;
      dy -= step_y;
      if (step_x * step_x + step_y * step_y < eps2) break;
    }
  }
  result = cv::Point2f(static_cast<float>(uv_.x + dx), static_cast<float>(uv_.y + dy));
  const cv::Size size = to.size();
  return result.x >= 0 && result.y >= 0 && result.x <= size.width - 1 &&
         result.y <= size.height - 1;
}

void track_points_lk(const FramePyramid& from, const FramePyramid& to,
                     const std::vector<cv::Point2f>& from_uv, std::vector<cv::Point2f>& to_uv,
                     std::vector<unsigned char>& found, const PyramidLkOptions& options) {
  to_uv.resize(from_uv.size());
  found.assign(from_uv.size(), 0);
  LkWindow window;
  for (size_t i = 0; i < from_uv.size(); ++i) {
    window.build(from, from_uv[i], options);
    to_uv[i] = from_uv[i];
    found[i] = window.track_into(to, from_uv[i], to_uv[i], options) ? 1 : 0;
  }
}

void backward_error_lk(const FramePyramid& from, const FramePyramid& to,
                       const std::vector<cv::Point2f>& from_uv,
                       const std::vector<cv::Point2f>& to_uv, std::vector<float>& fb_error_px,
                       const PyramidLkOptions& options) {
  fb_error_px.resize(from_uv.size());
  LkWindow window;
  for (size_t i = 0; i < from_uv.size(); ++i) {
    window.build(to, to_uv[i], options);
    cv::Point2f back;
    fb_error_px[i] = window.track_into(from, to_uv[i], back, options)
                         ? static_cast<float>(cv::norm(back - from_uv[i]))
                         : std::numeric_limits<float>::infinity();
  }
}

void forward_backward_lk(const FramePyramid& from, const FramePyramid& to,
                         const std::vector<cv::Point2f>& from_uv, std::vector<cv::Point2f>& to_uv,
                         std::vector<float>& fb_error_px, const PyramidLkOptions& options) {
  std::vector<unsigned char> found;
  track_points_lk(from, to, from_uv, to_uv, found, options);
  backward_error_lk(from, to, from_uv, to_uv, fb_error_px, options);
  for (size_t i = 0; i < from_uv.size(); ++i)
    if (!found[i]) fb_error_px[i] = std::numeric_limits<float>::infinity();
}

}  // namespace gv2r::core
