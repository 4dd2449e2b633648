// The path-following controller interface: from the pose belief, the current route segment and
// the measured wheel speeds to wheel speed commands. Controllers are made by makeController().
#pragma once

#include <memory>

#include "core/geom/pose2.hpp"
#include "core/io/commands.hpp"
#include "core/robot/stack_params.hpp"
#include "core/stack/odometry.hpp"

namespace ab {

struct Point2 {
  double x_m = 0.0;
  double y_m = 0.0;
};

struct ControlInput {
  Pose2 pose;                   // belief, odometry frame
  Point2 segment_start;         // the route segment being followed
  Point2 target;                // its end
  bool stop_at_target = false;  // come to rest there (else pass through)
  WheelSpeeds measured;         // from the encoders
  double dt_s = 0.0;
};

class Controller {
 public:
  virtual ~Controller() = default;
  virtual WheelCommand step(const ControlInput& in) = 0;
  // Called when the route moves on to a new segment.
  virtual void beginSegment() {}
};

// The nominal wheel radius and track the controller converts speeds with are the odometry's.
std::unique_ptr<Controller> makeController(const ControlParams& control,
                                           const OdometryParams& odometry);

// Wheel commands that turn the seed's equal-speed command into matched speeds: while the two
// measured wheel speeds differ by more than the tolerance, the faster wheel is commanded the
// slower one's measured speed plus the offset (seed-report: "Autonomous IK with Waypoints").
WheelCommand matchWheelSpeeds(const WheelCommand& cmd, const WheelSpeeds& measured,
                              const ControlParams& control);

}  // namespace ab
