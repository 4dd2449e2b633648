// Route following; see route_follower.hpp.
#include "robot/stack/route_follower.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ab {
namespace {
// Wheels count as stopped below this measured speed (encoder ticks make "exactly 0" too strict).
constexpr double kStoppedRadS = 0.02;
// A stop's fine moves are bounded so that a base that cannot settle (pushed, blocked) still ends
// its stop: at most this many moves, each at most this long.
constexpr int kMaxFineMoves = 12;
constexpr double kMoveLimitS = 30.0;
// A creep ends this close to its goal along the line: the last millimetre is left to the
// wheels' coasting after the (by then tiny) command goes to zero.
constexpr double kCreepDoneM = 0.001;
// The creep turns to the heading first when it is this far off, steers onto the heading's line
// over this look-ahead with at most this angle and this yaw-rate gain (1/s), and backs off this
// far for a run-up when a lateral offset is left with the point too near along the line.
constexpr double kCreepAlignRad = 0.2;
constexpr double kCreepLookaheadM = 0.04;
constexpr double kMaxSteerRad = 0.5;
constexpr double kCreepSteerGain = 2.0;
constexpr double kRunUpM = 0.1;
}  // namespace

static const ControllerTable::Entry& controllerEntry(const Components& components,
                                                     const std::string& name) {
  const ControllerTable::Entry* entry = components.controllers.find(name);
  if (!entry)
    throw std::invalid_argument("unknown controller '" + name +
                                "'; registered: " + components.controllers.names());
  return *entry;
}

RouteFollower::RouteFollower(const ControlParams& control, const OdometryParams& odometry,
                             const Components& components)
    : control_(control),
      wheel_radius_m_(odometry.wheel_radius_m),
      track_m_(odometry.track_m),
      odometry_(odometry),
      controller_params_(partParams(control.params, control)),
      controllers_(components.controllers),
      entry_(&controllerEntry(components, control.controller)) {
  restartController();
}

void RouteFollower::restartController() {
  // A fresh controller: the speed set-point and wheel loops of the last move are stale once the
  // base has come to rest (pure pursuit would otherwise resume at its arrival speed).
  controller_ = controllers_.make("controller", entry_->name, {odometry_, controller_params_});
}

// A user's controller may throw or return nonsense: either ends the episode with a message
// naming the component (an error row), never a crash or a NaN driving the simulation.
WheelCommand RouteFollower::controllerStep(const ControlInput& in) {
  WheelCommand c;
  try {
    c = controller_->step(in);
  } catch (const std::exception& e) {
    throw std::runtime_error("controller '" + entry_->name + "' threw: " + e.what());
  }
  if (!std::isfinite(c.left_rad_s) || !std::isfinite(c.right_rad_s))
    throw std::runtime_error(
        "controller '" + entry_->name + "' returned a non-finite wheel command (left " +
        std::to_string(c.left_rad_s) + ", right " + std::to_string(c.right_rad_s) + " rad/s)");
  return c;
}

