// The robot's beliefs about where it is and what the store looks like: its pose in the world
// frame (odometry from the start pose it is given, or Monte Carlo localisation) and, when
// mapping is on, the occupancy grid it builds from its lidar at that pose.
#pragma once

#include <cstdint>
#include <optional>

#include "core/io/readings.hpp"
#include "core/mapping/occupancy_grid.hpp"
#include "core/mapping/particle_filter.hpp"
#include "core/robot/robot_knowledge.hpp"

namespace ab {

class WorldModel {
 public:
  // `given_start`: the start pose the robot is told (world frame); its odometry frame's origin.
  WorldModel(const RobotKnowledge& knowledge, const Pose2& given_start, std::uint64_t seed);

  // One control step: the odometry pose (odometry frame) and the newest sweep, if any.
  void update(const Pose2& odometry_pose, const LidarScan* scan);

  // The pose belief in the world frame.
  Pose2 pose() const;
  // The same belief in the odometry frame (what routes given in that frame are followed by).
  Pose2 poseInOdometryFrame() const { return given_start_.between(pose()); }
  bool localizing() const { return mcl_.has_value(); }
  const OccupancyGrid* map() const { return map_ ? &*map_ : nullptr; }

 private:
  Pose2 given_start_;
  Pose2 odometry_;
  std::optional<MonteCarloLocalizer> mcl_;
  std::optional<OccupancyGrid> map_;
  int sweeps_since_refresh_ = 0;  // sweeps added to the map since the field was rebuilt
  bool mcl_on_built_map_ = false;
  int refresh_every_ = 10;
  // Map updates (mapping.update_min_*): the pose the last sweep was added at.
  bool sweepIsNews() const;
  double update_min_d_m_;
  double update_min_a_rad_;
  std::optional<Pose2> last_mapped_;
};

}  // namespace ab
