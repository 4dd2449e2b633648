// KITTI-style relative pose error; see rpe.hpp.
#include "sim/score/rpe.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "sim/score/trajectory_length.hpp"

namespace ab {

RpeResult rpeKitti2D(std::span<const Pose2> truth, std::span<const Pose2> estimate,
                     std::span<const double> segment_lengths_m, std::size_t stride) {
  if (truth.size() != estimate.size())
    throw std::invalid_argument("rpeKitti2D: truth and estimate differ in length");
  for (double len_m : segment_lengths_m)
    if (!(len_m > 0.0)) throw std::invalid_argument("rpeKitti2D: segment lengths must be > 0");
  stride = std::max<std::size_t>(stride, 1);

  const std::vector<double> dist_m = cumulativeDistance(truth);
  double sum_trans = 0.0;  // Σ |E.t| / L, dimensionless
  double sum_rot = 0.0;    // Σ |E.yaw| / L, rad/m
  std::size_t segments = 0;
  for (std::size_t i = 0; i < truth.size(); i += stride) {
    for (double len_m : segment_lengths_m) {
      // dist is non-decreasing (and so is dist[j] − dist[i]), so the first j whose travelled
      // distance reaches L is a binary search; comparing the difference, not dist[i] + L, keeps
      // the rounding exactly as documented.
      const double start_m = dist_m[i];
      const auto it =
          std::lower_bound(dist_m.begin() + static_cast<std::ptrdiff_t>(i) + 1, dist_m.end(), len_m,
                           [start_m](double d_m, double l_m) { return d_m - start_m < l_m; });
      if (it == dist_m.end()) continue;
      const auto j = static_cast<std::size_t>(it - dist_m.begin());
      const Pose2 dq = truth[i].between(truth[j]);
      const Pose2 dp = estimate[i].between(estimate[j]);
      const Pose2 e = dq.between(dp);
      sum_trans += std::hypot(e.x_m, e.y_m) / len_m;
      sum_rot += std::abs(wrapAngle(e.yaw_rad)) / len_m;
      ++segments;
    }
  }
  RpeResult r;
  r.segments = segments;
  if (segments == 0) {
    r.trans_pct = r.rot_deg_per_m = std::numeric_limits<double>::quiet_NaN();
    return r;
  }
  const auto n = static_cast<double>(segments);
  r.trans_pct = 100.0 * sum_trans / n;
  r.rot_deg_per_m = sum_rot / n * 180.0 / std::numbers::pi;
  return r;
}

}  // namespace ab
