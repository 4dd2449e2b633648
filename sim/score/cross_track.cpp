// Cross-track error; see cross_track.hpp.
#include "sim/score/cross_track.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace ab {
namespace {

// The squared distance: the root of the least square is the least root (the square root is
// monotonic and correctly rounded), so a polyline takes one root, not one per segment.
double squaredDistanceToSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                                const Eigen::Vector2d& b) {
  const Eigen::Vector2d seg = b - a;
  const double len_sq_m2 = seg.squaredNorm();
  if (len_sq_m2 == 0.0) return (p - a).squaredNorm();
  // Parameter of the foot of the perpendicular, clamped so the end points cap the segment.
  const double u = std::clamp((p - a).dot(seg) / len_sq_m2, 0.0, 1.0);
  return (p - (a + u * seg)).squaredNorm();
}

}  // namespace

double distanceToPolyline(const Eigen::Vector2d& p, std::span<const Eigen::Vector2d> route) {
  if (route.empty()) throw std::invalid_argument("distanceToPolyline: empty route");
  if (route.size() == 1) return (p - route[0]).norm();
  double best_m2 = std::numeric_limits<double>::infinity();
  for (std::size_t k = 1; k < route.size(); ++k)
    best_m2 = std::min(best_m2, squaredDistanceToSegment(p, route[k - 1], route[k]));
  return std::sqrt(best_m2);
}

CrossTrackResult crossTrack(std::span<const Pose2> path, std::span<const Eigen::Vector2d> route) {
  if (route.empty()) throw std::invalid_argument("crossTrack: empty route");
  CrossTrackResult r;
  r.count = path.size();
  if (path.empty()) {
    r.rmse_m = r.max_m = std::numeric_limits<double>::quiet_NaN();
    return r;
  }
  double sum_sq_m2 = 0.0;
  for (const Pose2& pose : path) {
    const double d_m = distanceToPolyline(Eigen::Vector2d(pose.x_m, pose.y_m), route);
    sum_sq_m2 += d_m * d_m;
    r.max_m = std::max(r.max_m, d_m);
  }
  r.rmse_m = std::sqrt(sum_sq_m2 / static_cast<double>(path.size()));
  return r;
}

}  // namespace ab
