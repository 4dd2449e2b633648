// The particle filter's odometry motion model; see motion_model.hpp.
#include "robot/mapping/motion_model.hpp"

#include <cmath>

namespace ab {

OdometryStep decomposeOdometry(const Pose2& before, const Pose2& after) {
  const double dx = after.x_m - before.x_m, dy = after.y_m - before.y_m;
  OdometryStep s;
  s.trans_m = std::hypot(dx, dy);
  s.rot1_rad = s.trans_m > 0.0 ? wrapAngle(std::atan2(dy, dx) - before.yaw_rad) : 0.0;
  s.rot2_rad = wrapAngle(after.yaw_rad - before.yaw_rad - s.rot1_rad);
  return s;
}

Pose2 sampleMotion(const Pose2& pose, const OdometryStep& step, const LocalizationParams& p,
                   Rng& rng) {
  const double turn = step.turn_rad(), t2 = step.trans_m * step.trans_m, r2 = turn * turn;
  const double eps_th = rng.normal(0.0, std::sqrt(p.alpha1 * r2 + p.alpha2 * t2));
  const double eps_t = rng.normal(0.0, std::sqrt(p.alpha3 * t2 + p.alpha4 * r2));
  const double heading = pose.yaw_rad + step.rot1_rad + 0.5 * eps_th;
  const double trans = step.trans_m + eps_t;
  return {pose.x_m + trans * std::cos(heading), pose.y_m + trans * std::sin(heading),
          wrapAngle(pose.yaw_rad + turn + eps_th)};
}

}  // namespace ab
