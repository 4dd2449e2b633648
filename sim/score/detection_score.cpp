// Detection matching and block map scores; see detection_score.hpp.
#include "sim/score/detection_score.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

namespace ab {
namespace {

struct Pair {
  double dist;
  int a;
  int b;
  bool operator<(const Pair& o) const { return std::tie(dist, a, b) < std::tie(o.dist, o.a, o.b); }
};

// Greedy one-to-one assignment of the candidate pairs, nearest first.
std::vector<Pair> assign(std::vector<Pair> pairs, std::size_t na, std::size_t nb) {
  std::sort(pairs.begin(), pairs.end());
  std::vector<bool> used_a(na, false), used_b(nb, false);
  std::vector<Pair> out;
  for (const Pair& p : pairs) {
    if (used_a[p.a] || used_b[p.b]) continue;
    used_a[p.a] = used_b[p.b] = true;
    out.push_back(p);
  }
  return out;
}

double ratio(long num, long den) {
  return den > 0 ? static_cast<double>(num) / den : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace

FrameMatch matchDetections(std::span<const BlockView> truth,
                           std::span<const ImageDetection> detections, int min_visible_px,
                           double tolerance_px) {
  std::vector<Pair> pairs;
  for (std::size_t d = 0; d < detections.size(); ++d) {
    for (std::size_t t = 0; t < truth.size(); ++t) {
      const double dist =
          std::hypot(detections[d].u_px - truth[t].u_px, detections[d].v_px - truth[t].v_px);
      if (truth[t].pixels > 0 && dist <= tolerance_px)
        pairs.push_back({dist, static_cast<int>(d), static_cast<int>(t)});
    }
  }
  FrameMatch m;
  std::vector<bool> matched_truth(truth.size(), false);
  int matched_dets = 0;
  for (const Pair& p : assign(std::move(pairs), detections.size(), truth.size())) {
    matched_truth[p.b] = true;
    ++matched_dets;
    if (truth[p.b].pixels >= min_visible_px) {
      ++m.tp;
      m.hits.emplace_back(p.a, truth[p.b].block);
    }
  }
  m.fp = static_cast<int>(detections.size()) - matched_dets;
  for (std::size_t t = 0; t < truth.size(); ++t)
    m.fn += !matched_truth[t] && truth[t].pixels >= min_visible_px;
  return m;
}

double DetectionTotals::precision() const { return ratio(tp, tp + fp); }
double DetectionTotals::recall() const { return ratio(tp, tp + fn); }

MapScore scoreBlockMap(std::span<const Eigen::Vector3d> truth,
                       std::span<const Eigen::Vector3d> mapped, double match_radius_m) {
  std::vector<Pair> pairs;
  for (std::size_t t = 0; t < truth.size(); ++t) {
    for (std::size_t e = 0; e < mapped.size(); ++e) {
      const double dist = (truth[t] - mapped[e]).norm();
      if (dist <= match_radius_m) pairs.push_back({dist, static_cast<int>(t), static_cast<int>(e)});
    }
  }
  const std::vector<Pair> matched = assign(std::move(pairs), truth.size(), mapped.size());
  MapScore s;
  s.blocks_mapped = static_cast<int>(matched.size());
  s.false_entries = static_cast<int>(mapped.size() - matched.size());
  double sum = 0.0;
  for (const Pair& p : matched) sum += p.dist;
  s.loc_err_mean_m =
      matched.empty() ? std::numeric_limits<double>::quiet_NaN() : sum / matched.size();
  return s;
}

}  // namespace ab
