#include "core/anchors/kmeans.hpp"

#include <algorithm>
#include <limits>
#include <random>
#include <set>

namespace gv2r::core {
namespace {

int nearest_centre(const Eigen::Vector3d& p, const std::vector<Eigen::Vector3d>& centres,
                   double* squared_distance) {
  int best = 0;
  double best_d = std::numeric_limits<double>::infinity();
  for (size_t c = 0; c < centres.size(); ++c) {
    const double d = (p - centres[c]).squaredNorm();
    if (d < best_d) {
      best_d = d;
      best = static_cast<int>(c);
    }
  }
  if (squared_distance) *squared_distance = best_d;
  return best;
}

KMeansResult run_once(const std::vector<Eigen::Vector3d>& points, int k, int iterations,
                      std::mt19937_64& rng) {
  KMeansResult result;
  const size_t n = points.size();
  // k-means++: first centre uniform, the others with probability ~ squared distance.
  std::uniform_int_distribution<size_t> pick(0, n - 1);
  result.centres.push_back(points[pick(rng)]);
  std::vector<double> d2(n);
  while (static_cast<int>(result.centres.size()) < k) {
    double total = 0.0;
    for (size_t i = 0; i < n; ++i) {
      nearest_centre(points[i], result.centres, &d2[i]);
      total += d2[i];
    }
    if (total <= 0.0) break;  // every point coincides with a centre
    std::uniform_real_distribution<double> u(0.0, total);
    double target = u(rng);
    size_t chosen = n - 1;
    for (size_t i = 0; i < n; ++i) {
      target -= d2[i];
      if (target <= 0.0) {
        chosen = i;
        break;
      }
    }
    result.centres.push_back(points[chosen]);
  }
  result.labels.assign(n, 0);
  for (int it = 0; it < iterations; ++it) {
    bool changed = it == 0;
    for (size_t i = 0; i < n; ++i) {
      const int label = nearest_centre(points[i], result.centres, nullptr);
      changed |= label != result.labels[i];
      result.labels[i] = label;
    }
    std::vector<Eigen::Vector3d> sums(result.centres.size(), Eigen::Vector3d::Zero());
    std::vector<int> counts(result.centres.size(), 0);
    for (size_t i = 0; i < n; ++i) {
      sums[static_cast<size_t>(result.labels[i])] += points[i];
      ++counts[static_cast<size_t>(result.labels[i])];
    }
    for (size_t c = 0; c < result.centres.size(); ++c)
      if (counts[c] > 0)
        result.centres[c] = sums[c] / counts[c];  // empty clusters keep their centre
    if (!changed) break;
  }
  result.inertia = 0.0;
  for (size_t i = 0; i < n; ++i)
    result.inertia +=
        (points[i] - result.centres[static_cast<size_t>(result.labels[i])]).squaredNorm();
  return result;
}

}  // namespace

KMeansResult kmeans(const std::vector<Eigen::Vector3d>& points, int k, int iterations, int attempts,
                    uint64_t seed) {
  if (k <= 0 || points.empty()) return {};
  // Never ask for more clusters than there are distinct points.
  std::set<std::tuple<double, double, double>> distinct;
  for (const auto& p : points) {
    distinct.insert({p.x(), p.y(), p.z()});
    if (static_cast<int>(distinct.size()) >= k) break;
  }
  k = std::min<int>(k, static_cast<int>(distinct.size()));
  std::mt19937_64 rng(seed);
  KMeansResult best;
  best.inertia = std::numeric_limits<double>::infinity();
  for (int a = 0; a < std::max(1, attempts); ++a) {
    KMeansResult candidate = run_once(points, k, std::max(1, iterations), rng);
    if (candidate.inertia < best.inertia) best = std::move(candidate);
  }
  return best;
}

}  // namespace gv2r::core
