// Wheel odometry as the reference project computed it, from encoder readings (or from the commanded
// speeds, the reference project's first, drifting version), heading from the encoders or the
// compass.
#pragma once

#include "robot/api/commands.hpp"
#include "robot/api/readings.hpp"
#include "robot/api/robot_knowledge.hpp"
#include "robot/geom/pose2.hpp"

namespace ab {


class Odometry {
 public:
  explicit Odometry(const OdometryParams& params) : params_(params) {}

  // Starts a new odometry frame at the robot's current place: pose (0, 0, 0), x forward.
  void reset(const EncoderReading& encoders, const CompassReading& compass);
  // Integrates the motion since the last call. `applied` is the command that was in force over
  // that interval (used only when odometry.source is commands).
  void update(const EncoderReading& encoders, const CompassReading& compass,
              const WheelCommand& applied);

  const Pose2& pose() const { return pose_; }
  // Wheel speeds measured as the reference project did: Δposition / Δt of the encoder readings.
  const WheelSpeeds& measuredSpeeds() const { return measured_; }

 private:
  OdometryParams params_;
  Pose2 pose_;
  WheelSpeeds measured_;
  EncoderReading last_encoders_;
  double compass_at_reset_rad_ = 0.0;
};

}  // namespace ab
