// Route following; see route_follower.hpp.
#include "core/stack/route_follower.hpp"

#include <cmath>

namespace ab {
namespace {
// Wheels count as stopped below this measured speed (encoder ticks make "exactly 0" too strict).
constexpr double kStoppedRadS = 0.02;
}  // namespace

RouteFollower::RouteFollower(const ControlParams& control, const OdometryParams& odometry)
    : control_(control), controller_(makeController(control, odometry)) {}

void RouteFollower::start(std::vector<RoutePoint> route, const Point2& from) {
  route_ = std::move(route);
  index_ = 0;
  segment_start_ = from;
  halting_ = false;
  reached_ = 0;
  stopped_action_.reset();
  controller_->beginSegment();
}

bool RouteFollower::reachedCurrent(const Pose2& pose) const {
  const RoutePoint& p = route_[index_];
  const double dx = p.at.x_m - pose.x_m, dy = p.at.y_m - pose.y_m;
  if (std::hypot(dx, dy) < control_.goal_tolerance_m) return true;
  if (p.stop) return false;
  // A pass-through point also counts once the robot is past it along the segment, so a
  // controller that cuts the corner within its look-ahead does not circle back to it.
  const double sx = p.at.x_m - segment_start_.x_m, sy = p.at.y_m - segment_start_.y_m;
  const double len = std::hypot(sx, sy);
  return len > 1e-9 && (-dx * sx - dy * sy) / len >= 0.0 &&
         std::hypot(dx, dy) < 2.0 * control_.lookahead_m;
}

WheelCommand RouteFollower::step(const Pose2& pose, const WheelSpeeds& measured, double dt_s,
                                 std::string* event) {
  if (halting_) {
    if (std::abs(measured.left_rad_s) < kStoppedRadS &&
        std::abs(measured.right_rad_s) < kStoppedRadS) {
      halting_ = false;
      stopped_action_ = route_[index_ - 1].action;
      if (event) *event = "stopped at point " + std::to_string(index_ - 1);
    }
    return {};
  }
  if (index_ >= route_.size()) return {};
  if (reachedCurrent(pose)) {
    const RoutePoint& p = route_[index_];
    if (event)
      *event = "reached point " + std::to_string(index_) + " action " + std::to_string(p.action);
    ++reached_;
    segment_start_ = p.at;
    halting_ = p.stop || index_ + 1 == route_.size();
    ++index_;
    controller_->beginSegment();
    if (halting_ || index_ >= route_.size()) return {};
  }
  const RoutePoint& p = route_[index_];
  ControlInput in;
  in.pose = pose;
  in.segment_start = segment_start_;
  in.target = p.at;
  in.stop_at_target = p.stop || index_ + 1 == route_.size();
  in.measured = measured;
  in.dt_s = dt_s;
  return controller_->step(in);
}

}  // namespace ab