void RouteFollower::start(std::vector<RoutePoint> route, const Point2& from) {
  route_ = std::move(route);
  index_ = 0;
  segment_start_ = from;
  phase_ = Phase::Drive;
  reached_ = 0;
  stopped_action_.reset();
  restartController();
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

bool RouteFollower::sharpTurnAhead() const {
  if (index_ + 1 >= route_.size()) return false;
  const Point2& a = segment_start_;
  const Point2& b = route_[index_].at;
  const Point2& c = route_[index_ + 1].at;
  const double in_rad = std::atan2(b.y_m - a.y_m, b.x_m - a.x_m);
  const double out_rad = std::atan2(c.y_m - b.y_m, c.x_m - b.x_m);
  return std::abs(wrapAngle(out_rad - in_rad)) > control_.corner_slow_rad;
}

WheelCommand RouteFollower::wheels(double v_m_s, double yaw_rate_rad_s) const {
  return {(v_m_s - 0.5 * track_m_ * yaw_rate_rad_s) / wheel_radius_m_,
          (v_m_s + 0.5 * track_m_ * yaw_rate_rad_s) / wheel_radius_m_};
}

WheelCommand RouteFollower::turnCommand(double error_rad) const {
  // Wheel speed of a spin at the proportional yaw rate. The rate is kept slow next to the
  // slower wheel's lag (gain × tau well under 1), so the turn creeps onto the heading instead
  // of coasting past it; the minimum keeps the last fraction of a degree from taking forever.
  const double rate = control_.stop_turn_gain * std::abs(error_rad);
  const double wheel = std::clamp(rate * 0.5 * track_m_ / wheel_radius_m_,
                                  control_.stop_min_speed_rad_s, control_.turn_speed_rad_s);
  return error_rad > 0.0 ? WheelCommand{-wheel, wheel} : WheelCommand{wheel, -wheel};
}

void RouteFollower::beginMove(Phase phase) {
  phase_ = phase;
  move_time_s_ = 0.0;
  ++moves_;
}

RouteFollower::LineOffset RouteFollower::lineOffset(const Pose2& pose) const {
  const RoutePoint& p = route_[index_ - 1];
  const double c = std::cos(*p.heading_rad), s = std::sin(*p.heading_rad);
  const double dx = pose.x_m - p.at.x_m, dy = pose.y_m - p.at.y_m;
  return {c * dx + s * dy, -s * dx + c * dy};
}

WheelCommand RouteFollower::settle(const Pose2& pose, double dt_s, std::string* event) {
  const RoutePoint& p = route_[index_ - 1];
  if (p.heading_rad && moves_ < kMaxFineMoves) {
    const double heading_error = wrapAngle(*p.heading_rad - pose.yaw_rad);
    const LineOffset off = lineOffset(pose);
    const double tol = control_.stop_position_tolerance_m;
    if (tol > 0.0 && std::hypot(off.along_m, off.lateral_m) > tol) {
      if (std::abs(heading_error) > kCreepAlignRad) {
        beginMove(Phase::Turn);  // square to the line first; the creep follows
      } else {
        // Creep along the heading's line onto the point, steering out the lateral offset on
        // the way; with the robot less than half a run-up behind the point (or past it) for
        // that, back off to a run-up first.
        const bool run_up = std::abs(off.lateral_m) > 0.5 * tol && off.along_m > -0.5 * kRunUpM;
        creep_to_m_ = run_up ? -kRunUpM : 0.0;
        beginMove(Phase::Creep);
      }
      return fineMove(pose, dt_s);
    }
    if (std::abs(heading_error) > control_.stop_heading_tolerance_rad) {
      beginMove(Phase::Turn);
      return fineMove(pose, dt_s);
    }
  }
  phase_ = Phase::Drive;
  restartController();
  stopped_action_ = p.action;
  if (event) *event = "stopped at point " + std::to_string(index_ - 1);
  return {};
}

WheelCommand RouteFollower::fineMove(const Pose2& pose, double dt_s) {
  move_time_s_ += dt_s;
  const double heading_rad = *route_[index_ - 1].heading_rad;
  if (phase_ == Phase::Turn) {
    const double error_rad = wrapAngle(heading_rad - pose.yaw_rad);
    if (std::abs(error_rad) > control_.stop_heading_tolerance_rad && move_time_s_ < kMoveLimitS)
      return turnCommand(error_rad);
    phase_ = Phase::Halt;
    return {};
  }
  // Creep: a speed proportional to what is left along the line (forwards or backwards), the
  // yaw steered to bring the lateral offset to zero over a short look-ahead.
  const LineOffset off = lineOffset(pose);
  const double left_m = creep_to_m_ - off.along_m;
  if (std::abs(left_m) <= kCreepDoneM || move_time_s_ >= kMoveLimitS) {
    phase_ = Phase::Halt;
    return {};
  }
  const double dir = left_m > 0.0 ? 1.0 : -1.0;
  const double speed_m_s = std::clamp(control_.creep_gain * std::abs(left_m),
                                      control_.stop_min_speed_rad_s * wheel_radius_m_,
                                      control_.creep_speed_rad_s * wheel_radius_m_);
  // Forwards the nose turns towards the line; backwards away from it, so the tail swings in.
  const double steer_rad =
      std::clamp(std::atan(off.lateral_m / kCreepLookaheadM), -kMaxSteerRad, kMaxSteerRad);
  const double yaw_error = wrapAngle(heading_rad - dir * steer_rad - pose.yaw_rad);
  return wheels(dir * speed_m_s, kCreepSteerGain * yaw_error);
}

WheelCommand RouteFollower::step(const Pose2& pose, const WheelSpeeds& measured, double dt_s,
                                 std::string* event) {
  switch (phase_) {
    case Phase::Halt:
      if (std::abs(measured.left_rad_s) >= kStoppedRadS ||
          std::abs(measured.right_rad_s) >= kStoppedRadS)
        return {};
      return settle(pose, dt_s, event);
    case Phase::Creep:
    case Phase::Turn:
      return fineMove(pose, dt_s);
    case Phase::Drive:
      break;
  }
  if (index_ >= route_.size()) return {};
  if (reachedCurrent(pose)) {
    const RoutePoint& p = route_[index_];
    if (event)
      *event = "reached point " + std::to_string(index_) + " action " + std::to_string(p.action);
    ++reached_;
    segment_start_ = p.at;
    const bool halt = p.stop || index_ + 1 == route_.size();
    ++index_;
    controller_->beginSegment();
    if (halt) {
      phase_ = Phase::Halt;
      moves_ = 0;
      return {};
    }
    if (index_ >= route_.size()) return {};
  }
  const RoutePoint& p = route_[index_];
  ControlInput in;
  in.pose = pose;
  in.segment_start = segment_start_;
  in.target = p.at;
  in.stop_at_target = p.stop || index_ + 1 == route_.size() || sharpTurnAhead();
  in.measured = measured;
  in.dt_s = dt_s;
  return controllerStep(in);
}

}  // namespace ab
