// The safety layer's geometry; see safety_sweep.hpp.
#include "robot/stack/safety_sweep.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace ab {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kStraight_1_m = 1e-6;  // below this curvature the arc is a straight line

// An angle wrapped to [0, 2 pi).
double positiveAngle(double a_rad) {
  const double two_pi = 2.0 * std::numbers::pi;
  a_rad = std::fmod(a_rad, two_pi);
  return a_rad < 0.0 ? a_rad + two_pi : a_rad;
}

// std::floor as an integer, without a library call: truncation towards zero, one less for a
// negative non-integer (exact for every cell index the memory can hold).
inline std::int64_t floorToInt(double v) {
  const auto i = static_cast<std::int64_t>(v);
  return static_cast<double>(i) > v ? i - 1 : i;
}

}  // namespace

double freeTravel_m(const Point2d& p_in, double radius_m, double direction, double curvature_1_m) {
  // Backing along an arc of curvature k is driving forward along the same arc mirrored in the
  // base's y axis (x -> -x, heading -> -heading): the point is mirrored instead.
  const double x = direction < 0.0 ? -p_in.x_m : p_in.x_m, y = p_in.y_m;
  const double r2 = radius_m * radius_m;
  const bool overlapping = x * x + y * y < r2;
  // Inside the disc already: moving brings the centre nearer iff the point lies ahead of it.
  if (overlapping && x > 0.0) return 0.0;
  if (std::abs(curvature_1_m) < kStraight_1_m) {
    if (overlapping || x <= 0.0 || std::abs(y) >= radius_m) return kInf;
    return std::max(0.0, x - std::sqrt(r2 - y * y));
  }
  // On the arc the centre circles the instantaneous centre of rotation (0, 1/k) at radius
  // rho; it is within radius_m of the point while its angle about that centre is within phi of
  // the point's (the law of cosines).
  const double rho = 1.0 / std::abs(curvature_1_m);
  const double qx = x, qy = y - 1.0 / curvature_1_m;
  const double dq = std::hypot(qx, qy);
  if (dq < 1e-12) return kInf;  // at the centre of rotation: its distance never changes
  const double c = (rho * rho + dq * dq - r2) / (2.0 * rho * dq);
  if (c >= 1.0) return kInf;  // the disc's track passes the point by
  if (c <= -1.0) return overlapping ? kInf : 0.0;
  const double phi = std::acos(c);
  const double gamma = std::atan2(qy, qx);
  const double beta0 = curvature_1_m > 0.0 ? -0.5 * std::numbers::pi : 0.5 * std::numbers::pi;
  // Turning left the centre goes round anticlockwise and meets the region at gamma - phi;
  // turning right, clockwise, at gamma + phi. Starting inside it (moving away), this is the
  // way round to the region's other end.
  const double turn_rad =
      curvature_1_m > 0.0 ? positiveAngle(gamma - phi - beta0) : positiveAngle(beta0 - gamma - phi);
  return rho * turn_rad;
}

double freeTravel_m(const std::vector<Point2d>& points, double radius_m, double direction,
                    double curvature_1_m) {
  // Two bounds skip most points before the exact test's square roots and trigonometry. Both
  // hold with a slack far wider than the exact test's rounding, so a point they skip is one
  // whose exact result could not lower the minimum: the minimum is the exact test's over all
  // points, to the bit.
  const double r2 = radius_m * radius_m;
  const bool arc = std::abs(curvature_1_m) >= kStraight_1_m;
  const double rho = arc ? 1.0 / std::abs(curvature_1_m) : 0.0;
  const double centre_y = arc ? 1.0 / curvature_1_m : 0.0;  // as the exact test computes it
  // (1) On an arc the disc's track is the annulus rho +- radius_m about the centre of
  // rotation: a point outside it is never touched.
  const double track_slack_m = 1e-6 * (1.0 + rho * rho);
  const double outer_m = rho + radius_m + track_slack_m;
  const double inner_m = rho - radius_m - track_slack_m;
  const double outer2 = outer_m * outer_m;
  const double inner2 = inner_m > 0.0 ? inner_m * inner_m : -1.0;
  // (2) The centre travels at least as far as the chord, so a point p is not reached before
  // |p| - radius_m: one farther than the best travel so far cannot lower it.
  const double travel_slack_m = 1e-6 * (1.0 + rho);
  double best = kInf;
  double reach2 = kInf;
  for (const Point2d& p : points) {
    const double x = direction < 0.0 ? -p.x_m : p.x_m, y = p.y_m;
    const double d2 = x * x + y * y;
    if (d2 >= r2 || x <= 0.0) {  // else the exact test's immediate 0
      if (d2 > reach2) continue;
      if (arc) {
        const double qy = y - centre_y;
        const double dq2 = x * x + qy * qy;
        if (dq2 >= outer2 || dq2 <= inner2) continue;
      }
    }
    const double travel_m = freeTravel_m(p, radius_m, direction, curvature_1_m);
    if (travel_m < best) {
      best = travel_m;
      if (best <= 0.0) break;
      const double reach_m = best + radius_m + travel_slack_m;
      reach2 = reach_m * reach_m;
    }
  }
  return best;
}

