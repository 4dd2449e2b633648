// The lidar safety layer; see safety_layer.hpp.
#include "robot/stack/safety_layer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace ab {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kMoving_m_s = 1e-3;  // a command slower than this asks for no travel
// Measured travel slower than this is not judged: the encoders resolve a wheel's speed to
// about 0.05 rad/s per control step, and from such counts a curvature means nothing.
constexpr double kMeasuredMoving_m_s = 0.01;
// A command whose arc is tighter than this radius turns on the spot: its small forward part
// is the controller's push on a lagging wheel, not travel it asks for.
constexpr double kSpotRadius_m = 0.1;
// What a lidar's range noise may shorten a return by (a Hokuyo's is ~1 cm, one sigma): a
// return this much beyond the layer's range may still read within it.
constexpr double kRangeNoiseAllowance_m = 0.05;

}  // namespace

double frontGap_m(const LidarScan& scan, double radius_m, double half_angle_rad) {
  double gap = kInf;
  for (std::size_t i = 0; i < scan.ranges_m.size(); ++i) {
    const double r = scan.ranges_m[i];
    if (!std::isfinite(r)) continue;
    const double a = scan.angle_min_rad + static_cast<double>(i) * scan.angle_increment_rad;
    const Point2d p{scan.mount_x_m + r * std::cos(a), scan.mount_y_m + r * std::sin(a)};
    if (std::abs(std::atan2(p.y_m, p.x_m)) > half_angle_rad) continue;
    gap = std::min(gap, freeTravel_m(p, radius_m, 1.0, 0.0));
  }
  return gap;
}

SafetyLayer::SafetyLayer(const SafetyParams& params, double footprint_radius_m,
                         double wheel_radius_m, double track_m)
    : params_(params),
      radius_m_(footprint_radius_m),
      wheel_radius_m_(wheel_radius_m),
      track_m_(track_m),
      memory_(params.memory_s, params.memory_range_m) {}

double SafetyLayer::neededRange_m(double mount_x_m, double mount_y_m) const {
  // The memory keeps returns within memory_range_m of the base: at most that plus the mount's
  // offset from the lidar (the triangle inequality).
  return params_.memory_range_m + std::hypot(mount_x_m, mount_y_m) + kRangeNoiseAllowance_m;
}

bool SafetyLayer::takeReplan() {
  const bool r = replan_;
  replan_ = false;
  return r;
}

void SafetyLayer::motion(double left_rad_s, double right_rad_s, double* v_m_s,
                         double* k_1_m) const {
  *v_m_s = 0.5 * wheel_radius_m_ * (left_rad_s + right_rad_s);
  const double w_rad_s = wheel_radius_m_ * (right_rad_s - left_rad_s) / track_m_;
  *k_1_m = std::abs(*v_m_s) > kMoving_m_s ? w_rad_s / *v_m_s : 0.0;
}

double SafetyLayer::gapAlong(double direction, double v_wanted, double k_wanted, double v_measured,
                             double k_measured) const {
  double gap = kInf;
  if (direction * v_wanted > kMoving_m_s)
    gap = std::min(gap, freeTravel_m(points_, radius_m_, direction, k_wanted));
  if (direction * v_measured > kMeasuredMoving_m_s)
    gap = std::min(gap, freeTravel_m(points_, radius_m_, direction, k_measured));
  return gap;
}

WheelCommand SafetyLayer::brake(const WheelSpeeds& measured, double direction) const {
  // Only ever against travel in `direction`: a brake that also pushed back against the travel
  // it causes would, on wheels that follow their commands within a control step, swing ever
  // wider.
  const double sum_rad_s = measured.left_rad_s + measured.right_rad_s;
  if (direction * sum_rad_s <= 0.0) return {};
  const double b = -0.5 * params_.brake_gain * sum_rad_s;
  return {b, b};
}

void SafetyLayer::startStop(double gap_m, double v_m_s, std::string* event) {
  ++stops_;
  phase_ = Phase::Backing;
  brake_direction_ = 1.0;
  phase_s_ = 0.0;
  backed_m_ = 0.0;
  if (event) {
    char text[128];
    std::snprintf(text, sizeof text, "safety stop: obstacle %.3f m along the path at %.2f m/s",
                  gap_m, v_m_s);
    *event = text;
  }
}

