// The safety layer's geometry; see safety_sweep.hpp.
#include "core/stack/safety_sweep.hpp"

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
  double best = kInf;
  for (const Point2d& p : points) {
    best = std::min(best, freeTravel_m(p, radius_m, direction, curvature_1_m));
    if (best <= 0.0) break;
  }
  return best;
}

ReturnMemory::ReturnMemory(double memory_s, double keep_range_m, double cell_m)
    : memory_s_(memory_s), keep_range_m_(keep_range_m), cell_m_(cell_m) {}

std::int64_t ReturnMemory::cellOf(double x_m, double y_m) const {
  const auto ix = static_cast<std::int64_t>(std::floor(x_m / cell_m_));
  const auto iy = static_cast<std::int64_t>(std::floor(y_m / cell_m_));
  return ix * (std::int64_t{1} << 32) + (iy & 0xffffffff);
}

void ReturnMemory::add(const LidarScan& scan, const Pose2& odom_pose, double half_angle_rad) {
  const double c = std::cos(odom_pose.yaw_rad), s = std::sin(odom_pose.yaw_rad);
  const double keep2 = keep_range_m_ * keep_range_m_;
  // A return farther from the lidar than this is farther than keep_range_m_ from the base
  // (the triangle inequality): most returns are, and they are skipped before any trigonometry.
  const double reach_m = keep_range_m_ + std::hypot(scan.mount_x_m, scan.mount_y_m);
  const bool whole_sweep = half_angle_rad >= std::numbers::pi;
  std::vector<Kept> fresh;
  for (std::size_t i = 0; i < scan.ranges_m.size(); ++i) {
    const double r = scan.ranges_m[i];
    if (!std::isfinite(r) || r > reach_m) continue;
    const double a = scan.angle_min_rad + static_cast<double>(i) * scan.angle_increment_rad;
    const double bx = scan.mount_x_m + r * std::cos(a), by = scan.mount_y_m + r * std::sin(a);
    if (bx * bx + by * by > keep2 ||
        (!whole_sweep && std::abs(std::atan2(by, bx)) > half_angle_rad))
      continue;
    const double x = odom_pose.x_m + c * bx - s * by, y = odom_pose.y_m + s * bx + c * by;
    fresh.push_back({x, y, scan.t_s, cellOf(x, y)});
  }
  // One return per cell, the newest sweep's first.
  std::stable_sort(fresh.begin(), fresh.end(),
                   [](const Kept& a, const Kept& b) { return a.cell < b.cell; });
  fresh.erase(std::unique(fresh.begin(), fresh.end(),
                          [](const Kept& a, const Kept& b) { return a.cell == b.cell; }),
              fresh.end());
  std::vector<std::int64_t> cells;
  cells.reserve(fresh.size());
  for (const Kept& k : fresh) cells.push_back(k.cell);
  for (const Kept& k : points_) {
    const double dx = k.x_m - odom_pose.x_m, dy = k.y_m - odom_pose.y_m;
    if (k.t_s < scan.t_s - memory_s_ || dx * dx + dy * dy > keep2 ||
        std::binary_search(cells.begin(), cells.end(), k.cell))
      continue;
    fresh.push_back(k);
  }
  points_ = std::move(fresh);
}

void ReturnMemory::inBaseFrame(const Pose2& odom_pose, std::vector<Point2d>* out) const {
  out->clear();
  const double c = std::cos(odom_pose.yaw_rad), s = std::sin(odom_pose.yaw_rad);
  for (const Kept& k : points_) {
    const double dx = k.x_m - odom_pose.x_m, dy = k.y_m - odom_pose.y_m;
    out->push_back({c * dx + s * dy, -s * dx + c * dy});
  }
}

}  // namespace ab
