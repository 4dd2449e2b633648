// The path-following controller interface, a component a user may replace: from the pose
// belief, the route segment being followed and the measured wheel speeds to wheel speed
// commands, once per control step. Registered by name in Components::controllers.
#pragma once

#include "robot/api/commands.hpp"
#include "robot/api/component_params.hpp"
#include "robot/api/readings.hpp"
#include "robot/api/robot_knowledge.hpp"
#include "robot/geom/pose2.hpp"

namespace ab {

struct Point2 {
  double x_m = 0.0;
  double y_m = 0.0;
};

struct ControlInput {
  Pose2 pose;                   // belief, odometry frame (origin = start pose, x forward)
  Point2 segment_start;         // the route segment being followed, odometry frame
  Point2 target;                // its end
  bool stop_at_target = false;  // come to rest there (else pass through)
  WheelSpeeds measured;         // from the encoders
  double dt_s = 0.0;            // the control step
};

class Controller {
 public:
  virtual ~Controller() = default;
  // The wheel speed set-points until the next control step. Every call has a new input.
  virtual WheelCommand step(const ControlInput& in) = 0;
  // Called when the route moves on to a new segment.
  virtual void beginSegment() {}
};

// What a controller is made from: the believed wheel radius and track (odometry section) and
// the controller's own parameters (control.params). The built-in stack adds the rest of its
// control section to them as settings (robot/stack/control_params.hpp), which its own
// controllers read; a controller needs only what its schema declares.
struct ControllerContext {
  const OdometryParams& odometry;
  const ComponentParams& params;
};

}  // namespace ab
