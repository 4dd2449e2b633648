// Drives a route of points in the odometry frame with a controller: segment by segment, coming
// to rest (both measured wheel speeds zero, the reference project's Stop state) where a point asks
// for it, and at a stop with a heading settling onto the point's pose with slow fine moves.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "robot/api/components.hpp"  // and RoutePoint (robot/api/mission.hpp)
#include "robot/stack/controller.hpp"
#include "robot/stack/stack_settings.hpp"

namespace ab {

class RouteFollower {
 public:
  // The controller is control.controller from `components`; it is made anew at each start.
  // Throws std::invalid_argument when no such controller is registered.
  RouteFollower(const ControlParams& control, const OdometryParams& odometry,
                const Components& components = builtinComponents());

  // Starts following `route` from the robot's current belief `from`.
  void start(std::vector<RoutePoint> route, const Point2& from);
  // One control step. `event` is set to a short text when a point is reached or a stop ends.
  WheelCommand step(const Pose2& pose, const WheelSpeeds& measured, double dt_s,
                    std::string* event);

  bool done() const { return index_ >= route_.size() && phase_ == Phase::Drive; }
  // The action of the point where the robot has just come to rest (once per stop), else
  // nullopt. The mission acts on it (the reference project's grasp) before stepping the follower
  // again.
  std::optional<int> takeStop() { return std::exchange(stopped_action_, std::nullopt); }
  int reached() const { return reached_; }

 private:
  // Drive: the controller follows the segment. Halt: zero command until both wheels are at
  // rest. At a stop with a heading, then (each move ends in Halt): Creep (along the heading's
  // line through the point, forwards or backwards, steering out the lateral offset) while the
  // point is farther than the position tolerance; Turn (on the spot to the heading).
  enum class Phase { Drive, Halt, Creep, Turn };
  struct LineOffset {
    double along_m = 0.0;    // ahead of the point along the heading
    double lateral_m = 0.0;  // left of the heading's line through the point
  };

  WheelCommand controllerStep(const ControlInput& in);
  void restartController();  // at a route's start and when a stop ends: the base is at rest
  bool reachedCurrent(const Pose2& pose) const;
  // The route turns by more than control.corner_slow_rad at the current (pass-through) point:
  // the controller approaches it as a stop, the follower does not halt there.
  bool sharpTurnAhead() const;
  // At rest at the current stop: the next fine move, or the end of the stop.
  WheelCommand settle(const Pose2& pose, double dt_s, std::string* event);
  WheelCommand fineMove(const Pose2& pose, double dt_s);
  void beginMove(Phase phase);
  LineOffset lineOffset(const Pose2& pose) const;  // of the current stop with a heading
  // Proportional turn on the spot towards `error_rad`, between the minimum and turn speed.
  WheelCommand turnCommand(double error_rad) const;
  // Wheel speeds for a forward speed and yaw rate with the believed wheel radius and track.
  WheelCommand wheels(double v_m_s, double yaw_rate_rad_s) const;

  ControlParams control_;
  double wheel_radius_m_;
  double track_m_;
  OdometryParams odometry_;
  ComponentParams controller_params_;  // control.params, the section as settings: the controller's
  const ControllerTable& controllers_;   // the registry the controller is made from
  const ControllerTable::Entry* entry_;  // control.controller in it
  std::unique_ptr<Controller> controller_;
  std::vector<RoutePoint> route_;
  std::size_t index_ = 0;
  Point2 segment_start_;
  Phase phase_ = Phase::Drive;
  int reached_ = 0;
  std::optional<int> stopped_action_;
  // The current stop's fine moves.
  double creep_to_m_ = 0.0;  // the creep's goal along the line (0 = the point, < 0 behind it)
  double move_time_s_ = 0.0;
  int moves_ = 0;
};

}  // namespace ab