ReturnMemory::ReturnMemory(double memory_s, double keep_range_m, double cell_m)
    : memory_s_(memory_s), keep_range_m_(keep_range_m), cell_m_(cell_m) {}

inline std::int64_t ReturnMemory::cellOf(double x_m, double y_m) const {
  const std::int64_t ix = floorToInt(x_m / cell_m_), iy = floorToInt(y_m / cell_m_);
  return ix * (std::int64_t{1} << 32) + (iy & 0xffffffff);
}

void ReturnMemory::cacheFan(const LidarScan& scan) {
  if (fan_cos_.size() == scan.ranges_m.size() && fan_angle_min_rad_ == scan.angle_min_rad &&
      fan_increment_rad_ == scan.angle_increment_rad)
    return;
  fan_angle_min_rad_ = scan.angle_min_rad;
  fan_increment_rad_ = scan.angle_increment_rad;
  fan_cos_.resize(scan.ranges_m.size());
  fan_sin_.resize(scan.ranges_m.size());
  for (std::size_t i = 0; i < scan.ranges_m.size(); ++i) {
    const double a = scan.angle_min_rad + static_cast<double>(i) * scan.angle_increment_rad;
    fan_cos_[i] = std::cos(a);
    fan_sin_[i] = std::sin(a);
  }
}

void ReturnMemory::add(const LidarScan& scan, const Pose2& odom_pose, double half_angle_rad) {
  cacheFan(scan);
  const double c = std::cos(odom_pose.yaw_rad), s = std::sin(odom_pose.yaw_rad);
  const double keep2 = keep_range_m_ * keep_range_m_;
  // A return farther from the lidar than this is farther than keep_range_m_ from the base
  // (the triangle inequality): most returns are, and they are skipped before any trigonometry.
  const double reach_m = keep_range_m_ + std::hypot(scan.mount_x_m, scan.mount_y_m);
  const bool whole_sweep = half_angle_rad >= std::numbers::pi;
  // A return ahead of the base's axle has a bearing within +-pi/2 (atan2 rounds pi/2 to the
  // same double): a sector at least that wide keeps it without computing the bearing.
  const bool ahead_kept = half_angle_rad >= 0.5 * std::numbers::pi;
  // Buffers written by index (sized once for the largest case): no capacity check per return.
  fresh_.resize(scan.ranges_m.size());
  std::size_t n = 0;
  for (std::size_t i = 0; i < scan.ranges_m.size(); ++i) {
    const double r = scan.ranges_m[i];
    if (!std::isfinite(r) || r > reach_m) continue;
    const double bx = scan.mount_x_m + r * fan_cos_[i], by = scan.mount_y_m + r * fan_sin_[i];
    if (bx * bx + by * by > keep2) continue;
    if (!whole_sweep && !(ahead_kept && bx > 0.0) && std::abs(std::atan2(by, bx)) > half_angle_rad)
      continue;
    const double x = odom_pose.x_m + c * bx - s * by, y = odom_pose.y_m + s * bx + c * by;
    const std::int64_t cell = cellOf(x, y);
    // Neighbouring rays often hit one cell: only the first of such a run can be kept.
    if (n > 0 && fresh_[n - 1].cell == cell) continue;
    fresh_[n++] = {x, y, scan.t_s, cell};
  }
  // One return per cell, the newest sweep's first (the first in sweep order when one sweep
  // has several in a cell). The memory is kept sorted by cell (its order changes no result:
  // the layer takes the least travel over it), so the old returns merge in one pass.
  order_.resize(n);
  for (std::size_t i = 0; i < n; ++i) order_[i] = {fresh_[i].cell, static_cast<int>(i)};
  std::sort(order_.begin(), order_.end());
  const auto still_kept = [&](const Kept& k) {
    const double dx = k.x_m - odom_pose.x_m, dy = k.y_m - odom_pose.y_m;
    return !(k.t_s < scan.t_s - memory_s_ || dx * dx + dy * dy > keep2);
  };
  if (next_.size() < n + points_.size()) next_.resize(n + points_.size());
  Kept* next = next_.data();
  std::size_t m = 0;
  auto old = points_.cbegin();
  for (std::size_t i = 0; i < n; ++i) {
    const std::int64_t cell = order_[i].first;
    if (i > 0 && order_[i - 1].first == cell) continue;
    for (; old != points_.cend() && old->cell < cell; ++old)
      if (still_kept(*old)) next[m++] = *old;
    if (old != points_.cend() && old->cell == cell) ++old;  // the new return replaces it
    next[m++] = fresh_[static_cast<std::size_t>(order_[i].second)];
  }
  for (; old != points_.cend(); ++old)
    if (still_kept(*old)) next[m++] = *old;
  // A copy, not a swap: both buffers keep their capacity.
  points_.assign(next, next + m);
}

void ReturnMemory::inBaseFrame(const Pose2& odom_pose, std::vector<Point2d>* out) const {
  out->resize(points_.size());
  Point2d* o = out->data();
  const double c = std::cos(odom_pose.yaw_rad), s = std::sin(odom_pose.yaw_rad);
  for (const Kept& k : points_) {
    const double dx = k.x_m - odom_pose.x_m, dy = k.y_m - odom_pose.y_m;
    *o++ = {c * dx + s * dy, -s * dx + c * dy};
  }
}

}  // namespace ab
