// Sense on demand; see sensing_schedule.hpp.
#include "robot/stack/sensing_schedule.hpp"

#include <cmath>

namespace ab {
namespace {
// Control-step times are sums of the step; a check due at t must not slip a step by rounding.
constexpr double kScheduleSlack_s = 1e-9;
// The head's pan axis ahead of base_link (TIAGo URDF), in the horizontal plane.
constexpr double kPanAxisAhead_m = 0.128;
}  // namespace

SensingSchedule::SensingSchedule(const RobotKnowledge& knowledge, bool every_sweep)
    : lidar_present_(knowledge.robot.lidar.present),
      every_sweep_(every_sweep),
      lidar_rate_hz_(lidar_present_ ? knowledge.robot.lidar.rate_hz : 0.0),
      camera_period_s_(knowledge.robot.camera.enabled ? 1.0 / knowledge.robot.camera.rate_hz
                                                      : 0.0) {}

void SensingSchedule::beforeLidar(SensorPort& sensors, double t_s, bool sweep_wanted) {
  if (!lidar_present_ || every_sweep_) return;
  // The lidar's own schedule (sim/world/lidar_model.cpp): a sweep at the first read at or after
  // each k / rate_hz. One it does not compute leaves its schedule where it was, so enabled at
  // the next sweep time it sweeps at once, on the same grid.
  const bool due =
      t_s * lidar_rate_hz_ + kScheduleSlack_s >= static_cast<double>(next_sweep_index_);
  if (due)
    next_sweep_index_ =
        static_cast<long long>(std::floor(t_s * lidar_rate_hz_ + kScheduleSlack_s)) + 1;
  const bool on = due && sweep_wanted;
  if (on != lidar_on_) {
    sensors.enable(Sensor::Lidar, on ? 1.0 / lidar_rate_hz_ : 0.0);
    lidar_on_ = on;
  }
}

void SensingSchedule::beforeCamera(SensorPort& sensors, double t_s,
                                   const std::function<bool()>& frame_useful) {
  if (camera_period_s_ > 0.0 && t_s + kScheduleSlack_s >= next_camera_check_s_) {
    next_camera_check_s_ = t_s + camera_period_s_;
    ++camera_checks_;
    const bool useful = frame_useful();
    if (useful != camera_on_) {
      // Enabled again after a pause, the camera takes its frame at once.
      sensors.enable(Sensor::Camera, useful ? camera_period_s_ : 0.0);
      camera_on_ = useful;
    }
  }
}

bool blockToConfirmInView(const BlockMap& map, const Pose2& base, double pan_rad, double hfov_rad,
                          double range_m, int confirm_sightings,
                          const std::function<bool(int)>& open) {
  const double yaw = base.yaw_rad + pan_rad;
  const Eigen::Vector2d axis(std::cos(yaw), std::sin(yaw));
  const Eigen::Vector2d cam(base.x_m + kPanAxisAhead_m * std::cos(base.yaw_rad),
                            base.y_m + kPanAxisAhead_m * std::sin(base.yaw_rad));
  const double cos_half = std::cos(0.5 * hfov_rad);
  const std::vector<MappedBlock>& blocks = map.blocks();
  for (std::size_t i = 0; i < blocks.size(); ++i) {
    if (blocks[i].sightings >= confirm_sightings || !open(static_cast<int>(i))) continue;
    const Eigen::Vector2d v = blocks[i].position_m.head<2>() - cam;
    const double d = v.norm();
    if (d <= range_m && v.dot(axis) >= cos_half * d) return true;
  }
  return false;
}

}  // namespace ab