WheelCommand SafetyLayer::filter(const WheelCommand& wanted, const LidarScan* scan,
                                 const WheelSpeeds& measured, const Pose2& odom_pose, double dt_s,
                                 std::string* event) {
  if (!params_.enabled) return wanted;
  if (scan) memory_.add(*scan, odom_pose, params_.sector_half_angle_rad);
  double v_w, k_w, v_m, k_m;
  motion(wanted.left_rad_s, wanted.right_rad_s, &v_w, &k_w);
  motion(measured.left_rad_s, measured.right_rad_s, &v_m, &k_m);
  // A command for a tighter arc than kSpotRadius_m turns on the spot: its forward part is the
  // controller's push on a lagging wheel.
  const bool spot_turn = std::abs(k_w) > 1.0 / kSpotRadius_m;
  phase_s_ += dt_s;
  const bool travelling = std::abs(v_w) > kMoving_m_s || std::abs(v_m) > kMeasuredMoving_m_s;
  if (travelling || phase_ == Phase::Backing) memory_.inBaseFrame(odom_pose, &points_);
  switch (phase_) {
    case Phase::Clear: {
      gap_m_ = kInf;
      if (!travelling) return wanted;
      WheelCommand out = wanted;
      for (const double direction : {1.0, -1.0}) {
        const double gap_m = gapAlong(direction, v_w, k_w, v_m, k_m);
        if (!std::isfinite(gap_m)) continue;
        gap_m_ = std::min(gap_m_, gap_m);
        const double wanted_m_s = direction * v_w, measured_m_s = direction * v_m;
        // Driving on towards a return inside the margin: stop, back off, plan again.
        if (gap_m < params_.margin_m && direction > 0.0 && !spot_turn && wanted_m_s > kMoving_m_s) {
          startStop(gap_m, v_m, event);
          return brake(measured, 1.0);
        }
        // At most the speed that covers the gap beyond the margin in reaction_s.
        const double allowed_m_s = std::max(0.0, gap_m - params_.margin_m) / params_.reaction_s;
        // Travel faster than that which the command does not stop (a lagging wheel's run-on,
        // its travel while the base turns on the spot): both wheels are commanded against it,
        // the turn given up (with one wheel lagging only the other can cancel its travel).
        if (measured_m_s > allowed_m_s + kMeasuredMoving_m_s) {
          const double c_rad_s = direction *
                                 (allowed_m_s - params_.brake_gain * (measured_m_s - allowed_m_s)) /
                                 wheel_radius_m_;
          return {c_rad_s, c_rad_s};
        }
        if (wanted_m_s <= allowed_m_s) continue;
        if (spot_turn) {
          // Less forward push, the same turn.
          const double cut_rad_s = direction * (wanted_m_s - allowed_m_s) / wheel_radius_m_;
          out.left_rad_s -= cut_rad_s;
          out.right_rad_s -= cut_rad_s;
        } else {
          // Both wheels scaled alike: the path's curvature is kept.
          const double k = allowed_m_s / wanted_m_s;
          out.left_rad_s *= k;
          out.right_rad_s *= k;
        }
      }
      return out;
    }
    case Phase::Backing: {
      backed_m_ -= std::min(v_m, 0.0) * dt_s;
      // Behind the base the lidar is blind: the way back is judged from the remembered
      // returns, straight back as commanded and along the arc the wheels make.
      gap_m_ =
          std::min(freeTravel_m(points_, radius_m_, -1.0, 0.0), gapAlong(-1.0, 0.0, 0.0, v_m, k_m));
      // First come to rest, then reverse until backoff_m are driven (or the time is up, or
      // the way behind ends).
      const bool blocked = phase_s_ >= params_.stop_s && gap_m_ < params_.margin_m;
      if (backed_m_ >= params_.backoff_m || phase_s_ > params_.backoff_timeout_s || blocked) {
        phase_ = Phase::Settling;
        phase_s_ = 0.0;
        return brake(measured, brake_direction_);
      }
      if (phase_s_ < params_.stop_s) return brake(measured, 1.0);
      brake_direction_ = -1.0;  // reversing: the travel to stop from now on is backwards
      return {-params_.backoff_speed_rad_s, -params_.backoff_speed_rad_s};
    }
    case Phase::Settling:
      if (std::abs(measured.left_rad_s) + std::abs(measured.right_rad_s) < 1e-3 ||
          phase_s_ > params_.backoff_timeout_s) {
        phase_ = Phase::Clear;
        replan_ = true;
      }
      return brake(measured, brake_direction_);
  }
  return {};
}

}  // namespace ab
