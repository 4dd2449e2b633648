// Synchronised trapezoidal joint profiles; see arm_trajectory.hpp.
#include "robot/arm/arm_trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ab {

ArmTrajectory::ArmTrajectory(const JointVector& from, const JointVector& to,
                             const JointVector& max_velocity, const JointVector& max_acceleration)
    : from_(from), to_(to) {
  double v = std::numeric_limits<double>::infinity(), a = v;
  for (int i = 0; i < kArmJointCount; ++i) {
    const double d = std::abs(to[i] - from[i]);
    if (d == 0.0) continue;
    v = std::min(v, max_velocity[i] / d);
    a = std::min(a, max_acceleration[i] / d);
  }
  if (!std::isfinite(v)) return;  // no motion
  accel_ = a;
  if (v * v / a <= 1.0) {  // the rate limit is reached: trapezoid
    peak_rate_ = v;
    ramp_s_ = v / a;
    duration_s_ = 1.0 / v + v / a;
  } else {  // triangle
    peak_rate_ = std::sqrt(a);
    ramp_s_ = 1.0 / std::sqrt(a);
    duration_s_ = 2.0 * ramp_s_;
  }
}

double ArmTrajectory::profile(double t) const {
  if (t <= 0.0) return 0.0;
  if (t >= duration_s_) return 1.0;
  if (t < ramp_s_) return 0.5 * accel_ * t * t;
  const double left = duration_s_ - t;
  if (left < ramp_s_) return 1.0 - 0.5 * accel_ * left * left;
  return 0.5 * accel_ * ramp_s_ * ramp_s_ + peak_rate_ * (t - ramp_s_);
}

double ArmTrajectory::profileRate(double t) const {
  if (t <= 0.0 || t >= duration_s_) return 0.0;
  if (t < ramp_s_) return accel_ * t;
  const double left = duration_s_ - t;
  if (left < ramp_s_) return accel_ * left;
  return peak_rate_;
}

JointVector ArmTrajectory::sample(double t_s) const {
  if (t_s >= duration_s_) return to_;  // exactly the target, not from + Δ·1
  return from_ + (to_ - from_) * profile(t_s);
}

JointVector ArmTrajectory::velocity(double t_s) const { return (to_ - from_) * profileRate(t_s); }

JointVector accelerationLimits(const ArmModel& model, double accel_time_s) {
  return model.velocity() / accel_time_s;
}

}  // namespace ab
