// The robot's beliefs about where it is and what the store looks like: its pose in the world
// frame (the registered localiser localization.method: odometry from the start pose it is
// given, Monte Carlo localisation, a user's) and, when mapping is on or the localiser needs it,
// the occupancy grid it builds from its lidar at that pose.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "robot/api/components.hpp"
#include "robot/api/readings.hpp"
#include "robot/api/robot_knowledge.hpp"
#include "robot/mapping/occupancy_grid.hpp"
#include "robot/stack/stack_settings.hpp"

namespace ab {

class WorldModel {
 public:
  // The odometry frame's origin is knowledge.start, the start pose the robot is told; `seed`
  // is the localiser's random stream; `components` gives the localiser (checked at load), made
  // with the localization and mapping sections of `settings` as its settings.
  WorldModel(const RobotKnowledge& knowledge, const StackSettings& settings, std::uint64_t seed,
             const Components& components = builtinComponents());

  // One control step: the odometry pose (odometry frame) and the newest sweep, if any. With
  // `mapping` false the map takes no sweep (nothing will read it again).
  void update(const Pose2& odometry_pose, const LidarScan* scan, bool mapping = true);

  // The pose belief in the world frame.
  Pose2 pose() const { return localizer_->pose(); }
  // The same belief in the odometry frame (what routes given in that frame are followed by).
  Pose2 poseInOdometryFrame() const { return given_start_.between(pose()); }
  // The localiser corrects the odometry (else routes are followed by the odometry itself).
  bool localizing() const { return localizer_->correctsOdometry(); }
  const OccupancyGrid* map() const { return map_ ? &map_->grid : nullptr; }
  // A sweep read with `odometry_pose` would be added to the map (the belief moved
  // mapping.update_min_* since the last sweep added). Exact for a localiser that does not
  // correct odometry (its belief is the given start composed with odometry).
  bool wantsSweepAt(const Pose2& odometry_pose) const {
    return map_ && sweepIsNews(given_start_.compose(odometry_pose));
  }

 private:
  // The built map as the localiser reads it.
  struct Map final : BuiltMap {
    Map(const GridGeometry& geometry, const MappingParams& params) : grid(geometry, params) {}
    CellMap snapshot() const override { return grid.cellMap(); }
    int updates() const override { return sweeps; }
    OccupancyGrid grid;
    int sweeps = 0;
  };
  // Map updates (mapping.update_min_*): the pose the last sweep was added at.
  bool sweepIsNews(const Pose2& belief) const;

  Pose2 given_start_;
  std::string localizer_name_;
  ComponentParams localizer_params_;  // localization.params, its sections as settings
  std::unique_ptr<Localizer> localizer_;
  std::optional<Map> map_;
  double update_min_d_m_;
  double update_min_a_rad_;
  std::optional<Pose2> last_mapped_;
};

}  // namespace ab
