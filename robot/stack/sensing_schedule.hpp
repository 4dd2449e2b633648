// Sense on demand for the built-in stack's autonomous mission: each sensor enabled through
// SensorPort::enable only while its reading can change what the robot knows. The camera runs
// while a frame could see an unseen shelf front or a mapped block still being confirmed, and
// during the close look. The lidar keeps its sweep times (k / rate_hz) but sweeps only at those
// the map takes (the belief moved mapping.update_min_* since the last sweep added), unless a
// consumer reads every sweep (a localiser that corrects odometry, the safety layer): the map is
// built from the same sweeps at the same poses as with the lidar always on, and the sweeps it
// would drop are not computed. What is disabled is never computed.
#pragma once

#include <Eigen/Core>
#include <functional>

#include "robot/api/robot_knowledge.hpp"
#include "robot/api/sensor_port.hpp"
#include "robot/geom/pose2.hpp"
#include "robot/perception/block_map.hpp"

namespace ab {

class SensingSchedule {
 public:
  // `every_sweep`: some consumer reads every lidar sweep, so the lidar keeps its full rate.
  SensingSchedule(const RobotKnowledge& knowledge, bool every_sweep);

  // Before the step's lidar read at t_s. `sweep_wanted`: the map would take a sweep now.
  void beforeLidar(SensorPort& sensors, double t_s, bool sweep_wanted);
  // Before the step's camera read at t_s. `frame_useful` is asked once per camera period (the
  // question costs a pass over the unseen shelf fronts, a frame a rendering).
  void beforeCamera(SensorPort& sensors, double t_s, const std::function<bool()>& frame_useful);

  int cameraChecks() const { return camera_checks_; }

 private:
  bool lidar_present_;
  bool every_sweep_;
  double lidar_rate_hz_;
  long long next_sweep_index_ = 0;  // the lidar's next sweep time is this / lidar_rate_hz_
  double camera_period_s_;
  bool lidar_on_ = true;  // the stack enables both at their full rates when it starts
  bool camera_on_ = true;
  double next_camera_check_s_ = 0.0;
  int camera_checks_ = 0;
};

// A mapped block not yet seen `confirm_sightings` times lies within range_m of a frame from
// `base` with the head panned by `pan_rad`, inside the camera's horizontal field of view: one
// more frame would refine (or confirm) it. `open(i)` says whether block i is still a target.
bool blockToConfirmInView(const BlockMap& map, const Pose2& base, double pan_rad, double hfov_rad,
                          double range_m, int confirm_sightings,
                          const std::function<bool(int)>& open);

}  // namespace ab
