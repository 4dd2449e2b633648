// amcl's differential-drive odometry model; see motion_model.hpp.
#include "core/mapping/motion_model.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace ab {
namespace {

double rotationNoiseBase(double rot_rad) {
  return std::min(std::abs(wrapAngle(rot_rad)), std::abs(wrapAngle(rot_rad - std::numbers::pi)));
}

}  // namespace

OdometryStep decomposeOdometry(const Pose2& before, const Pose2& after) {
  const double dx = after.x_m - before.x_m, dy = after.y_m - before.y_m;
  OdometryStep s;
  s.trans_m = std::hypot(dx, dy);
  s.rot1_rad = s.trans_m < 0.01 ? 0.0 : wrapAngle(std::atan2(dy, dx) - before.yaw_rad);
  s.rot2_rad = wrapAngle(after.yaw_rad - before.yaw_rad - s.rot1_rad);
  return s;
}

Pose2 sampleMotion(const Pose2& pose, const OdometryStep& step, const LocalizationParams& p,
                   Rng& rng) {
  const double r1 = rotationNoiseBase(step.rot1_rad), r2 = rotationNoiseBase(step.rot2_rad);
  const double t2 = step.trans_m * step.trans_m;
  const double rot1 =
      step.rot1_rad - rng.normal(0.0, std::sqrt(p.alpha1 * r1 * r1 + p.alpha2 * t2));
  const double trans =
      step.trans_m - rng.normal(0.0, std::sqrt(p.alpha3 * t2 + p.alpha4 * (r1 * r1 + r2 * r2)));
  const double rot2 =
      step.rot2_rad - rng.normal(0.0, std::sqrt(p.alpha1 * r2 * r2 + p.alpha2 * t2));
  const double heading = pose.yaw_rad + rot1;
  return {pose.x_m + trans * std::cos(heading), pose.y_m + trans * std::sin(heading),
          wrapAngle(heading + rot2)};
}

}  // namespace ab
