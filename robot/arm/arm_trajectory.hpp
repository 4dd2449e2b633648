// Timed joint motion: a synchronised trapezoidal velocity profile from one joint vector to
// another, so every joint starts and stops together and none exceeds its velocity or
// acceleration limit; an arm move therefore costs simulated seconds.
#pragma once

#include "robot/arm/arm_model.hpp"

namespace ab {

// All joints follow q(t) = from + (to − from)·s(t) with one normalised profile s: 0 → 1. Its
// peak rate V and acceleration A are the largest that keep every joint within its limits
// (V = min v_i/|Δ_i|, A = min a_i/|Δ_i|), so the move takes the least time any synchronised
// straight-line joint move can: T = 1/V + V/A (trapezoid) or 2/√A (triangle, when V²/A > 1).
class ArmTrajectory {
 public:
  ArmTrajectory() = default;  // at rest at zero
  ArmTrajectory(const JointVector& from, const JointVector& to, const JointVector& max_velocity,
                const JointVector& max_acceleration);

  double duration_s() const { return duration_s_; }
  const JointVector& from() const { return from_; }
  const JointVector& to() const { return to_; }
  // t_s since the start; before 0 → from, after the end → to.
  JointVector sample(double t_s) const;
  JointVector velocity(double t_s) const;

 private:
  double profile(double t_s) const;      // s(t)
  double profileRate(double t_s) const;  // ds/dt
  JointVector from_ = JointVector::Zero();
  JointVector to_ = JointVector::Zero();
  double duration_s_ = 0.0;
  double accel_ = 0.0;      // A of s, 1/s²
  double peak_rate_ = 0.0;  // reached rate of s, 1/s
  double ramp_s_ = 0.0;     // duration of each ramp
};

// The documented acceleration limits: each joint reaches its URDF velocity limit in
// `accel_time_s`.
JointVector accelerationLimits(const ArmModel& model, double accel_time_s);

}  // namespace ab
